#include "validation/qp_kkt_check.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "reference/sparse_csc.hpp"
#include "reference/umfpack_solver.hpp"

namespace loong::validation {
namespace {

// Box bounds, corridor rows and their slacks, general rows (lower and upper side) and the
// slacks of soft general rows.
enum class Kind { kLbu, kUbu, kLbx, kUbx, kG, kS, kLg, kUg, kSl, kSu };

// Index helpers over the view's flat row-major arrays.
struct View {
  const lrti_qp_view& v;
  int gs() const { return v.g_last - v.g_first + 1; }
  double A(int k, int i, int j) const { return v.A[(k * v.nx + i) * v.nx + j]; }
  double B(int k, int i, int j) const { return v.B[(k * v.nx + i) * v.nu + j]; }
  double Q(int k, int i, int j) const {  // lower triangle is the one the QP reads
    return i >= j ? v.Q[(k * v.nx + i) * v.nx + j] : v.Q[(k * v.nx + j) * v.nx + i];
  }
  double R(int k, int i, int j) const {
    return i >= j ? v.R[(k * v.nu + i) * v.nu + j] : v.R[(k * v.nu + j) * v.nu + i];
  }
  double S(int k, int i, int j) const { return v.S[(k * v.nu + i) * v.nx + j]; }
  int bu(int k, int i) const { return k * v.nu + i; }
  int bx(int k, int i) const { return k * v.nbx_a + i; }
  bool has_g(int k) const { return v.ng > 0 && k >= v.g_first && k <= v.g_last; }
  int g(int k, int i) const { return (k - v.g_first) * v.ng_a + i; }
  double D(int k, int i, int j) const { return v.D[g(k, i) * v.ngc_a + j]; }
  double x(int k, int i) const { return v.x[k * v.nx + i]; }
  double u(int k, int i) const { return v.u[k * v.nu + i]; }
  double pi(int k, int i) const { return v.pi[k * v.nx + i]; }
  // General rows of stage k = 0..n (row-major [n+1][ngen_a][nx], [n+1][ngen_a][nu]).
  int e(int k, int i) const { return k * v.ngen_a + i; }
  double Cg(int k, int i, int j) const { return v.Cg[e(k, i) * v.nx + j]; }
  double Dg(int k, int i, int j) const { return k < v.n ? v.Dg[e(k, i) * v.nu + j] : 0.0; }
  bool soft(int k, int i) const { return v.soft_gen[e(k, i)] != 0; }
  // Cg x_k + Dg u_k at the view's solution.
  double gen_row(int k, int i) const {
    double r = 0.0;
    for (int j = 0; j < v.nx; ++j) r += Cg(k, i, j) * x(k, j);
    if (k < v.n)
      for (int j = 0; j < v.nu; ++j) r += Dg(k, i, j) * u(k, j);
    return r;
  }
};

void for_each_inequality(const View& w, const std::function<void(Kind, int, int)>& f) {
  const lrti_qp_view& v = w.v;
  for (int k = 0; k < v.n; ++k)
    for (int i = 0; i < v.nu; ++i) {
      if (v.mask_lbu[w.bu(k, i)]) f(Kind::kLbu, k, i);
      if (v.mask_ubu[w.bu(k, i)]) f(Kind::kUbu, k, i);
    }
  for (int k = 1; k <= v.n; ++k)
    for (int i = 0; i < v.nbx; ++i) {
      if (v.mask_lbx[w.bx(k, i)]) f(Kind::kLbx, k, i);
      if (v.mask_ubx[w.bx(k, i)]) f(Kind::kUbx, k, i);
    }
  for (int k = 1; k <= v.n; ++k)
    if (w.has_g(k))
      for (int i = 0; i < v.ng; ++i)
        if (v.mask_g[w.g(k, i)]) {
          f(Kind::kG, k, i);
          f(Kind::kS, k, i);
        }
  for (int k = 0; k <= v.n; ++k)
    for (int i = 0; i < v.ngen; ++i) {
      if (v.mask_lg[w.e(k, i)]) {
        f(Kind::kLg, k, i);
        if (w.soft(k, i)) f(Kind::kSl, k, i);
      }
      if (v.mask_ug[w.e(k, i)]) {
        f(Kind::kUg, k, i);
        if (w.soft(k, i)) f(Kind::kSu, k, i);
      }
    }
}

// Value c >= 0 of an inequality at the view's solution, and its multiplier.
double constraint_value(const View& w, Kind kind, int k, int i) {
  const lrti_qp_view& v = w.v;
  switch (kind) {
    case Kind::kLbu:
      return w.u(k, i) - v.lbu[w.bu(k, i)];
    case Kind::kUbu:
      return v.ubu[w.bu(k, i)] - w.u(k, i);
    case Kind::kLbx:
      return w.x(k, v.idxbx[i]) - v.lbx[w.bx(k, i)];
    case Kind::kUbx:
      return v.ubx[w.bx(k, i)] - w.x(k, v.idxbx[i]);
    case Kind::kG: {
      double c = v.d[w.g(k, i)] + v.s[w.g(k, i)];
      for (int j = 0; j < v.ngc; ++j) c -= w.D(k, i, j) * w.x(k, j);
      return c;
    }
    case Kind::kS:
      return v.s[w.g(k, i)];
    case Kind::kLg:
      return w.gen_row(k, i) - v.lg[w.e(k, i)] + (w.soft(k, i) ? v.sl[w.e(k, i)] : 0.0);
    case Kind::kUg:
      return v.ug[w.e(k, i)] - w.gen_row(k, i) + (w.soft(k, i) ? v.su[w.e(k, i)] : 0.0);
    case Kind::kSl:
      return v.sl[w.e(k, i)];
    case Kind::kSu:
      return v.su[w.e(k, i)];
  }
  return 0.0;
}

double multiplier(const View& w, Kind kind, int k, int i) {
  const lrti_qp_view& v = w.v;
  switch (kind) {
    case Kind::kLbu:
      return v.lam_lbu[w.bu(k, i)];
    case Kind::kUbu:
      return v.lam_ubu[w.bu(k, i)];
    case Kind::kLbx:
      return v.lam_lbx[w.bx(k, i)];
    case Kind::kUbx:
      return v.lam_ubx[w.bx(k, i)];
    case Kind::kG:
      return v.lam_g[w.g(k, i)];
    case Kind::kS:
      return v.lam_s[w.g(k, i)];
    case Kind::kLg:
      return v.lam_lg[w.e(k, i)];
    case Kind::kUg:
      return v.lam_ug[w.e(k, i)];
    case Kind::kSl:
      return v.lam_sl[w.e(k, i)];
    case Kind::kSu:
      return v.lam_su[w.e(k, i)];
  }
  return 0.0;
}

void residuals(const View& w, QpKktCheck& out) {
  const lrti_qp_view& v = w.v;
  const int nx = v.nx, nu = v.nu, n = v.n;
  std::vector<double> ru(static_cast<std::size_t>(n * nu)),
      rx(static_cast<std::size_t>((n + 1) * nx));
  std::vector<double> rs(static_cast<std::size_t>(std::max(1, w.gs() * v.ng_a)), 0.0);
  // Stationarity of the general rows' slacks, per stage, row and side (lower, upper).
  std::vector<double> rgs(static_cast<std::size_t>(2 * (n + 1) * std::max(1, v.ngen_a)), 0.0);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) {
      double r = v.r[k * nu + i];
      for (int j = 0; j < nu; ++j) r += w.R(k, i, j) * w.u(k, j);
      for (int j = 0; j < nx; ++j) r += w.S(k, i, j) * w.x(k, j) + w.B(k, j, i) * w.pi(k, j);
      ru[static_cast<std::size_t>(k * nu + i)] = r;
    }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i) {
      double r = v.q[k * nx + i] - w.pi(k - 1, i);
      for (int j = 0; j < nx; ++j) r += w.Q(k, i, j) * w.x(k, j);
      if (k < n) {
        for (int j = 0; j < nu; ++j) r += w.S(k, j, i) * w.u(k, j);
        for (int j = 0; j < nx; ++j) r += w.A(k, j, i) * w.pi(k, j);
      }
      rx[static_cast<std::size_t>(k * nx + i)] = r;
    }
  for_each_inequality(w, [&](Kind kind, int k, int i) {
    const double l = multiplier(w, kind, k, i);
    switch (kind) {
      case Kind::kLbu:
        ru[static_cast<std::size_t>(w.bu(k, i))] -= l;
        break;
      case Kind::kUbu:
        ru[static_cast<std::size_t>(w.bu(k, i))] += l;
        break;
      case Kind::kLbx:
        rx[static_cast<std::size_t>(k * nx + v.idxbx[i])] -= l;
        break;
      case Kind::kUbx:
        rx[static_cast<std::size_t>(k * nx + v.idxbx[i])] += l;
        break;
      case Kind::kG:
        for (int j = 0; j < v.ngc; ++j)
          rx[static_cast<std::size_t>(k * nx + j)] += w.D(k, i, j) * l;
        rs[static_cast<std::size_t>(w.g(k, i))] +=
            v.zl[w.g(k, i)] + v.Zl[w.g(k, i)] * v.s[w.g(k, i)] - l;
        break;
      case Kind::kS:
        rs[static_cast<std::size_t>(w.g(k, i))] -= l;
        break;
      case Kind::kLg:
      case Kind::kUg: {
        // -lam_lg (Cg x + Dg u - lg + sl) - lam_ug (ug - Cg x - Dg u + su): gradient -+ lam.
        const double sign = kind == Kind::kLg ? -1.0 : 1.0;
        if (k > 0)  // x_0 is fixed: its row of the gradient is no condition
          for (int j = 0; j < nx; ++j)
            rx[static_cast<std::size_t>(k * nx + j)] += sign * w.Cg(k, i, j) * l;
        if (k < n)
          for (int j = 0; j < nu; ++j)
            ru[static_cast<std::size_t>(k * nu + j)] += sign * w.Dg(k, i, j) * l;
        if (w.soft(k, i)) {
          const int at = w.e(k, i);
          const double sv = kind == Kind::kLg ? v.sl[at] : v.su[at];
          rgs[static_cast<std::size_t>(2 * at + (kind == Kind::kLg ? 0 : 1))] +=
              v.zl_gen[at] + v.Zl_gen[at] * sv - l;
        }
        break;
      }
      case Kind::kSl:
      case Kind::kSu:
        rgs[static_cast<std::size_t>(2 * w.e(k, i) + (kind == Kind::kSl ? 0 : 1))] -= l;
        break;
    }
    const double c = constraint_value(w, kind, k, i);
    out.primal = std::max(out.primal, -c);
    out.dual = std::max(out.dual, -l);
    out.comp = std::max(out.comp, std::abs(l * c));
  });
  for (const auto* r : {&ru, &rx, &rs, &rgs})
    for (double e : *r) out.stat = std::max(out.stat, std::abs(e));
  for (int i = 0; i < nx; ++i) out.dyn = std::max(out.dyn, std::abs(w.x(0, i) - v.x0[i]));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nx; ++i) {
      double e = v.c[k * nx + i] - w.x(k + 1, i);
      for (int j = 0; j < nx; ++j) e += w.A(k, i, j) * w.x(k, j);
      for (int j = 0; j < nu; ++j) e += w.B(k, i, j) * w.u(k, j);
      out.dyn = std::max(out.dyn, std::abs(e));
    }
}

}  // namespace

double QpKktCheck::max_residual() const {
  return std::max({stat / gradient_scale, dyn, primal, dual, comp / gradient_scale});
}

QpKktCheck check_qp(const lrti_qp_view& view) {
  const View w{view};
  const lrti_qp_view& v = view;
  const int nx = v.nx, nu = v.nu, n = v.n, stage = nx + nu;
  QpKktCheck out;
  residuals(w, out);
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i)
      out.gradient_scale = std::max(out.gradient_scale, std::abs(v.q[k * nx + i]));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i)
      out.gradient_scale = std::max(out.gradient_scale, std::abs(v.r[k * nu + i]));

  // Unknowns: [u_0 | x_1 u_1 | ... | x_{N-1} u_{N-1} | x_N], then slacks, then multipliers.
  auto iu = [&](int k, int i) { return k * stage + i; };
  auto ix = [&](int k, int i) { return (k - 1) * stage + nu + i; };
  int nvar = n * stage;
  std::vector<int> is(static_cast<std::size_t>(std::max(1, w.gs() * v.ng_a)), -1);
  for (int k = 1; k <= n; ++k)
    if (w.has_g(k))
      for (int i = 0; i < v.ng; ++i)
        if (v.mask_g[w.g(k, i)]) is[static_cast<std::size_t>(w.g(k, i))] = nvar++;
  // Slacks of the soft general rows' enabled sides: isg[2 e + side] (side 0 lower, 1 upper).
  std::vector<int> isg(static_cast<std::size_t>(2 * (n + 1) * std::max(1, v.ngen_a)), -1);
  for (int k = 0; k <= n; ++k)
    for (int i = 0; i < v.ngen; ++i) {
      if (!w.soft(k, i)) continue;
      if (v.mask_lg[w.e(k, i)]) isg[static_cast<std::size_t>(2 * w.e(k, i))] = nvar++;
      if (v.mask_ug[w.e(k, i)]) isg[static_cast<std::size_t>(2 * w.e(k, i) + 1)] = nvar++;
    }
  std::vector<int> ti, tj;
  std::vector<double> tv, rhs(static_cast<std::size_t>(nvar), 0.0);
  auto add = [&](int i, int j, double val) {
    if (val == 0.0) return;
    ti.push_back(i);
    tj.push_back(j);
    tv.push_back(val);
  };
  auto add_sym = [&](int r, int c, double val) {
    add(r, c, val);
    add(c, r, val);
  };
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) {
      double g = v.r[k * nu + i];
      for (int j = 0; j < nu; ++j) add(iu(k, i), iu(k, j), w.R(k, i, j));
      for (int j = 0; j < nx; ++j) {
        if (k == 0) {
          g += w.S(k, i, j) * v.x0[j];
        } else {
          add_sym(iu(k, i), ix(k, j), w.S(k, i, j));
        }
      }
      rhs[static_cast<std::size_t>(iu(k, i))] = -g;
    }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < nx; ++j) add(ix(k, i), ix(k, j), w.Q(k, i, j));
      rhs[static_cast<std::size_t>(ix(k, i))] = -v.q[k * nx + i];
    }
  for (std::size_t a = 0; a < is.size(); ++a)
    if (is[a] >= 0) {
      add(is[a], is[a], v.Zl[a]);
      rhs[static_cast<std::size_t>(is[a])] = -v.zl[a];
    }
  for (std::size_t a = 0; a < isg.size(); ++a)
    if (isg[a] >= 0) {
      add(isg[a], isg[a], v.Zl_gen[a / 2]);
      rhs[static_cast<std::size_t>(isg[a])] = -v.zl_gen[a / 2];
    }
  int row = nvar;
  std::vector<double> b;
  for (int k = 0; k < n; ++k)  // A x_k + B u_k - x_{k+1} = -c_k
    for (int i = 0; i < nx; ++i) {
      double bi = -v.c[k * nx + i];
      for (int j = 0; j < nx; ++j) {
        if (k == 0) {
          bi -= w.A(k, i, j) * v.x0[j];
        } else {
          add_sym(row, ix(k, j), w.A(k, i, j));
        }
      }
      for (int j = 0; j < nu; ++j) add_sym(row, iu(k, j), w.B(k, i, j));
      add_sym(row, ix(k + 1, i), -1.0);
      b.push_back(bi);
      ++row;
    }
  // Active inequalities (multiplier above the constraint value) as equalities.
  struct Active {
    Kind kind;
    int k, i;
  };
  std::vector<Active> active;
  for_each_inequality(w, [&](Kind kind, int k, int i) {
    if (multiplier(w, kind, k, i) > constraint_value(w, kind, k, i)) active.push_back({kind, k, i});
  });
  const int base_rows = row;
  const std::size_t base_entries = ti.size();
  // The KKT system with the given active constraints as rows after the dynamics.
  auto solve_with = [&](const std::vector<Active>& rows) {
    ti.resize(base_entries);
    tj.resize(base_entries);
    tv.resize(base_entries);
    row = base_rows;
    std::vector<double> full = rhs;
    full.insert(full.end(), b.begin(), b.end());
    for (const Active& a : rows) {
      double bi = 0.0;
      switch (a.kind) {
        case Kind::kLbu:
          add_sym(row, iu(a.k, a.i), 1.0);
          bi = v.lbu[w.bu(a.k, a.i)];
          break;
        case Kind::kUbu:
          add_sym(row, iu(a.k, a.i), 1.0);
          bi = v.ubu[w.bu(a.k, a.i)];
          break;
        case Kind::kLbx:
          add_sym(row, ix(a.k, v.idxbx[a.i]), 1.0);
          bi = v.lbx[w.bx(a.k, a.i)];
          break;
        case Kind::kUbx:
          add_sym(row, ix(a.k, v.idxbx[a.i]), 1.0);
          bi = v.ubx[w.bx(a.k, a.i)];
          break;
        case Kind::kG:
          for (int j = 0; j < v.ngc; ++j) add_sym(row, ix(a.k, j), w.D(a.k, a.i, j));
          add_sym(row, is[static_cast<std::size_t>(w.g(a.k, a.i))], -1.0);
          bi = v.d[w.g(a.k, a.i)];
          break;
        case Kind::kS:
          add_sym(row, is[static_cast<std::size_t>(w.g(a.k, a.i))], 1.0);
          break;
        case Kind::kLg:
        case Kind::kUg: {  // Cg x + Dg u (+ sl | - su) = lg | ug
          const int side = a.kind == Kind::kLg ? 0 : 1;
          const int at = w.e(a.k, a.i);
          bi = side == 0 ? v.lg[at] : v.ug[at];
          for (int j = 0; j < nx; ++j) {
            if (a.k == 0) {
              bi -= w.Cg(0, a.i, j) * v.x0[j];
            } else {
              add_sym(row, ix(a.k, j), w.Cg(a.k, a.i, j));
            }
          }
          if (a.k < n)
            for (int j = 0; j < nu; ++j) add_sym(row, iu(a.k, j), w.Dg(a.k, a.i, j));
          const int sv = isg[static_cast<std::size_t>(2 * at + side)];
          if (sv >= 0) add_sym(row, sv, side == 0 ? 1.0 : -1.0);
          break;
        }
        case Kind::kSl:
        case Kind::kSu:
          add_sym(row,
                  isg[static_cast<std::size_t>(2 * w.e(a.k, a.i) + (a.kind == Kind::kSl ? 0 : 1))],
                  1.0);
          break;
      }
      full.push_back(bi);
      ++row;
    }
    const reference::SparseMatrixCsc kkt =
        reference::SparseMatrixCsc::fromTriplets(row, row, ti, tj, tv);
    return reference::solveSparseUmfpack(
        kkt, Eigen::Map<const Eigen::VectorXd>(full.data(), static_cast<Eigen::Index>(row)));
  };
  out.n_active = static_cast<int>(active.size());
  reference::SparseSolveResult sol = solve_with(active);
  if (!sol.success && sol.singular) {
    // A degenerate active set: some active constraints are linear combinations of the others
    // and the dynamics, so the KKT matrix is singular (an exact zero pivot) although the primal
    // solution is unique (the QP's Hessian is positive definite on the null space of the
    // dynamics); only the multipliers are not. Measured on racer_5inch's corridor_slack
    // cold-start QP: 2 of its 83 active constraints (rotor 4's minimum thrust on stages 13 and
    // 14, where all four rotors sit at the minimum and the pitch rate at its limit). Keep each
    // active constraint only if the system with it and the ones kept before stays regular: the
    // kept rows span the same constraint space, so the primal solution is the same and the
    // dropped constraints hold there (the comparison with the IPM's point below checks it).
    std::vector<Active> kept;
    reference::SparseSolveResult last;
    for (const Active& a : active) {
      kept.push_back(a);
      reference::SparseSolveResult trial = solve_with(kept);
      if (trial.success) {
        last = std::move(trial);
      } else {
        kept.pop_back();
      }
    }
    out.n_dependent = static_cast<int>(active.size() - kept.size());
    sol = kept.empty() ? solve_with(kept) : std::move(last);
  }
  out.dimension = row;
  if (!sol.success) {
    out.failure = "UMFPACK on the fixed-active-set KKT system: " + sol.message;
    return out;
  }
  out.ok = true;
  double diff = 0.0, scale = 1.0;
  auto cmp = [&](double ipm, double lu) {
    diff = std::max(diff, std::abs(ipm - lu));
    scale = std::max(scale, std::abs(lu));
  };
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) cmp(w.u(k, i), sol.solution[iu(k, i)]);
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i) cmp(w.x(k, i), sol.solution[ix(k, i)]);
  for (std::size_t a = 0; a < is.size(); ++a)
    if (is[a] >= 0) cmp(v.s[a], sol.solution[is[a]]);
  for (std::size_t a = 0; a < isg.size(); ++a)
    if (isg[a] >= 0) cmp(a % 2 == 0 ? v.sl[a / 2] : v.su[a / 2], sol.solution[isg[a]]);
  out.max_solution_diff = diff / scale;
  return out;
}

}  // namespace loong::validation

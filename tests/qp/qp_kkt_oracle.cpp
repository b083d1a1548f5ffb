#include "qp_kkt_oracle.h"

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace loong::qp_test {

namespace {

std::size_t sz(int n) {
  return static_cast<std::size_t>(n);
}

// Calls f(kind, k, i, ...) for every enabled inequality; used by the oracle and the residuals so
// both see the same constraint list. Constraint value c >= 0 is computed by the callers.
enum class Kind { kLbu, kUbu, kLbx, kUbx, kG, kS };

// c(w) >= 0 value of inequality (kind, k, i) at the point s.
double constraint_value(const Problem& p, const Solution& s, Kind kind, int k, int i) {
  const int nx = p.nx(), nu = p.nu();
  switch (kind) {
    case Kind::kLbu:
      return s.u[sz(k * nu + i)] - p.lbu[p.u_at(k, i)];
    case Kind::kUbu:
      return p.ubu[p.u_at(k, i)] - s.u[sz(k * nu + i)];
    case Kind::kLbx:
      return s.x[sz(k * nx + p.inst->idxbx[i])] - p.lbx[p.bx_at(k, i)];
    case Kind::kUbx:
      return p.ubx[p.bx_at(k, i)] - s.x[sz(k * nx + p.inst->idxbx[i])];
    case Kind::kG: {
      double v = p.d[p.g_at(k, i)] + s.s[p.g_at(k, i)];
      for (int j = 0; j < p.ngc(); ++j) v -= p.dv(k, i, j) * s.x[sz(k * nx + j)];
      return v;
    }
    case Kind::kS:
      return s.s[p.g_at(k, i)];
  }
  return 0.0;
}

double& multiplier(Solution& s, const Problem& p, Kind kind, int k, int i) {
  switch (kind) {
    case Kind::kLbu:
      return s.lam_lbu[p.u_at(k, i)];
    case Kind::kUbu:
      return s.lam_ubu[p.u_at(k, i)];
    case Kind::kLbx:
      return s.lam_lbx[p.bx_at(k, i)];
    case Kind::kUbx:
      return s.lam_ubx[p.bx_at(k, i)];
    case Kind::kG:
      return s.lam_g[p.g_at(k, i)];
    case Kind::kS:
      return s.lam_s[p.g_at(k, i)];
  }
  return s.lam_s[0];
}

// Visits every inequality with its enable flag.
void for_each_inequality(const Problem& p, const std::function<void(Kind, int, int, bool)>& f) {
  for (int k = 0; k < p.n(); ++k)
    for (int i = 0; i < p.nu(); ++i) {
      f(Kind::kLbu, k, i, p.mask_lbu[p.u_at(k, i)] != 0);
      f(Kind::kUbu, k, i, p.mask_ubu[p.u_at(k, i)] != 0);
    }
  for (int k = 1; k <= p.n(); ++k)
    for (int i = 0; i < p.nbx(); ++i) {
      f(Kind::kLbx, k, i, p.mask_lbx[p.bx_at(k, i)] != 0);
      f(Kind::kUbx, k, i, p.mask_ubx[p.bx_at(k, i)] != 0);
    }
  for (int k = 1; k <= p.n(); ++k)
    if (p.has_g(k))
      for (int i = 0; i < p.ng(); ++i) {
        f(Kind::kG, k, i, p.mask_g[p.g_at(k, i)] != 0);
        f(Kind::kS, k, i, p.mask_g[p.g_at(k, i)] != 0);
      }
}

// Stationarity residual vectors (u, x, s) at a primal-dual point.
void stationarity(const Problem& p, const Solution& s, std::vector<double>& ru,
                  std::vector<double>& rx, std::vector<double>& rs) {
  const int nx = p.nx(), nu = p.nu(), n = p.n();
  ru.assign(sz(n * nu), 0.0);
  rx.assign(sz((n + 1) * nx), 0.0);
  rs.assign(s.s.size(), 0.0);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) {
      double v = p.r[sz(k * nu + i)];
      for (int j = 0; j < nu; ++j) v += p.rsym(k, i, j) * s.u[sz(k * nu + j)];
      for (int j = 0; j < nx; ++j) v += p.sv(k, i, j) * s.x[sz(k * nx + j)];
      for (int j = 0; j < nx; ++j) v += p.bv(k, j, i) * s.pi[sz(k * nx + j)];
      ru[sz(k * nu + i)] = v;
    }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i) {
      double v = p.q[sz(k * nx + i)] - s.pi[sz((k - 1) * nx + i)];
      for (int j = 0; j < nx; ++j) v += p.qsym(k, i, j) * s.x[sz(k * nx + j)];
      if (k < n) {
        for (int j = 0; j < nu; ++j) v += p.sv(k, j, i) * s.u[sz(k * nu + j)];
        for (int j = 0; j < nx; ++j) v += p.av(k, j, i) * s.pi[sz(k * nx + j)];
      }
      rx[sz(k * nx + i)] = v;
    }
  for (int k = 1; k <= n; ++k)
    if (p.has_g(k))
      for (int i = 0; i < p.ng(); ++i) {
        const std::size_t at = p.g_at(k, i);
        rs[at] = p.zl[at] + p.Zl[at] * s.s[at];
      }
  Solution lam = s;  // only for multiplier() access
  for_each_inequality(p, [&](Kind kind, int k, int i, bool on) {
    if (!on) return;
    const double l = multiplier(lam, p, kind, k, i);
    switch (kind) {
      case Kind::kLbu:
        ru[sz(k * nu + i)] -= l;
        break;
      case Kind::kUbu:
        ru[sz(k * nu + i)] += l;
        break;
      case Kind::kLbx:
        rx[sz(k * nx + p.inst->idxbx[i])] -= l;
        break;
      case Kind::kUbx:
        rx[sz(k * nx + p.inst->idxbx[i])] += l;
        break;
      case Kind::kG:
        for (int j = 0; j < p.ngc(); ++j) rx[sz(k * nx + j)] += p.dv(k, i, j) * l;
        rs[p.g_at(k, i)] -= l;
        break;
      case Kind::kS:
        rs[p.g_at(k, i)] -= l;
        break;
    }
  });
  for (int k = 1; k <= n; ++k)
    if (p.has_g(k))
      for (int i = 0; i < p.ng(); ++i)
        if (!p.mask_g[p.g_at(k, i)]) rs[p.g_at(k, i)] = 0.0;  // no slack variable exists
}

double inf_norm(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

double KktResiduals::max() const {
  return std::max({stat, dyn, primal, dual, comp, disabled_multiplier});
}

KktResiduals kkt_residuals(const Problem& p, const Solution& s) {
  KktResiduals res;
  const int nx = p.nx(), nu = p.nu(), n = p.n();
  std::vector<double> ru, rx, rs;
  stationarity(p, s, ru, rx, rs);
  res.stat = std::max({inf_norm(ru), inf_norm(rx), inf_norm(rs)});
  for (int i = 0; i < nx; ++i) res.dyn = std::max(res.dyn, std::fabs(s.x[sz(i)] - p.x0[sz(i)]));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nx; ++i) {
      double v = p.c[sz(k * nx + i)] - s.x[sz((k + 1) * nx + i)];
      for (int j = 0; j < nx; ++j) v += p.av(k, i, j) * s.x[sz(k * nx + j)];
      for (int j = 0; j < nu; ++j) v += p.bv(k, i, j) * s.u[sz(k * nu + j)];
      res.dyn = std::max(res.dyn, std::fabs(v));
    }
  Solution lam = s;
  for_each_inequality(p, [&](Kind kind, int k, int i, bool on) {
    const double l = multiplier(lam, p, kind, k, i);
    if (!on) {
      res.disabled_multiplier = std::max(res.disabled_multiplier, std::fabs(l));
      return;
    }
    const double c = constraint_value(p, s, kind, k, i);
    res.primal = std::max(res.primal, -c);
    res.dual = std::max(res.dual, -l);
    res.comp = std::max(res.comp, std::fabs(l * c));
  });
  return res;
}

OracleResult solve_fixed_active_set(const Problem& p, const Solution& cand) {
  OracleResult out;
  const int nx = p.nx(), nu = p.nu(), n = p.n();
  const int stage = nu + nx;
  auto iu = [&](int k, int i) { return k * stage + i; };
  auto ix = [&](int k, int i) { return (k - 1) * stage + nu + i; };
  // Slack variables only for enabled soft rows.
  std::vector<int> is(cand.s.size(), -1);
  int nvar = n * stage;
  for (int k = 1; k <= n; ++k)
    if (p.has_g(k))
      for (int i = 0; i < p.ng(); ++i)
        if (p.mask_g[p.g_at(k, i)]) is[p.g_at(k, i)] = nvar++;

  std::vector<int> Ti, Tj;
  std::vector<double> Tx, rhs(sz(nvar), 0.0);
  auto add = [&](int i, int j, double v) {
    if (v == 0.0) return;
    Ti.push_back(i);
    Tj.push_back(j);
    Tx.push_back(v);
  };
  // Hessian and gradient (x_0 fixed: S_0 x_0 moves to the gradient of u_0).
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) {
      double g = p.r[sz(k * nu + i)];
      for (int j = 0; j < nu; ++j) add(iu(k, i), iu(k, j), p.rsym(k, i, j));
      for (int j = 0; j < nx; ++j) {
        if (k == 0) {
          g += p.sv(k, i, j) * p.x0[sz(j)];
        } else {
          add(iu(k, i), ix(k, j), p.sv(k, i, j));
          add(ix(k, j), iu(k, i), p.sv(k, i, j));
        }
      }
      rhs[sz(iu(k, i))] = -g;
    }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < nx; ++j) add(ix(k, i), ix(k, j), p.qsym(k, i, j));
      rhs[sz(ix(k, i))] = -p.q[sz(k * nx + i)];
    }
  for (std::size_t a = 0; a < is.size(); ++a)
    if (is[a] >= 0) {
      add(is[a], is[a], p.Zl[a]);
      rhs[sz(is[a])] = -p.zl[a];
    }
  // Constraint rows J w = b, appended after the variables; multiplier y.
  int row = nvar;
  std::vector<double> b;
  auto add_row_entry = [&](int r, int col, double v) {
    add(r, col, v);
    add(col, r, v);
  };
  for (int k = 0; k < n; ++k)  // A x_k + B u_k - x_{k+1} = -c_k   (y = pi_k)
    for (int i = 0; i < nx; ++i) {
      double bi = -p.c[sz(k * nx + i)];
      for (int j = 0; j < nx; ++j) {
        if (k == 0)
          bi -= p.av(k, i, j) * p.x0[sz(j)];
        else
          add_row_entry(row, ix(k, j), p.av(k, i, j));
      }
      for (int j = 0; j < nu; ++j) add_row_entry(row, iu(k, j), p.bv(k, i, j));
      add_row_entry(row, ix(k + 1, i), -1.0);
      b.push_back(bi);
      ++row;
    }
  struct ActiveRow {
    Kind kind;
    int k, i, row;
  };
  std::vector<ActiveRow> active;
  Solution cand_copy = cand;
  for_each_inequality(p, [&](Kind kind, int k, int i, bool on) {
    if (!on) return;
    const double c = constraint_value(p, cand, kind, k, i);
    const double l = multiplier(cand_copy, p, kind, k, i);
    if (!(l > c)) return;  // inactive: multiplier below the slack
    // Row: grad(c)' w = -const, multiplier y = -lam.
    double bi = 0.0;
    switch (kind) {
      case Kind::kLbu:
        add_row_entry(row, iu(k, i), 1.0);
        bi = p.lbu[p.u_at(k, i)];
        break;
      case Kind::kUbu:
        add_row_entry(row, iu(k, i), -1.0);
        bi = -p.ubu[p.u_at(k, i)];
        break;
      case Kind::kLbx:
        add_row_entry(row, ix(k, p.inst->idxbx[i]), 1.0);
        bi = p.lbx[p.bx_at(k, i)];
        break;
      case Kind::kUbx:
        add_row_entry(row, ix(k, p.inst->idxbx[i]), -1.0);
        bi = -p.ubx[p.bx_at(k, i)];
        break;
      case Kind::kG:
        for (int j = 0; j < p.ngc(); ++j) add_row_entry(row, ix(k, j), -p.dv(k, i, j));
        add_row_entry(row, is[p.g_at(k, i)], 1.0);
        bi = -p.d[p.g_at(k, i)];
        break;
      case Kind::kS:
        add_row_entry(row, is[p.g_at(k, i)], 1.0);
        bi = 0.0;
        break;
    }
    active.push_back({kind, k, i, row});
    b.push_back(bi);
    ++row;
  });
  out.n_active = static_cast<int>(active.size());
  const int dim = row;
  rhs.insert(rhs.end(), b.begin(), b.end());

  std::vector<int> Ap(sz(dim + 1)), Ai(Tx.size());
  std::vector<double> Ax(Tx.size()), sol(sz(dim), 0.0);
  int st = umfpack_di_triplet_to_col(dim, dim, static_cast<int>(Tx.size()), Ti.data(), Tj.data(),
                                     Tx.data(), Ap.data(), Ai.data(), Ax.data(), nullptr);
  if (st != UMFPACK_OK) {
    out.message = "umfpack_di_triplet_to_col failed: " + std::to_string(st);
    return out;
  }
  void *symbolic = nullptr, *numeric = nullptr;
  st = umfpack_di_symbolic(dim, dim, Ap.data(), Ai.data(), Ax.data(), &symbolic, nullptr, nullptr);
  if (st == UMFPACK_OK)
    st = umfpack_di_numeric(Ap.data(), Ai.data(), Ax.data(), symbolic, &numeric, nullptr, nullptr);
  if (st == UMFPACK_OK)
    st = umfpack_di_solve(UMFPACK_A, Ap.data(), Ai.data(), Ax.data(), sol.data(), rhs.data(),
                          numeric, nullptr, nullptr);
  if (symbolic) umfpack_di_free_symbolic(&symbolic);
  if (numeric) umfpack_di_free_numeric(&numeric);
  if (st != UMFPACK_OK) {
    out.message = "UMFPACK failed (singular KKT?): status " + std::to_string(st);
    return out;
  }
  // Unpack into a Solution with the candidate's shapes.
  Solution& o = out.sol;
  o = cand;
  std::fill(o.lam_lbu.begin(), o.lam_lbu.end(), 0.0);
  std::fill(o.lam_ubu.begin(), o.lam_ubu.end(), 0.0);
  std::fill(o.lam_lbx.begin(), o.lam_lbx.end(), 0.0);
  std::fill(o.lam_ubx.begin(), o.lam_ubx.end(), 0.0);
  std::fill(o.lam_g.begin(), o.lam_g.end(), 0.0);
  std::fill(o.lam_s.begin(), o.lam_s.end(), 0.0);
  std::fill(o.s.begin(), o.s.end(), 0.0);
  for (int i = 0; i < nx; ++i) o.x[sz(i)] = p.x0[sz(i)];
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < nu; ++i) o.u[sz(k * nu + i)] = sol[sz(iu(k, i))];
    for (int i = 0; i < nx; ++i) o.x[sz((k + 1) * nx + i)] = sol[sz(ix(k + 1, i))];
    for (int i = 0; i < nx; ++i) o.pi[sz(k * nx + i)] = sol[sz(nvar + k * nx + i)];
  }
  for (std::size_t a = 0; a < is.size(); ++a)
    if (is[a] >= 0) o.s[a] = sol[sz(is[a])];
  for (const ActiveRow& ar : active) multiplier(o, p, ar.kind, ar.k, ar.i) = -sol[sz(ar.row)];
  out.ok = true;
  return out;
}

double max_difference(const Solution& a, const Solution& b) {
  double m = 0.0;
  auto cmp = [&](const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) {
      m = INFINITY;
      return;
    }
    for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, std::fabs(x[i] - y[i]));
  };
  cmp(a.x, b.x);
  cmp(a.u, b.u);
  cmp(a.pi, b.pi);
  cmp(a.lam_lbu, b.lam_lbu);
  cmp(a.lam_ubu, b.lam_ubu);
  cmp(a.lam_lbx, b.lam_lbx);
  cmp(a.lam_ubx, b.lam_ubx);
  cmp(a.lam_g, b.lam_g);
  cmp(a.s, b.s);
  cmp(a.lam_s, b.lam_s);
  return m;
}

double max_abs(const Solution& a) {
  double m = 0.0;
  for (const auto* v : {&a.x, &a.u, &a.pi, &a.lam_lbu, &a.lam_ubu, &a.lam_lbx, &a.lam_ubx, &a.lam_g,
                        &a.s, &a.lam_s})
    m = std::max(m, inf_norm(*v));
  return m;
}

}  // namespace loong::qp_test

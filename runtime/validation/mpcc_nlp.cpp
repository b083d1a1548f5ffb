#include "validation/mpcc_nlp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace loong::validation {
namespace {

using Eigen::VectorXd;

// One NLP row of a general constraint (ocp::StageConstraint) on one stage: a hard row is one
// two-sided row lo <= h <= hi; each side of a soft row is its own row with its own slack,
// h + sl >= lo and h - su <= hi (sl, su >= 0, cost l1 s + l2/2 s^2).
struct GenRow {
  int k = 0, i = 0;
  int side = 0;    // 0 hard (both sides), -1 soft lower, +1 soft upper
  int slack = -1;  // index among the general-row slacks, -1 for a hard row
};

// Union of two structural patterns of the same shape, as a lower triangle when `lower`.
sym::Sparsity pattern_union(const sym::Sparsity& a, const sym::Sparsity& b, int rows, int cols,
                            bool lower) {
  sym::Mat m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      if ((a.rows > 0 && a.has(i, j)) || (b.rows > 0 && i < b.rows && j < b.cols && b.has(i, j)))
        m(i, j) = 1.0;
  return lower ? sym::Sparsity::of_lower(m) : sym::Sparsity::of(m);
}

// Index bookkeeping of the NLP variables and constraints.
struct Layout {
  int nx, nu, np, n, nz;
  int first_g = 1, cols = 0;
  std::vector<int> rows;         // enabled corridor rows per corridor stage
  std::vector<int> slack_start;  // first slack variable of each corridor stage
  int n_slack = 0;
  std::vector<GenRow> gen;  // general rows, stage by stage, in the description's order
  int n_gen_slack = 0;
  int nc = 0;  // constraints in the description
  // Lower-triangle Hessian patterns of a stage block (nz x nz) and of the terminal block
  // (nx x nx): the NLP stage's and the general rows' (d2(mu'h)/dz2) together.
  sym::Sparsity stage_hess, terminal_hess;

  Layout(const ReferenceCode& ref, const MpccCase& c) : Layout(ref.mpcc.problem, c) {
    stage_hess = pattern_union(ref.nlp_hess, ref.constr_hess_pattern, nz, nz, true);
    terminal_hess = pattern_union(ref.nlp_terminal_hess, ref.constr_hess_pattern, nx, nx, true);
  }
  Layout(const ocp::OcpProblem& pb, const MpccCase& c)
      : nx(pb.nx()), nu(pb.nu()), np(pb.np()), n(pb.horizon), nz(pb.nx() + pb.nu()) {
    const ocp::SoftRows& sr = pb.soft_rows;
    if (c.x0.size() != nx) throw std::invalid_argument("case " + c.name + ": x0 has wrong size");
    if (c.params.rows() != np || c.params.cols() != n + 1) {
      throw std::invalid_argument("case " + c.name + ": params must be np x (N + 1)");
    }
    if (c.D.size() != c.d.size()) throw std::invalid_argument("case " + c.name + ": D/d sizes");
    const int n_stages = sr.rows > 0 ? sr.last_stage - sr.first_stage + 1 : 0;
    if (static_cast<int>(c.D.size()) > n_stages) {
      throw std::invalid_argument("case " + c.name + ": corridor on more stages than the OCP has");
    }
    first_g = sr.first_stage;
    cols = sr.cols;
    for (std::size_t i = 0; i < c.D.size(); ++i) {
      const int r = static_cast<int>(c.D[i].rows());
      if (r > sr.rows || c.D[i].cols() != cols || c.d[i].size() != r) {
        throw std::invalid_argument("case " + c.name + ": corridor stage " +
                                    std::to_string(first_g + static_cast<int>(i)) +
                                    " has a D/d of the wrong shape or too many rows");
      }
      slack_start.push_back(slack_vars());
      rows.push_back(r);
      n_slack += r;
    }
    nc = static_cast<int>(pb.constraints.size());
    for (int k = 0; k <= n; ++k)
      for (int i = 0; i < nc; ++i) {
        const ocp::StageConstraint& sc = pb.constraints[static_cast<std::size_t>(i)];
        if (k < sc.first_stage || k > sc.last_stage) continue;
        if (!sc.soft) {
          gen.push_back({k, i, 0, -1});
          continue;
        }
        if (std::isfinite(sc.lower)) gen.push_back({k, i, -1, n_gen_slack++});
        if (std::isfinite(sc.upper)) gen.push_back({k, i, +1, n_gen_slack++});
      }
  }
  int slack_vars() const { return n_slack; }
  int var_x(int k) const { return k * nz; }
  int var_u(int k) const { return k * nz + nx; }
  int var_s0() const { return n * nz + nx; }
  int var_gs0() const { return var_s0() + n_slack; }
  int n_vars() const { return var_gs0() + n_gen_slack; }
  int n_dyn() const { return n * nx; }
  int row_gen0() const { return n_dyn() + n_slack; }
  int n_cons() const { return row_gen0() + static_cast<int>(gen.size()); }
};

// h, C = dh/dx (nc x nx), D = dh/du (nc x nu) of every general row at stage k of w (stage N:
// u = 0, its rows do not depend on u).
struct GenValues {
  VectorXd h;
  Eigen::MatrixXd C, D;
};

GenValues gen_call(const ReferenceCode& ref, const Layout& L, const VectorXd& w, const MpccCase& c,
                   int k, bool jacobians) {
  GenValues g;
  g.h = VectorXd::Zero(L.nc);
  // Row-major outputs: map as the transposes of column-major nx x nc / nu x nc.
  Eigen::MatrixXd ct = Eigen::MatrixXd::Zero(L.nx, L.nc), dt = Eigen::MatrixXd::Zero(L.nu, L.nc);
  const VectorXd p = c.params.col(k);
  const VectorXd zero_u = VectorXd::Zero(L.nu);
  const double* in[3] = {w.data() + L.var_x(k), k < L.n ? w.data() + L.var_u(k) : zero_u.data(),
                         p.data()};
  double* out[3] = {g.h.data(), jacobians ? ct.data() : nullptr, jacobians ? dt.data() : nullptr};
  ref.constr(in, out);
  if (jacobians) {
    g.C = ct.transpose();
    g.D = dt.transpose();
  }
  return g;
}

// The slacks of the soft general rows that hold them at (x, u): max(0, lo - h), max(0, h - hi)
// (the smallest, what the generated SQP uses too).
void set_gen_slacks(const ReferenceCode& ref, const Layout& L, const MpccCase& c, VectorXd& w) {
  const ocp::OcpProblem& pb = ref.mpcc.problem;
  int last_k = -1;
  GenValues g;
  for (const GenRow& r : L.gen) {
    if (r.slack < 0) continue;
    if (r.k != last_k) {
      g = gen_call(ref, L, w, c, r.k, false);
      last_k = r.k;
    }
    const ocp::StageConstraint& sc = pb.constraints[static_cast<std::size_t>(r.i)];
    w[L.var_gs0() + r.slack] =
        r.side < 0 ? std::max(0.0, sc.lower - g.h[r.i]) : std::max(0.0, g.h[r.i] - sc.upper);
  }
}

struct StageCall {
  double cost = 0.0;
  VectorXd grad, F, jac, hess;
};

// Evaluates the NLP stage function; `need` selects outputs (cost, grad, F, J, H).
// d2(mu'h)/dz2 of the general rows at stage k (nz x nz, z = [x; u]; full symmetric).
Eigen::MatrixXd gen_hessian(const ReferenceCode& ref, const Layout& L, const VectorXd& w,
                            const MpccCase& c, int k, const VectorXd& mu) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(L.nz, L.nz);
  if (L.nc == 0 || mu.cwiseAbs().maxCoeff() == 0.0) return H;
  const VectorXd p = c.params.col(k);
  const VectorXd zero_u = VectorXd::Zero(L.nu);
  Eigen::MatrixXd Q(L.nx, L.nx), S(L.nx, L.nu), R(L.nu, L.nu);  // S here is the transpose
  const double* in[4] = {w.data() + L.var_x(k), k < L.n ? w.data() + L.var_u(k) : zero_u.data(),
                         p.data(), mu.data()};
  double* out[3] = {Q.data(), S.data(), R.data()};
  ref.constr_hess(in, out);
  H.topLeftCorner(L.nx, L.nx) = Q.transpose();
  H.block(L.nx, 0, L.nu, L.nx) = S.transpose();
  H.block(0, L.nx, L.nx, L.nu) = S;
  H.bottomRightCorner(L.nu, L.nu) = R.transpose();
  return H;
}

StageCall stage_call(const ReferenceCode& ref, const Layout& L, const VectorXd& w,
                     const MpccCase& c, int k, double sigma, const double* lambda,
                     std::array<bool, 5> need, const VectorXd* gen_mu = nullptr) {
  StageCall r;
  const VectorXd p = c.params.col(k);
  const VectorXd zero = VectorXd::Zero(L.nx);
  NlpStageValues v = ref.nlp_stage(w.data() + L.var_x(k), w.data() + L.var_u(k), p.data(), sigma,
                                   lambda != nullptr ? lambda : zero.data(),
                                   {need[0], need[1], need[2], need[3], need[4]});
  r.cost = v.cost;
  r.grad = std::move(v.grad);
  r.F = std::move(v.F);
  // The dense J and H in the order of the structure declared to Ipopt (CSC, lower H).
  auto gather = [](const sym::Sparsity& s, const Eigen::MatrixXd& m, VectorXd& to) {
    to.resize(s.nnz());
    for (int col = 0; col < s.cols; ++col)
      for (int e = s.colptr[col]; e < s.colptr[col + 1]; ++e) to[e] = m(s.rowind[e], col);
  };
  if (need[3]) gather(ref.nlp_jac, v.J, r.jac);
  if (need[4]) {
    if (gen_mu != nullptr) v.H += gen_hessian(ref, L, w, c, k, *gen_mu);
    gather(L.stage_hess, v.H, r.hess);
  }
  return r;
}

StageCall terminal_call(const ReferenceCode& ref, const Layout& L, const VectorXd& w,
                        const MpccCase& c, double sigma, std::array<bool, 3> need,
                        const VectorXd* gen_mu = nullptr) {
  StageCall r;
  r.grad.resize(L.nx);
  VectorXd own(ref.nlp_terminal_hess.nnz());
  const VectorXd p = c.params.col(L.n);
  const double* in[3] = {w.data() + L.var_x(L.n), p.data(), &sigma};
  double* out[3] = {need[0] ? &r.cost : nullptr, need[1] ? r.grad.data() : nullptr,
                    need[2] ? own.data() : nullptr};
  ref.nlp_terminal(in, out);
  if (need[2]) {  // the terminal cost's lower triangle, plus the general rows' on stage N
    const sym::Sparsity& s = ref.nlp_terminal_hess;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(L.nx, L.nx);
    for (int col = 0; col < s.cols; ++col)
      for (int e = s.colptr[col]; e < s.colptr[col + 1]; ++e) H(s.rowind[e], col) = own[e];
    if (gen_mu != nullptr) H += gen_hessian(ref, L, w, c, L.n, *gen_mu).topLeftCorner(L.nx, L.nx);
    const sym::Sparsity& t = L.terminal_hess;
    r.hess.resize(t.nnz());
    for (int col = 0; col < t.cols; ++col)
      for (int e = t.colptr[col]; e < t.colptr[col + 1]; ++e) r.hess[e] = H(t.rowind[e], col);
  }
  return r;
}

double slack_cost(const ocp::SoftRows& sr, const VectorXd& w, const Layout& L) {
  double s = 0.0;
  for (int i = 0; i < L.n_slack; ++i) {
    const double v = w[L.var_s0() + i];
    s += sr.l1_weight * v + 0.5 * sr.l2_weight * v * v;
  }
  return s;
}

double gen_slack_cost(const ocp::OcpProblem& pb, const VectorXd& w, const Layout& L) {
  double s = 0.0;
  for (const GenRow& r : L.gen) {
    if (r.slack < 0) continue;
    const ocp::StageConstraint& sc = pb.constraints[static_cast<std::size_t>(r.i)];
    const double v = w[L.var_gs0() + r.slack];
    s += sc.l1_weight * v + 0.5 * sc.l2_weight * v * v;
  }
  return s;
}

double objective(const ReferenceCode& ref, const Layout& L, const MpccCase& c, const VectorXd& w) {
  double f = 0.0;
  for (int k = 0; k < L.n; ++k) {
    f += stage_call(ref, L, w, c, k, 1.0, nullptr, {true, false, false, false, false}).cost;
  }
  f += terminal_call(ref, L, w, c, 1.0, {true, false, false}).cost;
  return f + slack_cost(ref.mpcc.problem.soft_rows, w, L) + gen_slack_cost(ref.mpcc.problem, w, L);
}

// The NLP point of a trajectory with its corridor slacks; the general rows' slacks are the
// smallest that hold them (set_gen_slacks).
VectorXd pack(const ReferenceCode& ref, const MpccCase& c, const Layout& L,
              const Eigen::MatrixXd& x, const Eigen::MatrixXd& u,
              const std::vector<VectorXd>& slack) {
  VectorXd w = VectorXd::Zero(L.n_vars());
  for (int k = 0; k <= L.n; ++k) w.segment(L.var_x(k), L.nx) = x.col(k);
  for (int k = 0; k < L.n; ++k) w.segment(L.var_u(k), L.nu) = u.col(k);
  for (std::size_t i = 0; i < slack.size() && i < L.rows.size(); ++i) {
    const int r = std::min<int>(L.rows[i], static_cast<int>(slack[i].size()));
    w.segment(L.var_s0() + L.slack_start[i], r) = slack[i].head(r);
  }
  set_gen_slacks(ref, L, c, w);
  return w;
}

}  // namespace

reference::IpoptOptions reference_ipopt_options() {
  reference::IpoptOptions o;
  o.tolerance = 1e-12;
  o.max_iterations = 500;
  o.string_options.emplace_back("hessian_approximation", "exact");
  o.string_options.emplace_back("mu_strategy", "adaptive");
  // Ipopt relaxes every bound by default by 1e-8 max(1, |bound|): the corridor slacks could
  // then go to -1e-8, which an L1 penalty of 1e6 per row rewards with -0.01 of cost per row (a
  // 1e-6 relative cost gap on the active-corridor case). The reference solves the exact NLP.
  o.numeric_options.emplace_back("bound_relax_factor", 0.0);
  return o;
}

double mpcc_objective(const ReferenceCode& ref, const MpccCase& c, const Eigen::MatrixXd& x,
                      const Eigen::MatrixXd& u, const std::vector<VectorXd>& slack) {
  const Layout L(ref, c);
  return objective(ref, L, c, pack(ref, c, L, x, u, slack));
}

namespace {

// Ipopt's answer is a point of its central path: every bound pair has z * t ~ mu. A bound with a
// small multiplier (the last stage's thrust bound, z ~ 2e-4) then stays t = mu / z ~ 1e-5 N off
// it, 6e-4 N/s in the last thrust rate -- while the multipliers of the corridor slacks (~1e6,
// the L1 weight) keep Ipopt from driving mu much lower. The refinement takes Ipopt's active set
// (multiplier above the distance to the bound), makes those bounds and rows equalities, drops
// the others and solves again from Ipopt's point: an equality-constrained NLP, Newton's method
// without a barrier, converges to the exact KKT point of that active set. It is kept only if
// it solved, holds every dropped bound and row, and its objective is not above Ipopt's (a wrong
// active set could only raise it).
reference::IpoptResult refine_on_active_set(const reference::NlpProblem& nlp,
                                            const reference::IpoptResult& first,
                                            const reference::IpoptOptions& options) {
  const double inf = reference::kNlpInfinity;
  reference::NlpProblem eq = nlp;
  eq.x0 = first.x;
  for (int i = 0; i < nlp.n; ++i) {
    const double lo = nlp.x_lower[i], hi = nlp.x_upper[i], v = first.x[i];
    if (lo == hi) continue;  // x_0
    const bool at_lo = lo > -inf && first.lower_bound_multipliers[i] > v - lo;
    const bool at_hi = hi < inf && first.upper_bound_multipliers[i] > hi - v;
    eq.x_lower[i] = at_lo ? lo : (at_hi ? hi : -inf);
    eq.x_upper[i] = at_hi ? hi : (at_lo ? lo : inf);
  }
  for (int j = 0; j < nlp.m; ++j) {
    const double lo = nlp.g_lower[j], hi = nlp.g_upper[j], v = first.constraint_values[j];
    if (lo == hi) continue;  // dynamics
    const double lam = std::abs(first.constraint_multipliers[j]);
    const bool at_lo = lo > -inf && lam > v - lo;
    const bool at_hi = hi < inf && lam > hi - v;
    eq.g_lower[j] = at_lo ? lo : (at_hi ? hi : -inf);
    eq.g_upper[j] = at_hi ? hi : (at_lo ? lo : inf);
  }
  const reference::IpoptResult r = reference::solveWithIpopt(eq, options);
  if (r.status != reference::IpoptStatus::kSolveSucceeded) return first;
  const double tol = 1e-9;
  for (int i = 0; i < nlp.n; ++i) {
    if (r.x[i] < nlp.x_lower[i] - tol || r.x[i] > nlp.x_upper[i] + tol) return first;
  }
  VectorXd g(nlp.m);
  nlp.constraints(r.x, g);
  for (int j = 0; j < nlp.m; ++j) {
    if (g[j] < nlp.g_lower[j] - tol || g[j] > nlp.g_upper[j] + tol) return first;
  }
  if (r.objective > first.objective + 1e-12 * std::max(1.0, std::abs(first.objective))) {
    return first;
  }
  reference::IpoptResult out = r;
  out.status_text = first.status_text;
  return out;
}

}  // namespace

MpccNlpSolution solve_mpcc_nlp(const ReferenceCode& ref, const MpccCase& c,
                               const reference::IpoptOptions& options) {
  const ocp::OcpProblem& pb = ref.mpcc.problem;
  const Layout L(ref, c);
  const ocp::SoftRows& sr = pb.soft_rows;
  const double inf = reference::kNlpInfinity;

  reference::NlpProblem nlp;
  nlp.n = L.n_vars();
  nlp.m = L.n_cons();
  nlp.x_lower = VectorXd::Constant(nlp.n, -inf);
  nlp.x_upper = VectorXd::Constant(nlp.n, inf);
  nlp.x_lower.segment(0, L.nx) = c.x0;
  nlp.x_upper.segment(0, L.nx) = c.x0;
  for (int k = 1; k <= L.n; ++k) {
    for (const ocp::BoxBound& b : pb.state_bounds) {
      nlp.x_lower[L.var_x(k) + b.index] = b.lower;
      nlp.x_upper[L.var_x(k) + b.index] = b.upper;
    }
  }
  for (int k = 0; k < L.n; ++k) {
    for (const ocp::BoxBound& b : pb.input_bounds) {
      nlp.x_lower[L.var_u(k) + b.index] = b.lower;
      nlp.x_upper[L.var_u(k) + b.index] = b.upper;
    }
  }
  for (int i = 0; i < L.n_slack; ++i) nlp.x_lower[L.var_s0() + i] = 0.0;
  for (int i = 0; i < L.n_gen_slack; ++i) nlp.x_lower[L.var_gs0() + i] = 0.0;
  nlp.g_lower = VectorXd::Zero(nlp.m);
  nlp.g_upper = VectorXd::Zero(nlp.m);
  for (std::size_t i = 0; i < L.rows.size(); ++i) {
    for (int r = 0; r < L.rows[i]; ++r) {
      const int row = L.n_dyn() + L.slack_start[i] + r;
      nlp.g_lower[row] = -inf;
      nlp.g_upper[row] = c.d[i][r];
    }
  }
  for (std::size_t e = 0; e < L.gen.size(); ++e) {
    const GenRow& g = L.gen[e];
    const ocp::StageConstraint& sc = pb.constraints[static_cast<std::size_t>(g.i)];
    const int row = L.row_gen0() + static_cast<int>(e);
    nlp.g_lower[row] = g.side <= 0 && std::isfinite(sc.lower) ? sc.lower : -inf;
    nlp.g_upper[row] = g.side >= 0 && std::isfinite(sc.upper) ? sc.upper : inf;
  }

  // Start: the rollout of u = 0 (thrusts held) from x0, slacks 0.
  {
    Eigen::MatrixXd x(L.nx, L.n + 1), u = Eigen::MatrixXd::Zero(L.nu, L.n);
    x.col(0) = c.x0;
    VectorXd w = VectorXd::Zero(nlp.n);
    for (int k = 0; k < L.n; ++k) {
      w.segment(L.var_x(k), L.nx) = x.col(k);
      x.col(k + 1) =
          stage_call(ref, L, w, c, k, 0.0, nullptr, {false, false, true, false, false}).F;
    }
    nlp.x0 = pack(ref, c, L, x, u, {});
  }

  // Jacobian structure: stage blocks dF/dz and -I, then the corridor rows.
  const sym::Sparsity& js = ref.nlp_jac;
  for (int k = 0; k < L.n; ++k) {
    for (int col = 0; col < js.cols; ++col) {
      for (int e = js.colptr[col]; e < js.colptr[col + 1]; ++e) {
        nlp.jacobian_structure.rows.push_back(k * L.nx + js.rowind[e]);
        nlp.jacobian_structure.cols.push_back(L.var_x(k) + col);
      }
    }
    for (int i = 0; i < L.nx; ++i) {
      nlp.jacobian_structure.rows.push_back(k * L.nx + i);
      nlp.jacobian_structure.cols.push_back(L.var_x(k + 1) + i);
    }
  }
  for (std::size_t i = 0; i < L.rows.size(); ++i) {
    const int k = L.first_g + static_cast<int>(i);
    for (int r = 0; r < L.rows[i]; ++r) {
      const int row = L.n_dyn() + L.slack_start[i] + r;
      for (int j = 0; j < L.cols; ++j) {
        nlp.jacobian_structure.rows.push_back(row);
        nlp.jacobian_structure.cols.push_back(L.var_x(k) + j);
      }
      nlp.jacobian_structure.rows.push_back(row);
      nlp.jacobian_structure.cols.push_back(L.var_s0() + L.slack_start[i] + r);
    }
  }
  // General rows: the structural columns of h_i in x_k and u_k, and the row's slack.
  for (std::size_t e = 0; e < L.gen.size(); ++e) {
    const GenRow& g = L.gen[e];
    const int row = L.row_gen0() + static_cast<int>(e);
    for (int j : ref.constr_x_cols[static_cast<std::size_t>(g.i)]) {
      nlp.jacobian_structure.rows.push_back(row);
      nlp.jacobian_structure.cols.push_back(L.var_x(g.k) + j);
    }
    if (g.k < L.n)
      for (int j : ref.constr_u_cols[static_cast<std::size_t>(g.i)]) {
        nlp.jacobian_structure.rows.push_back(row);
        nlp.jacobian_structure.cols.push_back(L.var_u(g.k) + j);
      }
    if (g.slack >= 0) {
      nlp.jacobian_structure.rows.push_back(row);
      nlp.jacobian_structure.cols.push_back(L.var_gs0() + g.slack);
    }
  }
  // Hessian structure (lower triangle): stage blocks, terminal block, slack diagonal.
  auto add_block = [&](const sym::Sparsity& s, int offset) {
    for (int col = 0; col < s.cols; ++col) {
      for (int e = s.colptr[col]; e < s.colptr[col + 1]; ++e) {
        nlp.hessian_structure.rows.push_back(offset + s.rowind[e]);
        nlp.hessian_structure.cols.push_back(offset + col);
      }
    }
  };
  for (int k = 0; k < L.n; ++k) add_block(L.stage_hess, L.var_x(k));
  add_block(L.terminal_hess, L.var_x(L.n));
  for (int i = 0; i < L.n_slack + L.n_gen_slack; ++i) {
    nlp.hessian_structure.rows.push_back(L.var_s0() + i);
    nlp.hessian_structure.cols.push_back(L.var_s0() + i);
  }

  nlp.objective = [&](const VectorXd& w) { return objective(ref, L, c, w); };
  nlp.gradient = [&](const VectorXd& w, Eigen::Ref<VectorXd> g) {
    g.setZero();
    for (int k = 0; k < L.n; ++k) {
      g.segment(L.var_x(k), L.nz) +=
          stage_call(ref, L, w, c, k, 1.0, nullptr, {false, true, false, false, false}).grad;
    }
    g.segment(L.var_x(L.n), L.nx) += terminal_call(ref, L, w, c, 1.0, {false, true, false}).grad;
    for (int i = 0; i < L.n_slack; ++i) {
      g[L.var_s0() + i] = sr.l1_weight + sr.l2_weight * w[L.var_s0() + i];
    }
    for (const GenRow& r : L.gen) {
      if (r.slack < 0) continue;
      const ocp::StageConstraint& sc = pb.constraints[static_cast<std::size_t>(r.i)];
      g[L.var_gs0() + r.slack] = sc.l1_weight + sc.l2_weight * w[L.var_gs0() + r.slack];
    }
  };
  nlp.constraints = [&](const VectorXd& w, Eigen::Ref<VectorXd> g) {
    for (int k = 0; k < L.n; ++k) {
      g.segment(k * L.nx, L.nx) =
          stage_call(ref, L, w, c, k, 0.0, nullptr, {false, false, true, false, false}).F -
          w.segment(L.var_x(k + 1), L.nx);
    }
    for (std::size_t i = 0; i < L.rows.size(); ++i) {
      const int k = L.first_g + static_cast<int>(i);
      for (int r = 0; r < L.rows[i]; ++r) {
        const int sv = L.var_s0() + L.slack_start[i] + r;
        g[L.n_dyn() + L.slack_start[i] + r] =
            c.D[i].row(r).dot(w.segment(L.var_x(k), L.cols)) - w[sv];
      }
    }
    int last_k = -1;
    GenValues gv;
    for (std::size_t e = 0; e < L.gen.size(); ++e) {
      const GenRow& r = L.gen[e];
      if (r.k != last_k) {
        gv = gen_call(ref, L, w, c, r.k, false);
        last_k = r.k;
      }
      double v = gv.h[r.i];
      if (r.slack >= 0) v += r.side < 0 ? w[L.var_gs0() + r.slack] : -w[L.var_gs0() + r.slack];
      g[L.row_gen0() + static_cast<int>(e)] = v;
    }
  };
  nlp.jacobian_values = [&](const VectorXd& w, double* values) {
    int at = 0;
    for (int k = 0; k < L.n; ++k) {
      const StageCall s =
          stage_call(ref, L, w, c, k, 0.0, nullptr, {false, false, false, true, false});
      for (Eigen::Index e = 0; e < s.jac.size(); ++e) values[at++] = s.jac[e];
      for (int i = 0; i < L.nx; ++i) values[at++] = -1.0;
    }
    for (std::size_t i = 0; i < L.rows.size(); ++i) {
      for (int r = 0; r < L.rows[i]; ++r) {
        for (int j = 0; j < L.cols; ++j) values[at++] = c.D[i](r, j);
        values[at++] = -1.0;
      }
    }
    int last_k = -1;
    GenValues gv;
    for (const GenRow& r : L.gen) {
      if (r.k != last_k) {
        gv = gen_call(ref, L, w, c, r.k, true);
        last_k = r.k;
      }
      for (int j : ref.constr_x_cols[static_cast<std::size_t>(r.i)]) values[at++] = gv.C(r.i, j);
      if (r.k < L.n)
        for (int j : ref.constr_u_cols[static_cast<std::size_t>(r.i)]) values[at++] = gv.D(r.i, j);
      if (r.slack >= 0) values[at++] = r.side < 0 ? 1.0 : -1.0;
    }
  };
  nlp.hessian_values = [&](const VectorXd& w, double sigma, const VectorXd& lambda,
                           double* values) {
    int at = 0;
    // The general rows' multipliers per stage and row (both sides of a soft row add up: each
    // NLP row is h plus a slack, so its curvature is h's).
    std::vector<VectorXd> mu(static_cast<std::size_t>(L.n + 1), VectorXd::Zero(L.nc));
    for (std::size_t e = 0; e < L.gen.size(); ++e)
      mu[static_cast<std::size_t>(L.gen[e].k)][L.gen[e].i] +=
          lambda[L.row_gen0() + static_cast<int>(e)];
    for (int k = 0; k < L.n; ++k) {
      const StageCall s =
          stage_call(ref, L, w, c, k, sigma, lambda.data() + k * L.nx,
                     {false, false, false, false, true}, &mu[static_cast<std::size_t>(k)]);
      for (Eigen::Index e = 0; e < s.hess.size(); ++e) values[at++] = s.hess[e];
    }
    const StageCall t = terminal_call(ref, L, w, c, sigma, {false, false, true},
                                      &mu[static_cast<std::size_t>(L.n)]);
    for (Eigen::Index e = 0; e < t.hess.size(); ++e) values[at++] = t.hess[e];
    for (int i = 0; i < L.n_slack; ++i) values[at++] = sigma * sr.l2_weight;
    for (const GenRow& r : L.gen)
      if (r.slack >= 0)
        values[at++] = sigma * pb.constraints[static_cast<std::size_t>(r.i)].l2_weight;
  };

  const reference::IpoptResult first = reference::solveWithIpopt(nlp, options);
  MpccNlpSolution out;
  out.ok = first.status == reference::IpoptStatus::kSolveSucceeded;
  const reference::IpoptResult r = out.ok ? refine_on_active_set(nlp, first, options) : first;
  out.refined = r.iterations != first.iterations || r.x != first.x;
  out.status_text = r.status_text;
  if (!r.callback_error.empty()) out.status_text += " (callback: " + r.callback_error + ")";
  out.iterations = first.iterations;
  out.x.resize(L.nx, L.n + 1);
  out.u.resize(L.nu, L.n);
  for (int k = 0; k <= L.n; ++k) out.x.col(k) = r.x.segment(L.var_x(k), L.nx);
  for (int k = 0; k < L.n; ++k) out.u.col(k) = r.x.segment(L.var_u(k), L.nu);
  for (std::size_t i = 0; i < L.rows.size(); ++i) {
    out.slack.push_back(r.x.segment(L.var_s0() + L.slack_start[i], L.rows[i]));
    if (L.rows[i] > 0) out.max_slack = std::max(out.max_slack, out.slack.back().maxCoeff());
  }
  for (std::size_t e = 0; e < L.gen.size(); ++e) {
    const GenRow& g = L.gen[e];
    const int row = L.row_gen0() + static_cast<int>(e);
    GeneralRowState st;
    st.stage = g.k;
    st.row = g.i;
    st.side = g.side;
    st.multiplier = r.constraint_multipliers.size() > row ? r.constraint_multipliers[row] : 0.0;
    st.slack = g.slack >= 0 ? r.x[L.var_gs0() + g.slack] : 0.0;
    st.h = (r.constraint_values.size() > row ? r.constraint_values[row] : 0.0) +
           (g.side < 0 ? -st.slack : st.slack);
    // Distance of the NLP row (h plus its slack) to the nearer of its finite bounds.
    const double v = st.h + (g.side < 0 ? st.slack : -st.slack);
    double dist = inf;
    if (nlp.g_lower[row] > -inf) dist = std::min(dist, std::abs(v - nlp.g_lower[row]));
    if (nlp.g_upper[row] < inf) dist = std::min(dist, std::abs(nlp.g_upper[row] - v));
    st.active = std::abs(st.multiplier) > 1e-6 && dist <= 1e-6;
    if (st.active) ++out.general_active;
    out.general_max_multiplier = std::max(out.general_max_multiplier, std::abs(st.multiplier));
    out.general_max_slack = std::max(out.general_max_slack, st.slack);
    out.general.push_back(st);
  }
  out.cost = r.objective;
  return out;
}

}  // namespace loong::validation

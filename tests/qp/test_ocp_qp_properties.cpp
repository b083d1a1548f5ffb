// Behaviour of the OCP QP solver beyond optimality: disabled rows, soft rows on an infeasible
// corridor (analytic 1-D solution), bad data, status codes and warm starts.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <random>

#include "qp_kkt_oracle.h"
#include "qp_problem.h"

namespace loong::qp_test {
namespace {

constexpr int kSolved = 0, kMaxIter = 1, kNanData = 2, kFactorFailed = 3, kInvalid = 4;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

bool all_finite(const Solution& s) {
  for (const auto* v : {&s.x, &s.u, &s.pi, &s.lam_lbu, &s.lam_ubu, &s.lam_lbx, &s.lam_ubx, &s.lam_g,
                        &s.s, &s.lam_s})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  return true;
}

// cfg_small has state boxes on {0, 2} and 2 general rows, cfg_fewer on {0} and 1 row. The same
// QP solved by "small" with the extra bound and row disabled (and filled with garbage, even
// NaN/Inf and lb > ub) must give the solution of "fewer".
TEST(OcpQpProperties, DisabledRowsAndBoundsHaveNoEffect) {
  const qp_instance* few = qp_fewer_instance();
  const qp_instance* big = qp_small_instance();
  ASSERT_EQ(big->idxbx[0], few->idxbx[0]);
  Solver s_few(few), s_big(big);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(500 + static_cast<unsigned>(trial));
    const Problem pf = random_problem(few, rng);
    Problem pb(big);
    pb.x0 = pf.x0;
    pb.A = pf.A;
    pb.B = pf.B;
    pb.c = pf.c;
    pb.Q = pf.Q;
    pb.S = pf.S;
    pb.R = pf.R;
    pb.q = pf.q;
    pb.r = pf.r;
    pb.lbu = pf.lbu;
    pb.ubu = pf.ubu;
    pb.mask_lbu = pf.mask_lbu;
    pb.mask_ubu = pf.mask_ubu;
    for (int k = 0; k <= pf.n(); ++k) {
      pb.lbx[pb.bx_at(k, 0)] = pf.lbx[pf.bx_at(k, 0)];
      pb.ubx[pb.bx_at(k, 0)] = pf.ubx[pf.bx_at(k, 0)];
      pb.mask_lbx[pb.bx_at(k, 0)] = pf.mask_lbx[pf.bx_at(k, 0)];
      pb.mask_ubx[pb.bx_at(k, 0)] = pf.mask_ubx[pf.bx_at(k, 0)];
      pb.lbx[pb.bx_at(k, 1)] = trial % 2 ? kNaN : 5.0;  // disabled, inconsistent garbage
      pb.ubx[pb.bx_at(k, 1)] = trial % 2 ? kInf : -5.0;
    }
    for (int k = 1; k <= pf.n(); ++k) {
      if (!pf.has_g(k)) continue;
      for (int j = 0; j < pf.ngc(); ++j) {
        pb.dm(k, 0, j) = pf.dv(k, 0, j);
        pb.dm(k, 1, j) = trial % 2 ? kNaN : 1e6;
      }
      pb.d[pb.g_at(k, 0)] = pf.d[pf.g_at(k, 0)];
      pb.zl[pb.g_at(k, 0)] = pf.zl[pf.g_at(k, 0)];
      pb.Zl[pb.g_at(k, 0)] = pf.Zl[pf.g_at(k, 0)];
      pb.mask_g[pb.g_at(k, 0)] = pf.mask_g[pf.g_at(k, 0)];
      pb.d[pb.g_at(k, 1)] = -1e9;  // would force a huge slack if it were enabled
      pb.zl[pb.g_at(k, 1)] = trial % 2 ? kNaN : -1.0;
      pb.Zl[pb.g_at(k, 1)] = kInf;
    }
    s_few.load(pf);
    s_big.load(pb);
    ASSERT_EQ(s_few.solve(), kSolved);
    ASSERT_EQ(s_big.solve(), kSolved);
    const Solution a = s_few.read(), b = s_big.read();
    EXPECT_EQ(a.iter, b.iter);
    double diff = 0.0;
    auto cmp = [&](double x, double y) { diff = std::max(diff, std::fabs(x - y)); };
    for (std::size_t i = 0; i < a.x.size(); ++i) cmp(a.x[i], b.x[i]);
    for (std::size_t i = 0; i < a.u.size(); ++i) cmp(a.u[i], b.u[i]);
    for (std::size_t i = 0; i < a.pi.size(); ++i) cmp(a.pi[i], b.pi[i]);
    for (std::size_t i = 0; i < a.lam_lbu.size(); ++i) cmp(a.lam_lbu[i], b.lam_lbu[i]);
    for (int k = 0; k <= pf.n(); ++k) {
      cmp(a.lam_lbx[pf.bx_at(k, 0)], b.lam_lbx[pb.bx_at(k, 0)]);
      cmp(a.lam_ubx[pf.bx_at(k, 0)], b.lam_ubx[pb.bx_at(k, 0)]);
      EXPECT_EQ(b.lam_lbx[pb.bx_at(k, 1)], 0.0);
      EXPECT_EQ(b.lam_ubx[pb.bx_at(k, 1)], 0.0);
    }
    for (int k = 1; k <= pf.n(); ++k) {
      if (!pf.has_g(k)) continue;
      cmp(a.lam_g[pf.g_at(k, 0)], b.lam_g[pb.g_at(k, 0)]);
      cmp(a.s[pf.g_at(k, 0)], b.s[pb.g_at(k, 0)]);
      EXPECT_EQ(b.lam_g[pb.g_at(k, 1)], 0.0);
      EXPECT_EQ(b.s[pb.g_at(k, 1)], 0.0);
    }
    EXPECT_LE(diff, 1e-12);
  }
}

// 1-D: x1 = x0 + u, cost 1/2 u^2 (Q = 0), corridor row x1 <= 0 softened with weights zl, Zl.
struct Tiny {
  Problem p{qp_tiny_instance()};
  Tiny(double x0, double lb, double ub, double zl, double Zl) {
    p.x0[0] = x0;
    p.a(0, 0, 0) = 1.0;
    p.b(0, 0, 0) = 1.0;
    p.rm(0, 0, 0) = 1.0;
    p.lbu[0] = lb;
    p.ubu[0] = ub;
    p.mask_lbu[0] = p.mask_ubu[0] = 1;
    p.dm(1, 0, 0) = 1.0;
    p.d[0] = 0.0;
    p.zl[0] = zl;
    p.Zl[0] = Zl;
    p.mask_g[0] = 1;
  }
};

TEST(OcpQpProperties, InfeasibleCorridorRowIsSoftenedWithAnalyticSlack) {
  Solver solver(qp_tiny_instance());
  {
    // |u| <= 1 makes x1 >= 1 > 0: the row cannot hold. Minimising 1/2 u^2 + zl s + 1/2 Zl s^2
    // with s = 2 + u has its unconstrained minimum at u = -(zl + 2 Zl) / (1 + Zl) = -5/3 < -1,
    // so u = -1, s = 1, lam_g = zl + Zl s = 3, lam_lbu = u + lam_g = 2, pi = lam_g.
    Tiny t(2.0, -1.0, 1.0, 1.0, 2.0);
    solver.load(t.p);
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution s = solver.read();
    EXPECT_NEAR(s.u[0], -1.0, 1e-9);
    EXPECT_NEAR(s.x[1], 1.0, 1e-9);
    EXPECT_NEAR(s.s[0], 1.0, 1e-9);
    EXPECT_NEAR(s.lam_g[0], 3.0, 1e-9);
    EXPECT_NEAR(s.lam_lbu[0], 2.0, 1e-9);
    EXPECT_NEAR(s.lam_ubu[0], 0.0, 1e-9);
    EXPECT_NEAR(s.pi[0], 3.0, 1e-9);
    EXPECT_NEAR(s.lam_s[0], 0.0, 1e-9);
  }
  {
    // Wide input bounds: the interior minimum u = -(zl + x0 Zl) / (1 + Zl), s = x0 + u.
    const double x0 = 3.0, zl = 0.5, Zl = 0.5;
    const double u = -(zl + x0 * Zl) / (1.0 + Zl);
    Tiny t(x0, -10.0, 10.0, zl, Zl);
    solver.load(t.p);
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution s = solver.read();
    EXPECT_NEAR(s.u[0], u, 1e-9);
    EXPECT_NEAR(s.s[0], x0 + u, 1e-9);
    EXPECT_NEAR(s.lam_g[0], zl + Zl * (x0 + u), 1e-9);
  }
  {
    // Exact penalty: with zl larger than the multiplier the hard row would need, the slack is
    // zero and the row holds exactly: u = -x0, lam_g = x0 (from 1/2 u^2), s = 0.
    Tiny t(0.5, -10.0, 10.0, 2.0, 1.0);
    solver.load(t.p);
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution s = solver.read();
    EXPECT_NEAR(s.u[0], -0.5, 1e-9);
    EXPECT_NEAR(s.s[0], 0.0, 1e-9);
    EXPECT_NEAR(s.lam_g[0], 0.5, 1e-9);
    EXPECT_NEAR(s.lam_s[0], 1.5, 1e-9);
  }
}

TEST(OcpQpProperties, NanOrInfInDataGivesStatusAndLeavesSolutionUntouched) {
  const qp_instance* inst = qp_real_instance();
  Solver solver(inst);
  std::mt19937 rng(77);
  const Problem good = random_problem(inst, rng);
  solver.load(good);
  ASSERT_EQ(solver.solve(), kSolved);
  const Solution before = solver.read();
  struct Case {
    const char* what;
    std::vector<double> Problem::*field;
    std::size_t at;
    double value;
  };
  const Case cases[] = {{"A", &Problem::A, 100, kNaN},
                        {"B", &Problem::B, 7, kInf},
                        {"Q lower", &Problem::Q, 19 * 19 * 3 + 19 * 5 + 2, kNaN},
                        {"q", &Problem::q, 30, -kInf},
                        {"x0", &Problem::x0, 4, kNaN},
                        {"c", &Problem::c, 11, kNaN},
                        {"r", &Problem::r, 2, kNaN}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Problem bad = good;
    (bad.*(c.field))[c.at] = c.value;
    solver.load(bad);
    EXPECT_EQ(solver.solve(), kNanData);
    const Solution after = solver.read();
    EXPECT_EQ(max_difference(before, after), 0.0);
    EXPECT_TRUE(all_finite(after));
  }
  // NaN in an enabled bound and in an enabled corridor row.
  Problem bad = good;
  bad.mask_lbu[3] = 1;
  bad.lbu[3] = kNaN;
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kNanData);
  bad = good;
  bad.mask_g[bad.g_at(2, 5)] = 1;
  bad.dm(2, 5, 1) = kNaN;
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kNanData);
  EXPECT_EQ(max_difference(before, solver.read()), 0.0);
}

TEST(OcpQpProperties, InvalidDataAndFailuresGiveStatusCodes) {
  const qp_instance* inst = qp_small_instance();
  Solver solver(inst);
  std::mt19937 rng(78);
  const Problem good = random_problem(inst, rng);
  Problem bad = good;
  bad.mask_lbu[0] = bad.mask_ubu[0] = 1;
  bad.lbu[0] = 1.0;
  bad.ubu[0] = 0.5;
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kInvalid);
  bad = good;
  bad.mask_g[0] = 1;
  bad.zl[0] = -0.1;
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kInvalid);
  // Negative definite R: the Riccati Cholesky pivot is negative.
  bad = good;
  for (int k = 0; k < bad.n(); ++k) {
    for (int i = 0; i < bad.nu(); ++i) bad.mask_lbu[bad.u_at(k, i)] = 0;
    for (int i = 0; i < bad.nu(); ++i) bad.mask_ubu[bad.u_at(k, i)] = 0;
    bad.rm(k, 0, 0) = -100.0;
  }
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kFactorFailed);
  // Iteration cap: status, finite last iterate.
  solver.load(good);
  *solver.view().max_iter = 2;
  EXPECT_EQ(solver.solve(), kMaxIter);
  EXPECT_EQ(solver.read().iter, 2);
  EXPECT_TRUE(all_finite(solver.read()));
}

void check_warm_start(const qp_instance* inst, unsigned seed) {
  Solver solver(inst);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(seed + static_cast<unsigned>(trial));
    const Problem p = random_problem(inst, rng);
    solver.load(p);
    *solver.view().warm_start = 0;
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution cold = solver.read();
    EXPECT_GE(cold.iter, 5);
    *solver.view().warm_start = 1;
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution warm = solver.read();
    EXPECT_LE(warm.iter, 3);
    // Relative to the solution's magnitude, as the oracle comparisons (multipliers reach O(10)).
    EXPECT_LE(max_difference(cold, warm), 1e-8 * std::max(1.0, max_abs(cold)));
    EXPECT_LE(kkt_residuals(p, warm).max(), 1e-8);
  }
}

TEST(OcpQpProperties, WarmStartFromSolutionConvergesInAtMostThreeIterations) {
  check_warm_start(qp_small_instance(), 900);
  check_warm_start(qp_real_instance(), 950);
}

// The warm start of a perturbed QP (next RTI step) still converges to the right solution.
TEST(OcpQpProperties, WarmStartOfPerturbedQpMatchesOracle) {
  const qp_instance* inst = qp_real_instance();
  Solver solver(inst);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(1200 + static_cast<unsigned>(trial));
    Problem p = random_problem(inst, rng);
    solver.load(p);
    *solver.view().warm_start = 0;
    ASSERT_EQ(solver.solve(), kSolved);
    for (double& v : p.x0) v += 0.05 * n01(rng);
    for (double& v : p.r) v += 0.05 * n01(rng);
    solver.load(p);
    *solver.view().warm_start = 1;
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution s = solver.read();
    EXPECT_LE(kkt_residuals(p, s).max(), 1e-8);
  }
}

// The sparse Riccati products (LQP_A_PATTERN / LQP_B_PATTERN) solve the same QP as the dense
// kernels: the solver built with the pattern and the dense one agree on pattern-conforming data.
TEST(OcpQpProperties, SparsePatternSolverMatchesDenseSolver) {
  const qp_instance* sparse = qp_sparse_instance();
  const qp_instance* dense = qp_real_instance();
  ASSERT_GT(sparse->a_nnz, 0);
  ASSERT_GT(sparse->b_nnz, 0);
  Solver s_solver(sparse), d_solver(dense);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(1300 + static_cast<unsigned>(trial));
    RandomOptions opt;
    opt.psd_state_hessian = trial % 2 == 1;
    const Problem p = random_problem(sparse, rng, opt);
    Problem pd = p;
    pd.inst = dense;
    s_solver.load(p);
    d_solver.load(pd);
    *s_solver.view().warm_start = *d_solver.view().warm_start = 0;
    ASSERT_EQ(s_solver.solve(), kSolved);
    ASSERT_EQ(d_solver.solve(), kSolved);
    const Solution a = s_solver.read(), b = d_solver.read();
    EXPECT_LE(max_difference(a, b), 1e-7 * std::max(1.0, max_abs(b)));
    EXPECT_LE(kkt_residuals(p, a).max(), 1e-8);
  }
}

// A nonzero outside the declared pattern would be dropped silently by the sparse products, so
// it is rejected with a status and the previous solution is kept.
TEST(OcpQpProperties, EntryOutsideSparsityPatternIsInvalidData) {
  const qp_instance* inst = qp_sparse_instance();
  Solver solver(inst);
  std::mt19937 rng(1400);
  const Problem good = random_problem(inst, rng);
  solver.load(good);
  ASSERT_EQ(solver.solve(), kSolved);
  const Solution before = solver.read();
  Problem bad = good;
  bad.a(3, 0, 1) = 0.2;  // p_x' does not depend on p_y
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kInvalid);
  EXPECT_EQ(max_difference(before, solver.read()), 0.0);
  bad = good;
  bad.b(0, 0, 0) = 0.1;  // rotor-rate inputs act only on the thrust states
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kInvalid);
  // Explicit zeros inside the pattern are fine.
  bad = good;
  bad.a(2, 3, 13) = 0.0;
  solver.load(bad);
  EXPECT_EQ(solver.solve(), kSolved);
}

// rti_options: tolerances LQP_RTI_TOL (stationarity and complementarity relative to the cost
// gradient, dynamics and inequalities absolute) and warm start on; the warm-started solve of a
// perturbed QP meets that tolerance, needs no more iterations than the 1e-10 default and lands
// within a small multiple of the tolerance of the tight solution.
TEST(OcpQpProperties, RtiOptionsGiveLooserToleranceAndWarmStart) {
  const qp_instance* inst = qp_sparse_instance();
  ASSERT_GE(inst->rti_tol, 1e-8);
  ASSERT_LE(inst->rti_tol, 1e-6);
  Solver solver(inst);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(1500 + static_cast<unsigned>(trial));
    Problem p = random_problem(inst, rng);
    solver.load(p);
    ASSERT_EQ(solver.solve(), kSolved);  // default options: cold, 1e-10
    const Solution first = solver.read();
    for (double& v : p.x0) v += 0.02 * n01(rng);
    for (double& v : p.r) v += 0.02 * n01(rng);
    solver.load(p);
    solver.write_solution(first);
    *solver.view().warm_start = 1;
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution tight = solver.read();
    solver.write_solution(first);
    inst->rti_options(solver.raw());
    EXPECT_EQ(*solver.view().warm_start, 1);
    EXPECT_EQ(*solver.view().tol_stat, inst->rti_tol);
    EXPECT_EQ(*solver.view().tol_comp, inst->rti_tol);
    EXPECT_EQ(*solver.view().tol_scaled, 1);
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution loose = solver.read();
    const double scale = cost_gradient_scale(p, loose);
    EXPECT_LE(loose.res_stat, inst->rti_tol * scale);
    EXPECT_LE(loose.res_eq, inst->rti_tol);
    EXPECT_LE(loose.res_ineq, inst->rti_tol);
    EXPECT_LE(loose.res_comp, inst->rti_tol * scale);
    // The solver's own residuals, recomputed from the data.
    const KktResiduals kkt = kkt_residuals(p, loose);
    EXPECT_LE(kkt.stat, 10 * inst->rti_tol * scale);
    EXPECT_LE(kkt.comp, 10 * inst->rti_tol * scale);
    EXPECT_LE(loose.iter, tight.iter);
    EXPECT_LE(max_difference(loose, tight), 1e3 * inst->rti_tol * std::max(1.0, max_abs(tight)));
  }
}

}  // namespace
}  // namespace loong::qp_test

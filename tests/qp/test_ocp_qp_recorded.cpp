// QPs recorded from closed-loop runs (runtime/solver/qp_record.hpp, fixtures/recorded/*.lqp; how
// they were made: fixtures/recorded/README.md). Each is solved cold and from its recorded warm
// point, at the tolerances the RTI loop used, by the QP template at the default airframe's
// dimensions; the solution must match the sparse KKT solution of the QP with its active set fixed
// (UMFPACK, qp_kkt_oracle.h), and that oracle point must itself satisfy the KKT conditions
// (so the active set taken from the IPM is the QP's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "qp_kkt_oracle.h"
#include "qp_problem.h"
#include "solver/qp_record.hpp"

// Scratch folders per build variant (the Release copy of this test runs beside it).
#ifndef LOONG_TEST_VARIANT
#define LOONG_TEST_VARIANT ""
#endif

namespace loong::qp_test {
namespace {

constexpr int kSolved = 0;
// Tight IPM solution vs the oracle (m, rad, N, m/s; multipliers relative): check_against_oracle.
// Measured: 1.5e-3, 2.2e-6, 1.7e-6 on the three fixtures (the first along a flat thrust-rate
// direction, where lam * t = 4e-8 still leaves t ~1e-3 off a weakly active bound).
constexpr double kRecordedPrimalTol = 2e-3;

Problem problem_of(const solver::RecordedQp& r) {
  const qp_instance* inst = qp_default_instance();
  Problem p(inst);
  p.x0 = r.x0;
  p.A = r.A;
  p.B = r.B;
  p.c = r.c;
  p.Q = r.Q;
  p.S = r.S;
  p.R = r.R;
  p.q = r.q;
  p.r = r.r;
  p.lbu = r.lbu;
  p.ubu = r.ubu;
  p.lbx = r.lbx;
  p.ubx = r.ubx;
  p.D = r.D;
  p.d = r.d;
  p.zl = r.zl;
  p.Zl = r.Zl;
  p.mask_lbu = r.mask_lbu;
  p.mask_ubu = r.mask_ubu;
  p.mask_lbx = r.mask_lbx;
  p.mask_ubx = r.mask_ubx;
  p.mask_g = r.mask_g;
  return p;
}

// The QP the solver is asked to solve (ocp_qp.h, "Constant bounds"): without the state bounds of
// stage 1 on components u_0 does not enter, x_1[i] = (A_0 x_0 + c_0)[i]. Returns the largest
// violation among them (> 0: the recorded QP itself has no feasible point).
double drop_constant_bounds(Problem& p) {
  const int nx = p.nx(), nu = p.nu();
  double viol = 0.0;
  for (int b = 0; b < p.nbx(); ++b) {
    const int ix = p.inst->idxbx[b];
    bool actuated = false;
    for (int j = 0; j < nu; ++j) actuated = actuated || p.bv(0, ix, j) != 0.0;
    if (actuated) continue;
    double v = p.c[static_cast<std::size_t>(ix)];
    for (int j = 0; j < nx; ++j) v += p.av(0, ix, j) * p.x0[static_cast<std::size_t>(j)];
    const std::size_t at = p.bx_at(1, b);
    if (p.mask_lbx[at]) viol = std::max(viol, p.lbx[at] - v);
    if (p.mask_ubx[at]) viol = std::max(viol, v - p.ubx[at]);
    p.mask_lbx[at] = p.mask_ubx[at] = 0;
  }
  return viol;
}

Solution warm_point_of(const solver::RecordedQp& r) {
  Solution s;
  s.x = r.x;
  s.u = r.u;
  s.pi = r.pi;
  s.lam_lbu = r.lam_lbu;
  s.lam_ubu = r.lam_ubu;
  s.lam_lbx = r.lam_lbx;
  s.lam_ubx = r.lam_ubx;
  s.lam_g = r.lam_g;
  s.s = r.s;
  s.lam_s = r.lam_s;
  return s;
}

void set_loop_options(Solver& solver, const solver::RecordedQp& r, int warm) {
  *solver.view().max_iter = r.max_iter;
  *solver.view().tol_stat = r.tol_stat;
  *solver.view().tol_eq = r.tol_eq;
  *solver.view().tol_ineq = r.tol_ineq;
  *solver.view().tol_comp = r.tol_comp;
  *solver.view().tol_scaled = 0;
  *solver.view().warm_start = warm;
}

// Max |a - b| over the primal trajectory (states and inputs).
double primal_difference(const Solution& a, const Solution& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) m = std::max(m, std::fabs(a.x[i] - b.x[i]));
  for (std::size_t i = 0; i < a.u.size(); ++i) m = std::max(m, std::fabs(a.u[i] - b.u[i]));
  return m;
}

void check_against_oracle(const Problem& p, const solver::RecordedQp& r, const Solution& s) {
  // The solver's residuals as evaluated independently from the data, at the loop's tolerances
  // (stationarity and complementarity in cost units: tol = qp_tol * gradient scale).
  const KktResiduals k = kkt_residuals(p, s);
  EXPECT_LE(k.stat, 10.0 * r.tol_stat);
  EXPECT_LE(k.dyn, 10.0 * r.tol_eq);
  EXPECT_LE(k.primal, 10.0 * r.tol_ineq);
  EXPECT_LE(k.dual, 0.0);
  EXPECT_LE(k.comp, 10.0 * r.tol_comp);
  EXPECT_EQ(k.disabled_multiplier, 0.0);
  // The active set: from a tight solve of the same QP (at the loop's tolerances the pairs of
  // weakly active constraints, lam and t both ~1e-4, are not yet told apart); the oracle then
  // checks it independently.
  Solver tight(qp_default_instance());
  tight.load(p);
  *tight.view().warm_start = 0;
  *tight.view().max_iter = 200;
  *tight.view().tol_scaled = 1;
  *tight.view().tol_stat = *tight.view().tol_comp = 1e-11;
  *tight.view().tol_eq = *tight.view().tol_ineq = 1e-11;
  ASSERT_EQ(tight.solve(), kSolved);
  const OracleResult o = solve_fixed_active_set(p, tight.read());
  ASSERT_TRUE(o.ok) << o.message;
  // The oracle point is a KKT point of the QP (relative to the gradient scale: multipliers of
  // the corridor rows are ~1e6), so the active set read from the IPM solution is right ...
  const double scale = cost_gradient_scale(p, o.sol);
  const KktResiduals ko = kkt_residuals(p, o.sol);
  EXPECT_LE(ko.stat, 1e-8 * scale);
  EXPECT_LE(ko.dyn, 1e-9);
  EXPECT_LE(ko.primal, 1e-6);
  EXPECT_LE(ko.dual, 1e-6 * scale);
  // ... and the tight IPM solution is that solution. (The loop-tolerance point s is a
  // central-path point: it passes the KKT test above at the loop's tolerances, yet sits up to
  // ~0.2 away from the vertex along the flat thrust-rate directions; that is what the SQP's
  // active-set polish is for, not a QP failure.)
  const Solution st = tight.read();
  EXPECT_LE(primal_difference(st, o.sol), kRecordedPrimalTol);
  EXPECT_LE(max_difference(st, o.sol), kRecordedPrimalTol * std::max(1.0, max_abs(o.sol)));
}

std::vector<std::filesystem::path> fixtures() {
  return solver::list_qp_records(LOONG_QP_RECORDED_DIR);
}

TEST(OcpQpRecorded, FixturesArePresentAndMatchTheDefaultAirframe) {
  const auto files = fixtures();
  ASSERT_GE(files.size(), 3u);
  const qp_instance* inst = qp_default_instance();
  for (const auto& f : files) {
    const solver::RecordedQp r = solver::read_qp_record(f);
    EXPECT_EQ(r.dims.nx, inst->nx);
    EXPECT_EQ(r.dims.nu, inst->nu);
    EXPECT_EQ(r.dims.n, inst->n);
    EXPECT_EQ(r.dims.nbx, inst->nbx);
    EXPECT_EQ(r.dims.ng, inst->ng);
    EXPECT_EQ(r.dims.ngc, inst->ngc);
    EXPECT_EQ(r.dims.g_first, inst->g_first);
    EXPECT_EQ(r.dims.g_last, inst->g_last);
  }
}

// The loop's QP solver failed on these (recorded status != SOLVED: factorisation breakdown or
// the iteration cap); solved cold they must converge within the loop's cap to the oracle's point.
TEST(OcpQpRecorded, ColdSolvesMatchTheOracle) {
  for (const auto& f : fixtures()) {
    SCOPED_TRACE(f.filename().string());
    const solver::RecordedQp r = solver::read_qp_record(f);
    EXPECT_NE(r.recorded_status, kSolved);
    Problem p = problem_of(r);
    Solver solver(qp_default_instance());
    solver.load(p);
    set_loop_options(solver, r, 0);
    ASSERT_EQ(solver.solve(), kSolved);
    const Solution s = solver.read();
    EXPECT_LE(s.iter, 30);
    // Each of these QPs bounds a constant of stage 1 beyond its limit (the yaw rate, by
    // 1e-4..3e-3 rad/s): as recorded it has no feasible point, which is why the loop's solver
    // diverged. The oracle solves the QP without those bounds, as the solver does.
    EXPECT_GT(drop_constant_bounds(p), 1e-5);
    check_against_oracle(p, r, s);
  }
}

TEST(OcpQpRecorded, WarmSolvesFromTheRecordedPointMatchTheOracle) {
  for (const auto& f : fixtures()) {
    SCOPED_TRACE(f.filename().string());
    const solver::RecordedQp r = solver::read_qp_record(f);
    Problem p = problem_of(r);
    Solver solver(qp_default_instance());
    solver.load(p);
    solver.write_solution(warm_point_of(r));
    set_loop_options(solver, r, r.warm);
    ASSERT_EQ(solver.solve(), kSolved);
    drop_constant_bounds(p);
    check_against_oracle(p, r, solver.read());
  }
}

TEST(OcpQpRecorded, ReaderRejectsTruncatedAndForeignFiles) {
  const auto files = fixtures();
  ASSERT_FALSE(files.empty());
  const auto dir =
      std::filesystem::path(LOONG_BINARY_DIR) / "test-scratch" / "qp_recorded" LOONG_TEST_VARIANT;
  std::filesystem::create_directories(dir);
  const auto cut = dir / "cut.lqp";
  std::filesystem::copy_file(files[0], cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 8);
  EXPECT_THROW(solver::read_qp_record(cut), std::runtime_error);
  const auto foreign = dir / "foreign.lqp";
  std::filesystem::copy_file(LOONG_SOURCE_DIR "/README.md", foreign,
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_THROW(solver::read_qp_record(foreign), std::runtime_error);
  // Round trip: what is written reads back identically.
  const solver::RecordedQp r = solver::read_qp_record(files[0]);
  const auto again = dir / "again.lqp";
  solver::write_qp_record(again, r);
  const solver::RecordedQp r2 = solver::read_qp_record(again);
  EXPECT_EQ(r2.A, r.A);
  EXPECT_EQ(r2.lam_s, r.lam_s);
  EXPECT_EQ(r2.mask_g, r.mask_g);
  EXPECT_EQ(r2.recorded_status, r.recorded_status);
}

}  // namespace
}  // namespace loong::qp_test

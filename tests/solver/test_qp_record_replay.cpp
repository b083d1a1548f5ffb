// The QP recorder (MpccSolver::record_qps, runtime/solver/qp_record.hpp) is faithful: every QP of
// a closed-loop circle run of the checked-in default solver, recorded and solved again by the
// same generated QP code from the recorded data, warm point and options, takes exactly the
// iterations the loop's QP took and ends with the loop's status.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include "loong_default_solver.h"
#include "solver/circle_scenario.hpp"
#include "solver/mpcc_solver.hpp"
#include "solver/qp_record.hpp"

// Scratch folders per build variant (the Release copy of this test runs beside it).
#ifndef LOONG_TEST_VARIANT
#define LOONG_TEST_VARIANT ""
#endif

namespace loong::solver {
namespace {

using Qp = loong_default_qp_solver;

template <class A>
void put(A& dst, const std::vector<std::remove_all_extents_t<A>>& v) {
  ASSERT_EQ(v.size() * sizeof(v[0]), sizeof(dst));
  std::memcpy(&dst, v.data(), sizeof(dst));
}

void load(Qp& qp, const RecordedQp& r) {
  put(qp.data.x0, r.x0);
  put(qp.data.A, r.A);
  put(qp.data.B, r.B);
  put(qp.data.c, r.c);
  put(qp.data.Q, r.Q);
  put(qp.data.S, r.S);
  put(qp.data.R, r.R);
  put(qp.data.q, r.q);
  put(qp.data.r, r.r);
  put(qp.data.lbu, r.lbu);
  put(qp.data.ubu, r.ubu);
  put(qp.data.lbx, r.lbx);
  put(qp.data.ubx, r.ubx);
  put(qp.data.D, r.D);
  put(qp.data.d, r.d);
  put(qp.data.zl, r.zl);
  put(qp.data.Zl, r.Zl);
  put(qp.data.mask_lbu, r.mask_lbu);
  put(qp.data.mask_ubu, r.mask_ubu);
  put(qp.data.mask_lbx, r.mask_lbx);
  put(qp.data.mask_ubx, r.mask_ubx);
  put(qp.data.mask_g, r.mask_g);
  put(qp.data.Cg, r.Cg);
  put(qp.data.Dg, r.Dg);
  put(qp.data.lg, r.lg);
  put(qp.data.ug, r.ug);
  put(qp.data.zl_gen, r.zl_gen);
  put(qp.data.Zl_gen, r.Zl_gen);
  put(qp.data.mask_lg, r.mask_lg);
  put(qp.data.mask_ug, r.mask_ug);
  put(qp.data.soft_gen, r.soft_gen);
  put(qp.sol.lam_lg, r.lam_lg);
  put(qp.sol.lam_ug, r.lam_ug);
  put(qp.sol.sl, r.sl);
  put(qp.sol.su, r.su);
  put(qp.sol.lam_sl, r.lam_sl);
  put(qp.sol.lam_su, r.lam_su);
  put(qp.sol.x, r.x);
  put(qp.sol.u, r.u);
  put(qp.sol.pi, r.pi);
  put(qp.sol.lam_lbu, r.lam_lbu);
  put(qp.sol.lam_ubu, r.lam_ubu);
  put(qp.sol.lam_lbx, r.lam_lbx);
  put(qp.sol.lam_ubx, r.lam_ubx);
  put(qp.sol.lam_g, r.lam_g);
  put(qp.sol.s, r.s);
  put(qp.sol.lam_s, r.lam_s);
  loong_default_qp_default_options(&qp.opts);
  qp.opts.max_iter = r.max_iter;
  qp.opts.tol_stat = r.tol_stat;
  qp.opts.tol_eq = r.tol_eq;
  qp.opts.tol_ineq = r.tol_ineq;
  qp.opts.tol_comp = r.tol_comp;
  qp.opts.tol_scaled = 0;
  qp.opts.warm_start = r.warm;
}

TEST(QpRecordReplay, RecordedCircleQpsReplayToTheLoopsIterations) {
  const auto dir = std::filesystem::path(LOONG_BINARY_DIR) / "test-scratch" /
                   "qp_record_replay" LOONG_TEST_VARIANT;
  std::filesystem::remove_all(dir);
  MpccSolver s(loong_default_interface());
  CircleScenario sc;
  sc.steps = 60;
  s.record_qps(dir, QpRecordMode::kAll);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> xlo(s.nx(), -inf), xhi(s.nx(), inf), ulo(s.nu(), -inf),
      uhi(s.nu(), inf);
  const CircleRunLog log = run_circle(s, sc, xlo, xhi, ulo, uhi);
  s.stop_recording();
  const auto files = list_qp_records(dir);
  ASSERT_EQ(files.size(), static_cast<std::size_t>(sc.steps));
  std::unique_ptr<Qp, void (*)(void*)> mem(
      static_cast<Qp*>(std::aligned_alloc(64, (sizeof(Qp) + 63) / 64 * 64)), std::free);
  loong_default_qp_init(mem.get());
  int warm = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i].filename().string());
    const RecordedQp r = read_qp_record(files[i]);
    warm += r.warm;
    load(*mem, r);
    const int st = loong_default_qp_solve(mem.get());
    EXPECT_EQ(st, r.recorded_status);
    EXPECT_EQ(mem->stats.iter, r.recorded_iter);
    EXPECT_EQ(r.recorded_iter, log.qp_iterations[i]);
  }
  EXPECT_GE(warm, sc.steps - 1);  // all but the first QP warm-start in the loop
}

}  // namespace
}  // namespace loong::solver

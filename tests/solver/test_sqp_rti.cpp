#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/mpcc_solver.hpp"

namespace {

using loong::solver::MpccSolver;
using loong::solver::SolverStatus;

const char* kDefault = LOONG_SOURCE_DIR "/airframes/default.yaml";

std::filesystem::path cache() {
  return std::filesystem::path(LOONG_BINARY_DIR) / "test-solvers";
}

// Straight path p0 + theta t.
void set_straight(MpccSolver& s, const Eigen::Vector3d& p0, const Eigen::Vector3d& t) {
  const auto& I = s.iface();
  std::vector<double> p(s.np(), 0.0);
  for (int k = 0; k <= s.horizon(); ++k) {
    const double th = s.x(k)[I.idx_theta];
    p[I.par_theta_hat] = th;
    for (int i = 0; i < 3; ++i) {
      p[I.par_path_point + i] = p0[i] + th * t[i];
      p[I.par_tangent + i] = t[i];
    }
    ASSERT_EQ(s.set_params(k, p), SolverStatus::kSolved);
  }
}

TEST(SqpRti, ConvergesToKktPointOnStraightReference) {
  MpccSolver s = MpccSolver::from_airframe(kDefault, cache());
  std::vector<double> x0(s.x(0).begin(), s.x(0).end());
  x0[s.iface().idx_p + 2] = 1.5;
  ASSERT_EQ(s.reset(x0), SolverStatus::kSolved);
  ASSERT_EQ(s.set_x0(x0), SolverStatus::kSolved);
  set_straight(s, Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0, 1, 0));
  s.options().kkt_tol = 1e-8;
  s.options().qp_tol = 1e-10;
  s.options().qp_max_iter = 60;
  const SolverStatus st = s.solve(60);
  const auto& stats = s.stats();
  std::printf("status %s sqp %d qp total %d kkt %.3e %.3e %.3e %.3e cost %.6f\n",
              loong::solver::to_string(st), stats.sqp_iter, stats.qp_iter_total, stats.kkt_stat,
              stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp, stats.cost);
  EXPECT_EQ(st, SolverStatus::kSolved);
  EXPECT_LE(stats.kkt_stat, 1e-8);
  EXPECT_LE(stats.kkt_eq, 1e-8);
  EXPECT_LE(stats.kkt_ineq, 1e-8);
  EXPECT_LE(stats.kkt_comp, 1e-8);
  EXPECT_GT(s.x(s.horizon())[s.iface().idx_theta], 0.0);
}

}  // namespace

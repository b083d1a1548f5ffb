#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "airframe/airframe.hpp"
#include "solver/airframe_bounds.hpp"
#include "solver/circle_scenario.hpp"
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

double mean_tail(const std::vector<double>& v, int n) {
  double sum = 0.0;
  for (int i = static_cast<int>(v.size()) - n; i < static_cast<int>(v.size()); ++i) sum += v[i];
  return sum / n;
}

// Closed loop on the discrete model (the plant is the solver's own Euler step): a 10 m circle from
// hover with a 1 m tube corridor on stages 1..G. The thrust-limited speed on that circle follows
// from |a_lateral|^2 + |drag|^2 + g^2 <= (sum f_max / m)^2 with a_lateral = v^2 / R:
// for the default airframe v ~= 17.6 m/s.
TEST(SqpRti, ClosedLoopTracksCircleWithinBoundsAndCorridor) {
  const auto af = loong::airframe::load_airframe(kDefault);
  MpccSolver s = MpccSolver::from_airframe(kDefault, cache());
  const auto box = loong::solver::mpcc_boxes(af);
  loong::solver::CircleScenario sc;
  sc.radius = 10.0;
  sc.tube_half_width = 1.0;
  sc.steps = 400;  // 12 s, about three laps
  const auto log = loong::solver::run_circle(s, sc, box.x_lo, box.x_hi, box.u_lo, box.u_hi);

  double thrust_max = 0.0;
  for (const auto& r : af.params.rotors) thrust_max += r.thrust_max;
  const double a_max = thrust_max / af.params.mass, g = af.params.gravity;
  const double drag = af.params.drag[0];
  auto speed_bound = [&](double radius) {  // fixed point of v^2 = r sqrt(a^2 - g^2 - (drag v)^2)
    double v = 0.0;
    for (int i = 0; i < 50; ++i) {
      v = std::sqrt(radius * std::sqrt(a_max * a_max - g * g - drag * drag * v * v));
    }
    return v;
  };
  const double v_bound = speed_bound(sc.radius);
  const int tail = 100;  // the last 3 s
  double contour_tail = 0.0, lag_tail = 0.0;
  for (int i = sc.steps - tail; i < sc.steps; ++i) {
    contour_tail = std::max(contour_tail, log.contour_error[i]);
    lag_tail = std::max(lag_tail, log.lag_error[i]);
  }
  const double v_tail = mean_tail(log.progress_speed, tail);
  const double speed_tail = mean_tail(log.speed, tail);
  std::printf(
      "speed tail %.2f, v_theta tail %.2f (thrust bound %.2f), contour tail max %.3f, lag tail max "
      "%.3f, "
      "bound violation %.1e, corridor violation %.1e, max slack %.1e\n",
      speed_tail, v_tail, v_bound, contour_tail, lag_tail, log.max_bound_violation,
      log.max_corridor_violation, log.max_slack);
  EXPECT_EQ(log.failures, 0);
  for (int st : log.status) EXPECT_EQ(st, 0) << "every RTI step solves, no slack needed";
  EXPECT_LE(log.max_bound_violation, 1e-6);
  EXPECT_LE(log.max_corridor_violation, 1e-6);
  EXPECT_LE(log.max_slack, 1e-6);
  // Errors settle: the tail stays well inside the tube, the lag small.
  EXPECT_LE(contour_tail, 0.8);
  EXPECT_LE(lag_tail, 0.5);
  // Progress speed rises to what thrust allows: the collective thrust reaches its limit (and never
  // passes it: bound violation above), the progress speed reaches most of the continuous-time
  // bound. The flown speed may exceed that bound a little: explicit Euler at dt = 0.03 s adds
  // |dt a|^2 / 2 of kinetic energy per step when a is perpendicular to v (about 0.5 m^2/s^2 at
  // full lateral thrust), which the discrete model the MPCC plans with really has.
  double thrust_tail = 0.0;
  for (int i = sc.steps - tail; i < sc.steps; ++i)
    thrust_tail = std::max(thrust_tail, log.collective_thrust[i]);
  EXPECT_GE(thrust_tail, 0.97 * thrust_max);
  EXPECT_GE(v_tail, 0.8 * v_bound);
  EXPECT_LE(speed_tail, 1.15 * v_bound);
}

}  // namespace

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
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

// Newton SQP on the exact Hessian of the Lagrangian (opts.exact_hessian) with polished QP
// solutions reaches scaled KKT residuals of 1e-11 in a few iterations; Gauss-Newton (linear
// convergence, slow along the flat thrust-rate direction R_df = 0.01) needs many times more.
TEST(SqpRti, ExactHessianConvergesInFarFewerIterationsThanGaussNewton) {
  auto run = [](int exact, int iterations) {
    MpccSolver s = MpccSolver::from_airframe(kDefault, cache());
    std::vector<double> x0(s.x(0).begin(), s.x(0).end());
    x0[s.iface().idx_p + 2] = 1.5;
    EXPECT_EQ(s.reset(x0), SolverStatus::kSolved);
    EXPECT_EQ(s.set_x0(x0), SolverStatus::kSolved);
    set_straight(s, Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0, 1, 0));
    s.options().kkt_tol = 1e-11;
    s.options().qp_tol = 1e-8;
    s.options().qp_tol_absolute = 1;
    s.options().qp_polish = 1;
    s.options().qp_max_iter = 200;
    s.options().exact_hessian = exact;
    // As `loong validate` runs it: one RTI step (multipliers for the Hessian), then SQP.
    EXPECT_EQ(s.rti_step(), SolverStatus::kSolved);
    const SolverStatus st = s.solve(iterations);
    const auto& stats = s.stats();
    std::printf("%s: %s after %d SQP iterations, KKT %.1e %.1e %.1e %.1e, polished %d\n",
                exact ? "exact Hessian" : "Gauss-Newton", loong::solver::to_string(st),
                stats.sqp_iter, stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp,
                stats.qp_polished);
    return std::make_tuple(st, stats.sqp_iter,
                           std::max({stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp}),
                           stats.qp_polished);
  };
  const auto [st, iters, kkt, polished] = run(1, 30);
  EXPECT_EQ(st, SolverStatus::kSolved);
  EXPECT_LE(iters, 10);
  EXPECT_LE(kkt, 1e-11);
  EXPECT_EQ(polished, 1);
  const auto [gn_st, gn_iters, gn_kkt, gn_polished] = run(0, 30);
  // Measured: 4 exact-Hessian iterations, 29 Gauss-Newton ones.
  EXPECT_GT(gn_iters, 3 * iters);
  (void)gn_st;
  (void)gn_kkt;
  (void)gn_polished;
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

// Path through fixed stage parameters (theta_hat_k = v_guess * k * dt): the NLP is then fixed,
// and a full SQP must reach its KKT point. The curved one is a circle of radius 6 m.
void set_fixed_path(MpccSolver& s, bool curved) {
  const auto& I = s.iface();
  std::vector<double> p(s.np(), 0.0);
  for (int k = 0; k <= s.horizon(); ++k) {
    const double th = 4.0 * k * s.dt();
    double pd[3], t[3];
    if (curved) {
      loong::solver::circle_point(6.0, 1.5, th, pd, t);
    } else {
      pd[0] = 6.0;
      pd[1] = th;
      pd[2] = 1.5;
      t[0] = 0.0;
      t[1] = 1.0;
      t[2] = 0.0;
    }
    p[I.par_theta_hat] = th;
    for (int i = 0; i < 3; ++i) {
      p[I.par_path_point + i] = pd[i];
      p[I.par_tangent + i] = t[i];
    }
    ASSERT_EQ(s.set_params(k, p), SolverStatus::kSolved);
  }
}

class SqpEveryAirframe : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

TEST_P(SqpEveryAirframe, ReachesKktPointFromHover) {
  const auto [file, curved] = GetParam();
  MpccSolver s =
      MpccSolver::from_airframe(std::string(LOONG_SOURCE_DIR "/airframes/") + file, cache());
  std::vector<double> x0(s.x(0).begin(), s.x(0).end());
  x0[s.iface().idx_p] = 6.0;
  x0[s.iface().idx_p + 2] = 1.5;
  ASSERT_EQ(s.reset(x0), SolverStatus::kSolved);
  ASSERT_EQ(s.set_x0(x0), SolverStatus::kSolved);
  set_fixed_path(s, curved);
  s.options().kkt_tol = 1e-8;
  s.options().qp_tol = 1e-10;
  s.options().qp_max_iter = 80;
  const SolverStatus st = s.solve(100);
  const auto& stats = s.stats();
  std::printf("%s %s: %s after %d SQP iterations (%d QP iterations), KKT %.1e %.1e %.1e %.1e\n",
              file, curved ? "curved" : "straight", loong::solver::to_string(st), stats.sqp_iter,
              stats.qp_iter_total, stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp);
  EXPECT_EQ(st, SolverStatus::kSolved);
  EXPECT_LE(std::max({stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp}), 1e-8);
  // It is a real optimum, not the start: the drone has moved along the path.
  EXPECT_GT(s.x(s.horizon())[s.iface().idx_theta], 0.5);
}

INSTANTIATE_TEST_SUITE_P(Airframes, SqpEveryAirframe,
                         ::testing::Combine(::testing::Values("default.yaml", "racer_5inch.yaml",
                                                              "hexa_heavy.yaml"),
                                            ::testing::Bool()));

// --- Bad input: a status and a defined, finite output ----------------------------------------

struct Prepared {
  MpccSolver s;
  std::vector<double> x0;
};

Prepared hover_solver() {
  Prepared r{MpccSolver::from_airframe(kDefault, cache()), {}};
  r.x0.assign(r.s.x(0).begin(), r.s.x(0).end());
  r.x0[r.s.iface().idx_p + 2] = 1.5;
  r.s.reset(r.x0);
  set_fixed_path(r.s, false);
  r.s.set_x0(r.x0);
  EXPECT_EQ(r.s.rti_step(), SolverStatus::kSolved);
  return r;
}

std::vector<double> plan_of(const MpccSolver& s) {
  std::vector<double> v;
  for (int k = 0; k <= s.horizon(); ++k) v.insert(v.end(), s.x(k).begin(), s.x(k).end());
  for (int k = 0; k < s.horizon(); ++k) v.insert(v.end(), s.u(k).begin(), s.u(k).end());
  return v;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

TEST(SqpRtiBadInput, NanStateKeepsThePreviousPlan) {
  Prepared r = hover_solver();
  r.s.shift();
  const std::vector<double> before = plan_of(r.s);
  std::vector<double> bad = r.x0;
  bad[r.s.iface().idx_v] = std::nan("");
  ASSERT_EQ(r.s.preparation(), SolverStatus::kSolved);
  EXPECT_EQ(r.s.set_x0(bad), SolverStatus::kNanInput);
  EXPECT_EQ(r.s.feedback(), SolverStatus::kNanInput);
  EXPECT_EQ(plan_of(r.s), before) << "the shifted previous plan is the output";
  EXPECT_TRUE(all_finite(plan_of(r.s)));
  // The next good state recovers.
  r.s.set_x0(r.x0);
  EXPECT_EQ(r.s.rti_step(), SolverStatus::kSolved);
}

TEST(SqpRtiBadInput, NanParameterOrCorridorKeepsThePreviousPlan) {
  Prepared r = hover_solver();
  const std::vector<double> before = plan_of(r.s);
  std::vector<double> p(r.s.np(), 0.0);
  p[r.s.iface().par_tangent + 1] = std::nan("");
  EXPECT_EQ(r.s.set_params(3, p), SolverStatus::kNanInput);
  EXPECT_EQ(r.s.preparation(), SolverStatus::kNanInput);
  EXPECT_EQ(r.s.feedback(), SolverStatus::kNanInput);
  EXPECT_EQ(plan_of(r.s), before);
  set_fixed_path(r.s, false);
  Eigen::MatrixXd D(1, 3);
  D << 1.0, 0.0, std::numeric_limits<double>::infinity();
  Eigen::VectorXd d(1);
  d << 1.0;
  EXPECT_EQ(r.s.set_corridor(2, D, d), SolverStatus::kNanInput);
  EXPECT_EQ(r.s.rti_step(), SolverStatus::kNanInput);
  EXPECT_EQ(plan_of(r.s), before);
}

TEST(SqpRtiBadInput, ContradictoryCorridorIsSoftenedNotInfeasible) {
  Prepared r = hover_solver();
  // x <= 5 and x >= 7 on every corridor stage: no point satisfies both.
  Eigen::MatrixXd D(2, 3);
  D << 1.0, 0.0, 0.0, -1.0, 0.0, 0.0;
  Eigen::VectorXd d(2);
  d << 5.0, -7.0;
  for (int k = r.s.iface().g_first; k <= r.s.iface().corridor_last; ++k) {
    ASSERT_EQ(r.s.set_corridor(k, D, d), SolverStatus::kSolved);
  }
  r.s.shift();
  set_fixed_path(r.s, false);
  r.s.set_x0(r.x0);
  // Softened: the slacks carry the contradiction. (When the QP also hits its iteration cap on
  // this abrupt change, the status is max-iterations; the slack statistics are the same.)
  const SolverStatus st = r.s.rti_step();
  EXPECT_TRUE(st == SolverStatus::kSoftened || st == SolverStatus::kMaxIter) << to_string(st);
  EXPECT_GT(r.s.stats().max_slack, 0.5);
  EXPECT_GT(r.s.stats().n_slack_active, 0);
  EXPECT_TRUE(all_finite(plan_of(r.s)));
}

TEST(SqpRtiBadInput, EmptyCorridorZeroLengthPathAndBadTangent) {
  Prepared r = hover_solver();
  r.s.clear_corridor();
  r.s.shift();
  set_fixed_path(r.s, false);
  r.s.set_x0(r.x0);
  EXPECT_EQ(r.s.rti_step(), SolverStatus::kSolved) << "no corridor rows at all";
  // A tangent that is neither unit nor zero: a status, and the previous plan stays the output.
  r.s.shift();
  const std::vector<double> before = plan_of(r.s);
  std::vector<double> p(r.s.np(), 0.0);
  const auto& I = r.s.iface();
  for (int i = 0; i < 3; ++i) p[I.par_path_point + i] = r.x0[I.idx_p + i];
  p[I.par_tangent + 1] = 2.0;
  r.s.set_params(4, p);
  r.s.set_x0(r.x0);
  EXPECT_EQ(r.s.rti_step(), SolverStatus::kInvalidArgument);
  EXPECT_EQ(plan_of(r.s), before);
  // A zero-length path: every stage's path point is the hold point, the tangent zero (a fixed
  // point, as references mark the stages past their end). The MPCC holds there: finite plans,
  // no failure, the drone stays within a metre of the point over 1.5 s.
  p[I.par_tangent + 1] = 0.0;
  std::vector<double> x = r.x0;
  for (int step = 0; step < 50; ++step) {
    r.s.shift();
    for (int k = 0; k <= r.s.horizon(); ++k) r.s.set_params(k, p);
    r.s.set_x0(x);
    const SolverStatus st = r.s.rti_step();
    ASSERT_TRUE(st == SolverStatus::kSolved || st == SolverStatus::kMaxIter) << to_string(st);
    x.assign(r.s.x(1).begin(), r.s.x(1).end());
    ASSERT_TRUE(all_finite(plan_of(r.s)));
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[I.idx_p + i], r.x0[I.idx_p + i], 1.0);
}

TEST(SqpRtiBadInput, OutOfRangeArgumentsAreRejected) {
  Prepared r = hover_solver();
  std::vector<double> p(r.s.np(), 0.0);
  EXPECT_EQ(r.s.set_params(-1, p), SolverStatus::kInvalidArgument);
  EXPECT_EQ(r.s.set_params(r.s.horizon() + 1, p), SolverStatus::kInvalidArgument);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(r.s.iface().ng + 1, 3);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(r.s.iface().ng + 1);
  EXPECT_EQ(r.s.set_corridor(1, D, d), SolverStatus::kInvalidArgument);
  EXPECT_EQ(r.s.set_corridor(0, D.topRows(1), d.head(1)), SolverStatus::kInvalidArgument);
  EXPECT_EQ(r.s.set_corridor(r.s.iface().g_last + 1, D.topRows(1), d.head(1)),
            SolverStatus::kInvalidArgument);
}

}  // namespace

// Time allocation: the trapezoid heuristic against its closed form, status codes on bad input,
// the feasible uniform scaling (feasible, and minimal: 0.1 % faster violates), and the Ipopt
// minimum-time allocation (feasible at every sample, touches a limit, never slower than the
// scaling of the heuristic).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "trajectory/feasible_time_scaling.hpp"
#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/min_time_allocation.hpp"
#include "trajectory/minco_s3.hpp"

namespace loong::trajectory {
namespace {

WaypointProblem zigzag() {
  WaypointProblem p;
  p.waypoints.resize(3, 5);
  p.waypoints << 0.0, 4.0, 8.0, 11.0, 15.0,  //
      0.0, 2.0, -1.0, 2.0, 2.0,              //
      1.0, 1.5, 1.2, 2.0, 1.0;
  return p;
}

TEST(HeuristicAllocation, TrapezoidClosedForm) {
  // Long: cruise part exists. 10 m at 5 m/s, 10 m/s^2: 10/5 + 5/10.
  EXPECT_NEAR(trapezoid_duration(10.0, 5.0, 10.0), 2.5, 1e-15);
  // Short: triangular, 2 sqrt(d / a).
  EXPECT_NEAR(trapezoid_duration(1.0, 5.0, 10.0), 2.0 * std::sqrt(0.1), 1e-15);
  // Continuous at the switch distance v^2 / a.
  EXPECT_NEAR(trapezoid_duration(2.5, 5.0, 10.0), 1.0, 1e-15);
  EXPECT_NEAR(trapezoid_duration(2.5 - 1e-9, 5.0, 10.0), 1.0, 1e-9);

  Eigen::Matrix3Xd wp(3, 4);
  wp << 0.0, 10.0, 10.0, 10.001,  //
      0.0, 0.0, 1.0, 1.0,         //
      0.0, 0.0, 0.0, 0.0;
  Eigen::VectorXd d(3);
  ASSERT_EQ(heuristic_durations(wp, {5.0, 10.0, 0.1}, d), Status::kOk);
  EXPECT_NEAR(d[0], 2.5, 1e-12);
  EXPECT_NEAR(d[1], 2.0 * std::sqrt(0.1), 1e-12);
  EXPECT_NEAR(d[2], 0.1, 0.0);  // floor
}

TEST(HeuristicAllocation, RejectsBadInput) {
  Eigen::Matrix3Xd wp = zigzag().waypoints;
  Eigen::VectorXd d(4);
  Eigen::Matrix3Xd dup = wp;
  dup.col(2) = dup.col(1);
  EXPECT_EQ(heuristic_durations(dup, {}, d), Status::kZeroLengthSegment);
  Eigen::Matrix3Xd nan = wp;
  nan(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(heuristic_durations(nan, {}, d), Status::kNonFiniteInput);
  EXPECT_EQ(heuristic_durations(wp, {0.0, 10.0, 0.1}, d), Status::kInvalidLimits);
  EXPECT_EQ(heuristic_durations(wp, {5.0, -1.0, 0.1}, d), Status::kInvalidLimits);
  EXPECT_EQ(heuristic_durations(wp.leftCols(1), {}, d), Status::kNoSegments);
  Eigen::VectorXd wrong(3);
  EXPECT_EQ(heuristic_durations(wp, {}, wrong), Status::kOutOfRange);
}

TEST(FeasibleScaling, IsFeasibleAndMinimal) {
  const WaypointProblem p = zigzag();
  Eigen::VectorXd d(4);
  ASSERT_EQ(heuristic_durations(p.waypoints, {8.0, 15.0, 0.1}, d), Status::kOk);
  SampledLimits limits(DynamicLimits{1.0, 25.0, Eigen::Vector3d(10, 10, 3)}, FlatnessMap());
  MincoS3 minco(8);
  ScalingResult r;
  ASSERT_EQ(feasible_uniform_scaling(p, d, limits, &minco, &r, 1e-6), Status::kOk);
  EXPECT_LE(r.max_violation, 0.0);
  EXPECT_NEAR(r.total_duration, r.scale * d.sum(), 1e-12);
  // 0.1 % faster is infeasible.
  Eigen::VectorXd faster = 0.999 * r.scale * d;
  ASSERT_EQ(minco.solve(p.waypoints, faster, p.v0, p.a0, p.vf, p.af), Status::kOk);
  double v = 0.0;
  ASSERT_EQ(limits.max_violation(minco.trajectory(), &v), Status::kOk);
  EXPECT_GT(v, 0.0);
  Eigen::VectorXd bad = d;
  bad[0] = -1.0;
  EXPECT_EQ(feasible_uniform_scaling(p, bad, limits, &minco, &r), Status::kNonPositiveDuration);
}

TEST(MinTimeAllocation, FeasibleAndNoSlowerThanScaledHeuristic) {
  const WaypointProblem p = zigzag();
  Eigen::VectorXd d(4);
  ASSERT_EQ(heuristic_durations(p.waypoints, {8.0, 15.0, 0.1}, d), Status::kOk);
  const DynamicLimits lim{1.0, 25.0, Eigen::Vector3d(10, 10, 3)};
  SampledLimits limits(lim, FlatnessMap(), 16);
  MinTimeAllocator allocator(limits);
  MinTimeResult r;
  ASSERT_EQ(allocator.optimize(p, d, &r), Status::kOk) << "ipopt status " << r.ipopt_status;

  // Never slower than the feasible uniform scaling of the heuristic.
  MincoS3 minco(8);
  ScalingResult base;
  ASSERT_EQ(feasible_uniform_scaling(p, d, limits, &minco, &base), Status::kOk);
  EXPECT_LE(r.total_duration, base.total_duration * (1.0 + 1e-9));
  EXPECT_NEAR(r.initial_total, base.total_duration, 1e-12);

  // Limits hold at every sample, re-evaluated here from the returned durations; Ipopt's own
  // point was already within its tolerance.
  ASSERT_EQ(minco.solve(p.waypoints, r.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
  FlatnessMap map;
  const PiecewiseQuintic& traj = minco.trajectory();
  double worst_thrust = 0.0;
  for (int i = 0; i < traj.num_segments(); ++i) {
    for (int k = 0; k <= 16; ++k) {
      const double tau = traj.duration(i) * k / 16;
      FlatOutput f;
      f.velocity = traj.segment_derivative(i, tau, 1);
      f.acceleration = traj.segment_derivative(i, tau, 2);
      f.jerk = traj.segment_derivative(i, tau, 3);
      FlatState s;
      ASSERT_EQ(map.compute(f, &s), Status::kOk);
      EXPECT_LE(s.thrust, lim.max_thrust);
      EXPECT_GE(s.thrust, lim.min_thrust);
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(s.body_rates[a]), lim.max_body_rate[a]);
      worst_thrust = std::max(worst_thrust, s.thrust);
    }
  }
  EXPECT_LE(r.max_violation, 0.0);
  EXPECT_LT(r.ipopt_violation, 1e-5);
  // Minimum time means some limit is active (within 0.1 %).
  EXPECT_GT(r.max_violation, -1e-3);
  // Between the samples the limits may be exceeded only slightly (16 samples per segment).
  double dense = 0.0;
  ASSERT_EQ(limits.max_violation_dense(traj, 200, &dense), Status::kOk);
  EXPECT_LT(dense, 0.03);
  RecordProperty("min_time_total", std::to_string(r.total_duration));
  RecordProperty("scaled_heuristic_total", std::to_string(base.total_duration));
  std::printf("min-time %.4f s vs scaled heuristic %.4f s (%d Ipopt iterations), dense viol %.4f\n",
              r.total_duration, base.total_duration, r.iterations, dense);
}

TEST(MinTimeAllocation, RandomProblemsBeatOrMatchScaledHeuristic) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SampledLimits limits(DynamicLimits{}, FlatnessMap());  // DESIGN.md defaults: 33 m/s^2, w_z 0.3
  MinTimeAllocator allocator(limits);
  for (int trial = 0; trial < 2; ++trial) {
    WaypointProblem p;
    p.waypoints.resize(3, 4);
    p.waypoints.col(0).setZero();
    for (int i = 1; i < 4; ++i) {
      p.waypoints.col(i) = p.waypoints.col(i - 1) + Eigen::Vector3d(3 + u(rng), 2 * u(rng), u(rng));
    }
    Eigen::VectorXd d(3);
    ASSERT_EQ(heuristic_durations(p.waypoints, {}, d), Status::kOk);
    MinTimeResult r;
    ASSERT_EQ(allocator.optimize(p, d, &r), Status::kOk) << "trial " << trial;
    EXPECT_LE(r.total_duration, r.initial_total * (1.0 + 1e-9)) << "trial " << trial;
    EXPECT_LE(r.max_violation, 0.0);
    EXPECT_GT(r.max_violation, -1e-3);  // a limit is active at the minimum time
    EXPECT_TRUE((r.durations.array() > 0.0).all());
  }
}

TEST(MinTimeAllocation, RejectsBadInput) {
  WaypointProblem p = zigzag();
  SampledLimits limits(DynamicLimits{}, FlatnessMap());
  MinTimeAllocator allocator(limits);
  MinTimeResult r;
  Eigen::VectorXd d = Eigen::VectorXd::Constant(4, 1.0);
  d[2] = 0.0;
  EXPECT_EQ(allocator.optimize(p, d, &r), Status::kNonPositiveDuration);
  d[2] = 1.0;
  p.waypoints(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(allocator.optimize(p, d, &r), Status::kNonFiniteInput);
  EXPECT_EQ(allocator.optimize(zigzag(), Eigen::VectorXd::Ones(3), &r), Status::kOutOfRange);
  EXPECT_THROW(SampledLimits(DynamicLimits{5.0, 4.0, Eigen::Vector3d::Ones()}, FlatnessMap()),
               std::invalid_argument);
}

}  // namespace
}  // namespace loong::trajectory

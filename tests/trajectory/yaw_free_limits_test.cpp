// The yaw-free reading of the dynamic limits (sampled_limits.hpp, YawMode::kFree) against the
// full flatness map: with equal x/y drag the thrust and the tilt rate |z_B'| do not depend on the
// heading and equal the thrust and |(w_x, w_y)| of FlatnessMap::compute at every yaw and yaw
// rate; a banked turn that breaks the 0.3 rad/s yaw limit with yaw held at 0 is flyable with yaw
// free (w_z = 0), while a curve that is too fast still violates the thrust; bad setups throw.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "trajectory/flatness_map.hpp"
#include "trajectory/minco_s3.hpp"
#include "trajectory/sampled_limits.hpp"

namespace loong::trajectory {
namespace {

TEST(YawFreeLimits, ThrustAndTiltRateAreTheFlatnessMapsAtEveryHeading) {
  const FlatnessMap map;  // drag (0.3, 0.3, 0.5): equal x/y
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    FlatOutput f;
    f.velocity = 8.0 * Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng));
    f.acceleration = 6.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    f.jerk = 20.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    double thrust = 0.0, tilt = 0.0;
    ASSERT_EQ(map.thrust_and_tilt_rate(f, &thrust, &tilt), Status::kOk);
    for (int k = 0; k < 4; ++k) {
      f.yaw = 3.0 * u(rng);
      f.yaw_rate = 2.0 * u(rng);
      FlatState s;
      ASSERT_EQ(map.compute(f, &s), Status::kOk);
      EXPECT_NEAR(thrust, s.thrust, 1e-9 * (1.0 + std::abs(s.thrust))) << trial;
      EXPECT_NEAR(tilt, std::hypot(s.body_rates.x(), s.body_rates.y()), 1e-9 * (1.0 + tilt))
          << trial << " yaw " << f.yaw;
    }
  }
}

// A 90 degree banked turn at ~6 m/s through three waypoints, resting at both ends.
PiecewiseQuintic banked_turn(MincoS3* minco, double time_scale) {
  Eigen::Matrix3Xd wp(3, 3);
  wp << 0.0, 6.0, 6.0,  //
      0.0, 0.0, 6.0,    //
      1.5, 1.5, 1.5;
  Eigen::VectorXd d(2);
  d << 1.6 * time_scale, 1.6 * time_scale;
  EXPECT_EQ(minco->solve(wp, d, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
            Status::kOk);
  return minco->trajectory();
}

TEST(YawFreeLimits, ABankedTurnNeedsNoYawRateWhenYawIsFree) {
  MincoS3 minco(2);
  const PiecewiseQuintic turn = banked_turn(&minco, 1.0);
  DynamicLimits held;  // DESIGN.md: 33 m/s^2, 10/10/0.3 rad/s, yaw held at 0
  const SampledLimits held_limits(held, FlatnessMap(), 32);
  const SampledLimits free_limits(yaw_free_limits(), FlatnessMap(), 32);
  EXPECT_EQ(held_limits.values_per_sample(), 4);
  EXPECT_EQ(free_limits.values_per_sample(), 2);
  EXPECT_EQ(free_limits.num_constraints(2), 2 * 2 * 33);
  double v_held = 0.0, v_free = 0.0;
  ASSERT_EQ(held_limits.max_violation(turn, &v_held), Status::kOk);
  ASSERT_EQ(free_limits.max_violation(turn, &v_free), Status::kOk);
  // Held at yaw 0 the turn's body z rate exceeds 0.3 rad/s; with yaw free it is feasible.
  EXPECT_GT(v_held, 0.0);
  EXPECT_LE(v_free, 0.0);
  // The free reading is the thrust and the tilt rate at the samples, nothing else.
  std::vector<double> values(static_cast<std::size_t>(free_limits.num_constraints(2)));
  ASSERT_EQ(free_limits.evaluate(turn, values.data()), Status::kOk);
  const FlatnessMap map;
  const double tau = turn.duration(1) * 5 / 32;
  FlatOutput f;
  f.velocity = turn.segment_derivative(1, tau, 1);
  f.acceleration = turn.segment_derivative(1, tau, 2);
  f.jerk = turn.segment_derivative(1, tau, 3);
  double thrust = 0.0, tilt = 0.0;
  ASSERT_EQ(map.thrust_and_tilt_rate(f, &thrust, &tilt), Status::kOk);
  EXPECT_NEAR(values[2 * (33 + 5)], thrust / 33.0, 1e-12);
  EXPECT_NEAR(values[2 * (33 + 5) + 1], tilt / 10.0, 1e-12);

  // Three times as fast the same turn exceeds the thrust limit, yaw free or not.
  MincoS3 fast_minco(2);
  const PiecewiseQuintic fast = banked_turn(&fast_minco, 1.0 / 3.0);
  ASSERT_EQ(free_limits.max_violation(fast, &v_free), Status::kOk);
  EXPECT_GT(v_free, 0.0);
}

TEST(YawFreeLimits, RejectsUnequalXYDragAndReportsIt) {
  const FlatnessMap skewed(Eigen::Vector3d(0.3, 0.4, 0.5));
  EXPECT_THROW(SampledLimits(yaw_free_limits(), skewed), std::invalid_argument);
  EXPECT_NO_THROW(SampledLimits(DynamicLimits{}, skewed));  // held yaw handles any drag
  double thrust = 0.0, tilt = 0.0;
  EXPECT_EQ(skewed.thrust_and_tilt_rate(FlatOutput{}, &thrust, &tilt), Status::kOutOfRange);
  FlatOutput free_fall;  // a = g, no velocity: the thrust direction is undefined
  free_fall.acceleration = Eigen::Vector3d(0.0, 0.0, -9.81);
  EXPECT_EQ(FlatnessMap().thrust_and_tilt_rate(free_fall, &thrust, &tilt),
            Status::kFlatnessSingular);
  FlatOutput nan;
  nan.jerk.x() = std::nan("");
  EXPECT_EQ(FlatnessMap().thrust_and_tilt_rate(nan, &thrust, &tilt), Status::kNonFiniteInput);
}

}  // namespace
}  // namespace loong::trajectory

// Level-flight bound with the body drag: the isotropic case equals the closed-form point mass,
// the tilt optimum matches a brute-force search over the force balance, and the profile and the
// end-speed variant are consistent.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "scenario/level_flight_bound.hpp"
#include "scenario/point_mass_bound.hpp"

namespace loong::scenario {
namespace {

const LevelFlightBody kBody{.collective_max = 33.0, .gravity = 9.81, .drag_xy = 0.3, .drag_z = 0.5};

TEST(LevelFlightBound, IsotropicDragIsTheClosedFormPointMass) {
  LevelFlightBody iso = kBody;
  iso.drag_z = iso.drag_xy;
  for (double cap : {50.0, 30.0, 1e9}) {
    const LevelFlightBound b = min_time_level_flight(100.0, iso, cap);
    const PointMassBound ref =
        min_time_rest_to_rest(100.0, {level_flight_accel_max(33.0, 9.81), 0.3, cap});
    EXPECT_NEAR(b.time, ref.time, 1e-6 * ref.time) << cap;
    EXPECT_NEAR(b.peak_speed, ref.peak_speed, 1e-5 * ref.peak_speed) << cap;
    EXPECT_NEAR(b.accel_distance, ref.accel_distance, 1e-4) << cap;
    EXPECT_NEAR(b.brake_time, ref.brake_time, 1e-6) << cap;
  }
  EXPECT_NEAR(level_flight_accel(iso, 20.0, false), level_flight_accel_max(33.0, 9.81) - 6.0, 1e-9);
  EXPECT_NEAR(level_flight_accel(iso, 20.0, true), level_flight_accel_max(33.0, 9.81) + 6.0, 1e-9);
}

// Independent: scan the tilt, hold the height with the thrust (force balance written in world
// components, not the simplified form), keep the feasible thrusts, take the best along-path value.
double brute_force(const LevelFlightBody& b, double v, bool braking) {
  double best = -1e300;
  for (int i = 0; i < 200000; ++i) {
    const double phi = (i + 0.5) / 200000.0 * 0.5 * M_PI;
    const double sx = braking ? -std::sin(phi) : std::sin(phi), cz = std::cos(phi);
    // Body z = (sx, 0, cz), body x = (cz, 0, -sx); velocity (v, 0, 0).
    const double vz = v * sx, vx = v * cz;  // components on body z and body x
    const double drag_x = -(b.drag_xy * vx * cz + b.drag_z * vz * sx);
    const double drag_z = -(b.drag_xy * vx * -sx + b.drag_z * vz * cz);
    const double T = (b.gravity - drag_z) / cz;  // vertical balance
    if (T < 0.0 || T > b.collective_max) continue;
    const double ax = T * sx + drag_x;
    best = std::max(best, braking ? -ax : ax);
  }
  return best;
}

TEST(LevelFlightBound, TiltOptimumMatchesABruteForceSearch) {
  for (double v : {0.0, 10.0, 30.0, 50.0})
    for (bool braking : {false, true})
      EXPECT_NEAR(level_flight_accel(kBody, v, braking), brute_force(kBody, v, braking), 2e-3)
          << v << " " << braking;
  // The body's drag lifts when braking and pushes down when accelerating: braking is stronger.
  EXPECT_GT(level_flight_accel(kBody, 40.0, true), level_flight_accel(kBody, 40.0, false) + 20.0);
}

TEST(LevelFlightBound, BodyDragBoundOfTheHundredMetreMission) {
  const LevelFlightBound b = min_time_level_flight(100.0, kBody, 50.0);
  // More drag along the path while accelerating than 0.3: slower than the closed form's 3.653 s.
  EXPECT_GT(b.time, 3.7);
  EXPECT_LT(b.time, 3.9);
  EXPECT_LT(b.peak_speed, 50.0);
  EXPECT_NEAR(b.accel_distance + b.cruise_distance + b.brake_distance, 100.0, 1e-6);
  EXPECT_NEAR(b.accel_time + b.cruise_time + b.brake_time, b.time, 1e-12);
  // The profile: from rest to rest, monotone in time, its integral is the distance.
  ASSERT_GT(b.t.size(), 100u);
  EXPECT_DOUBLE_EQ(b.t.front(), 0.0);
  EXPECT_DOUBLE_EQ(b.v.front(), 0.0);
  EXPECT_NEAR(b.t.back(), b.time, 1e-12);
  EXPECT_DOUBLE_EQ(b.v.back(), 0.0);
  double s = 0.0;
  for (std::size_t i = 1; i < b.t.size(); ++i) {
    ASSERT_GE(b.t[i], b.t[i - 1]);
    s += 0.5 * (b.v[i] + b.v[i - 1]) * (b.t[i] - b.t[i - 1]);
  }
  EXPECT_NEAR(s, 100.0, 0.05);
  // Arriving within 1 m below 1 m/s is quicker, but not by more than the last metre's share.
  const LevelFlightBound a = min_time_level_flight(99.0, kBody, 50.0, 1.0);
  EXPECT_LT(a.time, b.time);
  EXPECT_GT(a.time, b.time - 0.1);
}

TEST(LevelFlightBound, BadInputNamesTheField) {
  const auto msg = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  LevelFlightBody weak = kBody;
  weak.collective_max = 9.0;
  EXPECT_NE(msg([&] { level_flight_accel(weak, 1.0, false); }).find("collective_max"),
            std::string::npos);
  EXPECT_NE(msg([&] { min_time_level_flight(-1.0, kBody, 50.0); }).find("distance"),
            std::string::npos);
  EXPECT_NE(msg([&] { min_time_level_flight(10.0, kBody, 50.0, 60.0); }).find("end_speed"),
            std::string::npos);
  LevelFlightBody neg = kBody;
  neg.drag_z = -1.0;
  EXPECT_NE(msg([&] { level_flight_accel(neg, 1.0, true); }).find("drag_z"), std::string::npos);
}

}  // namespace
}  // namespace loong::scenario

// Terminal braking: the envelope is the stopping curve at eta times the level-flight
// deceleration (independent RK4 check), the planned reference never passes the path end nor the
// envelope, starts braking earlier when the thrust needs time to turn, and the path acceleration
// is the model's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "scenario/terminal_braking.hpp"

namespace loong::scenario {
namespace {

BrakingModel model(double turn_time) {
  BrakingModel m;
  m.body = {.collective_max = 33.0, .gravity = 9.81, .drag_xy = 0.3, .drag_z = 0.5};
  m.speed_max = 50.0;
  m.eta = 0.9;
  m.turn_time = turn_time;
  return m;
}

TEST(TerminalBraking, EnvelopeStopsWithinTheDistance) {
  const BrakingModel m = model(0.0);
  const BrakingProfile p(m);
  EXPECT_DOUBLE_EQ(p.envelope(0.0), 0.0);
  for (double D : {1.0, 10.0, 30.0}) {
    // RK4 of v' = -eta a_brake(v) from the envelope speed to rest: the distance is D.
    double v = p.envelope(D), s = 0.0;
    const double h = 1e-4;
    const auto f = [&](double w) {
      return -m.eta * level_flight_accel(m.body, std::max(w, 0.0), true);
    };
    while (v > 0.0) {
      const double k1 = f(v), k2 = f(v + 0.5 * h * k1), k3 = f(v + 0.5 * h * k2),
                   k4 = f(v + h * k3);
      s += h * (v + h * (k1 + k2 + k3) / 6.0);
      v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
    }
    EXPECT_NEAR(s, D, 2e-3 * D + 1e-3) << D;
  }
  // Monotone in D.
  EXPECT_LT(p.envelope(5.0), p.envelope(6.0));
}

TEST(TerminalBraking, PlanStaysOnThePathAndUnderTheEnvelope) {
  const BrakingProfile p(model(0.26));
  std::vector<double> s;
  // Far from the end: no braking, the reference speeds up from 40 m/s towards the cap.
  EXPECT_FALSE(p.plan(0.0, 40.0, 0.0, 1000.0, 0.03, 20, s));
  ASSERT_EQ(s.size(), 21u);
  EXPECT_DOUBLE_EQ(s[0], 0.0);
  EXPECT_GT(s[20], 40.0 * 0.6);
  EXPECT_LT(s[20], 50.0 * 0.6 + 1e-9);
  // 30 m from the end at 43 m/s: it brakes, never passes the end, never exceeds the envelope.
  EXPECT_TRUE(p.plan(70.0, 43.0, 10.0, 100.0, 0.03, 20, s));
  for (int k = 1; k <= 20; ++k) {
    EXPECT_LE(s[k], 100.0);
    EXPECT_GE(s[k], s[k - 1]);
    const double v_mid = (s[k] - s[k - 1]) / 0.03;
    EXPECT_LE(v_mid, 50.0 + 1e-9);
  }
  // At the end at rest: the reference stays there.
  p.plan(100.0, 0.0, 0.0, 100.0, 0.03, 20, s);
  EXPECT_DOUBLE_EQ(s[20], 100.0);
}

TEST(TerminalBraking, EndTooCloseToStopAtIsPassedAtTheFeasibleDeceleration) {
  // SUPER map, 1.13 s: 19.5 m/s, not accelerating, the observed end 3 m ahead. The stop needs
  // the thrust turn (jerk-limited) plus ~10 m: the old profile stopped dead at the end (a
  // reference the MPCC could only chase by trading height for deceleration).
  const BrakingModel m = model(0.26);
  const BrakingProfile p(m);
  std::vector<double> s;
  ASSERT_TRUE(p.plan(0.0, 19.5, 0.0, 3.0, 0.03, 20, s));
  EXPECT_GT(s[20], 3.0 + 2.0);  // runs past the end
  const double a_full = level_flight_accel(m.body, 19.5, true);
  const double jerk = (level_flight_accel(m.body, 19.5, false) + a_full) / m.turn_time;
  for (int k = 1; k < 20; ++k) {
    const double v0 = (s[k] - s[k - 1]) / 0.03, v1 = (s[k + 1] - s[k]) / 0.03;
    // Never harder than the full level-flight deceleration at the higher speed (5 % for the
    // mid-point differences), and no faster than the jerk allows from zero acceleration.
    EXPECT_GE((v1 - v0) / 0.03, -1.05 * level_flight_accel(m.body, v0, true)) << k;
    EXPECT_GE((v1 - v0) / 0.03, -jerk * (k + 1) * 0.03 - 1e-6) << k;
    EXPECT_GE(v1, 0.0);
  }
  // A stop that fits is unchanged: it ends at the end, not past it.
  ASSERT_TRUE(p.plan(0.0, 10.0, 0.0, 6.0, 0.03, 20, s));
  EXPECT_LE(s[20], 6.0);
  EXPECT_GT(s[20], 5.0);
}

TEST(TerminalBraking, TurnTimeStartsBrakingEarlier) {
  // The distance from the end at 43 m/s (accelerating) where braking first binds in the horizon.
  const auto trigger = [](double turn) {
    const BrakingProfile p(model(turn));
    std::vector<double> s;
    for (double D = 100.0; D > 0.0; D -= 0.1)
      if (p.plan(0.0, 43.0, 10.0, D, 0.03, 20, s)) return D;
    return 0.0;
  };
  const double no_turn = trigger(0.0), turn = trigger(0.3);
  EXPECT_GT(turn, no_turn + 3.0);  // about v t_turn / 2 = 6 m earlier
  EXPECT_LT(turn, no_turn + 15.0);
}

TEST(TerminalBraking, PathAccelerationIsTheModel) {
  const LevelFlightBody b = model(0.0).body;
  const Eigen::Vector3d x(1.0, 0.0, 0.0);
  // Hover: level, weight-carrying thrust, at rest.
  EXPECT_NEAR(
      path_acceleration(b, {1, 0, 0, 0}, Eigen::Vector3d::Zero(), 9.81, Eigen::Vector3d(0, 0, 1)),
      0.0, 1e-12);
  // Pitched by phi about +y (nose down, thrust forward), at rest: c sin(phi) along x.
  const double phi = 0.7;
  const Eigen::Vector4d q(std::cos(phi / 2), 0.0, std::sin(phi / 2), 0.0);
  EXPECT_NEAR(path_acceleration(b, q, Eigen::Vector3d::Zero(), 20.0, x), 20.0 * std::sin(phi),
              1e-12);
  // Level, moving along x: the horizontal body drag only.
  EXPECT_NEAR(path_acceleration(b, {1, 0, 0, 0}, 10.0 * x, 9.81, x), -3.0, 1e-12);
  // The turn time is the rotation through both tilts: at the rate limit alone when the angular
  // acceleration is unbounded, longer with the rotors' authority and the torque slew.
  const double tilts = level_flight_tilt(b, 50.0, false) + level_flight_tilt(b, 50.0, true);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(braking_turn_time(b, 50.0, {10.0, inf, 0.0}), tilts / 10.0, 1e-15);
  EXPECT_GT(braking_turn_time(b, 50.0, {10.0, inf, 0.0}), 0.2);
  EXPECT_NEAR(braking_turn_time(b, 50.0, {10.0, 30.0, 0.05}),
              rotation_time({10.0, 30.0, 0.05}, tilts), 1e-15);
}

// corner_speed against the geometry of its arc: for turns of 10..170 deg, the circle tangent to
// both segments of a vertex at the origin, with radius v^2 / a_lat, comes closest to the vertex
// at exactly the clearance (the nearest of 20,001 points along the arc, brute force).
TEST(CornerSpeed, ItsArcLeavesTheVertexByTheClearance) {
  const double a_lat = 28.0, e = 0.45;
  for (double deg = 10.0; deg <= 170.0; deg += 20.0) {
    const double turn = deg * std::numbers::pi / 180.0;
    const double v = corner_speed(turn, e, a_lat);
    const double R = v * v / a_lat;
    // Incoming along +x to the vertex, outgoing at `turn` to the left: the centre lies on the
    // inner bisector, R / cos(turn / 2) from the vertex.
    const double bis = 0.5 * (std::numbers::pi + turn);  // direction of the inner bisector
    const double dc = R / std::cos(0.5 * turn);
    const double cx = dc * std::cos(bis), cy = dc * std::sin(bis);
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / 20000.0;
      nearest = std::min(nearest, std::hypot(cx + R * std::cos(phi), cy + R * std::sin(phi)));
    }
    EXPECT_NEAR(nearest, e, 1e-6 + R * 1e-6) << deg << " deg";
    // Tangent to the incoming line y = 0: the centre is R above it.
    EXPECT_NEAR(cy, R, 1e-9 * R) << deg << " deg";
  }
  EXPECT_TRUE(std::isinf(corner_speed(0.0, e, a_lat)));
  EXPECT_EQ(corner_speed(std::numbers::pi, e, a_lat), 0.0);
  EXPECT_EQ(corner_speed(1.0, 0.0, a_lat), 0.0);
  EXPECT_EQ(corner_speed(std::nan(""), e, a_lat), 0.0);
}

}  // namespace
}  // namespace loong::scenario

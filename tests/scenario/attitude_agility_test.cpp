// Attitude agility of an airframe (the terminal braking's turn time): the rotors' angular
// acceleration about the weakest horizontal axis against closed forms for the X and plus
// frames and a brute force over every rotor-thrust vertex for the hexa, and the rest-to-rest
// rotation time against a simulated bang-bang turn.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "scenario/attitude_agility.hpp"

namespace loong::scenario {
namespace {

airframe::Airframe load(const char* name) {
  return airframe::load_airframe(std::string(LOONG_SOURCE_DIR) + "/airframes/" + name);
}

// Largest rest-to-rest authority about axis angle th by enumerating every vertex of the
// rotor-thrust box (2^n thrust assignments): independent of the per-rotor max/min sum.
double vertex_accel(const airframe::Airframe& af, double th) {
  const auto& rs = af.params.rotors;
  const Eigen::Vector3d u(std::cos(th), std::sin(th), 0.0);
  double up = -1e300, down = 1e300;
  for (unsigned mask = 0; mask < (1u << rs.size()); ++mask) {
    Eigen::Vector3d tau = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const double f = (mask >> i) & 1u ? rs[i].thrust_max : rs[i].thrust_min;
      tau += rs[i].position.cross(Eigen::Vector3d(0.0, 0.0, f));
    }
    up = std::max(up, tau.dot(u));
    down = std::min(down, tau.dot(u));
  }
  return std::min(up, -down) / u.dot(af.params.inertia * u);
}

TEST(AttitudeAgility, XFrameIsWeakestAboutItsDiagonal) {
  const airframe::Airframe af = load("default.yaml");
  const AttitudeAgility a = attitude_agility(af);
  // Rotors at (+-l, +-l): about the diagonal only two rotors have an arm, sqrt(2) l each.
  const double l = af.params.rotors[0].position.x();
  const double f = af.params.rotors[0].thrust_max - af.params.rotors[0].thrust_min;
  const Eigen::Matrix3d& J = af.params.inertia;
  const double diagonal = std::sqrt(2.0) * l * f / (0.5 * (J(0, 0) + J(1, 1)));
  EXPECT_NEAR(a.accel_max, diagonal, 1e-9 * diagonal);
  EXPECT_NEAR(a.accel_max, 27.93, 0.01);  // rad/s^2
  EXPECT_DOUBLE_EQ(a.rate_max, 10.0);
  EXPECT_NEAR(a.torque_slew_time, f / af.limits.thrust_rate_max, 1e-15);
}

TEST(AttitudeAgility, PlusFrameIsWeakestAboutAnArm) {
  const airframe::Airframe af = load("quad_plus_7inch.yaml");
  const AttitudeAgility a = attitude_agility(af);
  // Rotors on the axes at distance L: about x only the two rotors on y push, L each.
  const double L = af.params.rotors[0].position.x();
  const double f = af.params.rotors[0].thrust_max - af.params.rotors[0].thrust_min;
  const double arm_axis = L * f / std::min(af.params.inertia(0, 0), af.params.inertia(1, 1));
  EXPECT_NEAR(a.accel_max, arm_axis, 1e-9 * arm_axis);
}

TEST(AttitudeAgility, HexaMatchesTheBruteForceOverThrustVertices) {
  for (const char* name : {"hexa_heavy.yaml", "racer_5inch.yaml", "fmax25.yaml"}) {
    const airframe::Airframe af = load(name);
    double worst = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 3600; ++j)
      worst = std::min(worst, vertex_accel(af, std::numbers::pi * j / 3600));
    // The component samples every 0.5 deg: within a fraction of a percent of the 0.05 deg grid.
    EXPECT_GE(attitude_agility(af).accel_max, worst * (1.0 - 1e-12)) << name;
    EXPECT_LE(attitude_agility(af).accel_max, worst * 1.002) << name;
  }
}

// Simulated time-optimal turn: full acceleration until the rate limit or until the remaining
// angle is the stopping angle, then coast / decelerate; explicit steps of h.
double simulated_turn(double rate_max, double accel_max, double angle) {
  const double h = 1e-6;
  double phi = 0.0, w = 0.0, t = 0.0;
  while (phi < angle && t < 100.0) {
    const bool stop = angle - phi <= w * w / (2.0 * accel_max);
    const double acc = stop ? -accel_max : (w < rate_max ? accel_max : 0.0);
    w = std::clamp(w + acc * h, 0.0, rate_max);
    phi += w * h;
    t += h;
    if (stop && w <= 0.0) break;
  }
  return t;
}

TEST(AttitudeAgility, RotationTimeIsTheBangBangTurn) {
  const double inf = std::numeric_limits<double>::infinity();
  // Rate-limited (long turn) and acceleration-limited (short turn) regimes.
  for (double angle : {0.3, 1.0, 2.2, 6.0}) {
    const AttitudeAgility a{10.0, 28.0, 0.0};
    EXPECT_NEAR(rotation_time(a, angle), simulated_turn(10.0, 28.0, angle), 2e-3) << angle;
  }
  EXPECT_NEAR(rotation_time({10.0, 28.0, 0.0}, 2.2), 2.0 * std::sqrt(2.2 / 28.0), 1e-15);
  EXPECT_NEAR(rotation_time({10.0, 28.0, 0.0}, 6.0), 0.6 + 10.0 / 28.0, 1e-15);
  EXPECT_NEAR(rotation_time({10.0, inf, 0.0}, 2.2), 0.22, 1e-15);
  EXPECT_NEAR(rotation_time({10.0, 28.0, 0.064}, 2.2), 2.0 * std::sqrt(2.2 / 28.0) + 0.064, 1e-15);
  EXPECT_THROW(rotation_time({0.0, 28.0, 0.0}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace loong::scenario

// Point-mass rest-to-rest minimum time: analytic no-drag cases, and the drag case against an
// independent numerical integration of the bang-bang flight.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenario/point_mass_bound.hpp"

namespace loong::scenario {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PointMassBound, NoDragNoCapIsTwoSqrtLOverA) {
  const PointMassBound b =
      min_time_rest_to_rest(100.0, {.accel_max = 4.0, .drag = 0.0, .speed_max = kInf});
  EXPECT_NEAR(b.time, 2.0 * std::sqrt(100.0 / 4.0), 1e-9);
  EXPECT_NEAR(b.peak_speed, std::sqrt(100.0 * 4.0), 1e-9);
  EXPECT_NEAR(b.accel_distance, 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(b.cruise_time, 0.0);
}

TEST(PointMassBound, NoDragWithSpeedCapCruises) {
  // a = 10, v = 20: accelerate 2 s over 20 m, cruise 60 m in 3 s, brake 2 s: 7 s = L/v + v/a.
  const PointMassBound b =
      min_time_rest_to_rest(100.0, {.accel_max = 10.0, .drag = 0.0, .speed_max = 20.0});
  EXPECT_NEAR(b.time, 100.0 / 20.0 + 20.0 / 10.0, 1e-12);
  EXPECT_NEAR(b.cruise_distance, 60.0, 1e-12);
  EXPECT_NEAR(b.peak_speed, 20.0, 0.0);
}

TEST(PointMassBound, TinyDragApproachesTheNoDragTime) {
  const PointMassBound b0 = min_time_rest_to_rest(100.0, {4.0, 0.0, kInf});
  const PointMassBound b1 = min_time_rest_to_rest(100.0, {4.0, 1e-9, kInf});
  EXPECT_NEAR(b1.time, b0.time, 1e-6);
}

// Integrates s'' = a - d s' by RK4 (step 1e-5 s): a = +a_max up to the switch speed, then
// a = -a_max to rest; the switch speed is found by bisection on the distance flown, and a cruise
// at the cap fills the rest when the cap binds. Independent of the closed forms.
double simulate_bang_bang(double L, double a, double d, double cap) {
  const double h = 1e-5;
  const auto fly = [&](double v_switch, double* total_distance) {
    double s = 0.0, v = 0.0, t = 0.0;
    // Accelerate with exact landing on v_switch (substep by the remaining speed gain).
    while (v < v_switch - 1e-13) {
      double step = h;
      const double acc = a - d * v;
      if (v + acc * step > v_switch) step = (v_switch - v) / acc;
      const auto f = [&](double vv) { return a - d * vv; };
      const double k1 = f(v), k2 = f(v + 0.5 * step * k1), k3 = f(v + 0.5 * step * k2),
                   k4 = f(v + step * k3);
      s += step * (v + step * (k1 + k2 + k3) / 6.0);
      v += step * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
      t += step;
    }
    // Brake distance from v_switch: integrate a copy.
    double sb = 0.0, vb = v, tb = 0.0;
    while (vb > 1e-13) {
      double step = h;
      const double acc = -a - d * vb;
      if (vb + acc * step < 0.0) step = -vb / acc;
      const auto f = [&](double vv) { return -a - d * vv; };
      const double k1 = f(vb), k2 = f(vb + 0.5 * step * k1), k3 = f(vb + 0.5 * step * k2),
                   k4 = f(vb + step * k3);
      sb += step * (vb + step * (k1 + k2 + k3) / 6.0);
      vb += step * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
      tb += step;
    }
    const double cruise = std::max(0.0, L - sb - s);
    *total_distance = s + sb;
    return t + cruise / v + tb;
  };
  double lo = 0.0, hi = std::min(cap, 0.999999 * a / d), dist = 0.0;
  fly(hi, &dist);
  if (dist <= L) return fly(hi, &dist);  // cap binds: cruise in between
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    fly(mid, &dist);
    (dist < L ? lo : hi) = mid;
  }
  return fly(0.5 * (lo + hi), &dist);
}

TEST(PointMassBound, DragCaseMatchesNumericalIntegration) {
  // The default airframe's numbers: c_max = 33, g = 9.81, horizontal drag 0.3, cap 50 m/s.
  const double a = level_flight_accel_max(33.0, 9.81);
  EXPECT_NEAR(a, std::sqrt(33.0 * 33.0 - 9.81 * 9.81), 1e-12);
  for (double cap : {50.0, 20.0}) {
    const PointMassBound b = min_time_rest_to_rest(100.0, {a, 0.3, cap});
    const double t_num = simulate_bang_bang(100.0, a, 0.3, cap);
    EXPECT_NEAR(b.time, t_num, 1e-6) << "cap " << cap;
    EXPECT_NEAR(b.accel_distance + b.cruise_distance + b.brake_distance, 100.0, 1e-9);
    // Drag slows acceleration more than it helps braking: slower than without drag.
    EXPECT_GT(b.time, min_time_rest_to_rest(100.0, {a, 0.0, cap}).time);
  }
}

TEST(PointMassBound, RejectsBadInputNamingTheField) {
  const auto message = [](double L, PointMassLimits l) {
    try {
      min_time_rest_to_rest(L, l);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0.0, {1, 0, 1}).find("distance"), std::string::npos);
  EXPECT_NE(message(1.0, {-1, 0, 1}).find("accel_max"), std::string::npos);
  EXPECT_NE(message(1.0, {1, -0.1, 1}).find("drag"), std::string::npos);
  EXPECT_NE(message(1.0, {1, 0, 0}).find("speed_max"), std::string::npos);
  EXPECT_THROW(level_flight_accel_max(9.0, 9.81), std::invalid_argument);
}

TEST(PointMassBound, LevelFlightDragMixesBodyDragsByTheTilt) {
  // c = 2 g: tilt 60 deg, cos^2 = 1/4: 0.25 * 0.3 + 0.75 * 0.5.
  EXPECT_NEAR(level_flight_drag(0.3, 0.5, 2.0 * 9.81, 9.81), 0.45, 1e-12);
  EXPECT_NEAR(level_flight_drag(0.3, 0.3, 33.0, 9.81), 0.3, 1e-12);
}

}  // namespace
}  // namespace loong::scenario

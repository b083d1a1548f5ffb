// Terminal braking profile: stopping distance equals the point-mass brake phase, the re-solved
// deceleration stops exactly within the distance left, the profile ends at rest at that distance.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario/point_mass_bound.hpp"
#include "scenario/terminal_braking.hpp"

namespace loong::scenario {
namespace {

TEST(TerminalBraking, StoppingDistanceMatchesThePointMassBrakePhase) {
  // Rest-to-rest bound with a huge acceleration: the brake phase from the peak is what we check.
  EXPECT_NEAR(stopping_distance(20.0, 10.0, 0.0), 20.0, 1e-12);  // v^2 / 2a
  const double v = 30.0, a = 25.0, d = 0.4;
  // Integrate v' = -a - d v to rest (RK4, tiny step) as an independent check.
  double s = 0.0, w = v;
  const double h = 1e-5;
  while (w > 0.0) {
    const auto f = [&](double x) { return -a - d * x; };
    const double k1 = f(w), k2 = f(w + 0.5 * h * k1), k3 = f(w + 0.5 * h * k2), k4 = f(w + h * k3);
    s += h * (w + h * (k1 + k2 + k3) / 6.0);
    w += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
  }
  EXPECT_NEAR(stopping_distance(v, a, d), s, 1e-3);
  EXPECT_NEAR(braking_distance_at(100.0, v, a, d), stopping_distance(v, a, d), 1e-9);
  EXPECT_DOUBLE_EQ(braking_distance_at(0.0, v, a, d), 0.0);
}

TEST(TerminalBraking, ResolvedDecelerationStopsWithinTheDistanceLeft) {
  const double v = 40.0, d = 0.3, cap = 28.0;
  for (double D : {40.0, 60.0, 120.0}) {
    const double a = braking_decel(v, D, d, cap);
    EXPECT_LE(a, cap);
    EXPECT_NEAR(stopping_distance(v, a, d), D, 1e-6 * D) << D;
  }
  // Too short to stop at the cap: the cap is returned.
  EXPECT_DOUBLE_EQ(braking_decel(v, 5.0, d, cap), cap);
}

}  // namespace
}  // namespace loong::scenario

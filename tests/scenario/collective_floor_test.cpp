// The closed-loop collective floor (scenario/collective_floor.hpp) against a closed form and a
// brute-force search over rotor thrust splits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario/collective_floor.hpp"

namespace loong::scenario {
namespace {

airframe::Airframe shipped(const std::string& name) {
  airframe::Airframe af =
      airframe::load_airframe(std::string(LOONG_SOURCE_DIR) + "/airframes/" + name);
  af.limits.has_collective_thrust = false;  // the floor is for airframes without a range
  return af;
}

// Largest |torque| about body x (axis 0) or y (axis 1), either sign, over a grid of splits of F
// over four rotors within their bounds (f_4 = F - f_1 - f_2 - f_3).
double grid_torque(const airframe::Airframe& af, int axis, double sign, double F, int steps) {
  const auto& R = af.params.rotors;
  double best = -1e300;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j)
      for (int k = 0; k <= steps; ++k) {
        const double f[4] = {R[0].thrust_max * i / steps, R[1].thrust_max * j / steps,
                             R[2].thrust_max * k / steps, 0.0};
        const double f4 = F - f[0] - f[1] - f[2];
        if (f4 < R[3].thrust_min - 1e-12 || f4 > R[3].thrust_max + 1e-12) continue;
        double tau = 0.0;
        for (int r = 0; r < 4; ++r) {
          const double fr = r == 3 ? f4 : f[r];
          tau += (axis == 0 ? R[r].position.y() : -R[r].position.x()) * fr;
        }
        best = std::max(best, sign * tau);
      }
  return best;
}

TEST(CollectiveFloor, XQuadIsTheClosedFormOfItsStifferAxis) {
  const airframe::Airframe af = shipped("default.yaml");
  const double T = af.mpcc.horizon * af.mpcc.dt;
  // Two rotors of a side carry the whole collective at the arm l / sqrt 2: c = J w / (T arm m),
  // the larger of x (J 0.050) and y (J 0.053).
  const double arm = 0.0795495128834866, m = 1.55;
  EXPECT_NEAR(rate_authority_collective(af, T), 0.053 * 10.0 / (T * arm * m), 1e-9);
}

TEST(CollectiveFloor, PlusQuadPutsTheCollectiveOnOneRotor) {
  // One rotor on each arm: every rotor at its minimum (the pair on the axis cancels), the rest of
  // the collective on the rotor of the positive arm, need / arm of it.
  const airframe::Airframe af = shipped("quad_plus_7inch.yaml");
  const auto& P = af.params;
  const double T = af.mpcc.horizon * af.mpcc.dt;
  double lo = 0.0, need = 0.0;
  for (const auto& r : P.rotors) lo += r.thrust_min;
  for (int axis = 0; axis < 2; ++axis) {
    double arm = 0.0;
    for (const auto& r : P.rotors)
      arm = std::max(arm, std::abs(axis == 0 ? r.position.y() : r.position.x()));
    need = std::max(need, P.inertia(axis, axis) * af.limits.body_rate_max[axis] / (T * arm));
  }
  EXPECT_NEAR(rate_authority_collective(af, T), (lo + need) / P.mass, 1e-9);
}

TEST(CollectiveFloor, BruteForceSplitsReachTheTorqueAtTheFloorAndNotBelow) {
  const airframe::Airframe af = shipped("default.yaml");
  const auto& P = af.params;
  const double T = af.mpcc.horizon * af.mpcc.dt;
  const double c = rate_authority_collective(af, T);
  const int steps = 60;
  bool short_below = false;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {1.0, -1.0}) {
      const double need = P.inertia(axis, axis) * af.limits.body_rate_max[axis] / T;
      // At the floor some split reaches the torque (the grid holds the optimal split: two rotors
      // at c m / 2 lie on it only approximately, so allow one grid step of torque).
      const double step_torque = 0.0795495128834866 * P.rotors[0].thrust_max / steps;
      EXPECT_GE(grid_torque(af, axis, sign, c * P.mass, steps), need - 2.0 * step_torque)
          << axis << " " << sign;
      // 3 % below it no split does about the binding axis (y: the larger inertia).
      const double below = grid_torque(af, axis, sign, 0.97 * c * P.mass, steps);
      if (axis == 1) {
        EXPECT_LT(below, need) << sign;
      }
      if (below < need) short_below = true;
    }
  EXPECT_TRUE(short_below);
}

TEST(CollectiveFloor, AddedOnlyWithoutARangeAndBelowHover) {
  airframe::Airframe af = shipped("default.yaml");
  const double T = af.mpcc.horizon * af.mpcc.dt;
  const airframe::Airframe with = with_collective_floor(af);
  ASSERT_TRUE(with.limits.has_collective_thrust);
  EXPECT_DOUBLE_EQ(with.limits.collective_thrust_min, rate_authority_collective(af, T));
  EXPECT_NEAR(with.limits.collective_thrust_max, 33.0, 1e-9);
  // A file's own range wins.
  af.limits.has_collective_thrust = true;
  af.limits.collective_thrust_min = 1.0;
  af.limits.collective_thrust_max = 30.0;
  EXPECT_EQ(with_collective_floor(af).limits.collective_thrust_min, 1.0);
  // A floor that would forbid descending (sluggish airframe: 10x the inertia) is not added.
  af.limits.has_collective_thrust = false;
  af.params.inertia *= 10.0;
  EXPECT_FALSE(with_collective_floor(af).limits.has_collective_thrust);
}

}  // namespace
}  // namespace loong::scenario

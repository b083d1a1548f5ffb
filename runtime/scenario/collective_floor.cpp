#include "scenario/collective_floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace loong::scenario {

namespace {

// Largest torque about the body axis with lever arms `arm` (torque of rotor i = arm_i f_i) for a
// total thrust F: the linear program max sum arm_i f_i, sum f_i = F, lo_i <= f_i <= hi_i, solved
// greedily (every rotor at its minimum, the rest of F to the longest arms first).
double max_torque(const std::vector<double>& arm, const std::vector<double>& lo,
                  const std::vector<double>& hi, double F) {
  std::vector<std::size_t> order(arm.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return arm[a] > arm[b]; });
  double left = F, torque = 0.0;
  for (std::size_t i = 0; i < arm.size(); ++i) {
    left -= lo[i];
    torque += arm[i] * lo[i];
  }
  for (std::size_t i : order) {
    const double add = std::clamp(left, 0.0, hi[i] - lo[i]);
    torque += arm[i] * add;
    left -= add;
  }
  return torque;
}

}  // namespace

double rate_authority_collective(const airframe::Airframe& af, double horizon) {
  const auto& P = af.params;
  const double m = P.mass;
  std::vector<double> lo, hi, arm_x, arm_y;
  double F_lo = 0.0;
  for (const auto& r : P.rotors) {
    lo.push_back(r.thrust_min);
    hi.push_back(r.thrust_max);
    arm_x.push_back(r.position.y());   // tau_x = y f
    arm_y.push_back(-r.position.x());  // tau_y = -x f
    F_lo += r.thrust_min;
  }
  double c = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double need = P.inertia(axis, axis) * af.limits.body_rate_max[axis] / horizon;
    // Both signs of the rate: the torque must be available in either direction.
    for (double sign : {1.0, -1.0}) {
      std::vector<double> arm = axis == 0 ? arm_x : arm_y;
      for (double& a : arm) a *= sign;
      // The greedy torque grows with F until every positive arm is full, then falls: bisect
      // on the rising part.
      double F_peak = F_lo;
      for (std::size_t i = 0; i < arm.size(); ++i)
        if (arm[i] > 0.0) F_peak += hi[i] - lo[i];
      if (max_torque(arm, lo, hi, F_peak) < need) return std::numeric_limits<double>::infinity();
      double a = F_lo, b = F_peak;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (a + b);
        (max_torque(arm, lo, hi, mid) >= need ? b : a) = mid;
      }
      c = std::max(c, b / m);
    }
  }
  return c;
}

airframe::Airframe with_collective_floor(airframe::Airframe af, double hover_share) {
  if (af.limits.has_collective_thrust) return af;
  const double floor = rate_authority_collective(af, af.mpcc.horizon * af.mpcc.dt);
  if (!(floor < hover_share * af.params.gravity)) return af;
  double f_max = 0.0;
  for (const auto& r : af.params.rotors) f_max += r.thrust_max;
  af.limits.has_collective_thrust = true;
  af.limits.collective_thrust_min = floor;
  af.limits.collective_thrust_max = f_max / af.params.mass;
  return af;
}

}  // namespace loong::scenario

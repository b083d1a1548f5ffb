#include "scenario/attitude_agility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace loong::scenario {

AttitudeAgility attitude_agility(const airframe::Airframe& af) {
  const auto& rotors = af.params.rotors;
  const Eigen::Matrix3d& J = af.params.inertia;
  AttitudeAgility a;
  a.rate_max = af.limits.body_rate_max.head<2>().minCoeff();
  double slew_range = 0.0;
  for (const auto& r : rotors) slew_range = std::max(slew_range, r.thrust_max - r.thrust_min);
  a.torque_slew_time = slew_range / af.limits.thrust_rate_max;
  constexpr int kAxes = 360;  // axis angles 0, 0.5, ..., 179.5 deg (u and -u are the same axis)
  a.accel_max = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kAxes; ++j) {
    const double th = std::numbers::pi * j / kAxes;
    const Eigen::Vector3d u(std::cos(th), std::sin(th), 0.0);
    double up = 0.0, down = 0.0;  // largest positive and negative torque about u
    for (const auto& r : rotors) {
      const double c = r.position.y() * u.x() - r.position.x() * u.y();  // (r x e_z) . u
      up += std::max(c * r.thrust_max, c * r.thrust_min);
      down += std::min(c * r.thrust_max, c * r.thrust_min);
    }
    const double authority = std::min(up, -down);
    if (!(authority > 0.0))
      throw std::invalid_argument("attitude agility: the rotors give no torque about an axis");
    a.accel_max = std::min(a.accel_max, authority / u.dot(J * u));
  }
  return a;
}

double rotation_time(const AttitudeAgility& a, double angle) {
  if (!(a.rate_max > 0.0) || !(a.accel_max > 0.0) || !(a.torque_slew_time >= 0.0))
    throw std::invalid_argument("rotation time: limits must be positive");
  const double phi = std::max(0.0, angle);
  double t;
  if (!std::isfinite(a.accel_max)) {
    t = phi / a.rate_max;
  } else if (phi * a.accel_max <= a.rate_max * a.rate_max) {
    t = 2.0 * std::sqrt(phi / a.accel_max);  // accelerate half way, decelerate the other half
  } else {
    t = phi / a.rate_max + a.rate_max / a.accel_max;  // ramps to and from the rate limit
  }
  return t + a.torque_slew_time;
}

}  // namespace loong::scenario

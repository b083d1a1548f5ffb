#include "fcu/setpoint_guard.hpp"

#include <algorithm>
#include <cmath>

namespace loong::fcu {
namespace {

// Clamps v to [lo, hi]; sets `clamped` if it moved.
double limit(double v, double lo, double hi, bool& clamped) {
  const double c = std::clamp(v, lo, hi);
  if (c != v) clamped = true;
  return c;
}

}  // namespace

SetpointStatus guard_setpoint(Setpoint& sp, const SetpointLimits& limits) {
  bool clamped = false;
  if (auto* r = std::get_if<RotorThrustSetpoint>(&sp)) {
    if (r->count != limits.rotor_count || r->count == 0 || r->count > kMaxRotors) {
      return SetpointStatus::kRejectedShape;
    }
    for (std::size_t i = 0; i < r->count; ++i) {
      if (!std::isfinite(r->thrust[i])) return SetpointStatus::kRejectedNonFinite;
    }
    for (std::size_t i = 0; i < r->count; ++i) {
      r->thrust[i] = limit(r->thrust[i], 0.0, limits.max_rotor_thrust, clamped);
    }
  } else {
    auto& b = std::get<BodyRateSetpoint>(sp);
    for (double v : b.rate) {
      if (!std::isfinite(v)) return SetpointStatus::kRejectedNonFinite;
    }
    if (!std::isfinite(b.collective)) return SetpointStatus::kRejectedNonFinite;
    for (std::size_t i = 0; i < 3; ++i) {
      b.rate[i] = limit(b.rate[i], -limits.max_body_rate[i], limits.max_body_rate[i], clamped);
    }
    b.collective = limit(b.collective, 0.0, limits.max_collective, clamped);
  }
  return clamped ? SetpointStatus::kClamped : SetpointStatus::kAccepted;
}

}  // namespace loong::fcu

#pragma once
// The gate every setpoint passes before it can reach a wire: a non-finite value rejects the
// whole setpoint (a NaN is a controller failure, and clamping it would invent a number);
// finite values outside the configured ranges are clamped and reported.
#include "fcu/fcu_link.hpp"
#include "fcu/setpoint.hpp"

namespace loong::fcu {

struct SetpointLimits {
  std::array<double, 3> max_body_rate{10, 10, 5};  // rad/s, symmetric
  double max_collective = 1e9;                     // N; min 0
  double max_rotor_thrust = 1e9;                   // N per rotor; min 0
  std::size_t rotor_count = 4;                     // rotor setpoints must have this count
};

// Checks and clamps `sp` in place. Returns kAccepted, kClamped, kRejectedNonFinite or
// kRejectedShape; on rejection `sp` is unspecified.
SetpointStatus guard_setpoint(Setpoint& sp, const SetpointLimits& limits);

}  // namespace loong::fcu

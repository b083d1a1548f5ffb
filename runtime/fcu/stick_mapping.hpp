#pragma once
// Body rates + collective thrust -> Betaflight stick command, through the FCU's rate curves
// (betaflight_rates.hpp) and the thrust curve (thrust_curve.hpp).
//
// Sign convention (Betaflight's sticks, mode independent): roll stick right = roll right
// (right side down), pitch stick forward = nose down, yaw stick right = nose right (clockwise
// seen from above). In loong's body frame (x forward, y left, z up) these are +wx, +wy and
// -wz: roll = +wx, pitch = +wy, yaw = -wz.
#include "fcu/betaflight_rates.hpp"
#include "fcu/rc_map.hpp"
#include "fcu/setpoint.hpp"
#include "fcu/thrust_curve.hpp"

namespace loong::fcu {

struct StickMapping {
  BetaflightRates roll, pitch, yaw;
  ThrustCurve thrust;
};

// Stick command for a finite setpoint (the caller checks finiteness); arm and throttle flags
// set for flight (arm = true, throttle_low = false). Rates beyond a curve's reach saturate.
StickCommand body_rate_to_sticks(const StickMapping& m, const BodyRateSetpoint& sp);

// The body rates [rad/s] a stick command makes the FCU command (the forward map, for tests
// and for reporting what was actually sent after rounding).
std::array<double, 3> sticks_to_body_rate(const StickMapping& m, const StickCommand& c);

}  // namespace loong::fcu

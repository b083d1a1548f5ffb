// How fast an airframe can turn its thrust axis, for the terminal braking's turn from forward to
// backward tilt. A multirotor turns its thrust only by turning its body: rest to rest, the turn
// by an angle is bounded by the body-rate limit and by the angular acceleration its rotors'
// differential thrust gives about the turn's axis, and the differential itself builds up at the
// thrust-rate limit. The rate limit alone (the braking model's earlier estimate) put the
// default airframe's turn at 0.25 s; the rotors give 27.9 rad/s^2 about its weakest axis,
// for a 0.66 s turn.
#pragma once

#include "airframe/airframe.hpp"

namespace loong::scenario {

struct AttitudeAgility {
  double rate_max = 0.0;          // rad/s, the smaller roll/pitch body-rate bound
  double accel_max = 0.0;         // rad/s^2, about the weakest horizontal body axis
  double torque_slew_time = 0.0;  // s, the slowest rotor from its thrust_min to thrust_max
};

// Rotor thrusts act along body z at their positions r_i, so about a horizontal unit axis u the
// torque is sum_i ((r_i x e_z) . u) f_i with f_i in [thrust_min, thrust_max]; the symmetric
// rest-to-rest authority is the smaller of its largest positive and negative values, divided by
// u' I u. The heading at a braking is arbitrary, so the weakest axis counts (sampled every
// 0.5 degrees; the diagonal of an X frame, the arm axis of a plus frame). Gyroscopic and yaw
// reaction torques are neglected: small against the differential at the body rates braking
// uses. Throws std::invalid_argument when an axis has no authority.
AttitudeAgility attitude_agility(const airframe::Airframe& af);

// Time-optimal rest-to-rest rotation by `angle` (rad) with |omega| <= rate_max and
// |omega'| <= accel_max (bang-bang, coasting at the rate limit when it is reached), plus one
// torque slew (the differential's build-up and reversal at the thrust-rate limit, lumped).
// accel_max = +inf gives angle / rate_max (+ slew).
double rotation_time(const AttitudeAgility& a, double angle);

}  // namespace loong::scenario

// The collective floor of closed-loop flight. A plan of the MPCC may cut every rotor to its
// lower bound: the quickest end of a push, but with all rotors idle no torque is left to turn
// the thrust back, so the attitude keeps the body rate it had while the vehicle falls (dense
// forest: 0.6 s at 60-80 deg tilt, a metre of height lost, a trunk met low). The floor keeps the
// collective where the rotors can still stop the largest roll or pitch rate within the MPCC's
// horizon: the plan always has the torque to re-orient before its horizon ends.
#pragma once

#include "airframe/airframe.hpp"

namespace loong::scenario {

// Smallest mass-normalised collective c [m/s^2] at which some split of c m over the rotors
// (thrust_min <= f_i <= thrust_max) gives the torque J_ii w_max,i / horizon about the body x and
// y axes (the larger of the two; yaw excluded: rotor drag torques are not what turns the thrust
// vector). Infinite when even the full collective cannot give it.
double rate_authority_collective(const airframe::Airframe& af, double horizon);

// af with limits.collective_thrust = [floor, f_max], floor = rate_authority_collective over the
// MPCC horizon (N dt), when af has no collective range of its own and the floor is below
// `hover_share` of gravity (the vehicle must be able to descend); otherwise af unchanged.
airframe::Airframe with_collective_floor(airframe::Airframe af, double hover_share = 0.75);

}  // namespace loong::scenario

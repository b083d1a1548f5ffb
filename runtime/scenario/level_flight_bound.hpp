// Minimum flight time along a straight level line of a thrust-vector point mass that has the
// quadrotor's collective-thrust limit, its anisotropic body drag and the progress-speed cap:
// the yardstick of issue 5's 100 m mission (the rotational dynamics are relaxed: the thrust
// direction turns instantly, so no quadrotor flight of the same line can be faster).
//
// Level flight at speed v >= 0 along +x, thrust T <= c_max along the body z axis tilted by phi
// from vertical, body drag -R diag(d_xy, d_xy, d_z) R^T v. The drag has a component along v,
// (d_xy cos^2 phi + d_z sin^2 phi) v, and a vertical one, (d_z - d_xy) sin phi cos phi v, which
// pushes down when the thrust tilts forward (accelerating) and lifts when it tilts back
// (braking). Holding the height fixes T, and the along-path acceleration simplifies to
//   accelerating: T = g / cos phi + k v sin phi,  s'' = g tan phi - d_xy v   (k = d_z - d_xy)
//   braking:      T = g / cos phi - k v sin phi,  s'' = -(g tan phi + d_xy v)
// Both grow with phi, so the best is the largest tilt with T <= c_max. With d_z = d_xy this is
// the isotropic case s'' = +-sqrt(c_max^2 - g^2) - d v of point_mass_bound.hpp.
//
// The 1-D problem s'' in [-a_brake(v), a_accel(v)], 0 <= v <= v_max is solved as usual: full
// acceleration, cruise at v_max if the cap is reached, full braking to the end speed; phase times
// and distances are integrals over v (composite Simpson, a(v) is smooth) and the peak speed is
// found by bisection on the distance.
#pragma once

#include <vector>

namespace loong::scenario {

struct LevelFlightBody {
  double collective_max = 0.0;  // m/s^2, sum of rotor thrust limits / mass (> gravity)
  double gravity = 9.81;        // m/s^2
  double drag_xy = 0.0;         // 1/s, horizontal body drag (the body x and y drag must agree)
  double drag_z = 0.0;          // 1/s, drag along the thrust axis
};

// Best along-path acceleration (braking = false) or deceleration (braking = true) at speed v.
// Throws std::invalid_argument naming the field for c_max <= g, negative drag or v < 0.
double level_flight_accel(const LevelFlightBody& body, double v, bool braking);
// The tilt of the thrust axis from vertical (rad) that gives it.
double level_flight_tilt(const LevelFlightBody& body, double v, bool braking);

struct LevelFlightBound {
  double time = 0.0, peak_speed = 0.0;
  double accel_time = 0.0, cruise_time = 0.0, brake_time = 0.0;              // s
  double accel_distance = 0.0, cruise_distance = 0.0, brake_distance = 0.0;  // m
  // The optimal speed over time (for plots), from rest to the end speed, every ~10 ms.
  std::vector<double> t, v;
};

// From rest over `distance` to `end_speed` (0: rest to rest; a flight that counts as arrived
// below some speed is compared with that speed). Throws std::invalid_argument naming the field
// for distance <= 0, speed_max <= 0, end_speed < 0 or end_speed >= speed_max.
LevelFlightBound min_time_level_flight(double distance, const LevelFlightBody& body,
                                       double speed_max, double end_speed = 0.0);

}  // namespace loong::scenario

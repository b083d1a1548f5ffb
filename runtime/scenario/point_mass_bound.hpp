// Minimum flight time of a point mass along a straight line, from rest to rest: the yardstick
// for how close closed-loop MPCC flight comes to time-optimal (issue 5: the empty-world 100 m
// mission must be within 15 % of it).
//
// Model (1-D, along the line): s'' = a - d s', |a| <= a_max, 0 <= s' <= v_max. With linear drag
// the system is linear, so by Pontryagin the optimum is bang-bang with one switch, plus a cruise
// arc at v_max when the speed cap binds (cruise needs a = d v_max <= a_max): accelerate at +a_max,
// (cruise), brake at -a_max. Closed forms per phase, as functions of the peak speed V:
//   accelerate 0 -> V:  t_a = -ln(1 - dV/a)/d,  x_a = -V/d - a ln(1 - dV/a)/d^2
//   brake      V -> 0:  t_b =  ln(1 + dV/a)/d,  x_b =  V/d - a ln(1 + dV/a)/d^2
// (d -> 0: t = V/a, x = V^2 / 2a). x_a + x_b grows monotonically in V; the peak is found by
// bisection to machine precision when the cap does not bind.
//
// For a quadrotor in level flight with mass-normalised collective thrust limit c_max, the thrust
// must also carry gravity, so the horizontal acceleration bound is a_max = sqrt(c_max^2 - g^2).
#pragma once

namespace loong::scenario {

struct PointMassLimits {
  double accel_max = 0.0;  // m/s^2, > 0
  double drag = 0.0;       // 1/s, >= 0
  double speed_max = 0.0;  // m/s, > 0 (may be +infinity)
};

struct PointMassBound {
  double time = 0.0;                                                         // s, total
  double peak_speed = 0.0;                                                   // m/s
  double accel_time = 0.0, cruise_time = 0.0, brake_time = 0.0;              // s
  double accel_distance = 0.0, cruise_distance = 0.0, brake_distance = 0.0;  // m
};

// Throws std::invalid_argument naming the field for distance <= 0, non-finite values, accel_max
// <= 0, drag < 0, speed_max <= 0, or a speed cap that drag makes unreachable (d v_max > a_max is
// fine: the cap then never binds).
PointMassBound min_time_rest_to_rest(double distance, const PointMassLimits& limits);

// Horizontal acceleration bound of level flight: sqrt(c_max^2 - g^2). Throws if c_max <= g.
double level_flight_accel_max(double collective_max, double gravity);

// Drag along the flight direction of a body in full-thrust level flight: its thrust axis is
// tilted by phi from vertical with cos(phi) = g / c_max, so a horizontal velocity has the
// components v cos(phi) on a horizontal body axis and v sin(phi) on the thrust axis, and the
// linear body drag R D R^T v has the component (d_xy cos^2 phi + d_z sin^2 phi) v along v.
double level_flight_drag(double drag_xy, double drag_z, double collective_max, double gravity);

}  // namespace loong::scenario

// Terminal braking of the MPCC controller. A contouring MPCC rewards progress and sees only its
// horizon (N dt = 0.6 s, 27 m at 45 m/s), less than the distance it needs to stop from top
// speed (about 30 m at 31 m/s^2): left alone it reaches the path end too fast to stop. So when
// the path left to the goal comes within the stopping distance of a point mass braking at
// `eta` times the thrust-limited deceleration, the stage references become a time-parameterised
// braking profile along the path that comes to rest exactly at the goal: each cycle the
// deceleration a is re-solved from the current speed v0 and the distance left D (x_b(v0, a) = D,
// so errors are corrected instead of accumulated), and stage k tracks the profile's position at
// k dt (tangent zero: a fixed point per stage, i.e. trajectory tracking). The profile first
// holds the speed for what is left of `turn_time` since the trigger (re-orienting the thrust
// takes time the point mass does not need), then decelerates. Defaults measured on the default
// airframe's 100 m mission (eta, turn, cap -> flight time): 0.9/0.3/1.0 over-rotated and
// overshot the goal; 0.6/0.5/1.0 4.64 s; 0.75/0.4/0.85 4.51 s; 0.8/0.4/0.9 4.46 s.
// Point mass with linear drag d under constant deceleration a (see point_mass_bound.hpp):
//   s(t) = (v0 + a/d)(1 - e^{-dt})/d - (a/d) t  until t_stop = ln(1 + d v0 / a) / d.
#pragma once

namespace loong::scenario {

struct BrakingModel {
  double accel_max = 0.0;  // m/s^2, thrust-limited horizontal deceleration (level flight)
  double drag = 0.0;       // 1/s
  double eta = 0.8;        // fraction of accel_max the trigger plans with
  // s: the vehicle must first turn its thrust from forward to backward (about 150 deg of
  // pitch); the profile holds the speed for this long after the trigger before decelerating.
  double turn_time = 0.4;
  // Fraction of accel_max the re-solved deceleration may use (the rest is margin for attitude
  // control: demanding all of it made the RTI over-rotate the vehicle).
  double cap = 0.9;
};

// Stopping distance from speed v at deceleration a.
double stopping_distance(double v, double a, double drag);
// Deceleration that stops from v within distance D (capped at a_cap when D is too short).
double braking_decel(double v, double D, double drag, double a_cap);
// Distance covered after time t of braking from v at deceleration a (constant after the stop).
double braking_distance_at(double t, double v, double a, double drag);

}  // namespace loong::scenario

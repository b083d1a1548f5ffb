// Terminal braking of the MPCC controller. A contouring MPCC rewards progress and sees only its
// horizon (N dt = 0.6 s, 27 m at 45 m/s), less than the distance it needs to stop from top
// speed: left alone it reaches the path end too fast to stop. The fix is a progress-speed limit
// from the distance left: the speed envelope v_env(D) from which the vehicle can still stop
// within D braking at `eta` times its level-flight deceleration (level_flight_bound.hpp: thrust
// tilted back, the body drag and its lift help). Each cycle a reference progress s(t) over the
// horizon is integrated from the vehicle's own arc length and speed along the path (so errors
// are corrected, not accumulated): it speeds up at the level-flight acceleration while below
// the envelope and the cap, and follows the envelope once it meets it. As soon as the envelope
// binds anywhere in the horizon, the stage references become these points (tangent zero: a
// fixed point per stage, i.e. trajectory tracking) and stay so to the goal.
//
// Why tracking rather than a bound on v_theta: the generated solver has no per-stage progress
// bound, and tracking a profile that starts at the vehicle needs none. Why this is better than
// a constant re-solved deceleration: below the envelope the optimum keeps its speed (or speeds
// up) and brakes late at full deceleration; a constant deceleration that stops exactly at the
// goal brakes early and gently, and each cycle behind it makes the next one gentler still.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "scenario/attitude_agility.hpp"
#include "scenario/level_flight_bound.hpp"

namespace loong::scenario {

struct BrakingModel {
  LevelFlightBody body;  // collective_max 0: no terminal braking (the path end is open)
  double speed_max = std::numeric_limits<double>::infinity();  // m/s, progress-speed cap
  // Fraction of the level-flight deceleration the envelope plans with. Measured on the default
  // airframe's 100 m mission (eta -> flight time, turn_time from braking_turn_time): 0.85 4.32 s,
  // 0.9 4.29 s, 0.95 4.19 s (stops ~0.1 m past the goal), 1.0 4.19 s. Without the turn ramp
  // (turn_time 0) the vehicle fell behind the turn: 0.9 overshot by 0.7 m, 0.91 lost the QP,
  // 0.92 and more over-rotated (4.8-5.3 s). turn_time 0.15-0.4 s at eta 0.95: 4.18-4.26 s.
  double eta = 0.95;
  double accel_eta = 1.0;  // fraction of the level-flight acceleration below the envelope
  // s, time to turn the thrust from full forward to full backward tilt (braking_turn_time()):
  // the profile's acceleration changes at most by (a_accel + a_brake) / turn_time per second.
  double turn_time = 0.0;
  bool enabled() const { return body.collective_max > 0.0; }
};

// Highest speed at which a path vertex turning by `angle` (rad, 0..pi) is flown on a circular
// arc tangent to both segments that leaves the vertex by at most `clearance` (m) with lateral
// acceleration `lateral_accel` (m/s^2): the arc's radius is R = e cos(a/2) / (1 - cos(a/2)), its
// speed sqrt(a_lat R). +infinity for a straight vertex, 0 for a U-turn, no clearance or NaN.
double corner_speed(double angle, double clearance, double lateral_accel);

// Thrust-axis turn from the forward tilt of full level acceleration to the backward tilt of full
// level braking at speed v: rotation_time(agility, phi_accel + phi_brake).
double braking_turn_time(const LevelFlightBody& body, double v, const AttitudeAgility& agility);

// Acceleration along unit tangent t of the airframe at attitude q = (w, x, y, z), velocity v and
// collective thrust c (m/s^2): the model's c z_B - g e_z - R D R^T v with D = diag(d_xy, d_xy,
// d_z), i.e. R D R^T v = d_xy v + (d_z - d_xy)(z_B . v) z_B.
double path_acceleration(const LevelFlightBody& body, const Eigen::Vector4d& q,
                         const Eigen::Vector3d& v, double c, const Eigen::Vector3d& t);

class BrakingProfile {
 public:
  // Tabulates the envelope and the acceleration of `model` (throws std::invalid_argument from
  // level_flight_bound for a body that cannot fly level). A disabled model gives an empty
  // profile whose plan() never binds.
  explicit BrakingProfile(const BrakingModel& model);

  // Speed from which a stop within distance D is still possible (0 for D <= 0).
  double envelope(double D) const;
  // Distance the envelope needs to stop from speed v (the inverse of envelope(); 0 when disabled).
  double stopping_distance(double v) const;

  // Reference arc length s[k] at k dt (k = 0..n) from arc length s0, speed v0 and acceleration
  // a0 along a path of `length`, s[0] = s0, past `length` only when even the full
  // deceleration (reached at the turn's jerk) cannot stop there. The acceleration ramps (see
  // turn_time): braking starts early enough that the ramp ends on the envelope. Returns whether
  // braking starts within the horizon.
  bool plan(double s0, double v0, double a0, double length, double dt, int n,
            std::vector<double>& s) const;

 private:
  BrakingModel model_;
  double v_top_ = 0.0;          // top of the tables
  std::vector<double> d_env_;   // stopping distance at speed v_i (increasing)
  std::vector<double> a_up_;    // acceleration at v_i
  std::vector<double> a_down_;  // full deceleration at v_i
  double accel(double v) const;
  double full_decel(double v) const;
};

}  // namespace loong::scenario

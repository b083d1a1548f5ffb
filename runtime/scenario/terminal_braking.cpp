#include "scenario/terminal_braking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace loong::scenario {

namespace {

// Speed table points: the tables are smooth in v, linear interpolation on 600 points is far
// below the controller's own errors.
constexpr int kPoints = 600;
// Integration steps per stage of the reference (dt = 30 ms -> 5 ms).
constexpr int kSubsteps = 6;
// m/s: a profile reaching the end faster than this could not stop there (runs past it).
constexpr double kStopSpeed = 1.0;

// Linear interpolation of table f (on v_i = top i / (size - 1)) at v, clamped to the table.
double lookup(const std::vector<double>& f, double top, double v) {
  const int n = static_cast<int>(f.size()) - 1;
  const double x = std::clamp(v / top * n, 0.0, double(n));
  const int i = std::min(static_cast<int>(x), n - 1);
  return f[i] + (x - i) * (f[i + 1] - f[i]);
}

}  // namespace

BrakingProfile::BrakingProfile(const BrakingModel& model) : model_(model) {
  if (!model_.enabled()) return;
  if (!(model_.eta > 0.0 && model_.eta <= 1.0))
    throw std::invalid_argument("terminal braking: eta must be in (0, 1]");
  if (!(model_.accel_eta > 0.0 && model_.accel_eta <= 1.0))
    throw std::invalid_argument("terminal braking: accel_eta must be in (0, 1]");
  if (!(model_.speed_max > 0.0))
    throw std::invalid_argument("terminal braking: speed_max must be > 0");
  // Above the cap too: a vehicle may overshoot it a little, the envelope must still answer.
  v_top_ = std::isfinite(model_.speed_max) ? 1.5 * model_.speed_max : 150.0;
  d_env_.assign(kPoints + 1, 0.0);
  a_up_.resize(kPoints + 1);
  a_down_.resize(kPoints + 1);
  for (int i = 0; i <= kPoints; ++i) {
    const double v = v_top_ * i / kPoints;
    a_up_[i] = std::max(0.0, level_flight_accel(model_.body, v, false));
    a_down_[i] = level_flight_accel(model_.body, v, true);
    if (i > 0) {
      const double vp = v_top_ * (i - 1) / kPoints;
      d_env_[i] =
          d_env_[i - 1] + 0.5 * (v - vp) * (v / a_down_[i] + vp / a_down_[i - 1]) / model_.eta;
    }
  }
}

double BrakingProfile::accel(double v) const {
  return lookup(a_up_, v_top_, v);
}
double BrakingProfile::full_decel(double v) const {
  return lookup(a_down_, v_top_, v);
}

double BrakingProfile::envelope(double D) const {
  if (d_env_.empty() || D >= d_env_.back()) return v_top_;
  if (D <= 0.0) return 0.0;
  const auto it = std::upper_bound(d_env_.begin(), d_env_.end(), D);
  const int i = static_cast<int>(it - d_env_.begin());  // d_env_[i-1] <= D < d_env_[i]
  const double w = (D - d_env_[i - 1]) / (d_env_[i] - d_env_[i - 1]);
  return v_top_ * (i - 1 + w) / kPoints;
}

double BrakingProfile::stopping_distance(double v) const {
  if (d_env_.empty()) return 0.0;
  return lookup(d_env_, v_top_, std::max(0.0, v));
}

bool BrakingProfile::plan(double s0, double v0, double a0, double length, double dt, int n,
                          std::vector<double>& s) const {
  s.assign(static_cast<std::size_t>(n) + 1, s0);
  if (d_env_.empty()) return false;
  bool binds = false, on_envelope = false, past_end = false;
  double x = std::min(s0, length), v = std::max(0.0, v0);
  double a = std::clamp(a0, -full_decel(v), accel(v));
  double a_flown = a;  // the profile's acceleration in the last sub-step
  const double h = dt / kSubsteps;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j < kSubsteps; ++j) {
      double v_next;
      if (!on_envelope) {
        // Would a ramp from a down to the envelope's deceleration, started now, end above the
        // envelope? Then start it (a point-mass estimate at constant jerk).
        const double a_end = -model_.eta * full_decel(v);
        const double a_free = model_.accel_eta * accel(v);
        const bool ramps = model_.turn_time > 0.0;
        const double jerk = ramps ? (accel(v) + full_decel(v)) / model_.turn_time : 0.0;
        const double tau = ramps ? std::max(0.0, a - a_end) / jerk : 0.0;
        const double v_ramp = v + a * tau - 0.5 * jerk * tau * tau;
        const double x_ramp = v * tau + 0.5 * a * tau * tau - jerk * tau * tau * tau / 6.0;
        if (v_ramp > envelope(length - x - x_ramp)) {
          binds = true;
          a = ramps ? std::max(a_end, a - jerk * h) : a_end;
          if (a <= a_end) on_envelope = true;
        } else {
          a = ramps ? std::min(a_free, a + jerk * h) : a_free;
        }
        v_next = std::min(v + a * h, model_.speed_max);
        // The envelope itself is never exceeded (a late start brakes at the full deceleration).
        const double limit = envelope(length - (x + 0.5 * (v + v_next) * h));
        if (v_next > limit) {
          binds = on_envelope = true;
          v_next = std::max(limit, v - full_decel(v) * h);
        }
      } else {
        // Braking: follow the envelope (the full deceleration if above it).
        v_next = std::min(v + model_.accel_eta * accel(v) * h, model_.speed_max);
        const double limit = envelope(length - (x + 0.5 * (v + v_next) * h));
        if (v_next > limit) v_next = std::max(limit, v - full_decel(v) * h);
      }
      // Never brake harder than the vehicle can: the deceleration grows at most at the thrust
      // turn's rate, up to the full level-flight deceleration. When the distance left is
      // shorter than such a stop, the profile runs past `length` (the end of the observed space
      // is a margin, not a wall): the MPCC tracks a stop it cannot make by trading height for
      // deceleration (its contour error is isotropic), which flew it into the ground on the
      // SUPER map.
      const double jerk = model_.turn_time > 0.0 ? (accel(v) + full_decel(v)) / model_.turn_time
                                                 : std::numeric_limits<double>::infinity();
      const double a_floor = std::max(-full_decel(v), a_flown - jerk * h);
      if (v_next < v + a_floor * h) {
        v_next = v + a_floor * h;
        past_end = true;
      }
      v_next = std::max(0.0, v_next);
      a_flown = (v_next - v) / h;
      const double x_next = x + 0.5 * (v + v_next) * h;
      // Reaching the end still fast (the full deceleration was not enough): run past it too.
      if (x_next > length && v_next > kStopSpeed) past_end = true;
      if (past_end) {
        x = x_next;
        v = v_next;
      } else {
        x = std::min(length, x_next);
        v = x >= length ? 0.0 : v_next;
      }
    }
    s[static_cast<std::size_t>(k)] = x;
  }
  return binds;
}

double corner_speed(double angle, double clearance, double lateral_accel) {
  if (!(angle >= 0.0)) return 0.0;  // NaN: no known way through, slow down
  if (angle <= 1e-9) return std::numeric_limits<double>::infinity();
  if (!(clearance > 0.0) || !(lateral_accel > 0.0) || !(angle < std::numbers::pi)) return 0.0;
  const double c = std::cos(0.5 * angle);
  return std::sqrt(lateral_accel * clearance * c / (1.0 - c));
}

double braking_turn_time(const LevelFlightBody& body, double v, const AttitudeAgility& agility) {
  return rotation_time(agility,
                       level_flight_tilt(body, v, false) + level_flight_tilt(body, v, true));
}

double path_acceleration(const LevelFlightBody& b, const Eigen::Vector4d& q,
                         const Eigen::Vector3d& v, double c, const Eigen::Vector3d& t) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const Eigen::Vector3d zb(2.0 * (x * z + w * y), 2.0 * (y * z - w * x),
                           1.0 - 2.0 * (x * x + y * y));
  const Eigen::Vector3d acc = c * zb - Eigen::Vector3d(0.0, 0.0, b.gravity) - b.drag_xy * v -
                              (b.drag_z - b.drag_xy) * zb.dot(v) * zb;
  return acc.dot(t);
}

}  // namespace loong::scenario

#include "scenario/point_mass_bound.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace loong::scenario {

namespace {

// Time and distance of accelerating from 0 to V (sign = +1) or braking from V to 0 (sign = -1)
// at full thrust against drag d. Uses log1p so that d -> 0 keeps full precision; d = 0 exactly
// is the constant-acceleration case.
struct Phase {
  double time, distance;
};

Phase accelerate(double V, double a, double d) {
  if (d == 0.0) return {V / a, V * V / (2.0 * a)};
  const double r = d * V / a;  // < 1 for a reachable speed
  const double l = std::log1p(-r);
  return {-l / d, -V / d - a * l / (d * d)};
}

Phase brake(double V, double a, double d) {
  if (d == 0.0) return {V / a, V * V / (2.0 * a)};
  const double l = std::log1p(d * V / a);
  return {l / d, V / d - a * l / (d * d)};
}

void require(bool ok, const char* field, const std::string& reason) {
  if (!ok) throw std::invalid_argument(std::string("point-mass bound: ") + field + " " + reason);
}

}  // namespace

double level_flight_accel_max(double collective_max, double gravity) {
  require(std::isfinite(collective_max) && std::isfinite(gravity) && gravity >= 0.0,
          "collective_max/gravity", "must be finite (gravity >= 0)");
  require(collective_max > gravity, "collective_max", "must exceed gravity to fly level");
  return std::sqrt(collective_max * collective_max - gravity * gravity);
}

double level_flight_drag(double drag_xy, double drag_z, double collective_max, double gravity) {
  level_flight_accel_max(collective_max, gravity);  // same checks
  const double c = gravity / collective_max;
  return drag_xy * c * c + drag_z * (1.0 - c * c);
}

PointMassBound min_time_rest_to_rest(double distance, const PointMassLimits& lim) {
  require(std::isfinite(distance) && distance > 0.0, "distance", "must be finite and > 0");
  require(std::isfinite(lim.accel_max) && lim.accel_max > 0.0, "accel_max",
          "must be finite and > 0");
  require(std::isfinite(lim.drag) && lim.drag >= 0.0, "drag", "must be finite and >= 0");
  require(!std::isnan(lim.speed_max) && lim.speed_max > 0.0, "speed_max", "must be > 0");
  const double a = lim.accel_max, d = lim.drag;
  // Drag caps the reachable speed at the terminal speed a/d (approached, never reached).
  const double v_term = d > 0.0 ? a / d : std::numeric_limits<double>::infinity();
  const auto total_distance = [&](double V) {
    return accelerate(V, a, d).distance + brake(V, a, d).distance;
  };

  PointMassBound out;
  const double v_cap = lim.speed_max;
  if (v_cap < v_term && total_distance(v_cap) <= distance) {
    // The cap binds: accelerate to v_max, cruise (thrust d v_max < a_max holds it), brake.
    const Phase up = accelerate(v_cap, a, d), down = brake(v_cap, a, d);
    out.peak_speed = v_cap;
    out.accel_time = up.time;
    out.accel_distance = up.distance;
    out.brake_time = down.time;
    out.brake_distance = down.distance;
    out.cruise_distance = distance - up.distance - down.distance;
    out.cruise_time = out.cruise_distance / v_cap;
  } else {
    // Bisection on the peak speed in (0, min(v_cap, v_term)): total_distance is increasing.
    double lo = 0.0, hi = std::min(v_cap, v_term);
    if (!std::isfinite(hi)) {
      hi = 1.0;
      while (total_distance(hi) < distance) hi *= 2.0;
    }
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (total_distance(mid) < distance ? lo : hi) = mid;
    }
    const double V = 0.5 * (lo + hi);
    const Phase up = accelerate(V, a, d), down = brake(V, a, d);
    out.peak_speed = V;
    out.accel_time = up.time;
    out.accel_distance = up.distance;
    out.brake_time = down.time;
    out.brake_distance = distance - up.distance;
  }
  out.time = out.accel_time + out.cruise_time + out.brake_time;
  return out;
}

}  // namespace loong::scenario

#include "scenario/level_flight_bound.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::scenario {

namespace {

void require(bool ok, const char* field, const std::string& reason) {
  if (!ok) throw std::invalid_argument(std::string("level-flight bound: ") + field + " " + reason);
}

void check(const LevelFlightBody& b) {
  require(std::isfinite(b.gravity) && b.gravity > 0.0, "gravity", "must be finite and > 0");
  require(std::isfinite(b.collective_max) && b.collective_max > b.gravity, "collective_max",
          "must be finite and exceed gravity (level flight needs it)");
  require(std::isfinite(b.drag_xy) && b.drag_xy >= 0.0, "drag_xy", "must be finite and >= 0");
  require(std::isfinite(b.drag_z) && b.drag_z >= 0.0, "drag_z", "must be finite and >= 0");
}

// Speed grid of the phase integrals: fine enough that the trapezoid rule is exact to ~1e-8
// relative on these smooth integrands (checked against the closed form in the tests).
constexpr int kGrid = 4000;

}  // namespace

double level_flight_tilt(const LevelFlightBody& b, double v, bool braking) {
  check(b);
  require(std::isfinite(v) && v >= 0.0, "v", "must be finite and >= 0");
  const double sigma = braking ? -1.0 : 1.0;
  const double kv = sigma * (b.drag_z - b.drag_xy) * v;
  // Thrust that holds the height at tilt phi minus the limit; > 0 near 90 deg (g / cos phi).
  const auto excess = [&](double phi) {
    return b.gravity / std::cos(phi) + kv * std::sin(phi) - b.collective_max;
  };
  // The largest feasible tilt is the last root below 90 deg: step down from the top until the
  // thrust fits, then bisect (excess(0) = g - c_max < 0, so a root exists).
  const double top = 0.5 * M_PI - 1e-9, step = 0.5 * M_PI / 128.0;
  double hi = top, lo = top;
  while (lo > 0.0 && excess(lo) > 0.0) {
    hi = lo;
    lo = std::max(0.0, lo - step);
  }
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  return lo;
}

double level_flight_accel(const LevelFlightBody& b, double v, bool braking) {
  const double along = b.gravity * std::tan(level_flight_tilt(b, v, braking));
  return braking ? along + b.drag_xy * v : along - b.drag_xy * v;
}

LevelFlightBound min_time_level_flight(double distance, const LevelFlightBody& body,
                                       double speed_max, double end_speed) {
  check(body);
  require(std::isfinite(distance) && distance > 0.0, "distance", "must be finite and > 0");
  require(!std::isnan(speed_max) && speed_max > 0.0, "speed_max", "must be > 0");
  require(std::isfinite(end_speed) && end_speed >= 0.0 && end_speed < speed_max, "end_speed",
          "must be >= 0 and below speed_max");
  // Drag caps the reachable speed where a_accel = 0 (approached, never reached): find it, and
  // cruise just below it if it is under the cap.
  double v_hi = speed_max;
  if (!std::isfinite(v_hi) || level_flight_accel(body, v_hi, false) <= 0.0) {
    double lo = 0.0, hi = std::isfinite(v_hi) ? v_hi : 1.0;
    while (!std::isfinite(speed_max) && level_flight_accel(body, hi, false) > 0.0) hi *= 2.0;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (level_flight_accel(body, mid, false) > 0.0 ? lo : hi) = mid;
    }
    v_hi = lo * (1.0 - 1e-6);
  }
  // Cumulative phase integrals on a speed grid: accelerating from 0 to v_i (time, distance),
  // braking from v_i to 0 (time, distance).
  const int n = kGrid;
  std::vector<double> vs(n + 1), ta(n + 1, 0.0), xa(n + 1, 0.0), tb(n + 1, 0.0), xb(n + 1, 0.0);
  std::vector<double> inv_a(n + 1), inv_b(n + 1);
  for (int i = 0; i <= n; ++i) {
    vs[i] = v_hi * i / n;
    inv_a[i] = 1.0 / level_flight_accel(body, vs[i], false);
    inv_b[i] = 1.0 / level_flight_accel(body, vs[i], true);
  }
  for (int i = 1; i <= n; ++i) {
    const double h = vs[i] - vs[i - 1];
    ta[i] = ta[i - 1] + 0.5 * h * (inv_a[i] + inv_a[i - 1]);
    xa[i] = xa[i - 1] + 0.5 * h * (vs[i] * inv_a[i] + vs[i - 1] * inv_a[i - 1]);
    tb[i] = tb[i - 1] + 0.5 * h * (inv_b[i] + inv_b[i - 1]);
    xb[i] = xb[i - 1] + 0.5 * h * (vs[i] * inv_b[i] + vs[i - 1] * inv_b[i - 1]);
  }
  // Linear interpolation of a table at speed v.
  const auto at = [&](const std::vector<double>& f, double v) {
    const double s = std::clamp(v / v_hi * n, 0.0, double(n));
    const int i = std::min(static_cast<int>(s), n - 1);
    return f[i] + (s - i) * (f[i + 1] - f[i]);
  };
  const double te = at(tb, end_speed), xe = at(xb, end_speed);  // braking below the end speed
  const auto total = [&](double V) { return at(xa, V) + (at(xb, V) - xe); };

  LevelFlightBound out;
  double V = v_hi;
  if (at(xa, end_speed) >= distance) {
    // Too short to reach the end speed: accelerate over the whole distance.
    double lo = 0.0, hi = end_speed;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (at(xa, mid) < distance ? lo : hi) = mid;
    }
    V = 0.5 * (lo + hi);
    out.accel_time = at(ta, V);
    out.accel_distance = distance;
  } else {
    if (total(v_hi) > distance) {
      double lo = end_speed, hi = v_hi;
      for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (total(mid) < distance ? lo : hi) = mid;
      }
      V = 0.5 * (lo + hi);
    }
    out.accel_time = at(ta, V);
    out.accel_distance = at(xa, V);
    out.brake_time = at(tb, V) - te;
    out.brake_distance = at(xb, V) - xe;
    out.cruise_distance = std::max(0.0, distance - out.accel_distance - out.brake_distance);
    out.cruise_time = out.cruise_distance / V;
  }
  out.peak_speed = V;
  out.time = out.accel_time + out.cruise_time + out.brake_time;

  // The profile, one sample per ~5 ms of the grid (accelerate, cruise, brake).
  const auto push = [&](double t, double v) {
    if (out.t.empty() || t - out.t.back() >= 0.005) {
      out.t.push_back(t);
      out.v.push_back(v);
    }
  };
  for (int i = 0; i <= n && vs[i] <= V; ++i) push(ta[i], vs[i]);
  push(out.accel_time, V);
  const double t_brake0 = out.accel_time + out.cruise_time;
  out.t.push_back(t_brake0);
  out.v.push_back(V);
  if (out.brake_time > 0.0)
    for (int i = n; i >= 0; --i)
      if (vs[i] < V && vs[i] >= end_speed) push(t_brake0 + at(tb, V) - tb[i], vs[i]);
  out.t.push_back(out.time);
  out.v.push_back(out.brake_time > 0.0 ? end_speed : V);
  return out;
}

}  // namespace loong::scenario

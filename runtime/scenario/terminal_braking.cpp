#include "scenario/terminal_braking.hpp"

#include <algorithm>
#include <cmath>

namespace loong::scenario {

double stopping_distance(double v, double a, double d) {
  if (v <= 0.0) return 0.0;
  if (d <= 0.0) return v * v / (2.0 * a);
  return v / d - a * std::log1p(d * v / a) / (d * d);
}

double braking_decel(double v, double D, double d, double a_cap) {
  if (v <= 0.0) return a_cap;
  if (D <= 0.0 || stopping_distance(v, a_cap, d) >= D) return a_cap;
  // stopping_distance decreases in a: bisection on a in (0, a_cap].
  double lo = 1e-6, hi = a_cap;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stopping_distance(v, mid, d) > D ? lo : hi) = mid;
  }
  return hi;
}

double braking_distance_at(double t, double v, double a, double d) {
  if (v <= 0.0 || t <= 0.0) return 0.0;
  if (d <= 0.0) {
    const double ts = v / a;
    const double tt = std::min(t, ts);
    return v * tt - 0.5 * a * tt * tt;
  }
  const double ts = std::log1p(d * v / a) / d;
  const double tt = std::min(t, ts);
  return (v + a / d) * (-std::expm1(-d * tt)) / d - a / d * tt;
}

}  // namespace loong::scenario

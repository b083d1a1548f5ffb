#include "fcu/thrust_curve.hpp"

#include <algorithm>
#include <cmath>

namespace loong::fcu {

std::optional<ThrustCurve> ThrustCurve::quadratic(double max_thrust, double k) {
  if (!std::isfinite(max_thrust) || !std::isfinite(k) || max_thrust <= 0 || k < 0 || k > 1) {
    return std::nullopt;
  }
  ThrustCurve c;
  c.max_ = max_thrust;
  c.k_ = k;
  return c;
}

std::optional<ThrustCurve> ThrustCurve::table(std::vector<std::pair<double, double>> points) {
  if (points.size() < 2 || points.front().first != 0.0 || points.back().first != 1.0) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].first) || !std::isfinite(points[i].second)) return std::nullopt;
    if (i > 0 &&
        (points[i].first <= points[i - 1].first || points[i].second <= points[i - 1].second)) {
      return std::nullopt;
    }
  }
  if (points.front().second < 0) return std::nullopt;
  ThrustCurve c;
  c.table_ = std::move(points);
  return c;
}

double ThrustCurve::thrust(double throttle) const {
  const double u = std::isfinite(throttle) ? std::clamp(throttle, 0.0, 1.0) : 0.0;
  if (table_.empty()) return max_ * (k_ * u * u + (1 - k_) * u);
  auto hi = std::lower_bound(table_.begin(), table_.end(), u,
                             [](const auto& p, double v) { return p.first < v; });
  if (hi == table_.begin()) return hi->second;
  const auto lo = hi - 1;
  const double s = (u - lo->first) / (hi->first - lo->first);
  return lo->second + s * (hi->second - lo->second);
}

double ThrustCurve::throttle(double thrust) const {
  if (!std::isfinite(thrust) || !valid()) return 0.0;
  if (table_.empty()) {
    const double t = std::clamp(thrust / max_, 0.0, 1.0);
    if (t == 0.0) return 0.0;  // k = 1 would divide 0 by 0
    // Root of k u^2 + (1 - k) u - t = 0 in the form without cancellation (valid for k = 0).
    const double b = 1 - k_;
    return std::clamp(2 * t / (b + std::sqrt(b * b + 4 * k_ * t)), 0.0, 1.0);
  }
  if (thrust <= table_.front().second) return 0.0;
  if (thrust >= table_.back().second) return 1.0;
  auto hi = std::lower_bound(table_.begin(), table_.end(), thrust,
                             [](const auto& p, double v) { return p.second < v; });
  const auto lo = hi - 1;
  const double s = (thrust - lo->second) / (hi->second - lo->second);
  return lo->first + s * (hi->first - lo->first);
}

}  // namespace loong::fcu

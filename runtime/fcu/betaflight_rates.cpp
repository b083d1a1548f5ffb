#include "fcu/betaflight_rates.hpp"

#include <algorithm>
#include <cmath>

namespace loong::fcu {
namespace {

constexpr double kRcRateIncremental = 14.54;

// The curve for a = |d| in [0, 1], before the rate limit.
double curve(const BetaflightRates& r, double a) {
  const double shaped = r.expo > 0 ? a * (1 - r.expo) + a * a * a * a * r.expo : a;
  double rc_rate = r.rc_rate;
  if (rc_rate > 2.0) rc_rate += kRcRateIncremental * (rc_rate - 2.0);
  double rate = 200.0 * rc_rate * shaped;
  if (r.super_rate > 0) rate /= std::clamp(1.0 - a * r.super_rate, 0.01, 1.0);
  return rate;
}

}  // namespace

bool BetaflightRates::valid() const {
  const auto in = [](double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  };
  return in(rc_rate, 1e-6, 2.55) && in(super_rate, 0, 1) && in(expo, 0, 1) &&
         in(rate_limit, 1e-6, 1e4);
}

double betaflight_rate(const BetaflightRates& r, double deflection) {
  if (!std::isfinite(deflection)) return 0;
  const double d = std::clamp(deflection, -1.0, 1.0);
  const double rate = std::min(curve(r, std::abs(d)), r.rate_limit);
  return d < 0 ? -rate : rate;
}

double betaflight_max_rate(const BetaflightRates& r) {
  return std::min(curve(r, 1.0), r.rate_limit);
}

double betaflight_deflection(const BetaflightRates& r, double rate_dps) {
  if (!std::isfinite(rate_dps)) return 0;
  const double target = std::abs(rate_dps);
  if (target >= betaflight_max_rate(r)) return rate_dps < 0 ? -1.0 : 1.0;
  // Bisection on [0, 1]: the curve is continuous and non-decreasing; 60 halvings reach the
  // resolution of a double on [0, 1].
  double lo = 0, hi = 1;
  for (int i = 0; i < 60 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (curve(r, mid) < target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // Where the curve is flat (expo = 1 at the centre) any point of [lo, hi] is exact; take the
  // one whose rate is closer.
  const double a = std::abs(curve(r, lo) - target) <= std::abs(curve(r, hi) - target) ? lo : hi;
  return rate_dps < 0 ? -a : a;
}

}  // namespace loong::fcu

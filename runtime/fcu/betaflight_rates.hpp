#pragma once
// Betaflight's "BETAFLIGHT" rate curve (rates_type = BETAFLIGHT) and its inverse: the stick
// deflection that makes the flight controller command a given body rate.
//
// With d the stick deflection in [-1, 1] (rcCommand / 500) and the rate profile's rc_rate,
// super_rate and expo as fractions (the CLI's roll_rc_rate = 100 is 1.00):
//   d_e   = d (1 - expo) + d |d|^3 expo                           (expo, if expo > 0)
//   rcr   = rc_rate, or rc_rate + 14.54 (rc_rate - 2) above 2      (RC_RATE_INCREMENTAL)
//   rate  = 200 rcr d_e / clamp(1 - |d| super_rate, 0.01, 1)       [deg/s]
//   rate  = clamp(rate, -rate_limit, rate_limit)                   (rate_limit default 1998)
// The curve is odd and, for expo in [0, 1] and super_rate in [0, 1], non-decreasing in |d|, so
// the inverse is a bisection on |d| (the curve has no closed-form inverse with expo and super
// rate together). Rates beyond the curve's reach saturate at full deflection.
namespace loong::fcu {

struct BetaflightRates {
  double rc_rate = 1.0;      // roll_rc_rate / 100
  double super_rate = 0.7;   // roll_srate / 100
  double expo = 0.0;         // roll_expo / 100
  double rate_limit = 1998;  // deg/s, rate_limit
  bool valid() const;        // the ranges above (rc_rate in (0, 2.55], the rest in [0, 1])
};

// Body rate [deg/s] for deflection d in [-1, 1] (clamped).
double betaflight_rate(const BetaflightRates& r, double deflection);
// The largest rate the curve reaches (at full deflection, after the rate limit) [deg/s].
double betaflight_max_rate(const BetaflightRates& r);
// Deflection in [-1, 1] whose rate is `rate_dps`; |rate| >= max rate gives +-1; a non-finite
// rate gives 0 (centred stick).
double betaflight_deflection(const BetaflightRates& r, double rate_dps);

}  // namespace loong::fcu

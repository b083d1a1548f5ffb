#pragma once
// Collective thrust <-> throttle fraction u in [0, 1] (the FCU's throttle after min_check).
//
// Two forms, both strictly increasing so that the inverse is unique:
//  - quadratic(max_thrust, k): T(u) = T_max (k u^2 + (1 - k) u), k in [0, 1]. k = 1 is the
//    ideal propeller (thrust ~ speed^2, speed ~ throttle at constant voltage); k = 0 is a
//    linear thrust response (an FCU with thrust linearisation). PX4's THR_MDL_FAC is this k.
//    T_max is the sum of the airframe's per-rotor thrust_max. This is the default because the
//    airframe file carries T_max and nothing else about the propulsion.
//  - table(points): a measured calibration (test stand), piecewise linear between points
//    (u_i, T_i) with u_0 = 0, u_last = 1 and both strictly increasing; covers idle thrust,
//    battery sag at the calibration voltage and ESC non-linearity.
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace loong::fcu {

class ThrustCurve {
 public:
  // An empty curve (valid() false: thrust 0 everywhere); a link refuses to start with one.
  ThrustCurve() = default;
  // nullopt for max_thrust <= 0, k outside [0, 1] or non-finite values.
  static std::optional<ThrustCurve> quadratic(double max_thrust, double k);
  // nullopt unless the points are finite, at least 2, strictly increasing in u and T, with
  // u_0 = 0 and u_last = 1.
  static std::optional<ThrustCurve> table(std::vector<std::pair<double, double>> points);

  double thrust(double throttle) const;  // N, throttle clamped to [0, 1]
  double throttle(double thrust) const;  // in [0, 1]: clamped below T(0) and above T(1);
                                         // non-finite thrust gives 0
  double min_thrust() const { return thrust(0.0); }
  double max_thrust() const { return thrust(1.0); }
  bool valid() const { return max_ > 0 || !table_.empty(); }

 private:
  double max_ = 0, k_ = 0;
  std::vector<std::pair<double, double>> table_;  // empty: quadratic
};

}  // namespace loong::fcu

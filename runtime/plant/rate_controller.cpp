#include "plant/rate_controller.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace loong::plant {

RateController::RateController(const RateGains& gains, const Eigen::Matrix3d& inertia,
                               double period)
    : gains_(gains), inertia_(inertia), period_(period) {
  if (!(period_ > 0.0)) throw std::invalid_argument("rate controller: period must be > 0");
  if ((gains_.kp.array() < 0.0).any() || (gains_.ki.array() < 0.0).any() ||
      (gains_.kd.array() < 0.0).any() || (gains_.integral_limit.array() < 0.0).any() ||
      !gains_.kp.allFinite() || !gains_.ki.allFinite() || !gains_.kd.allFinite()) {
    throw std::invalid_argument("rate controller: gains and integral limit must be finite, >= 0");
  }
  if (!inertia_.allFinite()) throw std::invalid_argument("rate controller: inertia not finite");
}

void RateController::reset() {
  integral_.setZero();
  has_previous_ = false;
}

Eigen::Vector3d RateController::update(const Eigen::Vector3d& rate_setpoint,
                                       const Eigen::Vector3d& rate) {
  const Eigen::Vector3d error = rate_setpoint - rate;
  integral_ = (integral_ + period_ * error)
                  .cwiseMax(-gains_.integral_limit)
                  .cwiseMin(gains_.integral_limit);
  const Eigen::Vector3d rate_derivative =
      has_previous_ ? Eigen::Vector3d((rate - previous_rate_) / period_) : Eigen::Vector3d::Zero();
  previous_rate_ = rate;
  has_previous_ = true;
  const Eigen::Vector3d accel = gains_.kp.cwiseProduct(error) + gains_.ki.cwiseProduct(integral_) -
                                gains_.kd.cwiseProduct(rate_derivative);
  return inertia_ * accel + rate.cross(inertia_ * rate);
}

}  // namespace loong::plant

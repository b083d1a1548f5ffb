#include "plant/state_noise.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace loong::plant {

StateNoise::StateNoise(const NoiseConfig& config) : config_(config) {
  for (double s :
       {config_.position_std, config_.velocity_std, config_.attitude_std, config_.rate_std}) {
    if (!std::isfinite(s) || s < 0.0) {
      throw std::invalid_argument("state noise: standard deviations must be finite and >= 0");
    }
  }
  reset();
}

void StateNoise::reset() {
  rng_.seed(config_.seed);
}

Eigen::VectorXd StateNoise::measure(const Eigen::VectorXd& x) {
  std::normal_distribution<double> normal(0.0, 1.0);
  auto draw = [&](double s) {
    Eigen::Vector3d d;
    for (int i = 0; i < 3; ++i) d[i] = s * normal(rng_);
    return d;
  };
  Eigen::VectorXd m = x;
  m.segment<3>(0) += draw(config_.position_std);
  const Eigen::Vector3d dtheta = draw(config_.attitude_std);
  m.segment<3>(7) += draw(config_.velocity_std);
  m.segment<3>(10) += draw(config_.rate_std);
  const double angle = dtheta.norm();
  if (angle > 0.0) {
    const Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, dtheta / angle));
    const Eigen::Quaterniond qm = q * dq;
    m.segment<4>(3) << qm.w(), qm.x(), qm.y(), qm.z();
  }
  return m;
}

}  // namespace loong::plant

#include "scenario/setpoint_shaper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace loong::scenario {

RotorThrustShaper::RotorThrustShaper(const loong_solver_interface& iface, double control_period)
    : I_(iface), period_(control_period) {}

void RotorThrustShaper::shape(const PlanSampler& plan, double t, const Eigen::VectorXd& /*est*/,
                              fcu::Setpoint& out) const {
  const Eigen::VectorXd x = plan(t + period_);
  fcu::RotorThrustSetpoint sp;
  sp.count = static_cast<std::size_t>(I_.n_rotors);
  for (int i = 0; i < I_.n_rotors; ++i) sp.thrust[static_cast<std::size_t>(i)] = x[I_.idx_f + i];
  out = sp;
}

void RotorThrustShaper::hover(fcu::Setpoint& out) const {
  fcu::RotorThrustSetpoint sp;
  sp.count = static_cast<std::size_t>(I_.n_rotors);
  for (int i = 0; i < I_.n_rotors; ++i)
    sp.thrust[static_cast<std::size_t>(i)] = I_.mass * I_.gravity / I_.n_rotors;
  out = sp;
}

BodyRateShaper::BodyRateShaper(const loong_solver_interface& iface, double control_period,
                               RateLoopModel model)
    : I_(iface), period_(control_period), model_(std::move(model)) {
  const auto ok = [](const Eigen::Vector3d& v) { return v.allFinite() && v.minCoeff() >= 0.0; };
  if (!ok(model_.bandwidth) || !ok(model_.rate_limit) || !(model_.delay >= 0.0) ||
      !std::isfinite(model_.delay) || !(control_period > 0.0))
    throw std::invalid_argument(
        "body-rate shaper: bandwidth, rate limit and delay must be finite and >= 0");
  if (model_.deadbeat && model_.delay > 0.0)
    throw std::invalid_argument("body-rate shaper: deadbeat needs delay 0");
}

void BodyRateShaper::shape(const PlanSampler& plan, double t, const Eigen::VectorXd& estimate,
                           fcu::Setpoint& out) const {
  // The setpoint acts from t + delay on, over one control period: the plan at the end of that
  // period, like the rotor thrusts, and the plan's angular acceleration around it.
  const double t1 = t + model_.delay + period_;
  const Eigen::VectorXd x = plan(t1);
  const double h = 0.5 * period_;
  const Eigen::Vector3d w_dot =
      (plan(t1 + h).segment<3>(I_.idx_w) - plan(t1 - h).segment<3>(I_.idx_w)) / (2.0 * h);
  const Eigen::Vector3d w0 = estimate.segment<3>(I_.idx_w);  // deadbeat: no delay
  fcu::BodyRateSetpoint sp;
  for (int i = 0; i < 3; ++i) {
    const double k = model_.bandwidth[i];
    double w = x[I_.idx_w + i] + (k > 0.0 ? w_dot[i] / k : 0.0);
    if (model_.deadbeat && k > 0.0) {
      const double e = std::exp(-k * period_);
      w = (x[I_.idx_w + i] - e * w0[i]) / (1.0 - e);
    }
    sp.rate[static_cast<std::size_t>(i)] =
        std::clamp(w, -model_.rate_limit[i], model_.rate_limit[i]);
  }
  sp.collective = x.segment(I_.idx_f, I_.n_rotors).sum();
  out = sp;
}

void BodyRateShaper::hover(fcu::Setpoint& out) const {
  fcu::BodyRateSetpoint sp;
  sp.collective = I_.mass * I_.gravity;
  out = sp;
}

std::unique_ptr<SetpointShaper> make_setpoint_shaper(fcu::SetpointKind kind,
                                                     const loong_solver_interface& iface,
                                                     double control_period,
                                                     const RateLoopModel& model) {
  if (kind == fcu::SetpointKind::kBodyRate)
    return std::make_unique<BodyRateShaper>(iface, control_period, model);
  return std::make_unique<RotorThrustShaper>(iface, control_period);
}

}  // namespace loong::scenario

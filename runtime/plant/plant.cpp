#include "plant/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace loong::plant {
namespace {

constexpr int kQuat = 3;
constexpr int kRate = 10;
constexpr int kThrust = 13;

double checkedTick(double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("plant: tick_rate_hz must be finite and > 0");
  }
  return 1.0 / rate_hz;
}

int innerSteps(const PlantConfig& c) {
  if (c.input_mode != InputMode::kBodyRate) return 1;
  const double ratio = c.rate_loop.inner_rate_hz / c.tick_rate_hz;
  const double n = std::round(ratio);
  if (!std::isfinite(ratio) || n < 1.0 || std::abs(ratio - n) > 1e-9 * n) {
    throw std::invalid_argument(
        "plant: rate_loop.inner_rate_hz (" + std::to_string(c.rate_loop.inner_rate_hz) +
        ") must be an integer multiple of tick_rate_hz (" + std::to_string(c.tick_rate_hz) + ")");
  }
  return static_cast<int>(n);
}

const models::QuadrotorParams& checkedParams(const PlantConfig& c) {
  if (c.command_delay_ticks < 0) throw std::invalid_argument("plant: command_delay_ticks < 0");
  if (!(c.params.mass > 0.0)) throw std::invalid_argument("plant: params.mass must be > 0");
  return c.params;
}

}  // namespace

Plant::Plant(PlantConfig config, GeneratedModelFunctions model)
    : config_(std::move(config)),
      model_(model, checkedParams(config_).n_rotors(), config_.motor_time_constant),
      integrator_(model_.stateSize(), model_.inputSize(), model_.rhs(), config_.cvode),
      mixer_(config_.params),
      rate_controller_(config_.rate_loop.gains, config_.params.inertia,
                       checkedTick(config_.tick_rate_hz) / innerSteps(config_)),
      noise_(config_.noise),
      wind_(config_.wind, checkedTick(config_.tick_rate_hz)),
      tick_(checkedTick(config_.tick_rate_hz)),
      inner_steps_(innerSteps(config_)) {
  integrator_.setDenseJacobian(model_.jacobian());
  const int n = config_.params.n_rotors();
  f_min_.resize(n);
  f_max_.resize(n);
  for (int i = 0; i < n; ++i) {
    f_min_[i] = config_.params.rotors[static_cast<size_t>(i)].thrust_min;
    f_max_[i] = config_.params.rotors[static_cast<size_t>(i)].thrust_max;
  }
}

Eigen::VectorXd Plant::thrustLimited(const Eigen::VectorXd& f) const {
  return f.cwiseMax(f_min_).cwiseMin(f_max_);
}

void Plant::reset(const Eigen::VectorXd& state) {
  if (state.size() != stateSize()) {
    throw std::invalid_argument("plant reset: state has size " + std::to_string(state.size()) +
                                ", expected " + std::to_string(stateSize()));
  }
  if (!state.allFinite()) throw std::invalid_argument("plant reset: state is not finite");
  const double qn = state.segment<4>(kQuat).norm();
  if (!(qn > 1e-12)) throw std::invalid_argument("plant reset: quaternion is zero");
  state_ = state;
  state_.segment<4>(kQuat) /= qn;
  const int n = config_.params.n_rotors();
  state_.segment(kThrust, n) = thrustLimited(state_.segment(kThrust, n));
  time_ = 0.0;
  noise_.reset();
  wind_.reset();
  rate_controller_.reset();
  PlantCommand hold;
  hold.rotor_thrusts = state_.segment(kThrust, n);
  hold.collective = state_.segment(kThrust, n).sum() / config_.params.mass;
  delay_line_.assign(static_cast<size_t>(config_.command_delay_ticks), hold);
  initialised_ = true;
}

void Plant::validateCommand(const PlantCommand& c) const {
  if (config_.input_mode == InputMode::kRotorThrust) {
    if (c.rotor_thrusts.size() != config_.params.n_rotors()) {
      throw std::invalid_argument("plant step: rotor_thrusts has size " +
                                  std::to_string(c.rotor_thrusts.size()) + ", expected " +
                                  std::to_string(config_.params.n_rotors()));
    }
    if (!c.rotor_thrusts.allFinite()) {
      throw std::invalid_argument("plant step: rotor_thrusts not finite");
    }
  } else if (!c.body_rate.allFinite() || !std::isfinite(c.collective)) {
    throw std::invalid_argument("plant step: body_rate / collective not finite");
  }
}

PlantStep Plant::step(const PlantCommand& command) {
  if (!initialised_) throw std::invalid_argument("plant step: call reset(state) first");
  validateCommand(command);
  delay_line_.push_back(command);
  const PlantCommand applied = delay_line_.front();
  delay_line_.pop_front();

  const int n = config_.params.n_rotors();
  const double dt = tick_ / inner_steps_;
  Eigen::VectorXd u(model_.inputSize());
  u.tail<3>() = wind_.velocity();
  Eigen::VectorXd x = state_;
  PlantStep out;
  out.wind = wind_.velocity();
  Eigen::VectorXd f_cmd;
  for (int k = 0; k < inner_steps_; ++k) {
    if (config_.input_mode == InputMode::kRotorThrust) {
      f_cmd = thrustLimited(applied.rotor_thrusts);
    } else {
      // The FCU sees the true rates: estimate noise models the planner's state estimate.
      const Eigen::Vector3d torque =
          rate_controller_.update(applied.body_rate, x.segment<3>(kRate));
      f_cmd = thrustLimited(mixer_.mix(config_.params.mass * applied.collective, torque).thrusts);
    }
    if (config_.motor_time_constant == 0.0) x.segment(kThrust, n) = f_cmd;
    u.head(n) = f_cmd;
    const double t0 = time_ + k * dt;
    const reference::IntegrationResult r = integrator_.integrate(x, u, t0, t0 + dt);
    if (!r.success || !r.state.allFinite()) {
      out.status = PlantStatus::kIntegrationFailed;
      out.message = "plant: CVODE failed at t = " + std::to_string(r.time_reached) + " (" +
                    r.flag_name + "): " + r.message +
                    "; state held at t = " + std::to_string(time_);
      out.time = time_;
      out.true_state = state_;
      out.measured_state = noise_.measure(state_);
      out.thrust_command = f_cmd;
      return out;
    }
    x = r.state;
    x.segment<4>(kQuat).normalize();
    x.segment(kThrust, n) = thrustLimited(x.segment(kThrust, n));
  }
  state_ = x;
  time_ += tick_;
  wind_.advance();
  out.time = time_;
  out.true_state = state_;
  out.measured_state = noise_.measure(state_);
  out.thrust_command = f_cmd;
  return out;
}

}  // namespace loong::plant

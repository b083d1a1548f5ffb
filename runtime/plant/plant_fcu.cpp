#include "plant/plant_fcu.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <utility>

namespace loong::plant {
namespace {

constexpr int kQuat = 3;
constexpr int kRate = 10;
constexpr int kThrust = 13;

PlantConfig with_mode(PlantConfig c, fcu::SetpointKind kind) {
  c.input_mode = input_mode_for(kind);
  return c;
}

}  // namespace

fcu::TimePoint sim_time_point(double seconds) {
  return fcu::TimePoint{} +
         std::chrono::round<fcu::Clock::duration>(std::chrono::duration<double>(seconds));
}

double sim_seconds(fcu::TimePoint t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

InputMode input_mode_for(fcu::SetpointKind kind) {
  return kind == fcu::SetpointKind::kBodyRate ? InputMode::kBodyRate : InputMode::kRotorThrust;
}

PlantFcu::PlantFcu(fcu::SetpointKind kind, PlantConfig config, GeneratedModelFunctions model)
    : kind_(kind), plant_(with_mode(std::move(config), kind), model) {}

void PlantFcu::reset(const Eigen::VectorXd& state) {
  plant_.reset(state);
  const int n = plant_.config().params.n_rotors();
  command_ = PlantCommand{};
  command_.rotor_thrusts = plant_.state().segment(kThrust, n);
  command_.collective = command_.rotor_thrusts.sum() / plant_.config().params.mass;
  last_ = PlantStep{};
  last_.time = 0.0;
  last_.true_state = plant_.state();
  last_.measured_state = plant_.state();
  last_.thrust_command = command_.rotor_thrusts;
  state_ = fcu::FcuState{};
  state_.phase = fcu::LinkPhase::kArmed;
  state_.fcu_reports_armed = true;
  state_.have_status = true;
  report_state(sim_time_point(0.0));
}

fcu::SetpointStatus PlantFcu::send(const fcu::Setpoint& setpoint, fcu::TimePoint /*now*/) {
  const auto reject = [&](fcu::SetpointStatus s) {
    ++counters_.setpoints_rejected;
    return s;
  };
  if (state_.phase != fcu::LinkPhase::kArmed) return reject(fcu::SetpointStatus::kRejectedNotArmed);
  if (fcu::kind_of(setpoint) != kind_) return reject(fcu::SetpointStatus::kRejectedUnsupported);
  const int n = plant_.config().params.n_rotors();
  if (const auto* r = std::get_if<fcu::RotorThrustSetpoint>(&setpoint)) {
    if (r->count != static_cast<std::size_t>(n)) return reject(fcu::SetpointStatus::kRejectedShape);
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(r->thrust[static_cast<std::size_t>(i)]))
        return reject(fcu::SetpointStatus::kRejectedNonFinite);
    command_.rotor_thrusts.resize(n);
    for (int i = 0; i < n; ++i) command_.rotor_thrusts[i] = r->thrust[static_cast<std::size_t>(i)];
  } else {
    const auto& b = std::get<fcu::BodyRateSetpoint>(setpoint);
    if (!std::isfinite(b.rate[0]) || !std::isfinite(b.rate[1]) || !std::isfinite(b.rate[2]) ||
        !std::isfinite(b.collective))
      return reject(fcu::SetpointStatus::kRejectedNonFinite);
    command_.body_rate = Eigen::Vector3d(b.rate[0], b.rate[1], b.rate[2]);
    command_.collective = b.collective / plant_.config().params.mass;
  }
  ++counters_.setpoints_accepted;
  return fcu::SetpointStatus::kAccepted;
}

void PlantFcu::update(fcu::TimePoint now) {
  if (state_.phase == fcu::LinkPhase::kShutdown) return;
  const double t_now = sim_seconds(now), tick = plant_.tick();
  while (last_.status == PlantStatus::kOk && plant_.time() + tick <= t_now + 0.5 * tick) {
    last_ = plant_.step(command_);
    ++counters_.frames_sent;
  }
  report_state(now);
}

void PlantFcu::report_state(fcu::TimePoint now) {
  const Eigen::VectorXd& x = plant_.state();
  const Eigen::Quaterniond q(x[kQuat], x[kQuat + 1], x[kQuat + 2], x[kQuat + 3]);
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  // Roll, pitch, yaw (Z-Y-X Tait-Bryan) as an FCU's estimator reports them.
  state_.attitude = {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                     std::atan2(R(1, 0), R(0, 0))};
  state_.have_attitude = true;
  state_.body_rate = {x[kRate], x[kRate + 1], x[kRate + 2]};
  state_.have_body_rate = true;
  state_.last_rx = now;
  state_.fcu_alive = true;
}

void PlantFcu::request_arm(fcu::TimePoint /*now*/) {
  if (state_.phase == fcu::LinkPhase::kDisarmed) {
    state_.phase = fcu::LinkPhase::kArmed;
    state_.fcu_reports_armed = true;
  }
}

void PlantFcu::request_disarm(fcu::TimePoint /*now*/) {
  if (state_.phase == fcu::LinkPhase::kShutdown) return;
  state_.phase = fcu::LinkPhase::kDisarmed;
  state_.fcu_reports_armed = false;
}

void PlantFcu::shutdown() {
  state_.phase = fcu::LinkPhase::kShutdown;
  state_.fcu_reports_armed = false;
}

}  // namespace loong::plant

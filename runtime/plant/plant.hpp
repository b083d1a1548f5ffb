#pragma once
// The reference flight plant: the generated rigid-body model integrated with CVODE (Adams,
// rtol 1e-10 / atol 1e-12 by default) between control ticks (100 Hz by default).
//
// State (generator/models/quadrotor.hpp): x = [p(3), q(4) = (w, x, y, z), v(3), w(3),
// f(n_rotors), theta, v_theta]; theta and v_theta are the MPCC progress states, carried along
// with zero progress acceleration.
//
// Per tick: the command enters a delay line of `command_delay_ticks`; the delayed command is
// turned into rotor thrust commands f_cmd (clamped to each rotor's [thrust_min, thrust_max]):
// directly (InputMode::kRotorThrust) or by the rate-loop FCU model (InputMode::kBodyRate: body
// rate PID + mixer, run at `rate_loop.inner_rate_hz` with f_cmd held between inner updates).
// Rotor thrusts follow f_cmd instantly (motor_time_constant = 0: the thrust states are set at each
// update) or through a first-order lag computed inside the rhs (see plant_model.hpp). Wind enters
// the drag term as the air-relative velocity. After each tick the quaternion is re-normalised and
// the thrust states clamped; the measured state adds the configured estimate noise.
#include <Eigen/Core>
#include <deque>
#include <memory>
#include <string>

#include "models/quadrotor.hpp"
#include "plant/default_model.hpp"
#include "plant/gust_wind.hpp"
#include "plant/mixer.hpp"
#include "plant/plant_model.hpp"
#include "plant/rate_controller.hpp"
#include "plant/state_noise.hpp"
#include "reference/cvode_integrator.hpp"

namespace loong::plant {

enum class InputMode { kRotorThrust, kBodyRate };

struct RateLoopConfig {
  double inner_rate_hz = 500.0;  // must be an integer multiple of the tick rate
  RateGains gains;
};

struct PlantConfig {
  // Must describe the same airframe as the generated model (mass, inertia, drag, rotors): the
  // mixer, the thrust limits and the hold command use it. Default: the default airframe.
  models::QuadrotorParams params = models::QuadrotorParams::paper_default();
  double tick_rate_hz = 100.0;
  reference::CvodeOptions cvode;  // Adams, rtol 1e-10, atol 1e-12
  InputMode input_mode = InputMode::kRotorThrust;
  double motor_time_constant = 0.0;  // s; 0 = rotors follow f_cmd instantly
  RateLoopConfig rate_loop;
  int command_delay_ticks = 0;
  NoiseConfig noise;
  WindConfig wind;
};

// Fields used depend on the input mode.
struct PlantCommand {
  Eigen::VectorXd rotor_thrusts;                        // N, kRotorThrust (n_rotors)
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  // rad/s, kBodyRate
  double collective = 0.0;                              // m/s^2 (Σf / m), kBodyRate
};

enum class PlantStatus { kOk, kIntegrationFailed };

struct PlantStep {
  PlantStatus status = PlantStatus::kOk;
  std::string message;             // why integration failed (CVODE flag and text)
  double time = 0.0;               // plant time after the step (unchanged on failure)
  Eigen::VectorXd true_state;      // on failure: the state held from before the step
  Eigen::VectorXd measured_state;  // true_state plus estimate noise
  Eigen::VectorXd thrust_command;  // f_cmd of the last inner update (after limits)
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();  // world wind velocity used on this tick
};

class Plant {
 public:
  // Throws std::invalid_argument for an inconsistent configuration (model size vs rotors, rates,
  // delay < 0, ...).
  explicit Plant(PlantConfig config, GeneratedModelFunctions model = defaultGeneratedModel());

  // Sets the true state (size nx, finite, non-zero quaternion, which is normalised), time 0,
  // restarts noise and wind from their seeds and fills the delay line with the hold command
  // (kRotorThrust: the state's thrusts; kBodyRate: zero rates, collective Σf/m).
  void reset(const Eigen::VectorXd& state);

  // Advances one tick. Throws std::invalid_argument for a malformed or non-finite command, or if
  // reset() was never called. Integration failure is reported in the result and the state held.
  PlantStep step(const PlantCommand& command);

  const Eigen::VectorXd& state() const { return state_; }
  double time() const { return time_; }
  double tick() const { return tick_; }
  int stateSize() const { return model_.stateSize(); }
  const PlantConfig& config() const { return config_; }

 private:
  Eigen::VectorXd thrustLimited(const Eigen::VectorXd& f) const;
  void validateCommand(const PlantCommand& command) const;

  PlantConfig config_;
  PlantModel model_;
  reference::CvodeIntegrator integrator_;
  Mixer mixer_;
  RateController rate_controller_;
  StateNoise noise_;
  GustWind wind_;
  double tick_;
  int inner_steps_;
  Eigen::VectorXd f_min_, f_max_;
  std::deque<PlantCommand> delay_line_;
  Eigen::VectorXd state_;
  double time_ = 0.0;
  bool initialised_ = false;
};

}  // namespace loong::plant

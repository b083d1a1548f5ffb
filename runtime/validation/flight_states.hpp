#pragma once
// The states (and held inputs) from which the discrete models are compared with CVODE, built
// from the airframe so every frame is exercised in its own envelope: hover, 20 m/s forward
// flight, a 60 degree bank, high body rates (2 rad/s roll and pitch, 90 % of the yaw limit), a mix
// of everything (unequal rotor thrusts, so a swapped rotor changes the torque) and body rates at
// 90 % of the limits on every axis.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"

namespace loong::validation {

struct FlightState {
  std::string name;
  Eigen::VectorXd x, u;
  // Part of the gated RK4 set; false for the rate-limit state, where RK4's own truncation error
  // at dt = 0.03 exceeds 1e-7 (it is reported on its own).
  bool rk4_gated = true;
};

std::vector<FlightState> flight_states(const airframe::Airframe& airframe);

// nu x steps piecewise-constant inputs around u0: every rotor's thrust rate and the progress
// acceleration vary from stage to stage (within the airframe's input bounds).
Eigen::MatrixXd varying_inputs(const airframe::Airframe& airframe, const Eigen::VectorXd& u0,
                               int steps);

// Hover at `position` with thrusts balancing gravity and zero rates.
Eigen::VectorXd hover_state(const airframe::Airframe& airframe, const Eigen::Vector3d& position);

}  // namespace loong::validation

#pragma once
// The states (and held inputs) from which the discrete models are compared with CVODE, built
// from the airframe so every frame is exercised in its own envelope: hover, 20 m/s forward
// flight, a 60 degree bank, body rates near the limits and a mix of everything (unequal rotor
// thrusts, so a swapped rotor changes the torque).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"

namespace loong::validation {

struct FlightState {
  std::string name;
  Eigen::VectorXd x, u;
};

std::vector<FlightState> flight_states(const airframe::Airframe& airframe);

// nu x steps piecewise-constant inputs around u0: every rotor's thrust rate and the progress
// acceleration vary from stage to stage (within the airframe's input bounds).
Eigen::MatrixXd varying_inputs(const airframe::Airframe& airframe, const Eigen::VectorXd& u0,
                               int steps);

// Hover at `position` with thrusts balancing gravity and zero rates.
Eigen::VectorXd hover_state(const airframe::Airframe& airframe, const Eigen::Vector3d& position);

}  // namespace loong::validation

#pragma once
// Shared set-up for the plant tests: the default airframe's constants and a hover state.
#include <Eigen/Core>

#include "models/quadrotor.hpp"
#include "plant/plant.hpp"

namespace loong::plant::test {

inline models::QuadrotorParams defaultParams() {
  return models::QuadrotorParams::paper_default();
}

// At rest at the origin, level, each rotor at thrust f.
inline Eigen::VectorXd restState(double f) {
  const int n = defaultParams().n_rotors();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(defaultParams().nx());
  x[3] = 1.0;
  x.segment(13, n).setConstant(f);
  return x;
}

inline double hoverThrust() {
  const auto p = defaultParams();
  return p.mass * p.gravity / p.n_rotors();
}

inline PlantCommand thrustCommand(double f) {
  PlantCommand c;
  c.rotor_thrusts = Eigen::VectorXd::Constant(defaultParams().n_rotors(), f);
  return c;
}

}  // namespace loong::plant::test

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

// Closed-form checks to 1e-9 integrate with rtol 1e-12 / atol 1e-14: the default rtol 1e-10 is a
// per-step relative control, which on O(10) states over hundreds of ticks (each a CVODE restart)
// accumulates to a few 1e-9 (measured: ~5e-9 on p_z after 1 s of free fall). The point here is the
// plant's wiring of the model, not the integrator's default tolerance.
inline PlantConfig closedFormConfig() {
  PlantConfig c;
  c.cvode.relative_tolerance = 1e-12;
  c.cvode.absolute_tolerance = 1e-14;
  return c;
}

inline PlantCommand thrustCommand(double f) {
  PlantCommand c;
  c.rotor_thrusts = Eigen::VectorXd::Constant(defaultParams().n_rotors(), f);
  return c;
}

}  // namespace loong::plant::test

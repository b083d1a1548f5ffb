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

// Closed-form checks to 1e-9 integrate with rtol 1e-12 / atol 1e-14. CVODE restarts at every
// tick, and the global error grows by about rtol * |x| per tick: at the default rtol 1e-10 we
// measured 1.2e-9 per tick on p_z ~ 10 m in free fall, which would fail a 1e-9 bound within one
// tick. The point here is the plant's wiring of the model, not the default tolerance.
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

#pragma once
// The plant's view of a generated C model: x' = f(x, u) and df/dx, evaluated with wind and motor
// lag applied *inside* the rhs so that CVODE integrates them exactly (no per-tick approximation).
//
// Motor lag: the generated model's input df drives the rotor-thrust states (f' = df). The plant
// feeds df = (f_cmd - f) / tau_m computed from the current state in every rhs call, which gives
// f' = (f_cmd - f) / tau_m with f_cmd held over the interval. Computing df once per tick and
// holding it would instead be an Euler step of the lag, wrong at the tick rate.
//
// Wind: the generated model has no wind input. Its drag is linear in v, -R D R^T v, so the
// wind's added acceleration R D R^T v_wind equals evaluating the model at the air-relative
// velocity v - v_wind; p' = v is then restored by adding v_wind back. This form also makes the
// generated Jacobian exact for the wind term.
#include <Eigen/Core>

#include "reference/c_model_adapter.hpp"
#include "reference/cvode_integrator.hpp"

namespace loong::plant {

// Generated functions of a quadrotor model (see generator/models/quadrotor.hpp for the layout).
struct GeneratedModelFunctions {
  reference::GeneratedFunction f = nullptr;      // in: x, u; out: xdot (dense, nx)
  reference::GeneratedFunction jac_x = nullptr;  // in: x, u; out: A values in CSC order
  const int* (*jac_x_sparsity)(int) = nullptr;   // {rows, cols, colptr, rowind}
  int nx = 0;
  int nu = 0;
  int work_size = 0;  // max scratch doubles of f and jac_x
};

// Integrator input layout: u = [f_cmd (n_rotors), v_wind (3)].
class PlantModel {
 public:
  // motor_time_constant 0: no lag (the plant sets the thrust states itself and df = 0).
  // Throws std::invalid_argument if the functions are missing or nx != 15 + n_rotors.
  PlantModel(GeneratedModelFunctions functions, int n_rotors, double motor_time_constant);

  int stateSize() const { return functions_.nx; }
  int inputSize() const { return n_rotors_ + 3; }

  reference::OdeRhs rhs() const;
  reference::DenseStateJacobian jacobian() const;

 private:
  GeneratedModelFunctions functions_;
  int n_rotors_;
  double motor_time_constant_;
};

}  // namespace loong::plant

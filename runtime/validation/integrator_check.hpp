#pragma once
// Discrete models (generated stage functions, out[0] = F(x, u)) against CVODE on the reference
// continuous model, from the flight states: one step dt and a whole horizon of N steps with a
// varying zero-order-hold input. Errors are absolute, per state block (SI units, quaternion
// components). CVODE runs once per state and serves every discrete model.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reference/cvode_integrator.hpp"
#include "validation/compiled_code.hpp"
#include "validation/flight_states.hpp"

namespace loong::validation {

// Max |error| per block of x = [p q v w | f theta v_theta].
struct BlockErrors {
  double p = 0, q = 0, v = 0, w = 0, rest = 0;
  double max() const;
  void update(const Eigen::VectorXd& error);  // error.size() == nx
  nlohmann::json to_json() const;
};

// CVODE's answer for every flight state.
struct CvodeReference {
  struct PerState {
    std::string state;
    bool ok = false;
    std::string failure;      // CVODE's flag name and message when !ok
    Eigen::VectorXd step;     // x(dt) under u held
    Eigen::MatrixXd inputs;   // nu x N
    Eigen::MatrixXd horizon;  // nx x (N + 1)
  };
  double dt = 0.0;
  int steps = 0;
  std::vector<PerState> states;
};

struct ContinuousModel {
  CFunction f, jac_x;
  reference::SparsityCsc jac_x_pattern;
  int nx = 0, nu = 0;
};

CvodeReference run_cvode(const ContinuousModel& model, const std::vector<FlightState>& states,
                         const std::vector<Eigen::MatrixXd>& inputs, double dt,
                         const reference::CvodeOptions& options);

struct DiscreteComparison {
  bool ok = false;                         // every CVODE run succeeded
  std::string failure;                     // first CVODE failure
  std::vector<std::string> names;          // per state
  std::vector<BlockErrors> step, horizon;  // per state
  std::vector<Eigen::MatrixXd> predicted;  // per state: nx x (N + 1) from F
  // Max over the states with rk4_gated == gated (or over all of them).
  BlockErrors max_step(const std::vector<FlightState>& states, int gated = -1) const;
  BlockErrors max_horizon(const std::vector<FlightState>& states, int gated = -1) const;
  // {state: {"step": {...}, "horizon": {...}}} for the same selection.
  nlohmann::json per_state(const std::vector<FlightState>& states, int gated = -1) const;
};

// `stage`: in {x, u, p}, out[0] = F; `np` parameters (F does not depend on them: zeros).
DiscreteComparison compare_discrete(const CFunction& stage, int nx, int np,
                                    const std::vector<FlightState>& states,
                                    const CvodeReference& cvode);

// Max relative difference |F - F_scheme| / max(1, |F_scheme|) between a generated stage
// function and the scheme (Euler or RK4, in double precision here) applied to the reference
// continuous model with the same `steps` sub-steps of dt / steps: catches a wrong model behind an
// Euler step, whose discretisation error would otherwise hide it.
double scheme_max_err(const CFunction& stage, int np, const ContinuousModel& reference, bool rk4,
                      double dt, int steps, const std::vector<FlightState>& states);

// Max relative difference between two continuous models f(x, u) at the flight states.
// Sub-steps that bring a measured RK4 one-stage error `err` at `steps` sub-steps under `tol` with
// a 1.5x margin, capped at airframe::kMaxIntegratorSteps (the key's range): RK4's truncation error
// is h^5 per sub-step over m sub-steps of h = dt / m, so the stage error falls as m^-4. Returns
// `steps` when err already meets tol.
int rk4_sub_steps_for(double err, double tol, int steps);

double model_max_err(const CFunction& f, const ContinuousModel& reference,
                     const std::vector<FlightState>& states);

}  // namespace loong::validation

#pragma once
// The Ipopt reference's stage over `steps` integrator sub-steps, composed at run time in C++ from
// the compiled one-sub-step functions of ocp/nlp_functions.hpp (<name>_nlp_substep,
// <name>_nlp_stage_cost), so the reference's code size does not grow with the steps either:
//
//   x_{i+1} = phi(x_i, u),  C_0 = I,  C_{i+1} = [Jphi_i; 0 I] C_i      (C_i = d(x_i, u)/d(x_0, u))
//   F = x_S,  J = top rows of C_S,  mu_S = lambda,  mu_i = (dphi_i/dx)' mu_{i+1}
//   H = Hess(sigma l)(x_0, u) + sum_i C_i' Hess(mu_{i+1}'phi)(x_i, u) C_i
//
// The same chain rule as the generated solver's C loops (ocp/substep_composition.hpp), written
// apart from them (dense Eigen, one matrix C instead of the A/B blocks), so that the SQP-Ipopt
// comparison catches a composition error in either; both are tested against the symbolic
// composition (nlp_stage_function, stage_function).
#include <Eigen/Core>

#include "validation/compiled_code.hpp"

namespace loong::validation {

struct NlpStageValues {
  double cost = 0.0;
  Eigen::VectorXd grad, F;  // nz, nx
  Eigen::MatrixXd J, H;     // nx x nz, nz x nz (full symmetric)
};

struct NlpStageNeed {
  bool cost = true, grad = true, F = true, J = true, H = true;
};

struct ComposedNlpStage {
  CFunction substep, stage_cost;
  int nx = 0, nu = 0, steps = 1;

  // x (nx), u (nu), p, lambda (nx; unused unless need.H). Throws std::runtime_error (naming the
  // function) if a compiled function fails.
  NlpStageValues operator()(const double* x, const double* u, const double* p, double sigma,
                            const double* lambda, NlpStageNeed need) const;
};

}  // namespace loong::validation

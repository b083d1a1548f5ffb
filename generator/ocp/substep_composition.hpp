#pragma once
// Integrator sub-steps composed at run time. A stage of `steps` sub-steps maps x_0 to
// x_S = phi(...phi(x_0, u)..., u) with phi one sub-step of length dt / steps. Expanding that
// composition symbolically makes the expression graph (and the generated C, and its compile
// time) grow with the step count; here the generated C evaluates the one-sub-step functions in
// a fixed-size loop instead (no heap, no recursion), so the code is that of one sub-step:
//
//   forward   x_{i+1} = phi(x_i, u), A_i = dphi/dx, B_i = dphi/du at (x_i, u)
//   chain     A = A_{S-1}...A_0,  B = sum_i (A_{S-1}...A_{i+1}) B_i
//             (accumulated forward: Ac <- A_i Ac, Bc <- A_i Bc + B_i)
//   adjoint   mu_S = lambda, mu_i = A_i' mu_{i+1}
//   Hessian   d2(lambda'F)/dz2 = sum_i J_i' Hess(mu_{i+1}'phi)(x_i, u) J_i,
//             J_i = d(x_i, u)/d(x_0, u) = [[Ac_i, Bc_i], [0, I]]  (Ac_0 = I, Bc_0 = 0)
//
// The stage's cost terms depend on (x_0, u, p) only and are evaluated once at the stage start.
#include <string>
#include <vector>

#include "codegen/c_emitter.hpp"
#include "ocp/ocp_problem.hpp"

namespace loong::ocp {

// Structural patterns (row-major, [i][j] nonzero) of the composed A = dF/dx and B = dF/du: the
// boolean chain rule over the sub-steps applied to one sub-step's Jacobian patterns. A superset
// of the exact pattern (no cancellation is assumed); the same as one sub-step's for steps = 1.
struct JacobianPatterns {
  std::vector<std::vector<bool>> a, b;  // nx x nx, nx x nu
};
JacobianPatterns composed_jacobian_patterns(const OcpProblem& problem);

// C definition and metadata of <name>_stage(in {x, u, p}, out {F, A, B, Q, S, R, q, r, cost}),
// composed from <name>_substep(in {x, u}, out {x+, A_i, B_i}) and <name>_stage_cost(in {x, u, p},
// out {Q, S, R, q, r, cost}); the two must be in `module` already (their work sizes are read
// from it). Same outputs, layout and NULL-output convention as stage_functions.hpp's.
void add_composed_stage(const OcpProblem& problem, codegen::CModule& module);

// <name>_stage_hess(in {x, u, p, lambda}, out {Q, S, R}) composed from <name>_substep,
// <name>_substep_hess(in {x, u, mu}, out {Hxx, Hux, Huu} of mu'phi) and
// <name>_stage_cost_hess(in {x, u, p}, out {Q, S, R} of l), all three already in `module`.
void add_composed_stage_hessian(const OcpProblem& problem, codegen::CModule& module);

}  // namespace loong::ocp

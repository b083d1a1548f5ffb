#pragma once
// Per-stage C functions of an OcpProblem for a full-space NLP solver (the Ipopt reference of
// `loong validate`), with exact first and second derivatives:
//
//   <name>_nlp_stage(in = {x, u, p, sigma, lambda}, out = {cost, grad, F, J, H})  stages 0..N-1
//   <name>_nlp_terminal(in = {x, p, sigma}, out = {cost, grad, H})               stage N
//
//   z       [x; u] (nx + nu), the stage's block of NLP variables
//   cost    l(x, u, p) = 1/2 r'Wr + c_x'x + c_u'u                    1
//   grad    dl/dz                                                    nz, dense
//   F       x+ = F(x, u) by the problem's integrator                 nx, dense
//   J       dF/dz                                                    nx x nz, structural CSC
//   H       d2/dz2 (sigma l + lambda'F), lower triangle              nz x nz, structural CSC
//
// Unlike the stage functions of the SQP (stage_functions.hpp) nothing here is Gauss-Newton: H
// carries the curvature of the dynamics, so an interior-point solver converges quadratically to
// the same KKT point. Output sparsities are the structural ones and are fixed at generation time,
// so the NLP declares its Jacobian and Hessian structure once.
//
// nlp_stage_function is the symbolic composition of the sub-steps (its graph grows with
// integrator_steps: racer_5inch's RK4 reference NLP C was 0.45 / 1.24 / 2.05 MB for 1 / 2 / 3
// sub-steps). It stays as the test oracle; `loong validate` compiles the one-sub-step pieces
// below and composes them at run time in C++ (validation/nlp_stage_composition.hpp), a second
// implementation of the chain rule, independent of the generated solver's C loops:
//
//   <name>_nlp_substep(in = {x, u, mu}, out = {phi, Jphi, Hphi})   one sub-step of dt / steps
//   <name>_nlp_stage_cost(in = {x, u, p, sigma}, out = {cost, grad, Hl})
//
//   phi   x+ of one sub-step                                           nx, dense
//   Jphi  d phi / dz                                                   nx x nz, dense
//   Hphi  d2 (mu'phi) / dz2                                            nz x nz, dense symmetric
//   Hl    d2 (sigma l) / dz2                                           nz x nz, dense symmetric
#include "codegen/c_emitter.hpp"
#include "ocp/ocp_problem.hpp"
#include "symbolic/function.hpp"

namespace loong::ocp {

enum NlpStageOutput { kNlpCost = 0, kNlpGrad, kNlpF, kNlpJac, kNlpHess };
enum NlpTerminalOutput { kNlpTermCost = 0, kNlpTermGrad, kNlpTermHess };
enum NlpSubstepOutput { kNlpStepF = 0, kNlpStepJac, kNlpStepHess };
enum NlpStageCostOutput { kNlpStageCost = 0, kNlpStageGrad, kNlpStageHess };

sym::Function nlp_stage_function(const OcpProblem& problem);       // <name>_nlp_stage
sym::Function nlp_terminal_function(const OcpProblem& problem);    // <name>_nlp_terminal
sym::Function nlp_substep_function(const OcpProblem& problem);     // <name>_nlp_substep
sym::Function nlp_stage_cost_function(const OcpProblem& problem);  // <name>_nlp_stage_cost

// Structural sparsity of the composed stage's J = dF/dz (nx x nz) and of the lower triangle of
// H = d2(sigma l + lambda'F)/dz2 (nz x nz), by the boolean chain rule over the sub-steps from one
// sub-step's patterns: what the NLP declares to Ipopt. Equal to nlp_stage_function's patterns
// for one sub-step, a superset (no cancellation assumed) for more.
struct NlpStagePatterns {
  sym::Sparsity jac, hess;
};
NlpStagePatterns composed_nlp_stage_patterns(const OcpProblem& problem);

// Validates the problem, then adds <name>_nlp_substep, <name>_nlp_stage_cost and
// <name>_nlp_terminal to `module` (work arrays: RK4 Hessians are large).
void emit_nlp_functions(const OcpProblem& problem, codegen::CModule& module);

}  // namespace loong::ocp

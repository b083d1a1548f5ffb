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
#include "codegen/c_emitter.hpp"
#include "ocp/ocp_problem.hpp"
#include "symbolic/function.hpp"

namespace loong::ocp {

enum NlpStageOutput { kNlpCost = 0, kNlpGrad, kNlpF, kNlpJac, kNlpHess };
enum NlpTerminalOutput { kNlpTermCost = 0, kNlpTermGrad, kNlpTermHess };

sym::Function nlp_stage_function(const OcpProblem& problem);     // <name>_nlp_stage
sym::Function nlp_terminal_function(const OcpProblem& problem);  // <name>_nlp_terminal

// Validates the problem, then adds both functions to `module` (work arrays: RK4 Hessians are
// large).
void emit_nlp_functions(const OcpProblem& problem, codegen::CModule& module);

}  // namespace loong::ocp

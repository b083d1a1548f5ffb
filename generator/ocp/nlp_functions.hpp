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
// F here is the symbolic composition of the sub-steps (OcpProblem::discrete_dynamics), not the
// run-time composition of the generated solver: an independent path that catches composition
// errors in the solver's Newton steps. It grows with integrator_steps; measured on racer_5inch
// (RK4): 1 step 0.5 MB, 2 steps 1.2 MB of reference NLP C, 4.9 s CPU to compile at -O0 (the
// reference's level), against 257 s at -O2 for the old symbolically composed solver.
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

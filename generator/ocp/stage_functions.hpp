#pragma once
// The per-stage C functions of an OcpProblem: one call per stage evaluates everything the QP
// needs at the linearisation point (x, u, p):
//
//   <name>_stage(in = {x, u, p}, out = {F, A, B, Q, S, R, q, r, cost})     stages 0..N-1
//   <name>_terminal(in = {x, p},  out = {Q, q, cost})                        stage N
//
//   F     x+ = F(x, u)                                   nx
//   A     dF/dx                                          nx*nx, row-major
//   B     dF/du                                          nx*nu, row-major
//   Q     Jx' W Jx   (Gauss-Newton)                      nx*nx, row-major, full symmetric
//   S     Ju' W Jx                                       nu*nx, row-major
//   R     Ju' W Ju                                       nu*nu, row-major, full symmetric
//   q, r  Jx' W r + c_x,  Ju' W r + c_u                  nx, nu
//   cost  1/2 r' W r + c_x'x + c_u'u                     1
//
// Every output is dense and row-major because that is exactly templates/qp/ocp_qp.h's data
// layout (A[k][i][j], B[k][i][j], Q[k][i][j], S[k][i][j], R[k][i][j]): the runtime copies each
// output with one memcpy. (The emitter writes column-major, so the row-major matrix M is emitted
// as M' column-major.) CSC would save stores on the structural zeros of A and B, but the QP reads
// dense arrays, so a scatter would cost more than it saves. Q and R carry both triangles: the QP
// reads only the lower one, and the upper entries are the same nodes (stores, no arithmetic).
//
// q, r are the gradient at the linearisation point (xbar, ubar), i.e. the QP in deltas
// dx = x - xbar, du = u - ubar with c = F - xbar_{k+1}. For ocp_qp.h's absolute variables instead:
// c = F - A xbar - B ubar, q_abs = q - Q xbar - S' ubar, r_abs = r - S xbar - R ubar.
#include <string>

#include "codegen/c_emitter.hpp"
#include "ocp/ocp_problem.hpp"
#include "symbolic/function.hpp"

namespace loong::ocp {

// The exact-Hessian SQP mode of solve() (templates/sqp/sqp_rti.c) replaces Q, S, R by the stage
// Hessian of the Lagrangian l + lambda'F (lambda: the multiplier of x_{k+1} = F(x_k, u_k)),
// i.e. the cost's exact second derivatives plus the discrete dynamics' curvature:
//
//   <name>_stage_hess(in = {x, u, p, lambda}, out = {Q, S, R})      stages 0..N-1
//   <name>_terminal_hess(in = {x, p}, out = {Q})                    stage N (cost only)
//
// Same layout as the stage function's Q, S, R (dense, row-major, Q and R exactly symmetric).
//
// Output positions of the stage and terminal functions.
enum StageOutput { kF = 0, kA, kB, kQ, kS, kR, kQVec, kRVec, kStageCost };
enum TerminalOutput { kTermQ = 0, kTermQVec, kTermCost };

// The whole stage as one symbolic function (sub-steps composed symbolically, so its graph grows
// with integrator_steps): the reference the run-time composition is tested against, and what the
// interpreter evaluates.
sym::Function stage_function(const OcpProblem& problem);             // named <name>_stage
sym::Function terminal_function(const OcpProblem& problem);          // named <name>_terminal
sym::Function stage_hessian_function(const OcpProblem& problem);     // <name>_stage_hess
sym::Function terminal_hessian_function(const OcpProblem& problem);  // <name>_terminal_hess

// The pieces the generated C composes at run time (ocp/substep_composition.hpp), each of the
// size of ONE sub-step whatever integrator_steps is:
//   <name>_substep(in = {x, u}, out = {x+, A_i, B_i})              phi of length dt / steps
//   <name>_substep_hess(in = {x, u, mu}, out = {Hxx, Hux, Huu})    d2(mu'phi)/dz2
//   <name>_stage_cost(in = {x, u, p}, out = {Q, S, R, q, r, cost}) the stage function's cost part
//   <name>_stage_cost_hess(in = {x, u, p}, out = {Q, S, R})        d2 l/dz2 (exact)
// Layouts as the stage functions' (dense, row-major, Q/R/Hxx/Huu exactly symmetric).
sym::Function substep_function(const OcpProblem& problem);
sym::Function substep_hessian_function(const OcpProblem& problem);
sym::Function stage_cost_function(const OcpProblem& problem);
sym::Function stage_cost_hessian_function(const OcpProblem& problem);

// Validate the problem, then add to `module` (work arrays for large ones) the stage and terminal
// functions (every solver), or the exact-Hessian ones (the solver's exact-Hessian SQP; the
// validation's reference stages do not need them). <name>_stage and <name>_stage_hess are
// written in C as run-time compositions of the one-sub-step functions above, with the calling
// convention, outputs and metadata of emitted functions.
void emit_ocp_stage_functions(const OcpProblem& problem, codegen::CModule& module);
void emit_ocp_hessian_functions(const OcpProblem& problem, codegen::CModule& module);

}  // namespace loong::ocp

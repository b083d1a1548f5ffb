#pragma once
// The general stage constraints of an OcpProblem (OcpProblem::constraints) as C functions, all
// rows of all constraints in one call (a stage evaluates every row; the solver masks the rows
// whose stage range does not hold the stage):
//
//   <name>_constr(in = {x, u, p}, out = {h, C, D})                  nc = constraints.size()
//     h   h_i(x, u, p)                                              nc
//     C   dh/dx                                                     nc*nx, row-major
//     D   dh/du                                                     nc*nu, row-major
//   <name>_constr_hess(in = {x, u, p, mu}, out = {Q, S, R})         d2(mu'h)/dz2
//     same layout as <name>_stage_hess: Q nx*nx, S nu*nx, R nu*nu, dense, row-major, symmetric
//
// On stage N (no input) the solver passes u = 0; rows that reach stage N do not depend on u
// (validate() checks that). The structural pattern of [D C] per row is what the generated config
// header lists for the QP (LQP_GEN_ZCOLS), so its general rows cost O(nnz) per stage.
#include <vector>

#include "codegen/c_emitter.hpp"
#include "ocp/ocp_problem.hpp"
#include "symbolic/function.hpp"

namespace loong::ocp {

enum ConstraintOutput { kConstrH = 0, kConstrC, kConstrD };

sym::Function constraint_function(const OcpProblem& problem);          // <name>_constr
sym::Function constraint_hessian_function(const OcpProblem& problem);  // <name>_constr_hess

// pattern[i][j]: h_i depends structurally on z_j, z = [u; x] (the QP's stage layout).
std::vector<std::vector<bool>> constraint_z_pattern(const OcpProblem& problem);

// Adds both functions to the module (nothing when the problem has no constraints).
void emit_constraint_functions(const OcpProblem& problem, codegen::CModule& module);

}  // namespace loong::ocp

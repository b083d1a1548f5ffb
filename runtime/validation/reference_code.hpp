#pragma once
// The reference side of `loong validate`, generated fresh from the airframe file by the symbolic
// engine and compiled on its own: it never shares a file with the code under test, so an error
// in (or an edit of) a generated folder cannot hide in both sides at once.
//
//   <name>_f, <name>_jac_x           continuous model x' = f(x, u) and df/dx (CVODE's rhs, KLU)
//   <name>_euler_stage, _rk4_stage   stage functions with the integrator forced to Euler / RK4
//   <name>_nlp_substep, _nlp_stage_cost, _nlp_terminal
//                                    exact NLP derivatives (ocp/nlp_functions.hpp) of the MPCC with
//                                    the airframe's own integrator (the Ipopt reference); the
//                                    stage's sub-steps composed at run time (nlp_stage)
//   <name>_ref_constr, _ref_constr_hess
//                                    the general constraints of the same OcpProblem the generator
//                                    builds (ocp/constraint_functions.hpp: h, C, D; Hessian of
//                                    mu'h), emitted again from the description: Ipopt's rows
#include <filesystem>
#include <vector>

#include "airframe/airframe.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "reference/sparse_csc.hpp"
#include "symbolic/sparsity.hpp"
#include "validation/compiled_code.hpp"
#include "validation/nlp_stage_composition.hpp"

namespace loong::validation {

struct ReferenceCode {
  ocp::QuadrotorMpcc mpcc;  // the airframe's MPCC (its own integrator): bounds, rows, weights
  CompiledCode code;
  CFunction model_f, model_jac_x;
  reference::SparsityCsc jac_x_pattern;
  CFunction euler_stage, rk4_stage;  // out[0] = F
  ComposedNlpStage nlp_stage;        // cost, grad, F, J, H of one stage over its sub-steps
  CFunction nlp_terminal;
  sym::Sparsity nlp_jac, nlp_hess, nlp_terminal_hess;  // the composed stage's (lower H)
  // General constraints (mpcc.problem.constraints; none: the functions stay empty). constr:
  // in {x, u, p}, out {h (nc), C (nc x nx row-major), D (nc x nu)}; constr_hess: in {x, u, p, mu},
  // out {Q, S, R} of mu'h, dense row-major. Structural patterns: the columns of x and u each row
  // depends on, and the lower triangle of d2(mu'h)/dz2 over z = [x; u] (nz x nz) for any mu.
  CFunction constr, constr_hess;
  std::vector<std::vector<int>> constr_x_cols, constr_u_cols;
  sym::Sparsity constr_hess_pattern;
  double generation_seconds = 0.0, compile_seconds = 0.0;
};

// Writes the reference modules into dir/src, compiles them into dir/build. Throws
// std::runtime_error (compiler output) or the airframe/OCP validation errors.
ReferenceCode build_reference(const airframe::Airframe& airframe, const std::filesystem::path& dir);

reference::SparsityCsc to_csc(const sym::Sparsity& s);

}  // namespace loong::validation

#pragma once
// The reference optimiser: the discretised MPCC NLP of an OcpProblem, exactly as
// ocp/ocp_problem.hpp states it, through Ipopt's TNLP with the exact derivatives of
// ocp/nlp_functions.hpp (compiled generated C, structure declared once):
//
//   variables  w = [x_0 u_0 | ... | x_{N-1} u_{N-1} | x_N | s | s_gen]   (x_0 fixed by bounds)
//   min        sum_k l(x_k, u_k, p_k) + l_N(x_N, p_N) + sum_rows (l1 s + l2/2 s^2)
//   s.t.       F(x_k, u_k) - x_{k+1} = 0                       k = 0..N-1
//              D_k p_k - s_k <= d_k,  s_k >= 0                  corridor stages, enabled rows
//              lo <= h_i(x_k, u_k, p_k) <= hi                  hard general rows (the
//                                                              description's constraints)
//              h_i + sl >= lo, h_i - su <= hi, sl, su >= 0      soft ones, cost l1 s + l2/2 s^2
//              state boxes on k = 1..N, input boxes on k = 0..N-1
#include <Eigen/Core>
#include <string>
#include <vector>

#include "reference/ipopt_nlp.hpp"
#include "validation/mpcc_case.hpp"
#include "validation/reference_code.hpp"

namespace loong::validation {

// One row of a general constraint (ocp::StageConstraint) on one stage at Ipopt's solution.
struct GeneralRowState {
  int stage = 0, row = 0;   // row: index in OcpProblem::constraints
  int side = 0;             // 0 hard (one two-sided NLP row), -1 / +1 a soft row's lower / upper
  double h = 0.0;           // h(x_k, u_k, p_k)
  double multiplier = 0.0;  // Ipopt's (sign convention: Lagrangian f + lambda'g)
  double slack = 0.0;       // soft: the side's slack
  bool active = false;      // |multiplier| > 1e-6 and the row at its bound (slack included) to 1e-6
};

struct MpccNlpSolution {
  bool ok = false;          // Ipopt reported Solve_Succeeded
  std::string status_text;  // Ipopt's own EXIT text (and a callback error, if any)
  int iterations = 0;
  Eigen::MatrixXd x;                   // nx x (N + 1)
  Eigen::MatrixXd u;                   // nu x N
  std::vector<Eigen::VectorXd> slack;  // per corridor stage (its enabled rows)
  double cost = 0.0;                   // objective incl. slack penalties
  double max_slack = 0.0;
  bool refined = false;                  // the active-set refinement (mpcc_nlp.cpp) was kept
  std::vector<GeneralRowState> general;  // every general row on every stage of its range
  int general_active = 0;
  double general_max_multiplier = 0.0, general_max_slack = 0.0;
};

// Validation defaults: tol 1e-12, exact Hessian, MUMPS.
reference::IpoptOptions reference_ipopt_options();

// Starts from the rollout of u = 0 (thrusts held) from x0; Ipopt's solution is then refined on
// its active set (equality-constrained solve, see mpcc_nlp.cpp). Throws std::invalid_argument on an
// inconsistent case (sizes, too many corridor rows); Ipopt outcomes are in the result.
MpccNlpSolution solve_mpcc_nlp(const ReferenceCode& ref, const MpccCase& c,
                               const reference::IpoptOptions& options);

// The same objective evaluated at a given trajectory (for the cost gap of another solver).
double mpcc_objective(const ReferenceCode& ref, const MpccCase& c, const Eigen::MatrixXd& x,
                      const Eigen::MatrixXd& u, const std::vector<Eigen::VectorXd>& slack);

}  // namespace loong::validation

#pragma once
// A generic stage-wise optimal-control problem, the input of the stage-function emitter:
//
//   min  sum_{k<N} [ 1/2 r(x_k,u_k,p_k)' W r(.) + c_x'x_k + c_u'u_k ]
//        + 1/2 r_N(x_N,p_N)' W_N r_N(.) + c_N'x_N
//   s.t. x_{k+1} = F(x_k, u_k) (the integrator applied to x' = f(x, u)),
//        box bounds on a subset of the states (k = 1..N) and on the inputs (k = 0..N-1),
//        general constraints lo <= h(x_k, u_k, p_k) <= hi (each hard or soft) on their stages,
//        linear rows D_k x_k[0..cols) - s <= d_k on k = first..last, slack cost zl*s + 1/2 Zl s^2.
//
// Constraints are data of the problem, in two kinds:
//  * StageConstraint: a symbolic row h(x, u, p) with constant or run-time bounds, hard or soft,
//    on a stage range. The generator emits h, its Jacobians (with their sparsity) and the
//    Hessian of mu'h; the QP sees it linearised as a general row lg <= C dx + D du <= ug.
//  * SoftRows: linear rows in x[0..cols) whose coefficients AND bounds are run-time data (the
//    corridor D p <= d with masked rows, and whatever else the runtime puts in those rows). They
//    need no symbolic function; the QP keeps them in its sparse soft-row block, which costs
//    O(rows * cols^2) per stage instead of a dense general row.
//
// p_k is one parameter vector per stage (same symbols, different values at run time). W, c may
// depend on p but not on x or u.
#include <limits>
#include <string>
#include <vector>

#include "ocp/integrator.hpp"
#include "symbolic/matrix.hpp"

namespace loong::ocp {

struct BoxBound {
  int index = 0;  // component of x (or u)
  double lower = 0.0, upper = 0.0;
};

struct SoftRows {
  int first_stage = 1, last_stage = 1;  // inclusive, 1 <= first <= last <= N
  int rows = 0;                         // rows per stage (0: none)
  int cols = 0;                         // rows touch x[0..cols) only
  double l1_weight = 0.0, l2_weight = 0.0;
};

// lo <= h(x, u, p) <= hi on stages first_stage..last_stage (inclusive; 0..N, x_0 is fixed so a
// row on stage 0 must depend on u; a row that depends on u ends at N-1). A side whose bound is
// infinite does not exist. Hard: the QP must satisfy the linearised row. Soft: each side gets a
// slack s >= 0 with cost l1 s + 1/2 l2 s^2 (exact penalty while l1 exceeds the multiplier).
// runtime_bounds: lower/upper are the defaults the solver starts with; the embedder can change
// them per stage and row at run time (<name>_set_constraint_bounds).
struct StageConstraint {
  std::string name;  // C identifier: documentation, error messages, config comments
  sym::Expr h;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool runtime_bounds = false;
  bool soft = false;
  double l1_weight = 0.0, l2_weight = 0.0;
  int first_stage = 1, last_stage = 1;
};

struct OcpProblem {
  std::string name;
  int horizon = 0;   // N
  sym::Mat x, u, p;  // symbols (column vectors)
  sym::Mat xdot;     // continuous dynamics f(x, u)
  Integrator integrator = Integrator::Euler;
  int integrator_steps = 1;  // sub-steps of the scheme per stage, 1..16
  double dt = 0.0;

  sym::Mat stage_residual;     // r(x, u, p)
  sym::Mat stage_weight;       // W: diagonal, one entry per residual, >= 0
  sym::Mat stage_linear_x;     // c_x (nx)
  sym::Mat stage_linear_u;     // c_u (nu)
  sym::Mat terminal_residual;  // r_N(x, p)
  sym::Mat terminal_weight;
  sym::Mat terminal_linear_x;

  std::vector<BoxBound> state_bounds;  // increasing indices: the QP's idxbx
  std::vector<BoxBound> input_bounds;
  SoftRows soft_rows;
  std::vector<StageConstraint> constraints;  // general rows, in this order in the QP

  int nx() const { return x.size(); }
  int nu() const { return u.size(); }
  int np() const { return p.size(); }
  // F(x, u) by the chosen integrator and sub-steps, composed symbolically: its expression graph
  // grows with the sub-steps. The reference of tests; generated code composes phi at run time.
  sym::Mat discrete_dynamics() const;
  // phi(x, u): one sub-step of length dt / integrator_steps (F is phi applied that many times).
  sym::Mat substep_dynamics() const;
};

// Dimensions, symbols, bounds and weights consistent; throws std::invalid_argument naming the
// problem and the field otherwise.
void validate(const OcpProblem& problem);

// Whether e depends on any symbol of m.
bool depends_on(const sym::Expr& e, const sym::Mat& m);

}  // namespace loong::ocp

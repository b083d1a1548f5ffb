#pragma once
// A generic stage-wise optimal-control problem, the input of the stage-function emitter:
//
//   min  sum_{k<N} [ 1/2 r(x_k,u_k,p_k)' W r(.) + c_x'x_k + c_u'u_k ]
//        + 1/2 r_N(x_N,p_N)' W_N r_N(.) + c_N'x_N
//   s.t. x_{k+1} = F(x_k, u_k) (the integrator applied to x' = f(x, u)),
//        box bounds on a subset of the states (k = 1..N) and on the inputs (k = 0..N-1),
//        soft rows D_k x_k[0..cols) - s <= d_k on k = first..last, slack cost zl*s + 1/2 Zl s^2.
//
// p_k is one parameter vector per stage (same symbols, different values at run time). The soft
// rows' D_k, d_k are QP data filled at run time (they are not symbolic), so only their
// dimensions and weights are part of the problem. W, c may depend on p but not on x or u.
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

}  // namespace loong::ocp

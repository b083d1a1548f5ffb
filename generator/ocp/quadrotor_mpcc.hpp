#pragma once
// The quadrotor MPCC of DESIGN.md as an OcpProblem, built from an airframe.
//
// Per-stage parameters p_k = [theta_hat, p_d(theta_hat) (3), t(theta_hat) (3)]: the reference
// path linearised around the progress estimate theta_hat, p_d(theta) ~ p_d(theta_hat) +
// t (theta - theta_hat), with t the unit tangent. With d = p - p_d(theta):
//   e_l = t . d,   e_c = d - e_l t.
// Residuals r = [sqrt(q_l) e_l, sqrt(q_c) e_c (3), sqrt(Qw) w (3), sqrt(R_df) df (n_rotors),
// sqrt(R_dv) dv_theta] with weight W = 2 I, so 1/2 r'Wr is exactly DESIGN.md's
// q_l |e_l|^2 + q_c |e_c|^2 + |w|^2_Qw + |df|^2_Rdf + R_dv dv^2; the linear term is -mu v_theta.
// The terminal stage keeps the state terms (e_l, e_c, w, -mu v_theta).
// Boxes: w (+-body_rate_max), f (rotor thrust limits), 0 <= v_theta <= v_max on stages 1..N;
// df (+-thrust_rate_max), dv_theta (+-progress_accel_max) on 0..N-1. The corridor is
// corridor_rows soft rows on p (3 columns) on stages 1..G.
#include "airframe/airframe.hpp"
#include "ocp/ocp_problem.hpp"

namespace loong::ocp {

// Slack weights of the soft corridor rows. The L1 weight makes the penalty exact (the corridor
// holds whenever it can, as long as the weight exceeds the rows' multipliers); the L2 weight
// keeps the slack QP strictly convex. Both are ours: the paper treats the corridor as hard.
struct CorridorSlack {
  double l1 = 1.0e6;  // per metre of violation
  double l2 = 1.0e6;  // per square metre
};

struct QuadrotorMpcc {
  OcpProblem problem;
  sym::Expr lag_error;     // e_l(x, p)
  sym::Mat contour_error;  // e_c(x, p), 3
  // Positions in p.
  static constexpr int kThetaHat = 0, kPathPoint = 1, kTangent = 4, kNumParams = 7;
};

QuadrotorMpcc build_quadrotor_mpcc(const airframe::Airframe& airframe,
                                   const CorridorSlack& slack = {});

}  // namespace loong::ocp

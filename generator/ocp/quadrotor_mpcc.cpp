#include "ocp/quadrotor_mpcc.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "models/quadrotor.hpp"

namespace loong::ocp {

QuadrotorMpcc build_quadrotor_mpcc(const airframe::Airframe& af, const CorridorSlack& slack) {
  airframe::validate(af);
  const models::QuadrotorParams& par = af.params;
  const airframe::Weights& wt = af.mpcc.weights;
  const int nr = par.n_rotors();
  const models::StateLayout L(nr);

  QuadrotorMpcc m;
  OcpProblem& pb = m.problem;
  pb.name = par.name;
  pb.horizon = af.mpcc.horizon;
  pb.dt = af.mpcc.dt;
  pb.integrator =
      af.mpcc.integrator == airframe::Integrator::RK4 ? Integrator::RK4 : Integrator::Euler;
  pb.integrator_steps = af.mpcc.integrator_steps;
  models::QuadrotorModel model = models::build_quadrotor(par);
  pb.x = model.x;
  pb.u = model.u;
  pb.xdot = model.xdot;
  pb.p = sym::Mat::symbols("p", QuadrotorMpcc::kNumParams);

  // Errors against the linearised path.
  const sym::Expr theta = pb.x[L.theta], theta_hat = pb.p[QuadrotorMpcc::kThetaHat];
  const sym::Mat pos = pb.x.segment(L.p, 3);
  const sym::Mat path_point = pb.p.segment(QuadrotorMpcc::kPathPoint, 3);
  const sym::Mat tangent = pb.p.segment(QuadrotorMpcc::kTangent, 3);
  const sym::Mat d = pos - (path_point + (theta - theta_hat) * tangent);
  m.lag_error = dot(tangent, d);
  m.contour_error = d - m.lag_error * tangent;

  const sym::Mat w = pb.x.segment(L.w, 3);
  std::vector<sym::Expr> state_terms{std::sqrt(wt.lag) * m.lag_error};
  for (int i = 0; i < 3; ++i) state_terms.push_back(std::sqrt(wt.contour) * m.contour_error[i]);
  for (int i = 0; i < 3; ++i) state_terms.push_back(std::sqrt(wt.body_rate[i]) * w[i]);
  std::vector<sym::Expr> stage_terms = state_terms;
  for (int i = 0; i < nr; ++i) stage_terms.push_back(std::sqrt(wt.thrust_rate) * pb.u[i]);
  stage_terms.push_back(std::sqrt(wt.progress_accel) * pb.u[nr]);

  pb.stage_residual = sym::Mat::column(stage_terms);
  pb.terminal_residual = sym::Mat::column(state_terms);
  pb.stage_weight = 2.0 * sym::Mat::column(std::vector<sym::Expr>(stage_terms.size(), 1.0));
  pb.terminal_weight = 2.0 * sym::Mat::column(std::vector<sym::Expr>(state_terms.size(), 1.0));
  pb.stage_linear_x = sym::Mat(pb.nx(), 1);
  pb.stage_linear_x[L.v_theta] = -wt.progress;
  pb.stage_linear_u = sym::Mat(pb.nu(), 1);
  pb.terminal_linear_x = pb.stage_linear_x;

  const airframe::Limits& lim = af.limits;
  for (int i = 0; i < 3; ++i) {
    pb.state_bounds.push_back({L.w + i, -lim.body_rate_max[i], lim.body_rate_max[i]});
  }
  for (int i = 0; i < nr; ++i) {
    pb.state_bounds.push_back({L.f + i, par.rotors[i].thrust_min, par.rotors[i].thrust_max});
  }
  pb.state_bounds.push_back({L.v_theta, 0.0, lim.progress_speed_max});
  for (int i = 0; i < nr; ++i) {
    pb.input_bounds.push_back({i, -lim.thrust_rate_max, lim.thrust_rate_max});
  }
  pb.input_bounds.push_back({nr, -lim.progress_accel_max, lim.progress_accel_max});

  // The soft rows act on p and q of every stage 1..N-1: the corridor on stages 1..G bounds the
  // positions, and rows set at run time bound the attitude (a linearised tilt bound,
  // q_x^2 + q_y^2 <= (1 - cos tilt_max) / 2) and the flight band on all stages. Rows on the
  // first G stages only left the tail free: it flipped past 90 deg and dived below the band for
  // progress, and the first stages followed it into the ground (SUPER map, forest).
  // The terminal stage carries none: its QP stage has no input to act through, and the rows
  // there broke the QP's agreement with the UMFPACK KKT oracle (loong validate).
  pb.soft_rows = {1,       std::max(1, pb.horizon - 1), af.mpcc.corridor_rows, L.q + 4, slack.l1,
                  slack.l2};

  // General constraints from the airframe's optional keys (README "Airframe file"). Both act on
  // stages 1..N: x_0 is the measured state.
  if (lim.has_collective_thrust) {
    // Mass-normalised collective thrust sum(f) / m in [min, max]: linear in the rotor thrusts,
    // hard (f_1 = f_0 + dt df_0 is reached through the inputs from stage 1 on).
    sym::Expr collective = 0.0;
    for (int i = 0; i < nr; ++i) collective = collective + pb.x[L.f + i];
    StageConstraint c;
    c.name = "collective_thrust";
    c.h = collective / par.mass;
    c.lower = lim.collective_thrust_min;
    c.upper = lim.collective_thrust_max;
    c.first_stage = 1;
    c.last_stage = pb.horizon;
    pb.constraints.push_back(c);
  }
  if (lim.has_tilt_max) {
    // Tilt (angle between body z and world z): for a unit quaternion, R(q)_33 = 1 - 2 (q_x^2 +
    // q_y^2), so tilt <= tilt_max <=> |(q_x, q_y)| <= sin(tilt_max / 2). The disc is replaced by
    // the regular octagon inscribed in it, eight rows linear in q: c_j q_x + s_j q_y <= cos(pi/8)
    // sin(tilt_max / 2), phi_j = j pi / 4. Linear rows, because the quadratic form has a zero
    // gradient at level attitude: a Gauss-Newton QP linearised there cannot see it, and the first
    // SQP steps from hover rolled past 100 deg (measured: a 15 deg bound on a 6 m circle, solve()
    // did not converge in 60 iterations). The octagon's vertices lie on the disc: the bound holds
    // exactly, at worst (between vertices) it is 2 asin(cos(pi/8) sin(tilt_max / 2)) (45.96 deg
    // for 50). Soft with the corridor's slack weights: at stage 1 the attitude is decided by x_0.
    const double kPi = 3.14159265358979323846;
    const double r = std::cos(kPi / 8.0) * std::sin(0.5 * lim.tilt_max_deg * kPi / 180.0);
    for (int j = 0; j < 8; ++j) {
      const double phi = j * kPi / 4.0;
      StageConstraint c;
      c.name = "tilt_" + std::to_string(j);
      auto snap = [](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; };  // cos(pi/2) = 6e-17
      c.h = snap(std::cos(phi)) * pb.x[L.q + 1] + snap(std::sin(phi)) * pb.x[L.q + 2];
      c.upper = r;
      c.soft = true;
      c.l1_weight = slack.l1;
      c.l2_weight = slack.l2;
      c.first_stage = 1;
      c.last_stage = pb.horizon;
      pb.constraints.push_back(c);
    }
  }
  validate(pb);
  return m;
}

}  // namespace loong::ocp

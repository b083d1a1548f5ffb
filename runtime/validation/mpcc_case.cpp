#include "validation/mpcc_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "models/quadrotor.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "validation/flight_states.hpp"

namespace loong::validation {
namespace {

using Path = std::function<void(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent)>;

// Parameters of stages 0..N: the path linearised at theta_hat_k = theta0 + k dt speed.
Eigen::MatrixXd path_params(const ocp::OcpProblem& pb, const Path& path, double theta0,
                            double speed) {
  using M = ocp::QuadrotorMpcc;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(pb.np(), pb.horizon + 1);
  for (int k = 0; k <= pb.horizon; ++k) {
    const double th = theta0 + k * pb.dt * speed;
    Eigen::Vector3d point, tangent;
    path(th, point, tangent);
    p(M::kThetaHat, k) = th;
    p.block<3, 1>(M::kPathPoint, k) = point;
    p.block<3, 1>(M::kTangent, k) = tangent;
  }
  return p;
}

Path straight(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d t = direction.normalized();
  return [origin, t](double th, Eigen::Vector3d& point, Eigen::Vector3d& tangent) {
    point = origin + th * t;
    tangent = t;
  };
}

// Horizontal circle of radius r through `start`, heading +x there, turning left.
Path circle(const Eigen::Vector3d& start, double r) {
  return [start, r](double th, Eigen::Vector3d& point, Eigen::Vector3d& tangent) {
    const double a = th / r;
    point = start + Eigen::Vector3d(r * std::sin(a), r * (1.0 - std::cos(a)), 0.0);
    tangent = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  };
}

// One half-space row n'p <= b on every corridor stage (1..G); the soft-row stages after the
// corridor get none, as in flight (they carry only the run-time state rows).
void wall(MpccCase& c, const ocp::OcpProblem& pb, int corridor_last, const Eigen::Vector3d& normal,
          double b) {
  const ocp::SoftRows& rows = pb.soft_rows;
  if (rows.rows == 0) return;
  for (int k = rows.first_stage; k <= rows.last_stage; ++k) {
    const int n = k <= corridor_last ? 1 : 0;
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, rows.cols);
    if (n == 0) {
      c.D.push_back(D);
      c.d.push_back(Eigen::VectorXd::Zero(0));
      continue;
    }
    D.row(0).head(3) = normal.transpose();
    c.D.push_back(D);
    c.d.push_back(Eigen::VectorXd::Constant(1, b));
  }
}

}  // namespace

std::vector<MpccCase> mpcc_cases(const airframe::Airframe& af, const ocp::OcpProblem& pb,
                                 const std::vector<double>& extra_slack_drifts) {
  const models::StateLayout L(af.params.n_rotors());
  const Eigen::Vector3d origin(0.0, 0.0, 2.0);
  std::vector<MpccCase> out;

  auto moving = [&](double speed) {
    Eigen::VectorXd x = hover_state(af, origin);
    x.segment(L.v, 3) << speed, 0.0, 0.0;
    x[L.v_theta] = speed;
    return x;
  };

  MpccCase hover{"hover_start",
                 "hover, straight path along +x",
                 hover_state(af, origin),
                 path_params(pb, straight(origin, {1, 0, 0}), 0.0, 2.0),
                 {},
                 {}};
  out.push_back(hover);

  MpccCase line{"straight",  "5 m/s along a climbing straight line",
                moving(5.0), path_params(pb, straight(origin, {1, 0, 0.2}), 0.0, 5.0),
                {},          {}};
  out.push_back(line);

  MpccCase curve{"curved",    "4 m/s into a 6 m radius left turn",
                 moving(4.0), path_params(pb, circle(origin, 6.0), 0.0, 4.0),
                 {},          {}};
  out.push_back(curve);

  if (pb.soft_rows.rows > 0) {
    // The turn pulls the vehicle to +y; a wall at y <= 0.02 holds it on the inside while the
    // corridor lasts (feasible: the vehicle starts at y = 0 heading +x).
    MpccCase active = curve;
    active.name = "corridor_active";
    active.description = "the curved case with a wall y <= 0.02 m on the corridor stages";
    wall(active, pb, af.mpcc.corridor_stages, {0, 1, 0}, 0.02);
    out.push_back(active);

    // 5 m/s forward but x <= -0.5 m from stage 1: no input can reverse that fast, so the corridor
    // must be softened (slack > 0) and both solvers must agree on how much.
    // The start drifts 1 m/s to the left (+y). Without that drift the case is mirror-symmetric in
    // y (path, wall, start and an X or + rotor layout), and on racer_5inch its optimum is not
    // unique: the vehicle flips back by ~150 deg to brake and rolls out of it after the corridor,
    // to the left or to the right at the same cost. Ipopt took one branch (w_x = -12 rad/s on
    // stages 12-14) and the generated SQP, run with full steps, the exact mirror image (+12 rad/s,
    // p_y, q_x, q_z negated, rotors 2/3 and 1/4 swapped), and the symmetric point between them is a
    // saddle: negative curvature of the Lagrangian no Hessian modification can remove, which is
    // what the SQP's Gauss-Newton fallback and Ipopt's inertia correction (76 of its 103
    // iterations) were fighting. With the drift the minimiser is unique: Ipopt needs 47 iterations
    // (21 regularised) and the SQP 11, to 2e-13 in x.
    MpccCase slack = line;
    slack.x0[L.v + 1] = 1.0;
    slack.name = "corridor_slack";
    slack.description =
        "5 m/s forward, drifting 1 m/s left, against a wall x <= -0.5 m behind the start "
        "(infeasible)";
    wall(slack, pb, af.mpcc.corridor_stages, {1, 0, 0}, -0.5);
    out.push_back(slack);
    for (const double drift : extra_slack_drifts) {
      MpccCase c = slack;
      c.x0[L.v + 1] = drift;
      c.name = fmt::format("corridor_slack_drift_{}", drift);
      c.description = fmt::format(
          "5 m/s forward, drifting {} m/s left, against a wall x <= -0.5 m behind the start "
          "(infeasible)",
          drift);
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace loong::validation

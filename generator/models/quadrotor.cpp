#include "models/quadrotor.hpp"

#include <cmath>

#include "symbolic/ad.hpp"

namespace loong::models {

using sym::Expr;
using sym::Mat;

QuadrotorParams QuadrotorParams::paper_default() {
  QuadrotorParams p;
  const double l = 0.1125, a = l / std::sqrt(2.0), c_tau = 0.02;
  const double f_max = 33.0 * p.mass / 4.0;
  // Order and spins reproduce the paper's X-quad map: tau_x = a (f1 + f2 − f3 − f4),
  // tau_y = a (−f1 + f2 + f3 − f4), tau_z = c_tau (f1 − f2 + f3 − f4).
  const double xy[4][2] = {{a, a}, {-a, a}, {-a, -a}, {a, -a}};
  const Spin spins[4] = {Spin::Clockwise, Spin::CounterClockwise, Spin::Clockwise,
                         Spin::CounterClockwise};
  for (int i = 0; i < 4; ++i) {
    p.rotors.push_back({Eigen::Vector3d(xy[i][0], xy[i][1], 0.0), spins[i], 0.0, f_max, c_tau});
  }
  return p;
}

Eigen::MatrixXd QuadrotorParams::torque_map() const {
  Eigen::MatrixXd M(3, n_rotors());
  for (int i = 0; i < n_rotors(); ++i) {
    const Rotor& r = rotors[static_cast<std::size_t>(i)];
    double s = r.spin == Spin::Clockwise ? 1.0 : -1.0;
    M.col(i) =
        r.position.cross(Eigen::Vector3d::UnitZ()) + s * r.torque_coeff * Eigen::Vector3d::UnitZ();
  }
  return M;
}

namespace {

Mat constant(const Eigen::MatrixXd& m) {
  Mat r(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (int j = 0; j < m.cols(); ++j)
    for (int i = 0; i < m.rows(); ++i) r(i, j) = Expr(m(i, j));
  return r;
}

}  // namespace

QuadrotorModel build_quadrotor(const QuadrotorParams& params) {
  return build_quadrotor(params, Mat::symbols("x", params.nx()), Mat::symbols("u", params.nu()));
}

QuadrotorModel build_quadrotor(const QuadrotorParams& params, const Mat& x, const Mat& u) {
  if (x.size() != params.nx() || u.size() != params.nu()) {
    throw sym::SymbolicError("build_quadrotor: x needs " + std::to_string(params.nx()) + " and u " +
                             std::to_string(params.nu()) + " symbols");
  }
  QuadrotorModel m{params, x, u, Mat()};
  const int nr = params.n_rotors();
  StateLayout L(nr);
  Mat p = m.x.segment(L.p, 3), q = m.x.segment(L.q, 4), v = m.x.segment(L.v, 3),
      w = m.x.segment(L.w, 3);
  Mat f = m.x.segment(L.f, nr);
  Expr v_theta = m.x[L.v_theta];
  Mat df = m.u.segment(0, nr);
  Expr dv_theta = m.u[nr];

  Mat R = sym::quat_to_rotation(q);
  Mat q_dot = 0.5 * sym::quat_mul(q, Mat{0.0, w[0], w[1], w[2]});
  Mat thrust{0.0, 0.0, sym::sum(f) / params.mass};
  Mat gravity{0.0, 0.0, -params.gravity};
  Mat D = Mat::diag(constant(params.drag));
  Mat v_dot = gravity + R * thrust - R * (D * (R.transpose() * v));
  Mat J = constant(params.inertia);
  Mat J_inv = constant(params.inertia.inverse());
  Mat tau = constant(params.torque_map()) * f;
  Mat w_dot = J_inv * (tau - sym::cross(w, J * w));
  m.xdot = sym::vcat({v, q_dot, v_dot, w_dot, df, Mat{v_theta}, Mat{dv_theta}});
  (void)p;
  return m;
}

std::vector<sym::Function> model_functions(const QuadrotorModel& model, const std::string& prefix) {
  Mat A = sym::jacobian(model.xdot, model.x);
  Mat B = sym::jacobian(model.xdot, model.u);
  std::vector<sym::Function> fs;
  fs.emplace_back(prefix + "_f");
  fs.back().input("x", model.x).input("u", model.u).output_dense("xdot", model.xdot);
  fs.emplace_back(prefix + "_jac_x");
  fs.back().input("x", model.x).input("u", model.u).output("A", A);
  fs.emplace_back(prefix + "_jac_u");
  fs.back().input("x", model.x).input("u", model.u).output("B", B);
  fs.emplace_back(prefix + "_f_jac");
  fs.back()
      .input("x", model.x)
      .input("u", model.u)
      .output_dense("xdot", model.xdot)
      .output("A", A)
      .output("B", B);
  return fs;
}

}  // namespace loong::models

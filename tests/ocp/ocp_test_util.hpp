#pragma once
// Shared helpers of the OCP tests: binding symbols to numbers and a plausible quadrotor state.
#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "models/quadrotor.hpp"
#include "symbolic/eval.hpp"

namespace loong::ocp::test {

inline std::vector<std::pair<sym::Expr, double>> bind(const sym::Mat& symbols,
                                                      const Eigen::VectorXd& values) {
  std::vector<std::pair<sym::Expr, double>> b;
  for (int i = 0; i < symbols.size(); ++i) b.emplace_back(symbols[i], values[i]);
  return b;
}

inline std::vector<std::pair<sym::Expr, double>> operator+(
    std::vector<std::pair<sym::Expr, double>> a,
    const std::vector<std::pair<sym::Expr, double>>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline Eigen::VectorXd eval(const sym::Mat& m, const std::vector<std::pair<sym::Expr, double>>& b) {
  std::vector<double> v = sym::evaluate(m.elements(), b);
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A state in flight: tilted unit quaternion, non-zero rates and velocity, thrusts near hover.
inline Eigen::VectorXd flying_state(const models::QuadrotorParams& par) {
  models::StateLayout L(par.n_rotors());
  Eigen::VectorXd x(par.nx());
  x.segment(L.p, 3) << 0.4, -1.2, 2.1;
  Eigen::Vector4d q(0.9, 0.2, -0.3, 0.15);
  x.segment(L.q, 4) = q.normalized();
  x.segment(L.v, 3) << 3.0, -1.5, 0.7;
  x.segment(L.w, 3) << 0.8, -1.1, 0.2;
  for (int i = 0; i < par.n_rotors(); ++i) x[L.f + i] = 3.5 + 0.3 * i;
  x[L.theta] = 1.7;
  x[L.v_theta] = 4.2;
  return x;
}

inline Eigen::VectorXd some_input(const models::QuadrotorParams& par) {
  Eigen::VectorXd u(par.nu());
  for (int i = 0; i < par.n_rotors(); ++i) u[i] = 12.0 - 9.0 * i;
  u[par.n_rotors()] = 2.5;
  return u;
}

}  // namespace loong::ocp::test

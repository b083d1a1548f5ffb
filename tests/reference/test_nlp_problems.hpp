#pragma once
// Textbook NLPs with known solutions, shared by the Ipopt tests.

#include <Eigen/Dense>

#include "reference/ipopt_nlp.hpp"

namespace loong::reference::test {

// Hock-Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25,
// sum x_i^2 = 40, 1 <= x <= 5, from (1, 5, 5, 1). Known optimum f* = 17.0140173.
inline NlpProblem hs071(bool exact_hessian) {
  NlpProblem p;
  p.n = 4;
  p.m = 2;
  p.x_lower = Eigen::Vector4d::Constant(1.0);
  p.x_upper = Eigen::Vector4d::Constant(5.0);
  p.g_lower = Eigen::Vector2d(25.0, 40.0);
  p.g_upper = Eigen::Vector2d(kNlpInfinity, 40.0);
  p.x0 = Eigen::Vector4d(1.0, 5.0, 5.0, 1.0);
  p.objective = [](const Eigen::VectorXd& x) { return x(0) * x(3) * (x(0) + x(1) + x(2)) + x(2); };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = x(3) * (2.0 * x(0) + x(1) + x(2));
    g(1) = x(0) * x(3);
    g(2) = x(0) * x(3) + 1.0;
    g(3) = x(0) * (x(0) + x(1) + x(2));
  };
  p.constraints = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = x.prod();
    g(1) = x.squaredNorm();
  };
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      p.jacobian_structure.rows.push_back(r);
      p.jacobian_structure.cols.push_back(c);
    }
  }
  p.jacobian_values = [](const Eigen::VectorXd& x, double* v) {
    v[0] = x(1) * x(2) * x(3);
    v[1] = x(0) * x(2) * x(3);
    v[2] = x(0) * x(1) * x(3);
    v[3] = x(0) * x(1) * x(2);
    for (int i = 0; i < 4; ++i) v[4 + i] = 2.0 * x(i);
  };
  if (!exact_hessian) return p;
  // Dense lower triangle, row-wise: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) ... (3,3).
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c <= r; ++c) {
      p.hessian_structure.rows.push_back(r);
      p.hessian_structure.cols.push_back(c);
    }
  }
  p.hessian_values = [](const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                        double* v) {
    const double l0 = lambda(0), l1 = lambda(1);
    v[0] = sigma * 2.0 * x(3) + l1 * 2.0;                          // (0,0)
    v[1] = sigma * x(3) + l0 * x(2) * x(3);                        // (1,0)
    v[2] = l1 * 2.0;                                               // (1,1)
    v[3] = sigma * x(3) + l0 * x(1) * x(3);                        // (2,0)
    v[4] = l0 * x(0) * x(3);                                       // (2,1)
    v[5] = l1 * 2.0;                                               // (2,2)
    v[6] = sigma * (2.0 * x(0) + x(1) + x(2)) + l0 * x(1) * x(2);  // (3,0)
    v[7] = sigma * x(0) + l0 * x(0) * x(2);                        // (3,1)
    v[8] = sigma * x(0) + l0 * x(0) * x(1);                        // (3,2)
    v[9] = l1 * 2.0;                                               // (3,3)
  };
  return p;
}

// Rosenbrock's banana, unconstrained, from (-1.2, 1): minimum 0 at (1, 1).
inline NlpProblem rosenbrock() {
  NlpProblem p;
  p.n = 2;
  p.m = 0;
  p.x_lower = Eigen::Vector2d::Constant(-kNlpInfinity);
  p.x_upper = Eigen::Vector2d::Constant(kNlpInfinity);
  p.g_lower.resize(0);
  p.g_upper.resize(0);
  p.x0 = Eigen::Vector2d(-1.2, 1.0);
  p.objective = [](const Eigen::VectorXd& x) {
    return (1.0 - x(0)) * (1.0 - x(0)) + 100.0 * (x(1) - x(0) * x(0)) * (x(1) - x(0) * x(0));
  };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = -2.0 * (1.0 - x(0)) - 400.0 * x(0) * (x(1) - x(0) * x(0));
    g(1) = 200.0 * (x(1) - x(0) * x(0));
  };
  p.hessian_structure = {{0, 1, 1}, {0, 0, 1}};
  p.hessian_values = [](const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd&, double* v) {
    v[0] = sigma * (2.0 - 400.0 * x(1) + 1200.0 * x(0) * x(0));
    v[1] = sigma * (-400.0 * x(0));
    v[2] = sigma * 200.0;
  };
  return p;
}

}  // namespace loong::reference::test

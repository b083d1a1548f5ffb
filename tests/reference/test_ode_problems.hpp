#pragma once
// Small ODEs with closed-form solutions, shared by the CVODE tests.

#include <Eigen/Dense>
#include <cmath>

#include "reference/cvode_integrator.hpp"
#include "reference/sparse_csc.hpp"

namespace loong::reference::test {

// CSC pattern of the structural non-zeros of a dense matrix (the entries that may be non-zero).
inline SparsityCsc patternOf(const Eigen::MatrixXd& structure) {
  return SparseMatrixCsc::fromDense(structure).pattern;
}

// Packs a dense Jacobian into the values of `pattern`.
inline void packValues(const Eigen::MatrixXd& dense, const SparsityCsc& pattern, double* values) {
  for (int j = 0; j < pattern.cols; ++j) {
    for (int k = pattern.col_ptr[j]; k < pattern.col_ptr[j + 1]; ++k) {
      values[k] = dense(pattern.row_idx[k], j);
    }
  }
}

// Linear ODE x' = A x + B u: rhs and Jacobian are exact, so the only error is CVODE's.
struct LinearOde {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;

  OdeRhs rhs() const {
    return [a = a, b = b](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          Eigen::Ref<Eigen::VectorXd> xdot) {
      xdot = a * x;
      if (u.size() > 0) xdot += b * u;
    };
  }
  DenseStateJacobian denseJacobian() const {
    return [a = a](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::MatrixXd> jac) { jac = a; };
  }
  SparsityCsc pattern() const { return patternOf(a); }
  SparseStateJacobian sparseJacobian() const {
    return [a = a, p = pattern()](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                  double* values) { packValues(a, p, values); };
  }
};

// q' = 1/2 q (x) [0, w] with q = [w, x, y, z] (Hamilton product), body rate w = u.
inline void quaternionRhs(const Eigen::VectorXd& q, const Eigen::VectorXd& w,
                          Eigen::Ref<Eigen::VectorXd> qdot) {
  qdot(0) = 0.5 * (-q(1) * w(0) - q(2) * w(1) - q(3) * w(2));
  qdot(1) = 0.5 * (q(0) * w(0) + q(2) * w(2) - q(3) * w(1));
  qdot(2) = 0.5 * (q(0) * w(1) + q(3) * w(0) - q(1) * w(2));
  qdot(3) = 0.5 * (q(0) * w(2) + q(1) * w(1) - q(2) * w(0));
}

// d qdot / d q: the rhs is linear in q, qdot = 1/2 Omega(w) q.
inline Eigen::Matrix4d quaternionJacobian(const Eigen::VectorXd& w) {
  Eigen::Matrix4d omega;
  omega << 0, -w(0), -w(1), -w(2),  //
      w(0), 0, w(2), -w(1),         //
      w(1), -w(2), 0, w(0),         //
      w(2), w(1), -w(0), 0;
  return 0.5 * omega;
}

}  // namespace loong::reference::test

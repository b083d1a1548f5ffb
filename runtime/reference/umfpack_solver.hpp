#pragma once
// Sparse direct solve A x = b with SuiteSparse UMFPACK: the independent oracle used to check
// the structured QP/KKT solutions of generated solvers. Reports the residual so a caller can
// tell an accurate solve from a nearly singular one.

#include <Eigen/Core>
#include <string>

#include "reference/sparse_csc.hpp"

namespace loong::reference {

struct SparseSolveResult {
  bool success = false;
  int status = 0;         // UMFPACK status (UMFPACK_OK, UMFPACK_WARNING_singular_matrix, ...)
  bool singular = false;  // the status was UMFPACK_WARNING_singular_matrix (a zero pivot)
  std::string message;    // what went wrong, empty on success
  Eigen::VectorXd solution;
  double residual_inf = 0.0;          // ||b - A x||_inf
  double relative_residual = 0.0;     // ||b - A x||_inf / (||A||_inf ||x||_inf + ||b||_inf)
  double reciprocal_condition = 0.0;  // UMFPACK's rough estimate (UMFPACK_RCOND)
};

// Square A only; throws std::invalid_argument for a malformed matrix or a size mismatch.
// Numerical trouble (singular matrix, non-finite entries) is reported, not thrown.
SparseSolveResult solveSparseUmfpack(const SparseMatrixCsc& a, const Eigen::VectorXd& b);

// Text for an UMFPACK status code.
std::string umfpackStatusText(int status);

}  // namespace loong::reference

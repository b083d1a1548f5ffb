#include "reference/umfpack_solver.hpp"

#include <umfpack.h>

#include <cmath>
#include <stdexcept>

namespace loong::reference {
namespace {

// RAII for UMFPACK's opaque factorisation objects.
struct SymbolicHandle {
  void* ptr = nullptr;
  ~SymbolicHandle() {
    if (ptr != nullptr) umfpack_di_free_symbolic(&ptr);
  }
};
struct NumericHandle {
  void* ptr = nullptr;
  ~NumericHandle() {
    if (ptr != nullptr) umfpack_di_free_numeric(&ptr);
  }
};

double infNormRows(const SparseMatrixCsc& a) {
  Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(a.pattern.rows);
  for (int j = 0; j < a.pattern.cols; ++j) {
    for (int k = a.pattern.col_ptr[j]; k < a.pattern.col_ptr[j + 1]; ++k) {
      row_sums(a.pattern.row_idx[k]) += std::abs(a.values[k]);
    }
  }
  return row_sums.size() > 0 ? row_sums.maxCoeff() : 0.0;
}

}  // namespace

std::string umfpackStatusText(int status) {
  switch (status) {
    case UMFPACK_OK:
      return "UMFPACK_OK";
    case UMFPACK_WARNING_singular_matrix:
      return "UMFPACK_WARNING_singular_matrix (matrix is singular)";
    case UMFPACK_WARNING_determinant_underflow:
      return "UMFPACK_WARNING_determinant_underflow";
    case UMFPACK_WARNING_determinant_overflow:
      return "UMFPACK_WARNING_determinant_overflow";
    case UMFPACK_ERROR_out_of_memory:
      return "UMFPACK_ERROR_out_of_memory";
    case UMFPACK_ERROR_invalid_Numeric_object:
      return "UMFPACK_ERROR_invalid_Numeric_object";
    case UMFPACK_ERROR_invalid_Symbolic_object:
      return "UMFPACK_ERROR_invalid_Symbolic_object";
    case UMFPACK_ERROR_argument_missing:
      return "UMFPACK_ERROR_argument_missing";
    case UMFPACK_ERROR_n_nonpositive:
      return "UMFPACK_ERROR_n_nonpositive";
    case UMFPACK_ERROR_invalid_matrix:
      return "UMFPACK_ERROR_invalid_matrix";
    case UMFPACK_ERROR_different_pattern:
      return "UMFPACK_ERROR_different_pattern";
    case UMFPACK_ERROR_invalid_system:
      return "UMFPACK_ERROR_invalid_system";
    case UMFPACK_ERROR_invalid_permutation:
      return "UMFPACK_ERROR_invalid_permutation";
    case UMFPACK_ERROR_internal_error:
      return "UMFPACK_ERROR_internal_error";
    case UMFPACK_ERROR_file_IO:
      return "UMFPACK_ERROR_file_IO";
    case UMFPACK_ERROR_ordering_failed:
      return "UMFPACK_ERROR_ordering_failed";
    default:
      return "UMFPACK status " + std::to_string(status);
  }
}

SparseSolveResult solveSparseUmfpack(const SparseMatrixCsc& a, const Eigen::VectorXd& b) {
  a.validate("solveSparseUmfpack matrix");
  const int n = a.pattern.rows;
  if (a.pattern.cols != n || n == 0) {
    throw std::invalid_argument("solveSparseUmfpack: matrix must be square and non-empty, got " +
                                std::to_string(a.pattern.rows) + " x " +
                                std::to_string(a.pattern.cols));
  }
  if (b.size() != n) {
    throw std::invalid_argument("solveSparseUmfpack: right-hand side has size " +
                                std::to_string(b.size()) + ", matrix has " + std::to_string(n) +
                                " rows");
  }

  SparseSolveResult result;
  auto fail = [&](int status, const std::string& stage) {
    result.status = status;
    result.message = stage + ": " + umfpackStatusText(status);
    result.singular = status == UMFPACK_WARNING_singular_matrix;
    return result;
  };
  // Non-finite data would factor "successfully" into garbage; refuse it up front.
  for (double v : a.values) {
    if (!std::isfinite(v))
      return fail(UMFPACK_ERROR_invalid_matrix, "matrix has non-finite entries");
  }
  if (!b.allFinite()) return fail(UMFPACK_ERROR_argument_missing, "right-hand side is not finite");

  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  const int* ap = a.pattern.col_ptr.data();
  const int* ai = a.pattern.row_idx.data();
  const double* ax = a.values.data();

  SymbolicHandle symbolic;
  int status = umfpack_di_symbolic(n, n, ap, ai, ax, &symbolic.ptr, control, info);
  if (status != UMFPACK_OK) return fail(status, "symbolic analysis");
  NumericHandle numeric;
  status = umfpack_di_numeric(ap, ai, ax, symbolic.ptr, &numeric.ptr, control, info);
  result.reciprocal_condition = info[UMFPACK_RCOND];
  // A singular matrix is a warning to UMFPACK (it still solves, with Inf/NaN); for an oracle
  // it is a failure.
  if (status != UMFPACK_OK) return fail(status, "numeric factorisation");

  result.solution.resize(n);
  status = umfpack_di_solve(UMFPACK_A, ap, ai, ax, result.solution.data(), b.data(), numeric.ptr,
                            control, info);
  if (status != UMFPACK_OK || !result.solution.allFinite()) {
    result.solution.resize(0);
    return fail(status != UMFPACK_OK ? status : UMFPACK_WARNING_singular_matrix, "solve");
  }

  const Eigen::VectorXd residual = b - a.multiply(result.solution);
  result.residual_inf = residual.lpNorm<Eigen::Infinity>();
  const double scale =
      infNormRows(a) * result.solution.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>();
  result.relative_residual = scale > 0.0 ? result.residual_inf / scale : 0.0;
  result.status = UMFPACK_OK;
  result.success = true;
  return result;
}

}  // namespace loong::reference

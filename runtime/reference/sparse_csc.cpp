#include "reference/sparse_csc.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace loong::reference {

void SparsityCsc::validate(const std::string& what) const {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(what + ": " + why); };
  if (rows < 0 || cols < 0) fail("negative dimensions");
  if (col_ptr.size() != static_cast<size_t>(cols) + 1) {
    fail("col_ptr has " + std::to_string(col_ptr.size()) +
         " entries, expected cols + 1 = " + std::to_string(cols + 1));
  }
  if (col_ptr[0] != 0) fail("col_ptr[0] must be 0");
  for (int j = 0; j < cols; ++j) {
    if (col_ptr[j + 1] < col_ptr[j]) fail("col_ptr decreases at column " + std::to_string(j));
  }
  if (row_idx.size() != static_cast<size_t>(col_ptr[cols])) {
    fail("row_idx has " + std::to_string(row_idx.size()) + " entries, col_ptr[cols] says " +
         std::to_string(col_ptr[cols]));
  }
  for (int j = 0; j < cols; ++j) {
    for (int k = col_ptr[j]; k < col_ptr[j + 1]; ++k) {
      if (row_idx[k] < 0 || row_idx[k] >= rows) {
        fail("row index " + std::to_string(row_idx[k]) + " out of range in column " +
             std::to_string(j));
      }
      // Sorted, duplicate-free columns are what UMFPACK and KLU require.
      if (k > col_ptr[j] && row_idx[k] <= row_idx[k - 1]) {
        fail("row indices not strictly increasing in column " + std::to_string(j));
      }
    }
  }
}

void SparseMatrixCsc::validate(const std::string& what) const {
  pattern.validate(what);
  if (values.size() != static_cast<size_t>(pattern.nonZeros())) {
    throw std::invalid_argument(what + ": " + std::to_string(values.size()) + " values for " +
                                std::to_string(pattern.nonZeros()) + " structural non-zeros");
  }
}

SparseMatrixCsc SparseMatrixCsc::fromTriplets(int rows, int cols,
                                              const std::vector<int>& row_indices,
                                              const std::vector<int>& col_indices,
                                              const std::vector<double>& triplet_values) {
  if (rows < 0 || cols < 0) throw std::invalid_argument("fromTriplets: negative dimensions");
  if (row_indices.size() != col_indices.size() || row_indices.size() != triplet_values.size()) {
    throw std::invalid_argument("fromTriplets: row, column and value arrays differ in length");
  }
  // (col, row) keys give column-major order with sorted rows directly.
  std::map<std::pair<int, int>, double> entries;
  for (size_t k = 0; k < row_indices.size(); ++k) {
    const int r = row_indices[k];
    const int c = col_indices[k];
    if (r < 0 || r >= rows || c < 0 || c >= cols) {
      throw std::invalid_argument("fromTriplets: entry " + std::to_string(k) + " at (" +
                                  std::to_string(r) + ", " + std::to_string(c) + ") outside a " +
                                  std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
    }
    entries[{c, r}] += triplet_values[k];
  }
  SparseMatrixCsc m;
  m.pattern.rows = rows;
  m.pattern.cols = cols;
  m.pattern.col_ptr.assign(static_cast<size_t>(cols) + 1, 0);
  for (const auto& [key, value] : entries) {
    ++m.pattern.col_ptr[key.first + 1];
    m.pattern.row_idx.push_back(key.second);
    m.values.push_back(value);
  }
  for (int j = 0; j < cols; ++j) m.pattern.col_ptr[j + 1] += m.pattern.col_ptr[j];
  return m;
}

SparseMatrixCsc SparseMatrixCsc::fromDense(const Eigen::MatrixXd& dense, double drop_tolerance) {
  SparseMatrixCsc m;
  m.pattern.rows = static_cast<int>(dense.rows());
  m.pattern.cols = static_cast<int>(dense.cols());
  m.pattern.col_ptr.push_back(0);
  for (Eigen::Index j = 0; j < dense.cols(); ++j) {
    for (Eigen::Index i = 0; i < dense.rows(); ++i) {
      if (std::abs(dense(i, j)) > drop_tolerance) {
        m.pattern.row_idx.push_back(static_cast<int>(i));
        m.values.push_back(dense(i, j));
      }
    }
    m.pattern.col_ptr.push_back(static_cast<int>(m.values.size()));
  }
  return m;
}

Eigen::MatrixXd SparseMatrixCsc::toDense() const {
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(pattern.rows, pattern.cols);
  for (int j = 0; j < pattern.cols; ++j) {
    for (int k = pattern.col_ptr[j]; k < pattern.col_ptr[j + 1]; ++k) {
      dense(pattern.row_idx[k], j) += values[k];
    }
  }
  return dense;
}

Eigen::VectorXd SparseMatrixCsc::multiply(const Eigen::VectorXd& x) const {
  if (x.size() != pattern.cols) {
    throw std::invalid_argument("SparseMatrixCsc::multiply: vector of size " +
                                std::to_string(x.size()) + " for " + std::to_string(pattern.cols) +
                                " columns");
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(pattern.rows);
  for (int j = 0; j < pattern.cols; ++j) {
    for (int k = pattern.col_ptr[j]; k < pattern.col_ptr[j + 1]; ++k) {
      y(pattern.row_idx[k]) += values[k] * x(j);
    }
  }
  return y;
}

}  // namespace loong::reference

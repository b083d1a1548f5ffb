#pragma once
// Compressed sparse column (CSC) storage shared by the reference tools: the KLU Jacobian pattern
// of CvodeIntegrator and the matrices handed to the UMFPACK oracle. Generated model code
// declares its Jacobians in exactly this form (column pointers + row indices).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace loong::reference {

struct SparsityCsc {
  int rows = 0;
  int cols = 0;
  std::vector<int> col_ptr;  // cols + 1 entries, col_ptr[0] == 0, non-decreasing
  std::vector<int> row_idx;  // col_ptr[cols] entries, strictly increasing within a column

  int nonZeros() const { return col_ptr.empty() ? 0 : col_ptr.back(); }
  // Throws std::invalid_argument naming `what` and the first defect found.
  void validate(const std::string& what) const;
};

struct SparseMatrixCsc {
  SparsityCsc pattern;
  std::vector<double> values;  // pattern.nonZeros() entries

  // Duplicate (row, col) entries are summed, as in the usual assembly convention.
  static SparseMatrixCsc fromTriplets(int rows, int cols, const std::vector<int>& row_indices,
                                      const std::vector<int>& col_indices,
                                      const std::vector<double>& triplet_values);
  static SparseMatrixCsc fromDense(const Eigen::MatrixXd& dense, double drop_tolerance = 0.0);

  Eigen::MatrixXd toDense() const;
  // y = A x; throws std::invalid_argument on a size mismatch.
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;
  void validate(const std::string& what) const;
};

}  // namespace loong::reference

#pragma once
// Compressed-sparse-column patterns of expression matrices.
#include <string>
#include <vector>

namespace loong::sym {

class Mat;

struct Sparsity {
  int rows = 0, cols = 0;
  std::vector<int> colptr;  // size cols + 1
  std::vector<int> rowind;  // size nnz, increasing within each column

  int nnz() const { return colptr.empty() ? 0 : colptr.back(); }
  bool has(int i, int j) const;
  // Position of (i, j) in the nonzeros, -1 if structurally zero.
  int find(int i, int j) const;

  static Sparsity dense(int rows, int cols);
  static Sparsity lower(int n);            // lower triangle including the diagonal
  static Sparsity of(const Mat& m);        // entries that are not the constant 0
  static Sparsity of_lower(const Mat& m);  // structural nonzeros of the lower triangle
  bool operator==(const Sparsity&) const = default;
  std::string to_string() const;  // "rows x cols, nnz"
};

}  // namespace loong::sym

// Banded LU factorisation with partial (row) pivoting for the MINCO block system.
//
// The MINCO matrix has lower and upper bandwidth 2s = 6 (s = 3), so factorising it costs
// O(n (kl + ku) kl) instead of O(n^3). Partial pivoting (LINPACK dgbfa-style: interchanges are
// applied to the trailing rows only, and the forward solve interleaves them with the
// elimination) keeps the solve robust when durations differ by orders of magnitude; the price is
// that U's upper bandwidth grows to kl + ku, which the storage reserves.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajectory/status.hpp"

namespace loong::trajectory {

class BandedLU {
 public:
  // Capacity max_n rows; kl, ku: lower and upper bandwidth of the matrix to be factorised.
  BandedLU(int max_n, int kl, int ku);

  // Starts a new n x n matrix with all band entries zero. n must be <= max_n.
  Status reset(int n);
  int size() const { return n_; }

  // Entry (i, j) of the matrix; requires -kl <= j - i <= ku before factorisation.
  double& at(int i, int j) { return band_[index(i, j)]; }
  double at(int i, int j) const { return band_[index(i, j)]; }

  // In-place LU; kSingularSystem on a zero (or non-finite) pivot.
  Status factorize();

  // Solves A x = b in place for the first n rows of b (any number of columns).
  void solve(Eigen::Ref<Eigen::MatrixXd> b) const;
  // Solves A^T x = b in place (used by the adjoint gradient of the MINCO energy).
  void solve_transposed(Eigen::Ref<Eigen::MatrixXd> b) const;

 private:
  int index(int i, int j) const { return i * width_ + (j - i + kl_); }

  int max_n_, kl_, ku_, width_;
  int n_ = 0;
  bool factorized_ = false;
  std::vector<double> band_;  // row i stores columns i - kl .. i + kl + ku
  std::vector<int> pivot_;
};

}  // namespace loong::trajectory

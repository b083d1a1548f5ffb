#include "trajectory/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace loong::trajectory {

BandedLU::BandedLU(int max_n, int kl, int ku)
    : max_n_(max_n), kl_(kl), ku_(ku), width_(2 * kl + ku + 1) {
  if (max_n < 1 || kl < 0 || ku < 0) {
    throw std::invalid_argument(
        "BandedLU: need max_n >= 1 and kl, ku >= 0 (got max_n=" + std::to_string(max_n) +
        ", kl=" + std::to_string(kl) + ", ku=" + std::to_string(ku) + ")");
  }
  band_.assign(static_cast<size_t>(max_n) * width_, 0.0);
  pivot_.assign(max_n, 0);
}

Status BandedLU::reset(int n) {
  if (n < 1 || n > max_n_) return Status::kTooManySegments;
  n_ = n;
  factorized_ = false;
  std::fill(band_.begin(), band_.begin() + static_cast<size_t>(n) * width_, 0.0);
  return Status::kOk;
}

Status BandedLU::factorize() {
  const int n = n_;
  for (int k = 0; k < n; ++k) {
    const int last_row = std::min(n - 1, k + kl_);
    const int last_col = std::min(n - 1, k + kl_ + ku_);
    int p = k;
    double best = std::abs(at(k, k));
    for (int i = k + 1; i <= last_row; ++i) {
      const double v = std::abs(at(i, k));
      if (v > best) {
        best = v;
        p = i;
      }
    }
    if (!(best > 0.0) || !std::isfinite(best)) return Status::kSingularSystem;
    pivot_[k] = p;
    if (p != k) {
      // Columns < k of both rows hold multipliers of earlier steps (LINPACK form): not swapped.
      for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(p, j));
    }
    const double inv = 1.0 / at(k, k);
    for (int i = k + 1; i <= last_row; ++i) {
      const double l = at(i, k) * inv;
      at(i, k) = l;
      if (l == 0.0) continue;
      for (int j = k + 1; j <= last_col; ++j) at(i, j) -= l * at(k, j);
    }
  }
  factorized_ = true;
  return Status::kOk;
}

// The solves run column by column on the contiguous column memory of b (plain scalar loops).
void BandedLU::solve(Eigen::Ref<Eigen::MatrixXd> b) const {
  const int n = n_;
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    double* x = b.col(c).data();
    // Forward: interchange then eliminate, step by step, exactly as in the factorisation.
    for (int k = 0; k < n; ++k) {
      const int p = pivot_[k];
      if (p != k) std::swap(x[k], x[p]);
      const int last_row = std::min(n - 1, k + kl_);
      const double xk = x[k];
      for (int i = k + 1; i <= last_row; ++i) x[i] -= at(i, k) * xk;
    }
    // Backward with U (upper bandwidth kl + ku).
    for (int k = n - 1; k >= 0; --k) {
      const int last_col = std::min(n - 1, k + kl_ + ku_);
      double sum = x[k];
      for (int j = k + 1; j <= last_col; ++j) sum -= at(k, j) * x[j];
      x[k] = sum / at(k, k);
    }
  }
}

void BandedLU::solve_transposed(Eigen::Ref<Eigen::MatrixXd> b) const {
  const int n = n_;
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    double* x = b.col(c).data();
    // A = (P_0 L_0 P_1 L_1 ...) U, so A^T x = b is U^T y = b followed by the L_k^T and P_k in
    // reverse order.
    for (int k = 0; k < n; ++k) {
      const int first = std::max(0, k - kl_ - ku_);
      double sum = x[k];
      for (int j = first; j < k; ++j) sum -= at(j, k) * x[j];
      x[k] = sum / at(k, k);
    }
    for (int k = n - 1; k >= 0; --k) {
      const int last_row = std::min(n - 1, k + kl_);
      double sum = x[k];
      for (int i = k + 1; i <= last_row; ++i) sum -= at(i, k) * x[i];
      x[k] = sum;
      const int p = pivot_[k];
      if (p != k) std::swap(x[k], x[p]);
    }
  }
}

}  // namespace loong::trajectory

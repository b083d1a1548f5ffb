#include "seidel_lp.hpp"

#include <algorithm>
#include <cmath>

namespace loong::corridor {

namespace {
// A projected normal shorter than this is treated as zero: the row no longer depends on the
// remaining variables (it was parallel to the pivot plane).
constexpr double kZeroNorm = 1e-12;

double dot(const double* a, const double* y, int k) {
  double s = 0.0;
  for (int j = 0; j < k; ++j) s += a[j] * y[j];
  return s;
}
}  // namespace

const char* to_string(LpStatus s) {
  switch (s) {
    case LpStatus::kOptimal:
      return "optimal";
    case LpStatus::kInfeasible:
      return "infeasible";
    case LpStatus::kUnbounded:
      return "unbounded";
    case LpStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

SeidelLp::SeidelLp(double box, double tol, std::uint32_t seed)
    : box_(box), tol_(tol), seed_(seed) {}

bool SeidelLp::push_projected(int k, int p, const double* h, const double* g_coef, double g_beta,
                              double* child, int& m) const {
  const int cs = k;  // child stride: (k-1) coefficients + offset
  double* out = child + static_cast<std::ptrdiff_t>(m) * cs;
  const double ratio = g_coef[p] / h[p];
  double norm2 = 0.0;
  int l2 = 0;
  for (int l = 0; l < k; ++l) {
    if (l == p) continue;
    out[l2] = g_coef[l] - ratio * h[l];
    norm2 += out[l2] * out[l2];
    ++l2;
  }
  double beta = g_beta - ratio * h[k];
  const double norm = std::sqrt(norm2);
  if (norm <= kZeroNorm) return beta >= -tol_;  // 0 <= beta: either always true or infeasible
  const double inv = 1.0 / norm;
  for (int l = 0; l < k - 1; ++l) out[l] *= inv;
  out[k - 1] = beta * inv;
  ++m;
  return true;
}

LpStatus SeidelLp::solve_level(int k, int n, const double* rows, const double* c, double* y) {
  const int s = k + 1;
  if (k == 1) {
    double lo = -box_, hi = box_;
    for (int i = 0; i < n; ++i) {
      const double a = rows[i * s], beta = rows[i * s + 1];
      if (std::abs(a) <= kZeroNorm) {
        if (beta < -tol_) return LpStatus::kInfeasible;
        continue;
      }
      if (a > 0) {
        hi = std::min(hi, beta / a);
      } else {
        lo = std::max(lo, beta / a);
      }
    }
    if (lo > hi + tol_) return LpStatus::kInfeasible;
    if (lo > hi) lo = hi = 0.5 * (lo + hi);  // touching within tolerance
    y[0] = c[0] > 0 ? lo : (c[0] < 0 ? hi : std::clamp(0.0, lo, hi));
    return LpStatus::kOptimal;
  }

  // Optimum of the box alone; ties (c_j = 0) take 0, any feasible choice is optimal then.
  for (int j = 0; j < k; ++j) y[j] = c[j] > 0 ? -box_ : (c[j] < 0 ? box_ : 0.0);

  double* child = level_[k - 1].data();
  for (int i = 0; i < n; ++i) {
    const double* h = rows + static_cast<std::ptrdiff_t>(i) * s;
    if (dot(h, y, k) <= h[k] + tol_) continue;

    // The optimum of rows 0..i lies on row i: eliminate the variable with the largest
    // coefficient (best conditioned) using a_i^T y = b_i.
    int p = 0;
    for (int j = 1; j < k; ++j)
      if (std::abs(h[j]) > std::abs(h[p])) p = j;
    if (std::abs(h[p]) <= kZeroNorm) return LpStatus::kInfeasible;

    int m = 0;
    double unit[kMaxDim] = {0.0, 0.0, 0.0, 0.0};
    // The eliminated variable's implicit box becomes two explicit rows of the sub-problem.
    unit[p] = 1.0;
    if (!push_projected(k, p, h, unit, box_, child, m)) return LpStatus::kInfeasible;
    unit[p] = -1.0;
    if (!push_projected(k, p, h, unit, box_, child, m)) return LpStatus::kInfeasible;
    for (int g = 0; g < i; ++g) {
      const double* row = rows + static_cast<std::ptrdiff_t>(g) * s;
      if (!push_projected(k, p, h, row, row[k], child, m)) return LpStatus::kInfeasible;
    }

    double cc[kMaxDim], yc[kMaxDim];
    const double ratio = c[p] / h[p];
    for (int l = 0, l2 = 0; l < k; ++l)
      if (l != p) cc[l2++] = c[l] - ratio * h[l];
    const LpStatus st = solve_level(k - 1, m, child, cc, yc);
    if (st != LpStatus::kOptimal) return st;

    double rest = 0.0;
    for (int l = 0, l2 = 0; l < k; ++l) {
      if (l == p) continue;
      y[l] = yc[l2++];
      rest += h[l] * y[l];
    }
    y[p] = (h[k] - rest) / h[p];
  }
  return LpStatus::kOptimal;
}

LpStatus SeidelLp::minimize(int dim, int n, const double* A, const double* b, const double* c,
                            double* x, double* value) {
  if (dim < 1 || dim > kMaxDim || n < 0) return LpStatus::kInvalidInput;
  for (int j = 0; j < dim; ++j)
    if (!std::isfinite(c[j])) return LpStatus::kInvalidInput;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(b[i])) return LpStatus::kInvalidInput;
    for (int j = 0; j < dim; ++j)
      if (!std::isfinite(A[i * dim + j])) return LpStatus::kInvalidInput;
  }

  // Each elimination level adds two box rows; size the buffers for the deepest recursion.
  for (int k = 1; k <= dim; ++k) {
    const std::size_t need = static_cast<std::size_t>(n + 2 * (dim - k)) * (k + 1);
    if (level_[k].size() < need) level_[k].resize(need);
  }
  perm_.resize(n);
  for (int i = 0; i < n; ++i) perm_[i] = i;
  // Same order for the same problem: deterministic results. splitmix64 (Steele, Lea & Flood,
  // OOPSLA 2014) restarts from the seed with one store; re-seeding a std::mt19937 on every call
  // filled and regenerated its 624-word state (~4 % of a front-end cycle).
  std::uint64_t state = seed_;
  const auto next = [&state] {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<std::uint32_t>((z ^ (z >> 31)) >> 32);
  };
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(next() % static_cast<std::uint32_t>(i + 1));
    std::swap(perm_[i], perm_[j]);
  }

  const int s = dim + 1;
  double* top = level_[dim].data();
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const double* a = A + static_cast<std::ptrdiff_t>(perm_[i]) * dim;
    double norm2 = 0.0;
    for (int j = 0; j < dim; ++j) norm2 += a[j] * a[j];
    const double norm = std::sqrt(norm2);
    if (norm <= kZeroNorm) {
      if (b[perm_[i]] < -tol_) return LpStatus::kInfeasible;
      continue;
    }
    double* out = top + static_cast<std::ptrdiff_t>(m) * s;
    for (int j = 0; j < dim; ++j) out[j] = a[j] / norm;
    out[dim] = b[perm_[i]] / norm;
    ++m;
  }

  double y[kMaxDim];
  const LpStatus st = solve_level(dim, m, top, c, y);
  if (st != LpStatus::kOptimal) return st;
  for (int j = 0; j < dim; ++j)
    if (std::abs(y[j]) >= 0.5 * box_) return LpStatus::kUnbounded;
  double v = 0.0;
  for (int j = 0; j < dim; ++j) {
    x[j] = y[j];
    v += c[j] * y[j];
  }
  if (value) *value = v;
  return LpStatus::kOptimal;
}

LpStatus SeidelLp::minimize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                            const Eigen::VectorXd& c, Eigen::VectorXd& x) {
  if (A.rows() != b.size() || A.cols() != c.size()) return LpStatus::kInvalidInput;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Ar = A;
  x.resize(A.cols());
  return minimize(static_cast<int>(A.cols()), static_cast<int>(A.rows()), Ar.data(), b.data(),
                  c.data(), x.data());
}

}  // namespace loong::corridor

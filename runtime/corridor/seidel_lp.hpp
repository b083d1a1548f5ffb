#pragma once
// Seidel's randomised incremental linear programming for small dimensions (1..4):
//   minimise c^T x  subject to  A x <= b.
// Expected O(d! n) time. Constraints are visited in a pseudo-random order drawn from a fixed seed,
// so the same problem always gives the same answer. When a constraint is violated by the current
// optimum, the new optimum lies on it: one variable is eliminated and a (d-1)-dimensional LP over
// the constraints seen so far is solved (recursion down to a 1-D interval).
//
// Unboundedness is handled with an implicit box |x_j| <= box on every variable: every
// sub-problem is then bounded; an optimum that ends on the box is reported as kUnbounded.
// Choose `box` far larger than the problem's scale (the default 1e6 suits metres).
//
// The solver owns its work buffers; they grow to the largest problem seen and are then reused,
// so repeated solves do not allocate.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace loong::corridor {

enum class LpStatus { kOptimal, kInfeasible, kUnbounded, kInvalidInput };

const char* to_string(LpStatus s);

class SeidelLp {
 public:
  static constexpr int kMaxDim = 4;

  explicit SeidelLp(double box = 1e6, double tol = 1e-9, std::uint32_t seed = 0x5eed1u);

  // A is n x dim row-major (row i = a_i), b has n entries, c has dim entries, x receives dim
  // entries. Rows with a_i = 0 are checked for 0 <= b_i and otherwise ignored. Non-finite input
  // or dim outside 1..4 gives kInvalidInput. x is written only for kOptimal.
  LpStatus minimize(int dim, int n, const double* A, const double* b, const double* c, double* x,
                    double* value = nullptr);

  // Convenience overload (rows of A are constraints); x is resized to A.cols().
  LpStatus minimize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                    Eigen::VectorXd& x);

 private:
  LpStatus solve_level(int k, int n, const double* rows, const double* c, double* y);
  // Projects row g (k coefficients + offset) onto the pivot row h (eliminating variable p) and
  // appends the normalised result to the level k-1 buffer. Returns false if the projected row is
  // 0 <= beta with beta < 0 (the sub-problem is infeasible).
  bool push_projected(int k, int p, const double* h, const double* g_coef, double g_beta,
                      double* child, int& m) const;

  double box_;
  double tol_;
  std::uint32_t seed_;
  std::vector<int> perm_;
  std::vector<double> level_[kMaxDim + 1];  // level_[k]: rows of the k-dimensional sub-problem
};

}  // namespace loong::corridor

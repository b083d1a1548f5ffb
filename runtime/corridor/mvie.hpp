#pragma once
// Maximum-volume inscribed ellipsoid (MVIE) of a bounded polytope {x : a_i^T x <= b_i}:
//   E = {L y + d : |y| <= 1},  maximise log det L  s.t.  |L^T a_i| + a_i^T d <= b_i.
// L is lower triangular with a positive diagonal (every ellipsoid has such a factor, and
// log det L = sum log L_jj is concave in it), so the problem is convex in (d, L) with 9 unknowns.
// Solved by a barrier method: Newton's method with backtracking on
//   phi_t = -t sum_j log L_jj - sum_i log(b_i - a_i^T d - |L^T a_i|)
// for increasing t, until the duality-gap bound m/t is below the requested tolerance.
// Started at the Chebyshev ball (half radius), which is strictly feasible, or at a warm-start
// ellipsoid (e.g. the previous CIRI round's) shrunk to 0.9 of the largest scale that fits; that
// skips the Chebyshev LP, and so its boundedness check: a warm start needs a bounded polytope.
#include <Eigen/Core>

#include <vector>

#include "chebyshev_center.hpp"
#include "polytope.hpp"

namespace loong::corridor {

struct Ellipsoid {
  Eigen::Matrix3d L = Eigen::Matrix3d::Identity();  // lower triangular, positive diagonal
  Eigen::Vector3d d = Eigen::Vector3d::Zero();

  double volume() const;
  // |L^{-1}(p - d)|: <= 1 inside the ellipsoid.
  double normalized_distance(const Eigen::Vector3d& p) const;
};

enum class MvieStatus {
  kOk,
  kMaxIterations,  // Newton budget spent; the ellipsoid is feasible but not fully converged
  kNoInterior,     // the polytope is empty or flat
  kUnbounded,      // the polytope is unbounded (infinite volume)
  kInvalidInput
};

const char* to_string(MvieStatus s);

struct MvieOptions {
  double gap_tolerance = 1e-8;         // bound on log det L below the optimum
  double centering_tolerance = 1e-10;  // half squared Newton decrement that ends a centring
  int max_newton_steps = 400;
  double t_growth = 20.0;  // barrier weight factor per outer iteration
};

struct MvieResult {
  MvieStatus status = MvieStatus::kInvalidInput;
  Ellipsoid ellipsoid;
  int newton_steps = 0;
};

class MvieSolver {
 public:
  // warm_start: optional start ellipsoid; ignored (Chebyshev start) when its centre is not
  // strictly inside p. p must be bounded when it is used (CIRI polytopes include the box faces).
  MvieResult solve(const Polytope& p, const MvieOptions& options = {},
                   const Ellipsoid* warm_start = nullptr);

 private:
  using Vec9 = Eigen::Matrix<double, 9, 1>;
  // phi_t at z, or +inf outside the domain.
  double barrier(const Vec9& z, double t) const;
  // z (relative to e.d) of e scaled to fit strictly inside p; false when it cannot be used.
  bool warm_start_point(const Polytope& p, const Ellipsoid& e, Vec9& z) const;

  ChebyshevSolver cheb_;
  std::vector<Eigen::Vector3d> a_;  // normals
  std::vector<double> b_;           // offsets, shifted so the Chebyshev centre is the origin
};

}  // namespace loong::corridor

#pragma once
// Chebyshev centre (centre of the largest inscribed ball) of a polytope or of the intersection of
// two polytopes, as the 4-D linear programme  max r  s.t.  a_i^T c + r |a_i| <= b_i.
// The radius is not constrained to be positive, so an empty intersection shows up as r <= 0
// instead of an infeasible LP.
#include <Eigen/Core>

#include <vector>

#include "polytope.hpp"
#include "seidel_lp.hpp"

namespace loong::corridor {

enum class ChebyshevStatus {
  kOk,         // radius > 0: centre is strictly inside
  kEmpty,      // radius <= 0: no interior (empty or flat set); centre is the least-violating point
  kUnbounded,  // the set contains arbitrarily large balls (no bounding faces)
  kInvalidInput  // no faces, non-finite data
};

const char* to_string(ChebyshevStatus s);

struct ChebyshevBall {
  ChebyshevStatus status = ChebyshevStatus::kInvalidInput;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

class ChebyshevSolver {
 public:
  ChebyshevBall center(const Polytope& p);
  ChebyshevBall center_of_intersection(const Polytope& p, const Polytope& q);

 private:
  ChebyshevBall solve();
  void append(const Polytope& p);

  SeidelLp lp_;
  std::vector<double> A_;  // rows [a^T, |a|]
  std::vector<double> b_;
};

}  // namespace loong::corridor

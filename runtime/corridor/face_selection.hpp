#pragma once
// Reduces a certified corridor to the MPCC face budget without losing the certificate.
//  1. Faces redundant for the polytope are dropped (one 3-D LP each: max a_i^T x over the other
//     faces; redundant if it cannot exceed b_i).
//  2. The remaining faces nearest to the seed (smallest slack at the seed end points) are kept,
//     at most max_faces - reserve (reserve = 0, 1, ... until step 3 succeeds).
//  3. Every point whose separating face was dropped is re-checked; if no kept face separates it
//     by r, its own face is added back while the budget allows, otherwise the kept face closest
//     to separating it is moved inwards just enough (b_i = a_i^T o - r), provided the seed stays
//     inside. Moving faces inwards never un-certifies other points.
#include <Eigen/Core>

#include <span>
#include <vector>

#include "corridor/polytope.hpp"
#include "corridor/seidel_lp.hpp"

namespace loong::corridor {

struct FaceSelectionInput {
  const Polytope* full = nullptr;
  std::span<const int> owner;  // owner[k]: face of *full that certifies points[k]
  std::span<const Eigen::Vector3d> points;
  Eigen::Vector3d seed_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d seed_b = Eigen::Vector3d::Zero();
  double robot_radius = 0.0;
  int max_faces = 0;
};

class FaceSelector {
 public:
  // Returns false if some point could not be kept certified within the budget (out is cleared).
  bool select(const FaceSelectionInput& in, Polytope& out);

  // Indices of *full's faces that are not redundant (valid after select()).
  const std::vector<int>& irredundant() const { return keep_; }

 private:
  bool redundant(const Polytope& p, int i);
  // Keeps the budget - reserve nearest faces, then restores every point's certificate.
  bool attempt(const FaceSelectionInput& in, int budget, int reserve, Polytope& out);

  SeidelLp lp_;
  std::vector<double> A_, b_;
  std::vector<int> keep_;
  std::vector<int> kept_slot_;  // full face -> index in out, or -1
  std::vector<double> order_key_;
  std::vector<char> removed_;
};

}  // namespace loong::corridor

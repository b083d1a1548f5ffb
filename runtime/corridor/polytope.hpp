#pragma once
// A convex polytope {p : a_i^T p <= b_i} in 3-D stored as a list of half-spaces. The list keeps
// its capacity when cleared, so builders that reuse a Polytope do not allocate per call.
#include <Eigen/Core>

#include <vector>

namespace loong::corridor {

struct Halfspace {
  Eigen::Vector3d a;  // outward unit normal
  double b = 0.0;     // offset: the half-space is a^T p <= b

  // Signed distance of p outside the face (positive = outside), valid because |a| = 1.
  double excess(const Eigen::Vector3d& p) const { return a.dot(p) - b; }
};

struct Polytope {
  std::vector<Halfspace> faces;

  int size() const { return static_cast<int>(faces.size()); }
  void clear() { faces.clear(); }
  void add(const Halfspace& h) { faces.push_back(h); }

  // Largest face excess of p: <= 0 inside, > 0 outside.
  double max_excess(const Eigen::Vector3d& p) const;
  bool contains(const Eigen::Vector3d& p, double tol = 1e-9) const { return max_excess(p) <= tol; }

  // Dense copies for consumers such as the MPCC parameter packing (allocates; not hot path).
  Eigen::Matrix<double, Eigen::Dynamic, 3> A() const;
  Eigen::VectorXd b() const;
};

// The six faces of an axis-aligned box lo <= p <= hi.
void add_box_faces(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Polytope& out);

}  // namespace loong::corridor

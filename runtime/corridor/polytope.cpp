#include "polytope.hpp"

#include <limits>

namespace loong::corridor {

double Polytope::max_excess(const Eigen::Vector3d& p) const {
  double worst = -std::numeric_limits<double>::infinity();
  for (const Halfspace& h : faces) worst = std::max(worst, h.excess(p));
  return worst;
}

Eigen::Matrix<double, Eigen::Dynamic, 3> Polytope::A() const {
  Eigen::Matrix<double, Eigen::Dynamic, 3> out(size(), 3);
  for (int i = 0; i < size(); ++i) out.row(i) = faces[i].a.transpose();
  return out;
}

Eigen::VectorXd Polytope::b() const {
  Eigen::VectorXd out(size());
  for (int i = 0; i < size(); ++i) out(i) = faces[i].b;
  return out;
}

void add_box_faces(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Polytope& out) {
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    out.add({e, hi(k)});
    out.add({-e, -lo(k)});
  }
}

}  // namespace loong::corridor

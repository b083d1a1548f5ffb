#include "frontend/polytope_slice.hpp"

namespace loong::frontend {

std::vector<Eigen::Vector2d> slice_polytope(const corridor::Polytope& p, double z0,
                                            const Eigen::Vector2d& centre, double half_width) {
  std::vector<Eigen::Vector2d> poly = {centre + Eigen::Vector2d(-half_width, -half_width),
                                       centre + Eigen::Vector2d(half_width, -half_width),
                                       centre + Eigen::Vector2d(half_width, half_width),
                                       centre + Eigen::Vector2d(-half_width, half_width)};
  std::vector<Eigen::Vector2d> next;
  for (const corridor::Halfspace& h : p.faces) {
    // In the plane z = z0 the face is the half-plane n^T q <= c.
    const Eigen::Vector2d n(h.a.x(), h.a.y());
    const double c = h.b - h.a.z() * z0;
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& s = poly[i];
      const Eigen::Vector2d& e = poly[(i + 1) % poly.size()];
      const double ds = n.dot(s) - c, de = n.dot(e) - c;
      if (ds <= 0.0) next.push_back(s);
      if ((ds < 0.0 && de > 0.0) || (ds > 0.0 && de < 0.0))
        next.push_back(s + (e - s) * (ds / (ds - de)));
    }
    poly.swap(next);
    if (poly.size() < 3) return {};
  }
  return poly;
}

}  // namespace loong::frontend

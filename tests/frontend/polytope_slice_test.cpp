#include "frontend/polytope_slice.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace loong::frontend {
namespace {

// Shoelace area of a polygon.
double area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

TEST(PolytopeSlice, OctahedronSliceIsSquareOfAnalyticArea) {
  // |x| + |y| + |z| <= 1: at height z0 the slice is a diamond with area 2 (1 - |z0|)^2.
  corridor::Polytope p;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        p.add({Eigen::Vector3d(sx, sy, sz) / std::sqrt(3.0), 1.0 / std::sqrt(3.0)});
  for (double z0 : {0.0, 0.3, -0.6}) {
    const auto s = slice_polytope(p, z0, Eigen::Vector2d::Zero(), 5.0);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_NEAR(area(s), 2.0 * (1.0 - std::abs(z0)) * (1.0 - std::abs(z0)), 1e-12);
  }
  EXPECT_TRUE(slice_polytope(p, 1.5, Eigen::Vector2d::Zero(), 5.0).empty());
}

}  // namespace
}  // namespace loong::frontend

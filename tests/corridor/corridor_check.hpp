#pragma once
// Independent checks of the corridor guarantee, shared by the corridor test files.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <span>

#include "corridor/polytope.hpp"

namespace loong::corridor::test {

// Rows are unit, both seed end points satisfy every row, and every point has a row with
// a^T o - b >= r (so the ball of radius r around it misses the interior).
inline ::testing::AssertionResult certified(const Polytope& p, const Eigen::Vector3d& s0,
                                            const Eigen::Vector3d& s1,
                                            std::span<const Eigen::Vector3d> points, double r,
                                            double tol = 1e-9) {
  if (p.size() == 0) return ::testing::AssertionFailure() << "no faces";
  for (int i = 0; i < p.size(); ++i) {
    const Halfspace& h = p.faces[i];
    if (std::abs(h.a.norm() - 1.0) > 1e-12)
      return ::testing::AssertionFailure() << "row " << i << " not unit: " << h.a.norm();
    if (h.excess(s0) > tol || h.excess(s1) > tol)
      return ::testing::AssertionFailure()
             << "seed outside row " << i << ": " << h.excess(s0) << ", " << h.excess(s1);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double e = p.max_excess(points[k]);
    if (e < r - tol)
      return ::testing::AssertionFailure() << "point " << k << " (" << points[k].transpose()
                                           << ") only " << e << " outside, radius " << r;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace loong::corridor::test

// Horizontal slice of a 3-D polytope for top-view plots: the polygon {(x, y) : A [x y z0]^T <= b}
// obtained by clipping a bounding square with every face's half-plane (Sutherland-Hodgman).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "corridor/polytope.hpp"

namespace loong::frontend {

// Counter-clockwise vertices of the slice at height z0, clipped to the square |x - cx|, |y - cy|
// <= half_width (a stand-in for faces the slice does not meet). Empty if the slice is empty.
std::vector<Eigen::Vector2d> slice_polytope(const corridor::Polytope& p, double z0,
                                            const Eigen::Vector2d& centre, double half_width);

}  // namespace loong::frontend

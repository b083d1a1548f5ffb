#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace loong::mapping {

// Amanatides-Woo voxel traversal of the segment a -> b on a grid of cubes of edge `resolution`
// (voxel i spans [i*res, (i+1)*res) per axis). Calls visit(Eigen::Vector3i) for every voxel
// whose interior the segment crosses, in order from the voxel of a to the voxel of b, and stops
// early when visit returns false. Returns false iff visit stopped it (or an input is
// non-finite).
//
// Exact, not sampled: the next voxel is always the one behind the nearest boundary crossing.
// When the segment passes (within 1e-9 voxel lengths of) an edge or corner, every voxel around
// that edge/corner is visited, so the result is conservative against rounding: no voxel the
// segment truly enters is skipped. Header-only so the visitor inlines in the hot loop.
template <class Visit>
bool traverseVoxels(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution,
                    Visit&& visit) {
  if (!a.allFinite() || !b.allFinite() || !(resolution > 0.0)) return false;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTie = 1e-9;
  const Eigen::Vector3d pa = a / resolution;
  const Eigen::Vector3d pb = b / resolution;
  const Eigen::Vector3d dir = pb - pa;
  Eigen::Vector3i v, end, step;
  Eigen::Vector3d t_max, t_delta;
  for (int k = 0; k < 3; ++k) {
    v[k] = static_cast<int>(std::floor(pa[k]));
    end[k] = static_cast<int>(std::floor(pb[k]));
    step[k] = end[k] > v[k] ? 1 : (end[k] < v[k] ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = kInf;
      t_delta[k] = kInf;
    } else {
      t_delta[k] = 1.0 / std::abs(dir[k]);
      const double boundary = step[k] > 0 ? v[k] + 1.0 : static_cast<double>(v[k]);
      t_max[k] = (boundary - pa[k]) / dir[k];
    }
  }
  if (!visit(static_cast<const Eigen::Vector3i&>(v))) return false;
  while (v != end) {
    // Axes that still have boundaries to cross before the end voxel.
    double t_min = kInf;
    for (int k = 0; k < 3; ++k) {
      if (v[k] != end[k]) t_min = std::min(t_min, t_max[k]);
    }
    int tied[3];
    int n_tied = 0;
    for (int k = 0; k < 3; ++k) {
      if (v[k] != end[k] && t_max[k] <= t_min + kTie) tied[n_tied++] = k;
    }
    if (n_tied > 1) {
      // Passing an edge/corner: also visit the voxels that share it (all proper subsets of the
      // tied steps), then step all tied axes at once.
      for (int mask = 1; mask < (1 << n_tied) - 1; ++mask) {
        Eigen::Vector3i u = v;
        for (int i = 0; i < n_tied; ++i) {
          if (mask & (1 << i)) u[tied[i]] += step[tied[i]];
        }
        if (!visit(static_cast<const Eigen::Vector3i&>(u))) return false;
      }
    }
    for (int i = 0; i < n_tied; ++i) {
      v[tied[i]] += step[tied[i]];
      t_max[tied[i]] += t_delta[tied[i]];
    }
    if (!visit(static_cast<const Eigen::Vector3i&>(v))) return false;
  }
  return true;
}

}  // namespace loong::mapping

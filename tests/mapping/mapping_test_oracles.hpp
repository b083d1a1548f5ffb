#pragma once

// Independent reference checks for the mapping tests: brute force, no shared code with the
// library beyond the map's public query interface.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "loong/mapping/sliding_voxel_map.hpp"

namespace loong::mapping::testing {

// Does segment a->b intersect the open box (lo + eps, hi - eps)? Slab method on the parameter
// interval [0, 1]; strict inequalities so touching a face, edge or corner does not count.
inline bool segmentHitsOpenBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               Eigen::Vector3d lo, Eigen::Vector3d hi, double eps) {
  lo.array() += eps;
  hi.array() -= eps;
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] <= lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k];
    double tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return t0 < t1;
}

// Distance from point p to the closed box [lo, hi].
inline double distanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

// Does segment a->b meet the closed box [lo - eps, hi + eps]? (slab method, closed)
inline bool segmentMeetsClosedBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  Eigen::Vector3d lo, Eigen::Vector3d hi, double eps) {
  lo.array() -= eps;
  hi.array() += eps;
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k];
    double tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Exact collision oracle: does the segment enter the interior of an inflated voxel or leave the
// window? Checks every voxel of the segment's bounding box.
inline bool segmentCollides(const SlidingVoxelMap& map, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const double res = map.resolution();
  const Eigen::Vector3d wlo = map.windowMinCorner(), whi = map.windowMaxCorner();
  if ((a.array() < wlo.array()).any() || (a.array() > whi.array()).any() ||
      (b.array() < wlo.array()).any() || (b.array() > whi.array()).any()) {
    return true;
  }
  Voxel lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = static_cast<int>(std::floor(std::min(a[k], b[k]) / res)) - 1;
    hi[k] = static_cast<int>(std::floor(std::max(a[k], b[k]) / res)) + 1;
  }
  Voxel v;
  for (v.z() = lo.z(); v.z() <= hi.z(); ++v.z()) {
    for (v.y() = lo.y(); v.y() <= hi.y(); ++v.y()) {
      for (v.x() = lo.x(); v.x() <= hi.x(); ++v.x()) {
        if (!map.inflated(v)) continue;
        const Eigen::Vector3d blo = v.cast<double>() * res;
        const Eigen::Vector3d bhi = blo + Eigen::Vector3d::Constant(res);
        if (segmentHitsOpenBox(a, b, blo, bhi, 1e-9)) return true;
      }
    }
  }
  return false;
}

// Sampling collision oracle: samples every `step` metres; a sample collides when it lies
// strictly inside (by 1e-9 m) an inflated voxel or outside the window.
inline bool segmentCollidesSampled(const SlidingVoxelMap& map, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, double step) {
  const double res = map.resolution();
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
    Voxel v;
    bool on_boundary = false;
    for (int k = 0; k < 3; ++k) {
      const double q = p[k] / res;
      v[k] = static_cast<int>(std::floor(q));
      const double frac = q - v[k];
      if (frac < 1e-8 || frac > 1.0 - 1e-8) on_boundary = true;
    }
    if (!map.inWindow(v) && !on_boundary) return true;
    if (!on_boundary && map.inflated(v)) return true;
  }
  return false;
}

// Random points inside the window of `map`, at least `margin` from its faces.
inline std::vector<Eigen::Vector3d> randomPointsInWindow(const SlidingVoxelMap& map, int count,
                                                         std::mt19937& rng, double margin = 0.0) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(count));
  const Eigen::Vector3d lo = map.windowMinCorner().array() + margin;
  const Eigen::Vector3d hi = map.windowMaxCorner().array() - margin;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * u(rng);
    pts.push_back(p);
  }
  return pts;
}

}  // namespace loong::mapping::testing

#include "scenario/observed_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace loong::scenario {

void ObservedSpace::reset(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw std::invalid_argument("observed space: cell must be finite and > 0");
  if (!lo.allFinite() || !hi.allFinite() || !((hi - lo).array() > 0.0).all())
    throw std::invalid_argument("observed space: box must be finite with hi > lo on every axis");
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    n_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / cell));
    cells *= n_[a];
  }
  if (cells > double(1 << 27))
    throw std::invalid_argument("observed space: more than 2^27 cells (use a larger cell)");
  lo_ = lo;
  cell_ = cell;
  seen_.assign(static_cast<std::size_t>(cells), 0);
  marked_ = 0;
}

bool ObservedSpace::index_of(const Eigen::Vector3d& p, std::size_t& i) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - lo_[a]) / cell_);
    if (!(f >= 0.0) || f >= n_[a]) return false;  // also false for NaN
    c[a] = static_cast<int>(f);
  }
  i = static_cast<std::size_t>(c[0]) +
      static_cast<std::size_t>(n_[0]) *
          (static_cast<std::size_t>(c[1]) + static_cast<std::size_t>(n_[1]) * c[2]);
  return true;
}

void ObservedSpace::add_rays(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> points,
                             int stride, double keep_out) {
  if (seen_.empty() || !origin.allFinite()) return;
  const std::size_t step = static_cast<std::size_t>(std::max(stride, 1));
  for (std::size_t k = 0; k < points.size(); k += step) {
    const Eigen::Vector3d d = points[k] - origin;
    const double len = d.norm() - keep_out;
    if (!(len > 0.0)) continue;
    add_segment(origin, origin + (len / d.norm()) * d);
  }
}

void ObservedSpace::add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (seen_.empty() || !a.allFinite() || !b.allFinite()) return;
  // Grid units: the grid is [0, n) per axis. The segment p(t) = pa + t d, t in [0, 1], is first
  // clipped to the grid box (slab method): most rays leave the flight band's thin grid after a
  // few metres (upwards into the sky, downwards into the ground), and cells outside the grid
  // are never marked anyway.
  const Eigen::Vector3d pa = (a - lo_) / cell_;
  const Eigen::Vector3d d = (b - a) / cell_;
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (!(pa[k] >= 0.0 && pa[k] < n_[k])) return;
      continue;
    }
    double ta = (0.0 - pa[k]) / d[k], tb = (n_[k] - pa[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return;
  // Amanatides-Woo from the cell of p(t0) to the cell of p(t1): the next cell is always the one
  // behind the nearest cell boundary the segment crosses, so every cell whose interior the
  // segment crosses is visited once (at an exact edge or corner crossing the tied axes step
  // together). Cell coordinates are clamped into the grid against the rounding of the clip.
  int v[3], end[3], step[3];
  double t_max[3], t_delta[3];
  std::ptrdiff_t stride[3] = {1, n_[0], std::ptrdiff_t(n_[0]) * n_[1]};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const auto cell_at = [&](double t) {
      return std::clamp(static_cast<int>(std::floor(pa[k] + t * d[k])), 0, n_[k] - 1);
    };
    v[k] = cell_at(t0);
    end[k] = cell_at(t1);
    step[k] = end[k] > v[k] ? 1 : (end[k] < v[k] ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = kInf;
      t_delta[k] = kInf;
    } else {
      t_delta[k] = 1.0 / std::abs(d[k]);
      t_max[k] = ((step[k] > 0 ? v[k] + 1.0 : double(v[k])) - pa[k]) / d[k];
    }
  }
  std::ptrdiff_t i = v[0] + stride[1] * v[1] + stride[2] * v[2];
  std::uint8_t* seen = seen_.data();
  std::size_t marked = 0;
  for (;;) {
    marked += seen[i] == 0;
    seen[i] = 1;
    if (v[0] == end[0] && v[1] == end[1] && v[2] == end[2]) break;
    // Only axes that have boundaries left before the end cell step (rounding cannot overshoot).
    double t_min = kInf;
    for (int k = 0; k < 3; ++k)
      if (v[k] != end[k]) t_min = std::min(t_min, t_max[k]);
    for (int k = 0; k < 3; ++k)
      if (v[k] != end[k] && t_max[k] == t_min) {
        v[k] += step[k];
        i += step[k] * stride[k];
        t_max[k] += t_delta[k];
      }
  }
  marked_ += marked;
}

bool ObservedSpace::observed(const Eigen::Vector3d& p) const {
  std::size_t i;
  return index_of(p, i) && seen_[i] != 0;
}

}  // namespace loong::scenario

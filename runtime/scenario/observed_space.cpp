#include "scenario/observed_space.hpp"

#include <algorithm>
#include <cmath>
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
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  const int steps = static_cast<int>(len / (0.5 * cell_));
  const Eigen::Vector3d du = steps > 0 ? Eigen::Vector3d(d / steps) : Eigen::Vector3d::Zero();
  for (int s = 0; s <= steps; ++s) {
    std::size_t i;
    if (index_of(a + s * du, i) && seen_[i] == 0) {
      seen_[i] = 1;
      ++marked_;
    }
  }
}

bool ObservedSpace::observed(const Eigen::Vector3d& p) const {
  std::size_t i;
  return index_of(p, i) && seen_[i] != 0;
}

}  // namespace loong::scenario

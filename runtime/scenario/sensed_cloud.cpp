#include "scenario/sensed_cloud.hpp"

#include <cmath>
#include <stdexcept>

namespace loong::scenario {

namespace {

// 21 bits per axis (two's complement, offset): +-1e6 voxels, far beyond any map.
constexpr std::int64_t kOffset = 1 << 20;
constexpr std::uint64_t kMask = (1u << 21) - 1u;

std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  return (static_cast<std::uint64_t>(i + kOffset) & kMask) |
         ((static_cast<std::uint64_t>(j + kOffset) & kMask) << 21) |
         ((static_cast<std::uint64_t>(k + kOffset) & kMask) << 42);
}

std::int64_t cell_index(double v, double size) {
  return static_cast<std::int64_t>(std::floor(v / size));
}

}  // namespace

SensedCloud::SensedCloud(double voxel, double cell) : voxel_(voxel), cell_(cell) {
  if (!(voxel > 0.0) || !(cell >= voxel) || !std::isfinite(cell))
    throw std::invalid_argument("SensedCloud: need 0 < voxel <= cell (finite)");
}

std::uint64_t SensedCloud::key(const Eigen::Vector3d& p, double size) {
  return pack(cell_index(p.x(), size), cell_index(p.y(), size), cell_index(p.z(), size));
}

std::size_t SensedCloud::insert(std::span<const Eigen::Vector3d> points) {
  std::size_t added = 0;
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) continue;
    if (!voxels_.insert(key(p, voxel_)).second) continue;
    cells_[key(p, cell_)].push_back(static_cast<std::uint32_t>(points_.size()));
    points_.push_back(p);
    ++added;
  }
  return added;
}

void SensedCloud::clear() {
  voxels_.clear();
  cells_.clear();
  points_.clear();
}

void SensedCloud::query_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            std::vector<Eigen::Vector3d>& out) const {
  out.clear();
  if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any()) return;
  const std::int64_t i0 = cell_index(lo.x(), cell_), i1 = cell_index(hi.x(), cell_);
  const std::int64_t j0 = cell_index(lo.y(), cell_), j1 = cell_index(hi.y(), cell_);
  const std::int64_t k0 = cell_index(lo.z(), cell_), k1 = cell_index(hi.z(), cell_);
  const auto take = [&](const std::vector<std::uint32_t>& cell) {
    for (const std::uint32_t idx : cell) {
      const Eigen::Vector3d& p = points_[idx];
      if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) out.push_back(p);
    }
  };
  // A box larger than the stored area: walk the stored cells instead of the empty ones.
  const double box_cells = double(i1 - i0 + 1) * double(j1 - j0 + 1) * double(k1 - k0 + 1);
  if (box_cells > double(cells_.size())) {
    for (const auto& [cell_key, cell] : cells_) take(cell);
    return;
  }
  for (std::int64_t k = k0; k <= k1; ++k)
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        const auto it = cells_.find(pack(i, j, k));
        if (it != cells_.end()) take(it->second);
      }
}

}  // namespace loong::scenario

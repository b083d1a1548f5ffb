#include "sim/point_cloud_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <sstream>
#include <stdexcept>

namespace loong::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// nanoflann's dataset interface over the voxel centres.
struct CentreCloud {
  const std::vector<Eigen::Vector3d>* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return (*pts)[i][static_cast<int>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentreCloud>,
                                                 CentreCloud, 3, std::uint32_t>;

// Exact chessboard (L-infinity) distance transform in place: 0 marks occupied cells, every
// other cell must start at 255. Two raster passes with the half-neighbourhoods of the
// 26-neighbourhood and unit weights (Rosenfeld & Pfaltz); values saturate at 255.
template <class Index>
void chessboard_transform(std::vector<std::uint8_t>& g, const long n[3], Index index) {
  auto pass = [&](long dir) {
    for (long kk = 0; kk < n[2]; ++kk) {
      const long k = dir > 0 ? kk : n[2] - 1 - kk;
      for (long jj = 0; jj < n[1]; ++jj) {
        const long j = dir > 0 ? jj : n[1] - 1 - jj;
        for (long ii = 0; ii < n[0]; ++ii) {
          const long i = dir > 0 ? ii : n[0] - 1 - ii;
          std::uint8_t& c = g[index(i, j, k)];
          if (c == 0) continue;
          int best = c;
          // Neighbours already visited in this pass: previous slice (9), previous row of
          // this slice (3), previous cell of this row (1).
          for (long dk = -1; dk <= 0; ++dk)
            for (long dj = -1; dj <= 1; ++dj)
              for (long di = -1; di <= 1; ++di) {
                if (dk == 0 && (dj > 0 || (dj == 0 && di >= 0))) continue;
                const long a = i + dir * di, b = j + dir * dj, cz = k + dir * dk;
                if (a < 0 || b < 0 || cz < 0 || a >= n[0] || b >= n[1] || cz >= n[2]) continue;
                best = std::min(best, g[index(a, b, cz)] + 1);
              }
          c = static_cast<std::uint8_t>(std::min(best, 255));
        }
      }
    }
  };
  pass(+1);
  pass(-1);
}

}  // namespace

struct PointCloudWorld::KdTree {
  CentreCloud cloud;
  Tree tree;
  explicit KdTree(const std::vector<Eigen::Vector3d>* pts)
      : cloud{pts}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

PointCloudWorld::PointCloudWorld(const std::vector<Eigen::Vector3d>& points, double resolution)
    : res_(resolution) {
  if (!std::isfinite(resolution) || !(resolution > 0.0))
    throw std::invalid_argument("PointCloudWorld: resolution must be finite and > 0");
  if (points.empty()) return;
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (std::size_t n = 0; n < points.size(); ++n) {
    if (!points[n].allFinite())
      throw std::invalid_argument("PointCloudWorld: point " + std::to_string(n) + " is not finite");
    lo = lo.cwiseMin(points[n]);
    hi = hi.cwiseMax(points[n]);
  }
  std::array<double, 3> cells{};
  for (int k = 0; k < 3; ++k) {
    origin_[k] = std::floor(lo[k] / res_) * res_;
    cells[k] = std::floor((hi[k] - origin_[k]) / res_) + 1.0;
  }
  if (cells[0] * cells[1] * cells[2] > 2147483648.0)
    throw std::invalid_argument(
        "PointCloudWorld: the cloud spans more than 2^31 voxels at resolution " +
        std::to_string(res_) + " m; use a coarser resolution");
  nx_ = static_cast<std::size_t>(cells[0]);
  ny_ = static_cast<std::size_t>(cells[1]);
  nz_ = static_cast<std::size_t>(cells[2]);
  bricks_x_ = (nx_ + 7) / 8;
  bricks_y_ = (ny_ + 7) / 8;
  bricks_z_ = (nz_ + 7) / 8;
  cheb_.assign(bricks_x_ * bricks_y_ * bricks_z_ * 512, 255);
  const std::size_t n[3] = {nx_, ny_, nz_};
  for (const auto& p : points) {
    std::size_t v[3];
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor((p[k] - origin_[k]) / res_);
      v[k] = static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(n[k] - 1)));
    }
    std::uint8_t& cell = cheb_[index(v[0], v[1], v[2])];
    if (cell == 0) continue;
    cell = 0;
    const Eigen::Vector3d c =
        origin_ + (Eigen::Vector3d(static_cast<double>(v[0]), static_cast<double>(v[1]),
                                   static_cast<double>(v[2])) +
                   Eigen::Vector3d::Constant(0.5)) *
                      res_;
    centres_.push_back(c);
    bounds_.extend(c - Eigen::Vector3d::Constant(0.5 * res_));
    bounds_.extend(c + Eigen::Vector3d::Constant(0.5 * res_));
  }
  tree_ = std::make_unique<KdTree>(&centres_);
  compute_chessboard_distance();
}

void PointCloudWorld::compute_chessboard_distance() {
  const long n[3] = {long(nx_), long(ny_), long(nz_)};
  chessboard_transform(cheb_, n, [this](long i, long j, long k) {
    return index(std::size_t(i), std::size_t(j), std::size_t(k));
  });
  // Coarse level: a coarse cell is "occupied" if any of its voxels is.
  for (int k = 0; k < 3; ++k) coarse_n_[k] = (n[k] + kCoarse - 1) / kCoarse;
  coarse_.assign(std::size_t(coarse_n_[0] * coarse_n_[1] * coarse_n_[2]), 255);
  for (const auto& c : centres_) {
    long v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = std::clamp(static_cast<long>(std::floor((c[k] - origin_[k]) / res_)), 0L, n[k] - 1) /
             kCoarse;
    coarse_[coarse_index(v[0], v[1], v[2])] = 0;
  }
  chessboard_transform(coarse_, coarse_n_,
                       [this](long i, long j, long k) { return coarse_index(i, j, k); });
}

PointCloudWorld::~PointCloudWorld() = default;

std::string PointCloudWorld::describe() const {
  std::ostringstream s;
  s << "point cloud: " << centres_.size() << " occupied voxels of " << res_ << " m";
  if (!bounds_.isEmpty()) {
    s << ", x " << bounds_.min().x() << ".." << bounds_.max().x() << ", y " << bounds_.min().y()
      << ".." << bounds_.max().y() << ", z " << bounds_.min().z() << ".." << bounds_.max().z();
  }
  return s.str();
}

std::optional<double> PointCloudWorld::raycast_unchecked(const Eigen::Vector3d& o,
                                                         const Eigen::Vector3d& d,
                                                         double max_range) const {
  if (centres_.empty()) return std::nullopt;
  // Clip to the fine grid's box with the slab method.
  const Eigen::Vector3d gmax =
      origin_ + Eigen::Vector3d(double(nx_), double(ny_), double(nz_)) * res_;
  double t0 = 0.0, t1 = max_range;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < origin_[k] || o[k] > gmax[k]) return std::nullopt;
      continue;
    }
    double ta = (origin_[k] - o[k]) / d[k], tb = (gmax[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return std::nullopt;

  // Walk: jump through provably free space, DDA-step next to obstacles.
  const double max_component = d.cwiseAbs().maxCoeff();
  const long n[3] = {long(nx_), long(ny_), long(nz_)};
  long idx[3];
  const double inv_res = 1.0 / res_;
  auto locate = [&](double t) {
    for (int k = 0; k < 3; ++k) {
      // Inline floor: std::floor is a libm call without SSE4.1 and sat on the hot path.
      const double v = (o[k] + t * d[k] - origin_[k]) * inv_res;
      const long i = static_cast<long>(v);
      idx[k] = i - (v < static_cast<double>(i) ? 1 : 0);
    }
  };
  auto inside = [&] {
    return idx[0] >= 0 && idx[1] >= 0 && idx[2] >= 0 && idx[0] < n[0] && idx[1] < n[1] &&
           idx[2] < n[2];
  };
  double t = t0;
  locate(t);
  // The grid entry point can round to just outside the box.
  for (int k = 0; k < 3; ++k) idx[k] = std::clamp(idx[k], 0L, n[k] - 1);
  double hit = kInf;
  while (true) {
    // Coarse level first: it stays in cache, and cc >= 2 proves this voxel free, so the large
    // fine grid is only read near obstacles (its loads dominated the cost before).
    const std::uint8_t cc =
        coarse_[coarse_index(idx[0] / kCoarse, idx[1] / kCoarse, idx[2] / kCoarse)];
    if (cc >= 2) {
      t += (cc - 1) * kCoarse * res_ * (1.0 - 1e-9) / max_component;
      if (t > t1) break;
      locate(t);
      if (!inside()) break;
      continue;
    }
    const std::uint8_t c =
        cheb_[index(std::size_t(idx[0]), std::size_t(idx[1]), std::size_t(idx[2]))];
    if (c == 0) {
      hit = t;
      break;
    }
    if (c >= 2) {
      // Slightly short of the free box's face so rounding never lands past it.
      t += (c - 1) * res_ * (1.0 - 1e-9) / max_component;
      if (t > t1) break;
      locate(t);
      if (!inside()) break;
      continue;
    }
    // Next to an obstacle: one exact DDA step to the neighbouring voxel.
    int axis = -1;
    double t_next = kInf;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0.0) continue;
      const double plane = origin_[k] + static_cast<double>(idx[k] + (d[k] > 0 ? 1 : 0)) * res_;
      const double tk = (plane - o[k]) / d[k];
      if (tk < t_next) t_next = tk, axis = k;
    }
    t = std::max(t, t_next);
    if (t > t1) break;
    idx[axis] += d[axis] > 0 ? 1 : -1;
    if (idx[axis] < 0 || idx[axis] >= n[axis]) break;
  }
  if (hit <= max_range) return hit;
  return std::nullopt;
}

double PointCloudWorld::distance_unchecked(const Eigen::Vector3d& p) const {
  if (centres_.empty()) return kInf;
  const double half = 0.5 * res_;
  auto cube_distance = [&](const Eigen::Vector3d& c) {
    return ((p - c).cwiseAbs() - Eigen::Vector3d::Constant(half)).cwiseMax(0.0).norm();
  };
  const double q[3] = {p.x(), p.y(), p.z()};
  std::uint32_t nearest = 0;
  double d2 = 0.0;
  tree_->tree.knnSearch(q, 1, &nearest, &d2);
  double best = cube_distance(centres_[nearest]);
  // A cube whose distance beats `best` has its centre within best + half diagonal of p.
  const double r = best + std::sqrt(3.0) * half;
  std::vector<std::pair<std::uint32_t, double>> matches;
  tree_->tree.radiusSearch(q, r * r * (1.0 + 1e-12), matches,
                           nanoflann::SearchParams(32, 0.f, false));
  for (const auto& m : matches) best = std::min(best, cube_distance(centres_[m.first]));
  return best;
}

}  // namespace loong::sim

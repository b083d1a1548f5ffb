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
constexpr int kBlock = 8;  // voxels per coarse block side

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

// One walk of a uniform grid along a ray between parameters t0 and t1 (Amanatides & Woo).
// visit(idx, t_enter, t_exit) returns true to stop; walk returns whether a visit stopped it.
struct GridRange {
  Eigen::Vector3d origin;
  double cell;
  std::array<long, 3> lo, hi;  // inclusive cell index range to walk in
};

template <class Visit>
bool walk(const GridRange& g, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
          double t1, Visit&& visit) {
  std::array<long, 3> idx, step;
  std::array<double, 3> tmax, tdelta;
  for (int k = 0; k < 3; ++k) {
    const double s = o[k] + t0 * d[k];
    idx[k] =
        std::clamp(static_cast<long>(std::floor((s - g.origin[k]) / g.cell)), g.lo[k], g.hi[k]);
    if (d[k] > 0.0) {
      step[k] = 1;
      tmax[k] = (g.origin[k] + static_cast<double>(idx[k] + 1) * g.cell - o[k]) / d[k];
      tdelta[k] = g.cell / d[k];
    } else if (d[k] < 0.0) {
      step[k] = -1;
      tmax[k] = (g.origin[k] + static_cast<double>(idx[k]) * g.cell - o[k]) / d[k];
      tdelta[k] = -g.cell / d[k];
    } else {
      step[k] = 0;
      tmax[k] = kInf;
      tdelta[k] = kInf;
    }
  }
  double t = t0;
  while (true) {
    const int axis = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
    const double t_exit = std::min(tmax[axis], t1);
    if (visit(idx, t, t_exit)) return true;
    if (tmax[axis] >= t1) return false;
    idx[axis] += step[axis];
    if (idx[axis] < g.lo[axis] || idx[axis] > g.hi[axis]) return false;
    t = std::max(t, tmax[axis]);
    tmax[axis] += tdelta[axis];
  }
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
  fine_.assign(nx_ * ny_ * nz_, 0);
  bx_ = (nx_ + kBlock - 1) / kBlock;
  by_ = (ny_ + kBlock - 1) / kBlock;
  bz_ = (nz_ + kBlock - 1) / kBlock;
  coarse_.assign(bx_ * by_ * bz_, 0);
  const std::size_t n[3] = {nx_, ny_, nz_};
  for (const auto& p : points) {
    std::size_t v[3];
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor((p[k] - origin_[k]) / res_);
      v[k] = static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(n[k] - 1)));
    }
    std::uint8_t& cell = fine_[(v[2] * ny_ + v[1]) * nx_ + v[0]];
    if (cell) continue;
    cell = 1;
    coarse_[((v[2] / kBlock) * by_ + v[1] / kBlock) * bx_ + v[0] / kBlock] = 1;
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

  const GridRange coarse{
      origin_, kBlock * res_, {0, 0, 0}, {long(bx_) - 1, long(by_) - 1, long(bz_) - 1}};
  double hit = kInf;
  walk(coarse, o, d, t0, t1, [&](const std::array<long, 3>& b, double te, double tx) {
    if (!coarse_[(std::size_t(b[2]) * by_ + std::size_t(b[1])) * bx_ + std::size_t(b[0])])
      return false;
    GridRange fine{origin_, res_, {}, {}};
    const std::size_t n[3] = {nx_, ny_, nz_};
    for (int k = 0; k < 3; ++k) {
      fine.lo[k] = b[k] * kBlock;
      fine.hi[k] = std::min<long>(fine.lo[k] + kBlock - 1, long(n[k]) - 1);
    }
    return walk(fine, o, d, te, tx, [&](const std::array<long, 3>& v, double ve, double) {
      if (!occupied(int(v[0]), int(v[1]), int(v[2]))) return false;
      hit = ve;
      return true;
    });
  });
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

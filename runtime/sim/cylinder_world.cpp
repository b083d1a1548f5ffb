#include "sim/cylinder_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace loong::sim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CylinderWorld::CylinderWorld(std::vector<Cylinder> cylinders, bool ground_plane, std::string name)
    : cylinders_(std::move(cylinders)), ground_(ground_plane), name_(std::move(name)) {
  double max_radius = 0.0;
  for (std::size_t k = 0; k < cylinders_.size(); ++k) {
    const Cylinder& c = cylinders_[k];
    if (!c.center.allFinite() || !std::isfinite(c.radius) || !(c.radius > 0.0) ||
        !std::isfinite(c.z_min) || !std::isfinite(c.z_max) || c.z_max < c.z_min)
      throw std::invalid_argument("CylinderWorld: cylinder " + std::to_string(k) +
                                  " has a bad centre, radius (must be > 0) or z range");
    bounds_.extend(Eigen::Vector3d(c.center.x() - c.radius, c.center.y() - c.radius, c.z_min));
    bounds_.extend(Eigen::Vector3d(c.center.x() + c.radius, c.center.y() + c.radius, c.z_max));
    max_radius = std::max(max_radius, c.radius);
  }
  if (cylinders_.empty()) return;
  // About one cylinder per cell (and at least one diameter): short per-cell lists, and a cell
  // step costs less than an intersection test, so smaller cells pay until they are mostly empty.
  const Eigen::Vector2d lo = bounds_.min().head<2>(), hi = bounds_.max().head<2>();
  const double area = std::max((hi - lo).prod(), 1e-6);
  cell_ = std::max({2.0 * max_radius, std::sqrt(area / double(cylinders_.size())), 0.25});
  grid_min_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)));
  cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  for (std::size_t k = 0; k < cylinders_.size(); ++k) {
    const Cylinder& c = cylinders_[k];
    auto idx = [&](double v, double v0, int n) {
      return std::clamp(static_cast<int>(std::floor((v - v0) / cell_)), 0, n - 1);
    };
    const int i0 = idx(c.center.x() - c.radius, lo.x(), nx_),
              i1 = idx(c.center.x() + c.radius, lo.x(), nx_);
    const int j0 = idx(c.center.y() - c.radius, lo.y(), ny_),
              j1 = idx(c.center.y() + c.radius, lo.y(), ny_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
               static_cast<std::size_t>(i)]
            .push_back(static_cast<std::uint32_t>(k));
  }
}

std::string CylinderWorld::describe() const {
  std::ostringstream s;
  s << name_ << ": " << cylinders_.size() << " cylinders";
  if (!bounds_.isEmpty()) {
    const Eigen::Vector3d e = bounds_.sizes();
    s << ", " << e.x() << " x " << e.y() << " x " << e.z() << " m";
  }
  if (ground_) s << ", ground plane";
  return s.str();
}

std::optional<double> CylinderWorld::raycast_unchecked(const Eigen::Vector3d& o,
                                                       const Eigen::Vector3d& d,
                                                       double max_range) const {
  double best = kInf;
  if (ground_) {
    if (o.z() <= 0.0) return 0.0;  // at or below the ground: inside the obstacle
    if (d.z() < 0.0) best = -o.z() / d.z();
  }
  if (!cells_.empty()) {
    // Clip the ray's x, y projection to the grid rectangle (slab method on the 3-D parameter t).
    double t0 = 0.0, t1 = std::min(max_range, best);
    const double top = bounds_.max().z(), bottom = bounds_.min().z();
    // Above every tree and rising (or below and falling): nothing to hit.
    if (!((o.z() > top && d.z() >= 0.0) || (o.z() < bottom && d.z() <= 0.0))) {
      const double gmin[2] = {grid_min_.x(), grid_min_.y()};
      const double gmax[2] = {grid_min_.x() + nx_ * cell_, grid_min_.y() + ny_ * cell_};
      bool miss = false;
      for (int k = 0; k < 2 && !miss; ++k) {
        if (d[k] == 0.0) {
          miss = o[k] < gmin[k] || o[k] > gmax[k];
        } else {
          double ta = (gmin[k] - o[k]) / d[k], tb = (gmax[k] - o[k]) / d[k];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
      }
      if (!miss && t0 <= t1) {
        // 2-D DDA (Amanatides & Woo) over the cells between t0 and t1.
        const double sx = o.x() + t0 * d.x(), sy = o.y() + t0 * d.y();
        int i = std::clamp(static_cast<int>(std::floor((sx - gmin[0]) / cell_)), 0, nx_ - 1);
        int j = std::clamp(static_cast<int>(std::floor((sy - gmin[1]) / cell_)), 0, ny_ - 1);
        const int si = d.x() > 0 ? 1 : -1, sj = d.y() > 0 ? 1 : -1;
        auto next_t = [&](int c, double g0, double oc, double dc, int s) {
          if (dc == 0.0) return kInf;
          const double boundary = g0 + (s > 0 ? c + 1 : c) * cell_;
          return (boundary - oc) / dc;
        };
        double tx = next_t(i, gmin[0], o.x(), d.x(), si);
        double ty = next_t(j, gmin[1], o.y(), d.y(), sj);
        const double dtx = d.x() == 0.0 ? kInf : cell_ / std::abs(d.x());
        const double dty = d.y() == 0.0 ? kInf : cell_ / std::abs(d.y());
        while (true) {
          for (std::uint32_t k : cell(i, j)) {
            const auto t = intersect_ray(cylinders_[k], o, d);
            if (t && *t < best) best = *t;
          }
          const double t_cell_exit = std::min(tx, ty);
          // A hit inside this cell cannot be beaten by a cylinder met in a later cell.
          if (best <= t_cell_exit || t_cell_exit > t1) break;
          if (tx < ty) {
            i += si;
            tx += dtx;
            if (i < 0 || i >= nx_) break;
          } else {
            j += sj;
            ty += dty;
            if (j < 0 || j >= ny_) break;
          }
        }
      }
    }
  }
  if (best <= max_range) return best;
  return std::nullopt;
}

double CylinderWorld::distance_unchecked(const Eigen::Vector3d& p) const {
  double best = ground_ ? std::max(p.z(), 0.0) : kInf;
  if (cells_.empty()) return best;
  // Search square rings of cells around p's cell; any cylinder listed in ring k is at least
  // (k - 1) cells away horizontally, so stop once that lower bound exceeds the best distance.
  const int ci = static_cast<int>(std::floor((p.x() - grid_min_.x()) / cell_));
  const int cj = static_cast<int>(std::floor((p.y() - grid_min_.y()) / cell_));
  const int dist_i = ci < 0 ? -ci : (ci >= nx_ ? ci - nx_ + 1 : 0);
  const int dist_j = cj < 0 ? -cj : (cj >= ny_ ? cj - ny_ + 1 : 0);
  const int k_first = std::max(dist_i, dist_j);
  const int k_last = k_first + std::max(nx_, ny_);
  for (int k = k_first; k <= k_last; ++k) {
    if (k >= 1 && (k - 1) * cell_ > best) break;
    const int ilo = std::max(ci - k, 0), ihi = std::min(ci + k, nx_ - 1);
    const int jlo = std::max(cj - k, 0), jhi = std::min(cj + k, ny_ - 1);
    for (int j = jlo; j <= jhi; ++j) {
      const bool edge_row = j == cj - k || j == cj + k;
      for (int i = ilo; i <= ihi; ++i) {
        if (!edge_row && i != ci - k && i != ci + k) continue;  // interior: done in earlier rings
        for (std::uint32_t idx : cell(i, j)) best = std::min(best, distance_to(cylinders_[idx], p));
      }
    }
  }
  return best;
}

}  // namespace loong::sim

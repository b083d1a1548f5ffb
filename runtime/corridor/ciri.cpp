#include "corridor/ciri.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace loong::corridor {

namespace {
// A point is separated by a face once its excess reaches r within this (rounding of b = a^T o - r).
constexpr double kSeparationTol = 1e-12;

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

// Thin ellipsoid around the seed: semi-axis half-length + eps along it, eps across.
void seed_ellipsoid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eps,
                    Eigen::Matrix3d& L, Eigen::Vector3d& d) {
  d = 0.5 * (a + b);
  const Eigen::Vector3d ab = b - a;
  const double len = ab.norm();
  Eigen::Matrix3d Q = eps * eps * Eigen::Matrix3d::Identity();
  if (len > 0.0) {
    const Eigen::Vector3d u = ab / len;
    const double along = 0.5 * len + eps;
    Q += (along * along - eps * eps) * u * u.transpose();
  }
  L = Q.llt().matrixL();
}
}  // namespace

const char* to_string(CorridorStatus s) {
  switch (s) {
    case CorridorStatus::kOk:
      return "ok";
    case CorridorStatus::kNoObstacles:
      return "no_obstacles";
    case CorridorStatus::kSeedInObstacle:
      return "seed_in_obstacle";
    case CorridorStatus::kSeedOutsideBounds:
      return "seed_outside_bounds";
    case CorridorStatus::kNotCertified:
      return "not_certified";
    case CorridorStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

void CorridorBuilder::separate_points(std::span<const Eigen::Vector3d> points,
                                      const Eigen::Matrix3d& L, const Eigen::Vector3d& d) {
  poly_.clear();
  add_box_faces(lo_, hi_, poly_);
  const Eigen::Matrix3d Linv =
      L.triangularView<Eigen::Lower>().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d Linv_t = Linv.transpose();

  active_.clear();
  dist2_.clear();
  for (int k : relevant_) {
    active_.push_back(k);
    dist2_.push_back((Linv * (points[k] - d)).squaredNorm());
  }

  const auto remove_at = [&](std::size_t i) {
    active_[i] = active_.back();
    active_.pop_back();
    dist2_[i] = dist2_.back();
    dist2_.pop_back();
  };

  while (!active_.empty()) {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < active_.size(); ++i)
      if (dist2_[i] < dist2_[nearest]) nearest = i;
    const Eigen::Vector3d o = points[active_[nearest]];

    // Tangent plane of the scaled ellipsoid through o: normal = gradient of |L^{-1}(x - d)|^2.
    Halfspace h;
    bool keeps_seed = false;
    const Eigen::Vector3d n = Linv_t * (Linv * (o - d));
    const double nn = n.norm();
    if (nn > 1e-12) {
      h.a = n / nn;
      h.b = h.a.dot(o) - r_;
      keeps_seed = h.a.dot(s0_) <= h.b && h.a.dot(s1_) <= h.b;
    }
    if (!keeps_seed) {
      // Plane normal to o - q (q the nearest seed point): the seed lies on the far side of the
      // plane through q, so shifting by |o - q| - r >= 0 keeps it inside.
      const Eigen::Vector3d w = o - closest_on_segment(s0_, s1_, o);
      h.a = w / w.norm();
      h.b = h.a.dot(o) - r_;
    }
    const int face = poly_.size();
    poly_.add(h);
    owner_[active_[nearest]] = face;
    remove_at(nearest);
    for (std::size_t i = active_.size(); i-- > 0;) {
      if (h.excess(points[active_[i]]) >= r_ - kSeparationTol) {
        owner_[active_[i]] = face;
        remove_at(i);
      }
    }
  }
}

CorridorStatus CorridorBuilder::build(const Eigen::Vector3d& seed_a, const Eigen::Vector3d& seed_b,
                                      std::span<const Eigen::Vector3d> points,
                                      const Eigen::Vector3d& box_lo,
                                      const Eigen::Vector3d& box_hi,
                                      const CorridorOptions& options, Corridor& out) {
  out.full.clear();
  out.mpcc.clear();
  out.rounds = 0;
  out.ellipsoid = Ellipsoid{};
  const auto fail = [&](CorridorStatus s) {
    out.full.clear();
    out.mpcc.clear();
    out.status = s;
    return s;
  };

  const double r = options.robot_radius;
  if (!seed_a.allFinite() || !seed_b.allFinite() || !box_lo.allFinite() || !box_hi.allFinite() ||
      !std::isfinite(r) || r < 0.0 || !(box_lo.array() < box_hi.array()).all() ||
      options.max_faces < 1 || options.max_rounds < 1 || !(options.seed_radius > 0.0) ||
      !std::isfinite(options.seed_radius) || !std::isfinite(options.min_volume_gain))
    return fail(CorridorStatus::kInvalidInput);
  for (const Eigen::Vector3d* s : {&seed_a, &seed_b})
    if ((s->array() < box_lo.array()).any() || (s->array() > box_hi.array()).any())
      return fail(CorridorStatus::kSeedOutsideBounds);

  s0_ = seed_a;
  s1_ = seed_b;
  lo_ = box_lo;
  hi_ = box_hi;
  r_ = r;

  // Points whose ball is already outside a box face need no plane of their own; the order of the
  // box excesses matches add_box_faces (+x, -x, +y, -y, +z, -z).
  const int n = static_cast<int>(points.size());
  owner_.assign(n, -1);
  relevant_.clear();
  bool bad_point = false, seed_hit = false;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& p = points[k];
    if (!p.allFinite()) {
      bad_point = true;
      break;
    }
    const double dist = (p - closest_on_segment(s0_, s1_, p)).norm();
    if (dist < r || dist == 0.0) seed_hit = true;
    int box_face = 0;
    double box_excess = -1e300;
    for (int a = 0; a < 3; ++a) {
      const double e_hi = p(a) - hi_(a), e_lo = lo_(a) - p(a);
      if (e_hi > box_excess) box_excess = e_hi, box_face = 2 * a;
      if (e_lo > box_excess) box_excess = e_lo, box_face = 2 * a + 1;
    }
    if (box_excess >= r) {
      owner_[k] = box_face;
    } else {
      relevant_.push_back(k);
    }
  }
  if (bad_point) return fail(CorridorStatus::kInvalidInput);
  if (seed_hit) return fail(CorridorStatus::kSeedInObstacle);

  Eigen::Matrix3d L;
  Eigen::Vector3d d;
  seed_ellipsoid(s0_, s1_, options.seed_radius, L, d);
  double best_volume = 0.0;
  for (int round = 0; round < options.max_rounds; ++round) {
    separate_points(points, L, d);
    const MvieResult e = mvie_.solve(poly_, options.mvie);
    const bool have_ellipsoid = e.status == MvieStatus::kOk || e.status == MvieStatus::kMaxIterations;
    if (round > 0 && (!have_ellipsoid || e.ellipsoid.volume() <= best_volume)) break;
    // Every round's polytope is certified; keep the one with the largest inscribed ellipsoid.
    out.full.faces = poly_.faces;
    best_owner_ = owner_;
    out.rounds = round + 1;
    if (!have_ellipsoid) break;  // flat polytope (seed touching obstacles): no further inflation
    const double volume = e.ellipsoid.volume();
    const double gain = round == 0 ? 1e300 : (volume - best_volume) / best_volume;
    best_volume = volume;
    out.ellipsoid = e.ellipsoid;
    L = e.ellipsoid.L;
    d = e.ellipsoid.d;
    if (gain < options.min_volume_gain) break;
  }

  FaceSelectionInput sel;
  sel.full = &out.full;
  sel.owner = best_owner_;
  sel.points = points;
  sel.seed_a = s0_;
  sel.seed_b = s1_;
  sel.robot_radius = r;
  sel.max_faces = options.max_faces;
  if (!selector_.select(sel, out.mpcc)) {
    out.status = CorridorStatus::kNotCertified;
    return out.status;
  }
  out.status = relevant_.empty() ? CorridorStatus::kNoObstacles : CorridorStatus::kOk;
  return out.status;
}

}  // namespace loong::corridor

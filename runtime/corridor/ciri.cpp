#include "corridor/ciri.hpp"

#include "corridor/segment_clearance.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace loong::corridor {

namespace {
// A point is separated by a face once its excess reaches r within this (rounding of b = a^T o - r).
constexpr double kSeparationTol = 1e-12;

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
  const Eigen::Matrix3d Linv = L.triangularView<Eigen::Lower>().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d Linv_t = Linv.transpose();

  // Structure of arrays so the per-point passes vectorise; the active set is compacted in place
  // after every new face, and the same pass finds the next nearest point.
  const std::size_t n = relevant_.size();
  px_.resize(n);
  py_.resize(n);
  pz_.resize(n);
  dist2_.resize(n);
  active_.resize(n);
  const double l00 = Linv(0, 0), l10 = Linv(1, 0), l11 = Linv(1, 1), l20 = Linv(2, 0),
               l21 = Linv(2, 1), l22 = Linv(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points[relevant_[i]];
    px_[i] = p.x();
    py_[i] = p.y();
    pz_[i] = p.z();
    active_[i] = relevant_[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = px_[i] - d.x(), dy = py_[i] - d.y(), dz = pz_[i] - d.z();
    const double y0 = l00 * dx, y1 = l10 * dx + l11 * dy, y2 = l20 * dx + l21 * dy + l22 * dz;
    dist2_[i] = y0 * y0 + y1 * y1 + y2 * y2;
  }
  std::size_t count = n;
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < count; ++i)
    if (dist2_[i] < dist2_[nearest]) nearest = i;

  while (count > 0) {
    const Eigen::Vector3d o(px_[nearest], py_[nearest], pz_[nearest]);

    // Tangent plane of the scaled ellipsoid through o: normal = gradient of |L^{-1}(x - d)|^2.
    Halfspace h;
    bool keeps_seed = false;
    const Eigen::Vector3d g = Linv_t * (Linv * (o - d));
    const double gn = g.norm();
    if (gn > 1e-12) {
      h.a = g / gn;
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

    // Points with a^T p >= b + r (minus rounding) are separated: record and drop them. o itself
    // is dropped explicitly in case rounding leaves it a hair short.
    const double ax = h.a.x(), ay = h.a.y(), az = h.a.z();
    const double threshold = h.b + r_ - kSeparationTol;
    std::size_t w = 0;
    std::size_t next = 0;
    double next_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) {
      if (i == nearest || ax * px_[i] + ay * py_[i] + az * pz_[i] >= threshold) {
        owner_[active_[i]] = face;
        continue;
      }
      px_[w] = px_[i];
      py_[w] = py_[i];
      pz_[w] = pz_[i];
      dist2_[w] = dist2_[i];
      active_[w] = active_[i];
      if (dist2_[w] < next_d2) {
        next_d2 = dist2_[w];
        next = w;
      }
      ++w;
    }
    count = w;
    nearest = next;
  }
}

CorridorStatus CorridorBuilder::build(const Eigen::Vector3d& seed_a, const Eigen::Vector3d& seed_b,
                                      std::span<const Eigen::Vector3d> points,
                                      const Eigen::Vector3d& box_lo, const Eigen::Vector3d& box_hi,
                                      const CorridorOptions& options, Corridor& out) {
  out.full.clear();
  out.mpcc.clear();
  out.rounds = 0;
  out.mvie_newton_steps = 0;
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
  const Eigen::Vector3d seed_dir = s1_ - s0_;
  const double seed_len2 = seed_dir.squaredNorm();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& p = points[k];
    if (!p.allFinite()) {
      bad_point = true;
      break;
    }
    // Squared distance to the seed segment, inlined: this pass touches every input point.
    const Eigen::Vector3d rel = p - s0_;
    const double t = seed_len2 > 0.0 ? std::clamp(rel.dot(seed_dir) / seed_len2, 0.0, 1.0) : 0.0;
    const double dist2 = (rel - t * seed_dir).squaredNorm();
    if (dist2 < r * r || dist2 == 0.0) seed_hit = true;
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
    // The ellipsoid the planes were built around starts the MVIE (shrunk to fit): from round 1 on
    // it is the previous optimum, whose polytope differs in the planes of a few points; in round 0
    // the thin seed ellipsoid. Either saves the Chebyshev LP.
    Ellipsoid start;
    start.L = L;
    start.d = d;
    const MvieResult e = mvie_.solve(poly_, options.mvie, &start);
    out.mvie_newton_steps += e.newton_steps;
    const bool have_ellipsoid =
        e.status == MvieStatus::kOk || e.status == MvieStatus::kMaxIterations;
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

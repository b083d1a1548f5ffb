#include "corridor/face_selection.hpp"

#include <algorithm>
#include <numeric>

namespace loong::corridor {

namespace {
// A face is redundant if the others keep a_i^T x within this of b_i.
constexpr double kRedundancyTol = 1e-9;
// Certificate margin used when re-checking: excess >= r - kCertTol counts as separated.
constexpr double kCertTol = 1e-12;
}  // namespace

bool FaceSelector::redundant(const Polytope& p, int i) {
  A_.clear();
  b_.clear();
  for (int j = 0; j < p.size(); ++j) {
    if (removed_[j]) continue;
    const Halfspace& h = p.faces[j];
    A_.insert(A_.end(), {h.a.x(), h.a.y(), h.a.z()});
    // Relaxing face i itself keeps the LP bounded while letting it show whether i is active.
    b_.push_back(j == i ? h.b + 1.0 : h.b);
  }
  const Eigen::Vector3d c = -p.faces[i].a;
  double x[3];
  const LpStatus st =
      lp_.minimize(3, static_cast<int>(b_.size()), A_.data(), b_.data(), c.data(), x, nullptr);
  if (st != LpStatus::kOptimal) return false;
  return p.faces[i].a.dot(Eigen::Vector3d(x[0], x[1], x[2])) <= p.faces[i].b + kRedundancyTol;
}

bool FaceSelector::select(const FaceSelectionInput& in, Polytope& out) {
  out.clear();
  const Polytope& full = *in.full;
  const int m = full.size();

  removed_.assign(m, 0);
  for (int i = 0; i < m; ++i)
    if (redundant(full, i)) removed_[i] = 1;
  keep_.clear();
  for (int i = 0; i < m; ++i)
    if (!removed_[i]) keep_.push_back(i);

  // Nearest to the seed first: the faces that bound the MPCC's motion along the seed.
  order_key_.assign(m, 0.0);
  for (int i : keep_) {
    const Halfspace& h = full.faces[i];
    order_key_[i] = std::min(h.b - h.a.dot(in.seed_a), h.b - h.a.dot(in.seed_b));
  }
  std::stable_sort(keep_.begin(), keep_.end(),
                   [&](int x, int y) { return order_key_[x] < order_key_[y]; });

  // Try keeping the nearest faces with 0, 1, 2, ... slots reserved for faces of points that
  // lose their certificate; the first attempt that certifies every point wins.
  const int budget = std::max(in.max_faces, 0);
  for (int reserve = 0; reserve < std::max(budget, 1); ++reserve)
    if (attempt(in, budget, reserve, out)) return true;
  out.clear();
  return false;
}

bool FaceSelector::attempt(const FaceSelectionInput& in, int budget, int reserve, Polytope& out) {
  const Polytope& full = *in.full;
  out.clear();
  kept_slot_.assign(full.size(), -1);
  for (int i : keep_) {
    if (out.size() >= budget - reserve) break;
    kept_slot_[i] = out.size();
    out.add(full.faces[i]);
  }

  const double r = in.robot_radius;
  for (std::size_t k = 0; k < in.points.size(); ++k) {
    const int own = in.owner[k];
    if (own >= 0 && kept_slot_[own] >= 0) continue;  // its separating face is kept unchanged
    const Eigen::Vector3d& o = in.points[k];
    if (out.size() > 0 && out.max_excess(o) >= r - kCertTol) continue;
    if (own >= 0 && out.size() < budget) {
      kept_slot_[own] = out.size();
      out.add(full.faces[own]);
      continue;
    }
    // Tighten the kept face that needs the smallest move, if the seed stays inside it.
    int pick = -1;
    double pick_excess = -1e300;
    for (int j = 0; j < out.size(); ++j) {
      const Halfspace& h = out.faces[j];
      const double nb = h.a.dot(o) - r;
      if (h.a.dot(in.seed_a) > nb || h.a.dot(in.seed_b) > nb) continue;
      const double e = h.excess(o);
      if (e > pick_excess) {
        pick_excess = e;
        pick = j;
      }
    }
    if (pick < 0) return false;
    out.faces[pick].b = out.faces[pick].a.dot(o) - r;
  }
  return true;
}

}  // namespace loong::corridor

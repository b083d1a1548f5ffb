#include "scenario/polyline_reference.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace loong::scenario {

PolylineReference::PolylineReference(std::vector<Eigen::Vector3d> waypoints,
                                     PolylineReferenceConfig config)
    : waypoints_(std::move(waypoints)), config_(std::move(config)) {
  for (const auto& w : waypoints_)
    if (!w.allFinite()) throw std::invalid_argument("polyline reference: waypoint not finite");
  if (!(config_.corridor_margin > 0.0))
    throw std::invalid_argument("polyline reference: corridor_margin must be > 0");
}

void PolylineReference::reset(const Mission& mission, const Eigen::VectorXd& x0) {
  points_.clear();
  points_.push_back(x0.segment<3>(0));
  for (const auto& w : waypoints_) points_.push_back(w);
  points_.push_back(mission.goal);
  arc_.assign(1, 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    arc_.push_back(arc_.back() + (points_[i] - points_[i - 1]).norm());
  corridor_ = corridor::Corridor{};
}

void PolylineReference::sample(double theta, Eigen::Vector3d& point,
                               Eigen::Vector3d& tangent) const {
  if (!(theta < length())) {  // past the end (or NaN): fixed end point, no tangent
    point = points_.back();
    tangent.setZero();
    return;
  }
  theta = std::max(theta, 0.0);
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), theta);
  std::size_t i = static_cast<std::size_t>(it - arc_.begin()) - 1;
  while (i + 1 < points_.size() && arc_[i + 1] - arc_[i] <= 0.0) ++i;  // skip repeated points
  const Eigen::Vector3d seg = points_[i + 1] - points_[i];
  const double len = arc_[i + 1] - arc_[i];
  tangent = seg / len;
  point = points_[i] + (theta - arc_[i]) * tangent;
}

double PolylineReference::project(const Eigen::Vector3d& p) const {
  double best = 0.0, best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector3d seg = points_[i + 1] - points_[i];
    const double len2 = seg.squaredNorm();
    const double a = len2 > 0.0 ? std::clamp((p - points_[i]).dot(seg) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (points_[i] + a * seg - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = arc_[i] + a * (arc_[i + 1] - arc_[i]);
    }
  }
  return best;
}

bool PolylineReference::update(const ControllerInput& in, double, const Eigen::Vector3d& p_G) {
  const Eigen::Vector3d p = in.state->segment<3>(0);
  Eigen::Vector3d seed_end = p_G;
  if ((seed_end - p).norm() < 0.05) seed_end = p + Eigen::Vector3d(0.05, 0.0, 0.0);
  const Eigen::Vector3d lo = p.cwiseMin(seed_end).array() - config_.corridor_margin;
  const Eigen::Vector3d hi = p.cwiseMax(seed_end).array() + config_.corridor_margin;
  // Points up to r outside the box are not separated by its faces: pass them too.
  const double r = config_.corridor.robot_radius;
  in.sensed->query_box(lo.array() - r, hi.array() + r, crop_);
  corridor::Corridor next;
  const corridor::CorridorStatus s =
      builder_.build(p, seed_end, crop_, lo, hi, config_.corridor, next);
  if (corridor::usable(s)) {
    corridor_ = std::move(next);
  } else {
    // Keep the last usable corridor (it held the plan a cycle ago); the metric shows if the
    // vehicle leaves it. An unusable first corridor leaves the plan unconstrained.
    corridor_.status = s;
  }
  return true;
}

}  // namespace loong::scenario

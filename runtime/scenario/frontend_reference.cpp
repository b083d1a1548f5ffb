#include "scenario/frontend_reference.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace loong::scenario {

FrontEndReference::FrontEndReference(FrontEndReferenceConfig config) : config_(std::move(config)) {
  frontend::validate(config_.front_end);
  const double res = config_.map.resolution;
  if (!(config_.band_margin >= 0.0) || !std::isfinite(config_.band_margin))
    throw std::invalid_argument("frontend reference: band_margin must be finite and >= 0");
  if (config_.limit_to_observed &&
      (!(config_.observed_cell > 0.0) || config_.observed_stride < 1 ||
       config_.no_return_stride < 1 || !(config_.observed_margin >= 0.0) ||
       !(config_.observed_extent >= 0.0)))
    throw std::invalid_argument(
        "frontend reference: observed_cell > 0, observed_stride >= 1, observed_margin >= 0 and "
        "observed_extent >= 0 required");
  if (!std::isfinite(config_.z_min) || !std::isfinite(config_.z_max) ||
      !(config_.z_max - config_.z_min >= 4.0 * res))
    throw std::invalid_argument(
        "frontend reference: flight band z_min " + std::to_string(config_.z_min) + ", z_max " +
        std::to_string(config_.z_max) + " must be finite with z_max - z_min >= 4 map voxels");
  // The window spans the band vertically (recentred at the band's middle height).
  config_.map.window_size.z() = config_.z_max - config_.z_min;
  if (config_.lidar) lidar_.emplace(*config_.lidar);  // throws naming a bad LiDAR field
  corridor_.faces.reserve(static_cast<std::size_t>(config_.front_end.corridor.max_faces) + 2);
}

Eigen::Vector3d FrontEndReference::window_centre(const Eigen::Vector3d& p) const {
  return {p.x(), p.y(), 0.5 * (config_.z_min + config_.z_max)};
}

void FrontEndReference::reset(const Mission& mission, const Eigen::VectorXd& x0) {
  goal_ = mission.goal;
  map_ = std::make_unique<mapping::SlidingVoxelMap>(config_.map, window_centre(x0.segment<3>(0)));
  front_end_ = std::make_unique<frontend::FrontEnd>(*map_, config_.front_end);
  plan_ = nullptr;
  offset_ = 0.0;
  have_p_G_ = false;
  have_frame_ = false;
  observed_length_ = std::numeric_limits<double>::infinity();
  if (config_.limit_to_observed) {
    const Eigen::Vector3d e(config_.observed_extent, config_.observed_extent, 0.0);
    const Eigen::Vector3d lo =
        mission.start.cwiseMin(mission.goal) - e +
        Eigen::Vector3d(
            0, 0, config_.z_min - config_.band_margin - mission.start.cwiseMin(mission.goal).z());
    const Eigen::Vector3d hi =
        mission.start.cwiseMax(mission.goal) + e +
        Eigen::Vector3d(
            0, 0, config_.z_max + config_.band_margin - mission.start.cwiseMax(mission.goal).z());
    observed_.reset(lo, hi, config_.observed_cell);
  }
}

bool FrontEndReference::update(const ControllerInput& in, double theta_0,
                               const Eigen::Vector3d& p_G) {
  const Eigen::VectorXd& x = *in.state;
  if (in.frame) {
    map_->recenter(window_centre(x.segment<3>(0)));
    map_->insert(in.frame->points);
    if (config_.limit_to_observed) {
      // Rays are traced from where the frame was taken (the LiDAR at the body origin then); a
      // return's own cell is surface, not free space.
      const sim::LidarFrame& f = *in.frame;
      observed_.add_rays(f.origin, f.points, config_.observed_stride, config_.observed_cell);
      if (lidar_) {
        // Rays without a return: nothing within the range, free up to no_return_range. A ray
        // stopped in the blind zone is not one of them: a surface closer than min_range hides
        // everything behind it (tracing it to 25 m marked the space behind a wall as seen).
        const std::vector<Eigen::Vector3d> dirs = lidar_->pattern(f.frame);
        ray_stopped_.assign(dirs.size(), 0);
        for (const std::uint32_t r : f.ray)
          if (r < ray_stopped_.size()) ray_stopped_[r] = 1;
        for (const std::uint32_t r : f.blind_ray)
          if (r < ray_stopped_.size()) ray_stopped_[r] = 1;
        const Eigen::Matrix3d R = f.orientation.normalized().toRotationMatrix();
        const double range = std::min(config_.no_return_range, lidar_->config().max_range);
        for (std::size_t r = 0; r < dirs.size(); r += config_.no_return_stride)
          if (!ray_stopped_[r]) observed_.add_segment(f.origin, f.origin + range * (R * dirs[r]));
      }
      have_frame_ = true;
    }
  }
  frontend::FrontEndInput fi;
  fi.position = x.segment<3>(0);
  fi.velocity = x.segment<3>(7);
  fi.goal = goal_;
  // p_G (A* start, local corridor seed end) may lie a little outside the band, where the map
  // window ends: A* would fail with "start outside window" every cycle. Its height is clamped
  // into the band (one voxel inside).
  const double res = config_.map.resolution;
  if (have_p_G_)
    fi.previous_p_G = Eigen::Vector3d(
        p_G.x(), p_G.y(), std::clamp(p_G.z(), config_.z_min + res, config_.z_max - res));
  const frontend::FrontEndResult r = front_end_->cycle(fi);
  status_ = r.status;
  plan_ = r.plan;
  offset_ = theta_0;
  have_p_G_ = true;
  if (plan_ != nullptr) {
    limit_to_band(fi.position);
    measure_observed_length();
  }
  return plan_ != nullptr;
}

void FrontEndReference::measure_observed_length() {
  observed_length_ = std::numeric_limits<double>::infinity();
  // Before the first frame nothing is known either way: the first cycle has a frame.
  if (!config_.limit_to_observed || !have_frame_ || plan_->braking) return;
  const double len = plan_->arc_length.total_length();
  const double step = 0.5 * config_.observed_cell;
  trajectory::PathSample s;
  for (double a = 0.0; a <= len; a += step) {
    if (plan_->arc_length.sample(a, &s) != trajectory::Status::kOk) return;
    // Heights are judged inside the band: the observed grid ends at band -+ margin, and a curve
    // that starts or dips below it (the vehicle on the corridor floor, 0.8 m) was "unobserved"
    // there: the usable length stayed 0 and the vehicle hovered for 15 s (SUPER map).
    Eigen::Vector3d q = s.position;
    q.z() = std::clamp(q.z(), config_.z_min, config_.z_max);
    if (!observed_.observed(q)) {
      observed_length_ = std::max(0.0, a - config_.observed_margin);
      return;
    }
  }
}

void FrontEndReference::limit_to_band(const Eigen::Vector3d& p_c) {
  corridor_.faces = plan_->local_corridor.mpcc.faces;  // capacity reserved: no allocation
  // Never cut off the current position: its stage is not constrained, the next ones must be
  // reachable from it.
  const double lo = std::min(config_.z_min - config_.band_margin, p_c.z());
  const double hi = std::max(config_.z_max + config_.band_margin, p_c.z());
  constexpr double kAxis = 1.0 - 1e-9;  // box faces are exactly axis-aligned
  bool floor = false, ceiling = false;
  for (corridor::Halfspace& h : corridor_.faces) {
    if (h.a.z() <= -kAxis) {
      h.b = std::min(h.b, -lo);  // -z <= b
      floor = true;
    } else if (h.a.z() >= kAxis) {
      h.b = std::min(h.b, hi);
      ceiling = true;
    }
  }
  // Tightening keeps the corridor's certificate (it only shrinks); missing rows are added while
  // the solver's row budget allows (the face selection keeps the seed's nearest faces first).
  const int budget = config_.front_end.corridor.max_faces;
  if (!floor && corridor_.size() < budget) corridor_.add({Eigen::Vector3d(0, 0, -1), -lo});
  if (!ceiling && corridor_.size() < budget) corridor_.add({Eigen::Vector3d(0, 0, 1), hi});
}

void FrontEndReference::sample(double theta, Eigen::Vector3d& point,
                               Eigen::Vector3d& tangent) const {
  trajectory::PathSample s;
  const double len = plan_->arc_length.total_length();
  const double local = theta - offset_;
  if (plan_->braking || plan_->arc_length.sample(local, &s) != trajectory::Status::kOk) {
    point = plan_->p_c;
    tangent.setZero();
    return;
  }
  point = s.position;
  tangent = s.tangent;
  // Past the end of a plan that ends at the goal: a fixed end point (see reference_source.hpp).
  if (local >= len && (point - goal_).norm() <= config_.goal_tolerance) tangent.setZero();
}

const corridor::Polytope& FrontEndReference::corridor() const {
  return plan_ ? corridor_ : empty_;
}

double FrontEndReference::project(const Eigen::Vector3d& p) const {
  if (!plan_ || plan_->path.size() < 2) return offset_;
  double best = offset_, best_d2 = std::numeric_limits<double>::infinity(), arc = 0.0;
  for (std::size_t i = 0; i + 1 < plan_->path.size(); ++i) {
    const Eigen::Vector3d seg = plan_->path[i + 1] - plan_->path[i];
    const double len2 = seg.squaredNorm();
    const double a = len2 > 0.0 ? std::clamp((p - plan_->path[i]).dot(seg) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (plan_->path[i] + a * seg - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = offset_ + arc + a * std::sqrt(len2);
    }
    arc += std::sqrt(len2);
  }
  return best;
}

double FrontEndReference::remaining(double theta) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!plan_ || plan_->braking || plan_->path.empty()) return inf;
  const double local = theta - offset_;
  const double to_observed_end = std::max(0.0, observed_length_ - local);  // inf when unlimited
  if ((plan_->path.back() - goal_).norm() > config_.goal_tolerance) return to_observed_end;
  return std::min(to_observed_end, std::max(0.0, plan_->arc_length.total_length() - local));
}

}  // namespace loong::scenario

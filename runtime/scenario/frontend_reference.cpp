#include "scenario/frontend_reference.hpp"

#include <cmath>
#include <limits>

namespace loong::scenario {

FrontEndReference::FrontEndReference(FrontEndReferenceConfig config) : config_(std::move(config)) {
  frontend::validate(config_.front_end);
}

void FrontEndReference::reset(const Mission& mission, const Eigen::VectorXd& x0) {
  goal_ = mission.goal;
  map_ = std::make_unique<mapping::SlidingVoxelMap>(config_.map, x0.segment<3>(0));
  front_end_ = std::make_unique<frontend::FrontEnd>(*map_, config_.front_end);
  plan_ = nullptr;
  offset_ = 0.0;
  have_p_G_ = false;
}

bool FrontEndReference::update(const ControllerInput& in, double theta_0,
                               const Eigen::Vector3d& p_G) {
  const Eigen::VectorXd& x = *in.state;
  if (in.frame) {
    map_->recenter(x.segment<3>(0));
    map_->insert(in.frame->points);
  }
  frontend::FrontEndInput fi;
  fi.position = x.segment<3>(0);
  fi.velocity = x.segment<3>(7);
  fi.goal = goal_;
  if (have_p_G_) fi.previous_p_G = p_G;
  const frontend::FrontEndResult r = front_end_->cycle(fi);
  status_ = r.status;
  plan_ = r.plan;
  offset_ = theta_0;
  have_p_G_ = true;
  return plan_ != nullptr;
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
  return plan_ ? plan_->local_corridor.mpcc : empty_;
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
  if (!plan_ || plan_->braking || plan_->path.empty() ||
      (plan_->path.back() - goal_).norm() > config_.goal_tolerance)
    return std::numeric_limits<double>::infinity();
  return std::max(0.0, plan_->arc_length.total_length() - (theta - offset_));
}

}  // namespace loong::scenario

// The planning front end as the MPCC's reference source: every cycle the sensed frame goes into
// the front end's sliding voxel map (re-centred on the vehicle), FrontEnd::cycle plans from the
// current state to the goal (A*, shortening, corridors, MINCO, arc-length table) and its local
// corridor bounds stages 1..G. The MPCC's progress theta is mapped onto each new plan by the
// offset theta_0 of the cycle it was made in (the plan starts at the current position), so the
// progress states never jump. The goal is "reached by the path" when the plan ends within
// `goal_tolerance` of it; only then does the controller's terminal braking see a finite
// remaining distance.
#pragma once

#include <memory>

#include "frontend/front_end.hpp"
#include "loong/mapping/local_map_config.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"
#include "scenario/reference_source.hpp"

namespace loong::scenario {

struct FrontEndReferenceConfig {
  frontend::FrontEndConfig front_end;
  mapping::LocalMapConfig map;  // window, resolution, inflation (>= robot radius + voxel)
  double goal_tolerance = 0.5;  // m
};

class FrontEndReference final : public ReferenceSource {
 public:
  explicit FrontEndReference(FrontEndReferenceConfig config);

  std::string name() const override { return "frontend"; }
  void reset(const Mission& mission, const Eigen::VectorXd& initial_state) override;
  bool update(const ControllerInput& in, double theta_0, const Eigen::Vector3d& p_G) override;
  void sample(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const override;
  const corridor::Polytope& corridor() const override;
  double project(const Eigen::Vector3d& p) const override;
  double remaining(double theta) const override;

  frontend::FrontEndStatus last_status() const { return status_; }

 private:
  FrontEndReferenceConfig config_;
  std::unique_ptr<mapping::SlidingVoxelMap> map_;
  std::unique_ptr<frontend::FrontEnd> front_end_;
  const frontend::FrontEndPlan* plan_ = nullptr;
  frontend::FrontEndStatus status_ = frontend::FrontEndStatus::kInvalidInput;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  double offset_ = 0.0;
  bool have_p_G_ = false;
  corridor::Polytope empty_;
};

}  // namespace loong::scenario

// A fixed reference path: the straight segment start -> goal, or a waypoint polyline, by arc
// length. Its corridor is the true local free space around the plan ahead: a CIRI polytope
// (runtime/corridor) seeded by the segment from the current position to the plan's p_G, built
// each cycle on the sensed points (every LiDAR return so far, i.e. points of the true surfaces)
// inside the seed's box +- margin. With no point near, it is that box.
#pragma once

#include <algorithm>
#include <vector>

#include "corridor/ciri.hpp"
#include "scenario/reference_source.hpp"

namespace loong::scenario {

struct PolylineReferenceConfig {
  double corridor_margin = 3.0;        // m, box around the seed segment
  corridor::CorridorOptions corridor;  // robot radius, face budget (set to the solver's rows)
};

class PolylineReference final : public ReferenceSource {
 public:
  // waypoints: intermediate points between the trial's start and goal (may be empty: straight
  // segment). Throws std::invalid_argument on a non-finite waypoint.
  PolylineReference(std::vector<Eigen::Vector3d> waypoints, PolylineReferenceConfig config);

  std::string name() const override { return waypoints_.empty() ? "straight" : "waypoints"; }
  void reset(const Mission& mission, const Eigen::VectorXd& initial_state) override;
  bool update(const ControllerInput& in, double theta_0, const Eigen::Vector3d& p_G) override;
  void sample(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const override;
  const corridor::Polytope& corridor() const override { return corridor_.mpcc; }
  double project(const Eigen::Vector3d& p) const override;
  double remaining(double theta) const override { return std::max(0.0, length() - theta); }

  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  corridor::CorridorStatus corridor_status() const { return corridor_.status; }

 private:
  std::vector<Eigen::Vector3d> waypoints_, points_;
  std::vector<double> arc_;  // arc length at each point
  PolylineReferenceConfig config_;
  corridor::CorridorBuilder builder_;
  corridor::Corridor corridor_;
  std::vector<Eigen::Vector3d> crop_;
};

}  // namespace loong::scenario

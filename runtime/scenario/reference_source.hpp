// Where the MPCC controller gets its path and corridor each cycle. The controller works in its
// own progress coordinate theta (the MPCC state, growing from 0 at the trial start); a source
// maps theta to a path point and unit tangent, and gives the corridor rows for stages 1..G.
// Sources that re-plan (the front end) re-anchor their new path at the theta of the current
// position, so the MPCC's progress states never jump.
//
// Past the end of the path the tangent is zero: the stage's reference is the fixed end point,
// the lag term vanishes and the contour term pulls the plan to the goal, so the MPCC brakes
// instead of chasing progress beyond the goal.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "corridor/polytope.hpp"
#include "scenario/controller.hpp"

namespace loong::scenario {

// A vertex of the reference path where its direction turns: the vehicle flies it on an arc and
// may leave the path there by at most `clearance` (the free distance around the vertex beyond
// the robot). The controller's terminal braking keeps the speed there within what the arc
// allows (corner_speed in terminal_braking.hpp).
struct PathCorner {
  double theta = 0.0;      // progress of the vertex
  double angle = 0.0;      // rad, turn between the incoming and outgoing directions, in [0, pi]
  double clearance = 0.0;  // m, how far the vehicle may cut (or overshoot) the vertex
};

class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  virtual std::string name() const = 0;
  virtual void reset(const Mission& mission, const Eigen::VectorXd& initial_state) = 0;
  // Once per cycle, before sampling. theta_0: progress of the current state; p_G: the planned
  // position at the last corridor stage G (trajectory reuse, corridor seed end). Returns false
  // when this cycle has no usable reference (the controller then falls back).
  virtual bool update(const ControllerInput& in, double theta_0, const Eigen::Vector3d& p_G) = 0;
  virtual void sample(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const = 0;
  // Corridor for stages 1..G (empty: none this cycle).
  virtual const corridor::Polytope& corridor() const = 0;
  // Progress of the path point nearest to p (the controller's terminal braking measures the
  // distance left from the true position, not from the MPCC's progress state).
  virtual double project(const Eigen::Vector3d& p) const = 0;
  // Path length from progress theta to where the vehicle must be able to stop: the goal, or the
  // end of what a re-planning source has planned and observed (+infinity: no end known).
  virtual double remaining(double theta) const = 0;
  // Rows for the stages after the corridor (G+1..N), e.g. a flight band's floor and ceiling
  // (empty: none). They hold for the whole horizon, unlike the local corridor.
  virtual const corridor::Polytope& horizon_rows() const { return no_rows_; }
  // The turning vertices of the current path, in order of progress (empty: none known).
  virtual std::span<const PathCorner> corners() const { return {}; }
  // The planner's status of the last update, for diagnostics ("" for sources without one).
  virtual std::string status() const { return ""; }
  // Mapping-thread work for a frame (Controller::map), used from the next update. Default: none.
  virtual void map(const ControllerInput& /*in*/) {}

 private:
  corridor::Polytope no_rows_;
};

}  // namespace loong::scenario

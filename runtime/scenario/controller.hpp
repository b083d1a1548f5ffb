// The seam between the scenario runner and whatever flies the vehicle. The runner owns the
// plant, the LiDAR and the collision truth; a Controller sees only what a flight computer would:
// time, the estimated state, and the sensed points (all of them, and the frame that arrived on
// this tick). It answers with a typed setpoint for the FCU (fcu/setpoint.hpp: rotor thrusts, or
// body rates + collective thrust for a rate-loop FCU), which the runner sends through the FCU
// seam (plant/plant_fcu.hpp), and optionally the corridor its plan is confined to, which the
// runner checks against the true position (the corridor-violation metric).
//
// The runner measures the thread CPU time of step(): that is the "computation time per control
// cycle" of the paper, so a controller should do all its per-cycle work inside step().
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "corridor/polytope.hpp"
#include "fcu/setpoint.hpp"
#include "scenario/mission.hpp"
#include "scenario/sensed_cloud.hpp"
#include "sim/lidar.hpp"

namespace loong::scenario {

struct ControllerInput {
  double time = 0.0;                       // s since the trial started
  const Eigen::VectorXd* state = nullptr;  // estimated state (plant layout, plant noise)
  const SensedCloud* sensed = nullptr;     // every return so far, de-duplicated
  const sim::LidarFrame* frame = nullptr;  // the frame taken on this tick, nullptr if none
};

enum class ControllerStatus {
  kOk,
  kFallback,  // the planner failed this cycle; the command is a safe fallback (shifted plan, hover)
  kFailed,    // nothing sensible can be commanded: the runner ends the trial (solver failure)
};

const char* to_string(ControllerStatus s);

// What the planner did this cycle, for the runner's failure analysis (not for control). The
// runner clears the members before each step; a controller assigns them in place, so the
// strings and the vector keep their capacity between cycles.
struct ControllerDiagnostics {
  std::string solver_status;          // e.g. "solved", "softened"; "" when there is no solver
  std::string frontend_status;        // the front end's last status; "" when there is none
  std::vector<Eigen::Vector3d> plan;  // predicted positions of this cycle's plan (may be empty)
  // The reference point of each stage the plan was solved for (may be empty).
  std::vector<Eigen::Vector3d> reference;
  // Path left to the end the terminal braking stops at (goal, window edge, observed end) from
  // the vehicle's projection [m]; +inf when there is none. braking: the braking profile holds.
  double remaining = std::numeric_limits<double>::infinity();
  bool braking = false;
};

struct ControllerOutput {
  ControllerStatus status = ControllerStatus::kOk;
  std::string message;          // why, for kFallback / kFailed
  fcu::Setpoint setpoint;       // of the controller's setpoint_kind(), finite
  corridor::Polytope corridor;  // the plan's corridor (stages 1..G); empty = none
  ControllerDiagnostics diagnostics;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // What the controller sends: the runner puts the simulated FCU that takes it behind the seam.
  virtual fcu::SetpointKind setpoint_kind() const = 0;
  virtual std::string name() const = 0;
  // Called once before each trial, with the trial's mission and initial true state.
  virtual void reset(const Mission& mission, const Eigen::VectorXd& initial_state) = 0;
  // One control cycle. `out` is reused between calls (its buffers keep their capacity).
  virtual void step(const ControllerInput& in, ControllerOutput& out) = 0;
  // The vehicle's mapping thread, after the cycle's step: what it does with in.frame (map
  // insertion, observed-space rays) is used from the next step on, and its time is the mapping
  // thread's, not the control cycle's (the runner times the two apart). Default: nothing.
  virtual void map(const ControllerInput& /*in*/) {}
};

}  // namespace loong::scenario

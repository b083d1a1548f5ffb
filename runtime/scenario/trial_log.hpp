// What the runner records of one trial: one sample per control tick, taken after the plant step
// (sample 0 is the initial state at t = 0 with no cycle data), and how the trial ended.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "corridor/polytope.hpp"
#include "frontend/cycle_profile.hpp"
#include "scenario/corridor_trace.hpp"

namespace loong::scenario {

enum class TrialOutcome {
  kGoal,           // reached the goal region (success)
  kCollision,      // the robot sphere touched an obstacle (world truth)
  kSolverFailure,  // the controller gave up, or fell back too many cycles in a row
  kTimeLimit,      // the time limit passed first
  kPlantFailure,   // CVODE failed to integrate (reported, never expected)
};

const char* to_string(TrialOutcome o);

struct TrialSample {
  double time = 0.0;                                    // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   // true, world frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   // true, world frame
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  // true, body frame
  double thrust_sum = 0.0;                              // N, sum of the true rotor thrust states
  double collective = 0.0;                              // m/s^2, thrust_sum / mass
  double tilt_deg = 0.0;         // deg, angle between the body z axis and the world z axis (true)
  double clearance = 0.0;        // m, world distance of the position (+inf: no obstacle)
  double compute_ms = 0.0;       // thread CPU time of the controller step leading here
  double mapping_ms = 0.0;       // thread CPU time of the controller's mapping stage after it
  double corridor_excess = 0.0;  // m, max face excess of position w.r.t. the issued corridor
  bool has_corridor = false;     // the controller issued a corridor on this cycle
  bool fallback = false;         // the controller reported kFallback on this cycle
  bool lidar_frame = false;      // a LiDAR frame arrived on this cycle
  double remaining = std::numeric_limits<double>::infinity();  // m, ControllerDiagnostics
  bool braking = false;                                        // ControllerDiagnostics
  // Phases of compute_ms (thread CPU shares: the step's wall laps times its CPU/wall ratio).
  frontend::CycleProfile profile;
};

// What the controller planned on one cycle (for the failure pictures): its predicted positions
// and the corridor it issued, with the vehicle's true position after the cycle's plant step.
struct CycleSnapshot {
  double time = 0.0;                                   // s, of the cycle
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // true position after the plant step
  std::vector<Eigen::Vector3d> plan;                   // predicted positions (may be empty)
  std::vector<Eigen::Vector3d> reference;              // stage reference points (may be empty)
  corridor::Polytope corridor;                         // empty = none issued
};

// The last `capacity` cycles' snapshots in a ring: bounded memory for any trial length, and
// once full, push() copies into existing elements (their vectors keep their capacity).
class SnapshotRing {
 public:
  SnapshotRing() = default;
  explicit SnapshotRing(std::size_t capacity) : capacity_(capacity) {}
  // The slot to fill for a new cycle (the oldest one once the ring is full).
  CycleSnapshot& push() {
    if (capacity_ == 0) return scratch_;
    if (items_.size() < capacity_) return items_.emplace_back();
    CycleSnapshot& s = items_[next_];
    next_ = (next_ + 1) % capacity_;
    return s;
  }
  std::size_t size() const { return items_.size(); }
  std::size_t capacity() const { return capacity_; }
  // i = 0 is the oldest kept cycle, size() - 1 the newest.
  const CycleSnapshot& operator[](std::size_t i) const {
    return items_[(next_ + i) % items_.size()];
  }

 private:
  std::size_t capacity_ = 50;
  std::vector<CycleSnapshot> items_;
  std::size_t next_ = 0;  // oldest element once full
  CycleSnapshot scratch_;
};

struct TrialLog {
  std::vector<TrialSample> samples;  // samples[0]: initial state
  TrialOutcome outcome = TrialOutcome::kTimeLimit;
  std::string message;    // detail of the outcome (e.g. the solver's last message)
  double end_time = 0.0;  // s, time at which the outcome was decided
  // Where the outcome was decided: the contact point of a collision, else the last position.
  Eigen::Vector3d end_position = Eigen::Vector3d::Zero();
  // The controller's diagnostics of the last cycle ("" when it reports none).
  std::string last_solver_status, last_frontend_status;
  SnapshotRing recent;      // the last cycles' plans and corridors
  CorridorTrace corridors;  // the corridors flown through, one per few metres (corridor_trace.hpp)
};

}  // namespace loong::scenario

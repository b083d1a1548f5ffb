// The planning front end of one control cycle (DESIGN.md, "Planning front end"):
//   A* (weighted, node budget) -> shortening -> one CIRI corridor per path segment ->
//   overlap waypoints -> time allocation (MLP, heuristic fallback) -> MINCO (s = 3) -> arc-length
//   table -> MPCC reference (N+1 stage samples) + the local corridor of stages 1..G (seed p_c ->
//   p_G).
//
// All buffers are allocated in the constructor. cycle() never throws: every failure gives a
// FrontEndStatus and a finite safe plan (the previous plan held, or a braking reference at the
// current position when there is none).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "corridor/ciri.hpp"
#include "corridor/overlap_waypoint.hpp"
#include "frontend/cpu_timer.hpp"
#include "frontend/front_end_config.hpp"
#include "frontend/front_end_plan.hpp"
#include "loong/mapping/astar_planner.hpp"
#include "loong/mapping/path_shortening.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"
#include "trajectory/minco_s3.hpp"
#include "trajectory/sampled_limits.hpp"
#include "trajectory/time_allocation_mlp.hpp"

namespace loong::frontend {

enum class FrontEndStatus {
  kOk,
  kInvalidInput,        // NaN / Inf in position, velocity, acceleration, goal or p_G
  kGoalInObstacle,      // the goal lies in an inflated voxel of the map
  kStartOutsideWindow,  // the A* start is not inside the map window
  kNoPath,              // A* found no path (start/goal blocked, unreachable)
  kCorridorFailed,      // not even the first path segment got a corridor
  kTrajectoryFailed,    // time allocation, MINCO or the arc-length table failed
};

const char* to_string(FrontEndStatus s);

// Where the durations of the plan came from.
enum class AllocationSource {
  kHeuristic,    // no MLP weights configured
  kMlp,          // the learned allocation
  kMlpFallback,  // MLP loaded, but its output failed or violated the limits: heuristic used
};

const char* to_string(AllocationSource s);

// Thread CPU times of one cycle [ms] (the machine is shared: wall time would measure the others).
// total_ms is the cycle's thread CPU time; the module times are its shares, split by monotonic
// laps (LapTimer in cpu_timer.hpp: two thread-CPU clock reads per cycle instead of one per
// module), so they add up to at most total_ms.
struct FrontEndTimings {
  double astar_ms = 0.0;
  double shorten_ms = 0.0;
  double corridors_ms = 0.0;  // path corridors and the local corridor
  double waypoints_ms = 0.0;
  double allocation_ms = 0.0;  // MLP features and inference
  double minco_ms = 0.0;       // MINCO solves, the MLP's limit check, the heuristic allocation
  double reference_ms = 0.0;   // arc-length table and stage samples
  double total_ms = 0.0;
};

struct FrontEndInput {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  // p_G of the previous MPCC solution; used as the A* start when config.trajectory_reuse is on.
  std::optional<Eigen::Vector3d> previous_p_G;
};

struct FrontEndResult {
  FrontEndStatus status = FrontEndStatus::kInvalidInput;
  // The plan to use: the new one on kOk, otherwise the held previous plan or a braking plan.
  const FrontEndPlan* plan = nullptr;
  bool holding_previous = false;
  // The reuse-seeded plan failed and this cycle was planned from p_c alone.
  bool reuse_dropped = false;
  FrontEndTimings timings;
  AllocationSource allocation = AllocationSource::kHeuristic;
  double mlp_violation = 0.0;  // max normalised limit violation of the MLP's MINCO (if used)
  mapping::SearchStatus astar_status = mapping::SearchStatus::kInvalidInput;
  std::size_t astar_expansions = 0;
};

class FrontEnd {
 public:
  // Keeps a reference to `map` (fed with points by the caller; it must outlive the front end).
  // Throws std::invalid_argument naming the bad field of the config, std::runtime_error naming
  // the weights file when it cannot be loaded.
  FrontEnd(const mapping::SlidingVoxelMap& map, const FrontEndConfig& config);

  FrontEndResult cycle(const FrontEndInput& input);

  const FrontEndConfig& config() const { return config_; }
  const FrontEndPlan& current_plan() const { return plans_[current_]; }

 private:
  FrontEndStatus plan_into(const FrontEndInput& in, FrontEndPlan& plan, LapTimer& clock,
                           FrontEndTimings& t, FrontEndResult& result);
  // Corridor of seed a -> b on the map points cropped to the seed box +- margin (box: the crop
  // box used; stamp: the map stamp it is certified at), or a corridor of the previous plan that
  // contains the seed, re-certified on the current map unless the map did not change in its box.
  corridor::CorridorStatus build_corridor(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          corridor::Corridor& out, Eigen::AlignedBox3d& box,
                                          std::uint32_t& stamp, int* reused = nullptr);
  bool reuse_corridor(const Eigen::Vector3d& a, const Eigen::Vector3d& b, corridor::Corridor& out,
                      Eigen::AlignedBox3d& box, std::uint32_t& stamp);
  // Durations and MINCO through the plan's waypoints: MLP first (when loaded), heuristic else.
  bool allocate_and_solve(const FrontEndInput& in, int segments, FrontEndPlan& plan,
                          LapTimer& clock, FrontEndTimings& t, FrontEndResult& result);
  void build_braking_plan(const Eigen::Vector3d& hold, const Eigen::Vector3d& velocity,
                          FrontEndPlan& plan);

  const mapping::SlidingVoxelMap& map_;
  FrontEndConfig config_;
  mapping::AStarPlanner astar_;
  mapping::PathShortener shortener_;
  corridor::CorridorBuilder corridor_builder_;
  corridor::OverlapWaypointFinder waypoint_finder_;
  trajectory::MincoS3 minco_;
  std::optional<trajectory::TimeAllocationMlp> mlp_;
  trajectory::SampledLimits limits_;
  Eigen::VectorXd mlp_features_;
  Eigen::Matrix3Xd mlp_rel_;  // waypoints relative to p_c (M columns)
  std::vector<Eigen::Vector3d> crop_;
  // Previous-plan corridors already reused by this plan's path (index max_segments: the local
  // corridor): each is taken at most once, since a repeated corridor gives coinciding overlap
  // waypoints (overlap(A, B) = overlap(B, A)).
  std::vector<char> reuse_taken_;
  // Double buffer: the cycle writes plans_[1 - current_] and flips on success, so a failure
  // leaves the previous plan (its arc-length table points at its own curve) untouched.
  FrontEndPlan plans_[2];
  int current_ = 0;
  bool have_plan_ = false;
  Eigen::Vector3d last_finite_position_;
};

}  // namespace loong::frontend

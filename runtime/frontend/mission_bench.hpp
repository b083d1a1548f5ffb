// The front end along a straight mission on a point-cloud map (the SUPER benchmark mission
// (0,-50,1.5) -> (0,50,1.5) by default): at each step the sliding map is recentred and fed the
// map points in its window, then one front-end cycle runs with trajectory reuse (p_G of the
// previous plan). Collects the thread-CPU time of every module per cycle. The mission is flown
// `warmup_passes + passes` times, each pass on a fresh map and front end (identical work); only
// the last `passes` are collected, so first-touch page faults and cold code are excluded and the
// median is taken over passes x cycles samples (one pass's median moved by ~0.1 ms from run to
// run on the loaded VM). Shared by bench_frontend and `loong bench --frontend`.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "frontend/front_end_config.hpp"

namespace loong::frontend {

struct MissionBenchOptions {
  Eigen::Vector3d start = Eigen::Vector3d(0.0, -50.0, 1.5);
  Eigen::Vector3d goal = Eigen::Vector3d(0.0, 50.0, 1.5);
  double step = 1.0;              // distance between cycles along the mission [m]
  double inflation_radius = 0.4;  // robot radius 0.2 + resolution * sqrt(3)
  int warmup_passes = 1;          // flown first, not collected
  int passes = 5;                 // collected
  FrontEndConfig config;
};

// Per-cycle thread CPU times [ms], module groups as reported, over all collected passes (the
// counts too).
struct MissionBenchTimes {
  std::vector<double> astar;      // A* + shortening
  std::vector<double> corridors;  // path corridors + local corridor (map crop included)
  std::vector<double> waypoints;
  std::vector<double> minco_alloc;  // time allocation + MINCO
  std::vector<double> reference;    // arc-length table + stage samples
  std::vector<double> total;
  int passes = 0;
  int cycles = 0;
  int planned_ok = 0;
  int mlp_allocations = 0;   // cycles whose durations came from the MLP
  int segments = 0;          // path segments (= corridors besides the local one) over all cycles
  int reused_corridors = 0;  // corridors taken over (re-certified) from the previous cycle
};

// Throws std::invalid_argument on a bad config, a non-positive step, passes < 1 or
// warmup_passes < 0.
MissionBenchTimes run_mission_bench(const std::vector<Eigen::Vector3d>& cloud,
                                    const MissionBenchOptions& options);

// Nearest-rank percentile (q in [0, 1]) of a sample; 0 for an empty one.
double percentile(std::vector<double> v, double q);

}  // namespace loong::frontend

#pragma once
// A stand-in for the A* + shortening front end when only a point cloud and a straight mission
// are at hand (benchmarks, tests, the CLI demo): a greedy polyline from start towards goal whose
// segments are chosen, step by step along the mission, among lateral/vertical offsets to have the
// largest clearance to the cloud. Segments with clearance below `min_clearance` are not emitted;
// the polyline then restarts at the next clear vertex (so callers must not assume continuity:
// Seed::joined says whether a seed starts where the previous one ended).
#include <Eigen/Core>

#include <span>
#include <vector>

namespace loong::corridor {

struct MissionSeedOptions {
  double step = 2.5;            // advance along the mission per segment (m)
  double lateral_range = 6.0;   // offsets tried across the mission, +- (m)
  double lateral_step = 0.25;   // spacing of those offsets (m)
  double vertical_range = 0.5;  // offsets tried in z, +- (m)
  double min_clearance = 0.3;   // required distance from segment to every point (m)
};

struct Seed {
  Eigen::Vector3d a, b;
  bool joined = false;  // a equals the previous seed's b
};

std::vector<Seed> mission_seeds(std::span<const Eigen::Vector3d> points,
                                const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                const MissionSeedOptions& options = {});

}  // namespace loong::corridor

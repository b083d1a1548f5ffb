// Text specifications of worlds, as given on the command line (`loong sim --world SPEC`):
//   empty
//   map:PATH.pcd                   point-cloud world, voxels of 0.1 m (the SUPER maps' sampling)
//   forest:seed=S[,density=D,radius=A-B,height=A-B,size=XxY]
//   time-critical:seed=S
// Parsing errors are std::invalid_argument naming the spec and the bad key or value.
// Bounds (forest): density in [0, 10] per m^2, size at most 10000 m per side, radius at most
// 50 m, height at most 1000 m, and density * size at most kMaxForestTrees (100,000) trees, so
// the memory of the world is bounded by what the spec asks, checked before anything is built.
#pragma once

#include <memory>
#include <string>

#include "sim/procedural_worlds.hpp"
#include "sim/world.hpp"

namespace loong::sim {

struct WorldSpec {
  enum class Kind { empty, map, forest, time_critical };
  Kind kind = Kind::empty;
  std::string map_path;         // Kind::map
  double map_resolution = 0.1;  // Kind::map
  ForestParams forest;          // Kind::forest and Kind::time_critical
};

WorldSpec parse_world_spec(const std::string& spec);
// Builds the world (loads the PCD for Kind::map; errors from load_pcd propagate).
std::unique_ptr<World> make_world(const WorldSpec& spec);
std::unique_ptr<World> make_world(const std::string& spec);

}  // namespace loong::sim

// Seeded procedural worlds built from vertical cylinders on a ground plane.
//
// Forest: trees (cylinders from z = 0 to a random height) placed uniformly at random with a
// minimum free gap between trunks, until the requested density (trees per m^2) is reached or
// placement stops succeeding.
//
// Time-critical field: after the LOONG paper's "time-critical task" (a 15 m x 120 m x 4 m
// corridor with dense random obstacles, flown end to end along +y). Pillars reach the full
// 4 m height so there is no flying over them; the first and last 5 m along y are kept clear
// for the start and goal, and a 0.8 m minimum gap keeps a 0.2 m-radius robot able to pass.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "sim/cylinder_world.hpp"

namespace loong::sim {

struct ForestParams {
  std::uint64_t seed = 1;
  double density = 0.05;  // trees per m^2 of the x-y area
  double radius_min = 0.2, radius_max = 0.5;
  double height_min = 3.0, height_max = 8.0;
  double size_x = 50.0, size_y = 50.0;  // area x in [-size_x/2, size_x/2], likewise y
  double min_gap = 1.0;                 // free distance between neighbouring trunks
  double end_margin_y = 0.0;            // no trunk within this distance of y = +-size_y/2
  bool ground_plane = true;
};

// Most trees a forest may ask for (density * area): a spec's density and size multiply, so the
// product, not each factor, is what is bounded. The paper's forests hold a few hundred.
inline constexpr std::size_t kMaxForestTrees = 100000;

// The number of trees `params` asks for, llround(density * size_x * size_y) (finite inputs).
double forest_tree_target(const ForestParams& params);

// Throws std::invalid_argument naming the bad parameter (also when the forest asks for more
// than kMaxForestTrees trees). Memory is O(trees): the placement grid has at most about one
// cell per requested tree, however large the area.
std::vector<Cylinder> generate_forest(const ForestParams& params);
std::unique_ptr<CylinderWorld> make_forest_world(const ForestParams& params);

// The parameters of the time-critical field for a seed (15 x 120 m, pillars 4 m high).
ForestParams time_critical_params(std::uint64_t seed);
std::unique_ptr<CylinderWorld> make_time_critical_world(std::uint64_t seed);

}  // namespace loong::sim

#pragma once
// Corridors in a campaign's trial results: the height slice of a corridor polytope (the polygon
// {(x, y) : a_i . (x, y, z) <= b_i for all faces}), the compact JSON of a trial's corridor trace
// (scenario/corridor_trace.hpp) as such slices, its reader, and the picture's decimation by
// distance flown.
//
// JSON (key "corridors" of a `loong sim --trial-index I --json` record):
//   {"spacing": 2.0,                  // m flown between kept corridors (after any doubling)
//    "slices": [{"t": 0.01,           // s, the cycle's time
//                "s": 0.0,            // m, flown before it
//                "z": 1.5,            // m, the slice height: the vehicle's height on that cycle
//                "xy": [x0, y0, x1, y1, ...]}, ...]}  // the slice's vertices, counter-clockwise
// Coordinates are rounded to 1 cm; at most kMaxSliceVertices vertices per slice (a larger slice
// loses its flattest vertices: the polygon drawn lies inside the true slice) and at most the
// trace's capacity + 1 (65) slices, so one trial's corridors stay below about 52 kB of JSON as
// `loong sim` writes it (indented; 21 kB compact).
// A corridor whose slice at the vehicle's height is empty (the vehicle below its floor or above
// its ceiling) is kept at the nearest height with a slice, 0.1 m steps up to 1 m away; beyond
// that it is left out.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "corridor/polytope.hpp"
#include "scenario/corridor_trace.hpp"

namespace loong::campaign {

constexpr std::size_t kMaxSliceVertices = 24;
constexpr double kSliceHalfBox = 30.0;  // m: a slice is clipped to +-30 m around the vehicle

// The slice of `p` at height z inside the box [lo, hi] (x, y), counter-clockwise; empty when the
// slice is empty or degenerate (fewer than 3 vertices, or zero area).
std::vector<Eigen::Vector2d> slice_polytope(const corridor::Polytope& p, double z,
                                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

// Drops the vertex spanning the smallest triangle with its neighbours until at most
// `max_vertices` remain (a convex polygon stays convex and inside the original).
std::vector<Eigen::Vector2d> simplify_polygon(std::vector<Eigen::Vector2d> poly,
                                              std::size_t max_vertices);

struct CorridorSlice {
  double time = 0.0, flown = 0.0, z = 0.0;
  std::vector<Eigen::Vector2d> polygon;
};

// The trace's slices (see above) and their JSON both ways. read throws nlohmann::json::exception
// on a missing key or a wrong type, std::invalid_argument on an odd or short "xy".
std::vector<CorridorSlice> trace_slices(const std::vector<scenario::TracedCorridor>& trace);
nlohmann::json slices_json(const std::vector<CorridorSlice>& slices, double spacing);
std::vector<CorridorSlice> read_slices(const nlohmann::json& corridors);

// The picture's decimation: indices of the slices drawn, the first one and then each one at
// least `spacing` metres flown after the last drawn one (flown must be non-decreasing).
std::vector<std::size_t> decimate_by_distance(const std::vector<CorridorSlice>& slices,
                                              double spacing);

}  // namespace loong::campaign

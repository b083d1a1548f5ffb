#include "sim/procedural_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace loong::sim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("forest parameters: " + what);
}

}  // namespace

double forest_tree_target(const ForestParams& p) {
  return std::round(p.density * p.size_x * p.size_y);
}

std::vector<Cylinder> generate_forest(const ForestParams& p) {
  require(std::isfinite(p.density) && p.density >= 0.0 && p.density <= 10.0,
          "density must be in [0, 10] trees per m^2");
  require(std::isfinite(p.radius_min) && p.radius_min > 0.0 && p.radius_max >= p.radius_min &&
              std::isfinite(p.radius_max),
          "radius range must satisfy 0 < min <= max");
  require(std::isfinite(p.height_min) && p.height_min > 0.0 && p.height_max >= p.height_min &&
              std::isfinite(p.height_max),
          "height range must satisfy 0 < min <= max");
  require(std::isfinite(p.size_x) && std::isfinite(p.size_y) && p.size_x > 0.0 && p.size_y > 0.0 &&
              p.size_x <= 1e4 && p.size_y <= 1e4,
          "size must be positive and at most 10 km per side");
  require(std::isfinite(p.min_gap) && p.min_gap >= 0.0, "min_gap must be >= 0");
  require(std::isfinite(p.end_margin_y) && p.end_margin_y >= 0.0 && 2.0 * p.end_margin_y < p.size_y,
          "end_margin_y must be >= 0 and leave part of the area");
  // A trunk's centre is drawn at least its radius inside the area: an area narrower than the
  // widest trunk would put trunks outside it (found by fuzzing: size=.1x25, radius=0.2-0.7).
  require(p.size_x >= 2.0 * p.radius_max && p.size_y - 2.0 * p.end_margin_y >= 2.0 * p.radius_max,
          "the area must be at least one trunk diameter (2 * radius max) wide on each side");

  // mt19937_64 with explicit uniform mapping: same forest for the same seed on every platform
  // (std::uniform_real_distribution's algorithm is implementation-defined).
  std::mt19937_64 rng(p.seed);
  auto uniform = [&rng](double a, double b) {
    const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
    return a + (b - a) * u;
  };
  const double area = p.size_x * p.size_y;
  const double asked = forest_tree_target(p);
  require(asked <= static_cast<double>(kMaxForestTrees),
          "density * area asks for " + std::to_string(static_cast<long long>(asked)) +
              " trees, at most " + std::to_string(kMaxForestTrees));
  const std::size_t target = static_cast<std::size_t>(asked);
  std::vector<Cylinder> trees;
  trees.reserve(target);
  // Dart throwing with a bounded number of failures: dense requests end at the packing limit
  // instead of looping forever. A coarse hash grid makes the gap check local: its cells are at
  // least a diameter plus the gap wide (neighbours are in the 3 x 3 block; the placement does not
  // depend on the cell size), and at least sqrt(area / trees) so that they number about one per
  // tree whatever the area (a 10 km square with thin trees must not allocate 10^8 cells).
  const double cell =
      std::max(2.0 * p.radius_max + p.min_gap,
               std::sqrt(area / std::max<double>(1.0, static_cast<double>(target))));
  const int nx = static_cast<int>(std::ceil(p.size_x / cell)) + 1;
  const int ny = static_cast<int>(std::ceil(p.size_y / cell)) + 1;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) *
                                               static_cast<std::size_t>(ny));
  auto cell_of = [&](double x, double y) {
    const int i = std::clamp(static_cast<int>((x + 0.5 * p.size_x) / cell), 0, nx - 1);
    const int j = std::clamp(static_cast<int>((y + 0.5 * p.size_y) / cell), 0, ny - 1);
    return std::pair<int, int>(i, j);
  };
  std::size_t failures = 0;
  const std::size_t max_failures = 200 + 50 * target;
  while (trees.size() < target && failures < max_failures) {
    Cylinder c;
    c.radius = uniform(p.radius_min, p.radius_max);
    c.center = {uniform(-0.5 * p.size_x + c.radius, 0.5 * p.size_x - c.radius),
                uniform(-0.5 * p.size_y + p.end_margin_y + c.radius,
                        0.5 * p.size_y - p.end_margin_y - c.radius)};
    c.z_min = 0.0;
    c.z_max = uniform(p.height_min, p.height_max);
    const auto [ci, cj] = cell_of(c.center.x(), c.center.y());
    bool ok = true;
    for (int j = std::max(cj - 1, 0); ok && j <= std::min(cj + 1, ny - 1); ++j)
      for (int i = std::max(ci - 1, 0); ok && i <= std::min(ci + 1, nx - 1); ++i)
        for (std::uint32_t k : grid[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                                    static_cast<std::size_t>(i)])
          if ((trees[k].center - c.center).norm() < trees[k].radius + c.radius + p.min_gap) {
            ok = false;
            break;
          }
    if (!ok) {
      ++failures;
      continue;
    }
    grid[static_cast<std::size_t>(cj) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ci)]
        .push_back(static_cast<std::uint32_t>(trees.size()));
    trees.push_back(c);
  }
  return trees;
}

std::unique_ptr<CylinderWorld> make_forest_world(const ForestParams& p) {
  return std::make_unique<CylinderWorld>(generate_forest(p), p.ground_plane, "forest");
}

ForestParams time_critical_params(std::uint64_t seed) {
  ForestParams p;
  p.seed = seed;
  p.size_x = 15.0;
  p.size_y = 120.0;
  p.height_min = p.height_max = 4.0;
  p.radius_min = 0.15;
  p.radius_max = 0.5;
  // About 0.12 pillars per m^2: roughly the obstacle count of SUPER's 15 x 110 m benchmark map
  // that stands in for the paper's unpublished scenario.
  p.density = 0.12;
  p.min_gap = 0.8;
  p.end_margin_y = 5.0;
  p.ground_plane = true;
  return p;
}

std::unique_ptr<CylinderWorld> make_time_critical_world(std::uint64_t seed) {
  return std::make_unique<CylinderWorld>(generate_forest(time_critical_params(seed)), true,
                                         "time-critical");
}

}  // namespace loong::sim

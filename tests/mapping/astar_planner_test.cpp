#include "loong/mapping/astar_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <vector>

#include "mapping_test_oracles.hpp"

namespace loong::mapping {
namespace {

// Plain reference Dijkstra over every free voxel of the window, 26-connected, Euclidean step
// lengths. Returns +inf when the goal is unreachable.
// scale(u): factor of the step cost into u (1: plain lengths).
double referenceDijkstra(const SlidingVoxelMap& map, const Voxel& start, const Voxel& goal,
                         int z_lo = std::numeric_limits<int>::min(),
                         int z_hi = std::numeric_limits<int>::max(),
                         const std::function<double(const Voxel&)>& scale = nullptr) {
  const Voxel o = map.windowOrigin();
  const Eigen::Vector3i n = map.dims();
  auto index = [&](const Voxel& v) {
    const Voxel l = v - o;
    return static_cast<std::size_t>(l.x() + n.x() * (l.y() + n.y() * l.z()));
  };
  std::vector<double> dist(static_cast<std::size_t>(n.prod()),
                           std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[index(start)] = 0.0;
  open.push({0.0, index(start)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Voxel v = o + Voxel(static_cast<int>(i % n.x()), static_cast<int>((i / n.x()) % n.y()),
                              static_cast<int>(i / (n.x() * n.y())));
    if (v == goal) return d;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Voxel u = v + Voxel(dx, dy, dz);
          if (u == v || !map.inWindow(u) || map.inflated(u) || u.z() < z_lo || u.z() > z_hi)
            continue;
          const double nd = d + std::sqrt(dx * dx + dy * dy + dz * dz) * map.resolution() *
                                    (scale ? scale(u) : 1.0);
          if (nd < dist[index(u)]) {
            dist[index(u)] = nd;
            open.push({nd, index(u)});
          }
        }
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// A random start and goal in free (not inflated) voxels of the window; false after 1000 draws.
bool randomFreePair(const SlidingVoxelMap& map, std::mt19937& rng, Eigen::Vector3d& s,
                    Eigen::Vector3d& g) {
  for (int tries = 0; tries < 1000; ++tries) {
    const auto pts = testing::randomPointsInWindow(map, 2, rng);
    s = pts[0];
    g = pts[1];
    if (!map.inflatedAt(s) && !map.inflatedAt(g)) return true;
  }
  return false;
}

Voxel voxelOf(const SlidingVoxelMap& map, const Eigen::Vector3d& p) {
  Voxel v;
  EXPECT_TRUE(map.voxelOf(p, v));
  return v;
}

// A returned path must be a chain of 26-neighbour free voxel centres whose length is reported.
void expectValidGridPath(const SlidingVoxelMap& map, const AStarResult& r) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(voxelOf(map, r.path.front()), r.start_voxel);
  double len = 0.0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const Voxel v = voxelOf(map, r.path[i]);
    EXPECT_FALSE(map.inflated(v));
    EXPECT_LT((r.path[i] - map.voxelCentre(v)).norm(), 1e-12);
    if (i > 0) {
      const Voxel d = v - voxelOf(map, r.path[i - 1]);
      EXPECT_LE(d.cwiseAbs().maxCoeff(), 1);
      EXPECT_GE(d.cwiseAbs().maxCoeff(), 1);
      len += (r.path[i] - r.path[i - 1]).norm();
    }
  }
  EXPECT_NEAR(len, r.length, 1e-9);
}

LocalMapConfig gridConfig(double radius) {
  LocalMapConfig cfg;
  cfg.resolution = 0.1;
  cfg.window_size = Eigen::Vector3d(2.0, 2.0, 1.0);
  cfg.inflation_radius = radius;
  return cfg;
}

TEST(AStarPlanner, PathLengthEqualsReferenceDijkstraOn240RandomGrids) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> obstacles(20, 400);
  const double radii[] = {0.0, 0.1, 0.15};
  AStarConfig acfg;
  acfg.search_margin = 10.0;  // whole window, as the reference
  acfg.node_budget = 5000;    // > the 4000 voxels of the window: never exhausted
  int found = 0, unreachable = 0;
  for (int grid = 0; grid < 240; ++grid) {
    SlidingVoxelMap map(gridConfig(radii[grid % 3]));
    map.insert(testing::randomPointsInWindow(map, obstacles(rng), rng));
    if (grid % 4 == 0) {  // a wall with a few holes makes detours and disconnected pockets
      std::vector<Eigen::Vector3d> wall;
      for (double y = -1.0; y < 1.0; y += 0.05) {
        for (double z = -0.5; z < 0.5; z += 0.05) {
          if (std::uniform_real_distribution<double>(0, 1)(rng) > 0.02)
            wall.emplace_back(0.02, y, z);
        }
      }
      map.insert(wall);
    }
    AStarPlanner planner(map, acfg);
    Eigen::Vector3d s, g;
    ASSERT_TRUE(randomFreePair(map, rng, s, g));
    const AStarResult r = planner.search(s, g);
    const double ref = referenceDijkstra(map, voxelOf(map, s), voxelOf(map, g));
    if (std::isinf(ref)) {
      EXPECT_EQ(r.status, SearchStatus::kNoPath) << "grid " << grid;
      EXPECT_TRUE(r.path.empty());
      ++unreachable;
    } else {
      ASSERT_EQ(r.status, SearchStatus::kFound) << "grid " << grid;
      EXPECT_NEAR(r.length, ref, 1e-9) << "grid " << grid;
      expectValidGridPath(map, r);
      EXPECT_EQ(voxelOf(map, r.path.back()), voxelOf(map, g));
      ++found;
    }
  }
  EXPECT_GE(found, 150);
  EXPECT_GE(unreachable, 5);
}

TEST(AStarPlanner, WeightedSearchStaysWithinItsSuboptimalityBound) {
  std::mt19937 rng(99);
  AStarConfig exact, weighted;
  exact.search_margin = weighted.search_margin = 10.0;
  exact.node_budget = weighted.node_budget = 5000;
  weighted.heuristic_weight = 1.5;
  int compared = 0, fewer = 0;
  for (int grid = 0; grid < 60; ++grid) {
    SlidingVoxelMap map(gridConfig(0.1));
    map.insert(testing::randomPointsInWindow(map, 150, rng));
    const auto ends = testing::randomPointsInWindow(map, 2, rng);
    if (map.inflatedAt(ends[0]) || map.inflatedAt(ends[1])) continue;
    AStarPlanner exact_planner(map, exact), weighted_planner(map, weighted);
    const AStarResult a = exact_planner.search(ends[0], ends[1]);
    const AStarResult w = weighted_planner.search(ends[0], ends[1]);
    ASSERT_EQ(a.status, w.status);
    if (a.status != SearchStatus::kFound) continue;
    expectValidGridPath(map, w);
    EXPECT_GE(w.length, a.length - 1e-9);
    EXPECT_LE(w.length, 1.5 * a.length + 1e-9);
    ++compared;
    if (w.expansions < a.expansions) ++fewer;
  }
  EXPECT_GE(compared, 30);
  EXPECT_GE(fewer, compared / 2);
}

TEST(AStarPlanner, ClearancePenaltyCostEqualsWeightedDijkstraOn60RandomGrids) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> obstacles(20, 200);
  AStarConfig acfg;
  acfg.search_margin = 10.0;
  acfg.node_budget = 5000;
  acfg.clearance_voxels = 2;
  acfg.clearance_penalty = 1.5;
  AStarConfig plain = acfg;
  plain.clearance_voxels = 0;
  int found = 0, detours = 0;
  for (int grid = 0; grid < 60; ++grid) {
    SlidingVoxelMap map(gridConfig(grid % 2 == 0 ? 0.0 : 0.1));
    map.insert(testing::randomPointsInWindow(map, obstacles(rng), rng));
    // Independent oracle of the factor: an inflated voxel 2 voxels away along some axis.
    const auto scale = [&](const Voxel& u) {
      for (int a = 0; a < 3; ++a)
        for (int sgn : {-1, 1}) {
          Voxel w = u;
          w[a] += 2 * sgn;
          if (map.inWindow(w) && map.inflated(w)) return 2.5;
        }
      return 1.0;
    };
    Eigen::Vector3d s, g;
    ASSERT_TRUE(randomFreePair(map, rng, s, g));
    AStarPlanner planner(map, acfg), shortest(map, plain);
    const AStarResult r = planner.search(s, g);
    const double ref =
        referenceDijkstra(map, voxelOf(map, s), voxelOf(map, g), std::numeric_limits<int>::min(),
                          std::numeric_limits<int>::max(), scale);
    if (std::isinf(ref)) {
      EXPECT_EQ(r.status, SearchStatus::kNoPath) << "grid " << grid;
      continue;
    }
    ASSERT_EQ(r.status, SearchStatus::kFound) << "grid " << grid;
    EXPECT_NEAR(r.cost, ref, 1e-9) << "grid " << grid;
    expectValidGridPath(map, r);
    const AStarResult p = shortest.search(s, g);
    ASSERT_EQ(p.status, SearchStatus::kFound);
    EXPECT_NEAR(p.cost, p.length, 1e-9);   // no penalty: cost = length
    EXPECT_GE(r.length, p.length - 1e-9);  // the penalty never shortens the path
    detours += r.length > p.length + 1e-9;
    ++found;
  }
  EXPECT_GE(found, 40);
  EXPECT_GE(detours, 5);  // the penalty does change paths
}

TEST(AStarPlanner, FlightBandKeepsThePathToItsHeights) {
  SlidingVoxelMap map(gridConfig(0.0));
  // A wall across the window at x = 0 with a hole below the band (z < -0.25) and one inside it
  // (z in [0.1, 0.2], y in [0.5, 0.7]).
  std::vector<Eigen::Vector3d> wall;
  for (double y = -0.995; y < 1.0; y += 0.05)
    for (double z = -0.495; z < 0.5; z += 0.05) {
      const bool low_hole = z < -0.25;
      const bool band_hole = z > 0.1 && z < 0.2 && y > 0.5 && y < 0.7;
      if (!low_hole && !band_hole) wall.emplace_back(0.02, y, z);
    }
  map.insert(wall);
  const Eigen::Vector3d s(-0.55, 0.05, 0.05), g(0.55, 0.05, 0.05);
  AStarConfig free_cfg;
  free_cfg.search_margin = 10.0;
  AStarPlanner free_search(map, free_cfg);
  const AStarResult low = free_search.search(s, g);
  ASSERT_EQ(low.status, SearchStatus::kFound);
  double z_low = 1.0;
  for (const Eigen::Vector3d& p : low.path) z_low = std::min(z_low, p.z());
  EXPECT_LT(z_low, -0.2);  // the shortest path dives through the low hole
  AStarConfig band_cfg = free_cfg;
  band_cfg.z_min = -0.1;
  band_cfg.z_max = 0.3;
  AStarPlanner band_search(map, band_cfg);
  const AStarResult r = band_search.search(s, g);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  for (const Eigen::Vector3d& p : r.path) {
    EXPECT_GE(p.z(), band_cfg.z_min);
    EXPECT_LE(p.z(), band_cfg.z_max);
  }
  // Voxel centres in [-0.1, 0.3]: indices -1..2.
  EXPECT_NEAR(r.length, referenceDijkstra(map, voxelOf(map, s), voxelOf(map, g), -1, 2), 1e-9);
  EXPECT_GT(r.length, low.length);
  expectValidGridPath(map, r);
  // Without the band hole there is no path inside the band.
  std::vector<Eigen::Vector3d> plug;
  for (double y = 0.505; y < 0.7; y += 0.05)
    for (double z = 0.105; z < 0.2; z += 0.05) plug.emplace_back(0.02, y, z);
  map.insert(plug);
  EXPECT_EQ(band_search.search(s, g).status, SearchStatus::kNoPath);
  EXPECT_EQ(free_search.search(s, g).status, SearchStatus::kFound);
  AStarConfig bad = free_cfg;
  bad.z_min = 1.0;
  bad.z_max = 0.5;
  EXPECT_THROW(AStarPlanner(map, bad), std::invalid_argument);
}

TEST(AStarPlanner, EnclosedGoalGivesNoPath) {
  SlidingVoxelMap map(gridConfig(0.0));
  // Hollow cube shell of voxels around the goal voxel (5,5,2).
  std::vector<Eigen::Vector3d> shell;
  for (int x = 3; x <= 7; ++x)
    for (int y = 3; y <= 7; ++y)
      for (int z = 0; z <= 4; ++z)
        if (x == 3 || x == 7 || y == 3 || y == 7 || z == 0 || z == 4)
          shell.emplace_back((x + 0.5) * 0.1, (y + 0.5) * 0.1, (z + 0.5) * 0.1);
  map.insert(shell);
  AStarPlanner planner(map, AStarConfig{});
  const AStarResult r =
      planner.search(Eigen::Vector3d(-0.75, -0.75, 0.05), Eigen::Vector3d(0.55, 0.55, 0.25));
  EXPECT_EQ(r.status, SearchStatus::kNoPath);
  EXPECT_TRUE(r.path.empty());
  EXPECT_GT(r.expansions, 1000u);  // it did search the outside
}

// Brute-force nearest free voxel distance (in voxels) from v.
double nearestFreeDistance(const SlidingVoxelMap& map, const Voxel& v) {
  double best = std::numeric_limits<double>::infinity();
  Voxel u;
  const Voxel lo = map.windowOrigin(), hi = map.windowMax();
  for (u.z() = lo.z(); u.z() <= hi.z(); ++u.z())
    for (u.y() = lo.y(); u.y() <= hi.y(); ++u.y())
      for (u.x() = lo.x(); u.x() <= hi.x(); ++u.x())
        if (!map.inflated(u)) best = std::min(best, (u - v).cast<double>().norm());
  return best;
}

SlidingVoxelMap mapWithBlock() {
  SlidingVoxelMap map(gridConfig(0.1));
  std::vector<Eigen::Vector3d> block;  // solid block x,y in [0.2,0.5], z in [-0.2,0.1]
  for (double x = 0.205; x < 0.5; x += 0.1)
    for (double y = 0.205; y < 0.5; y += 0.1)
      for (double z = -0.195; z < 0.1; z += 0.1) block.emplace_back(x, y, z);
  map.insert(block);
  return map;
}

TEST(AStarPlanner, GoalInsideObstacleGoesToNearestFreeVoxel) {
  const SlidingVoxelMap map = mapWithBlock();
  AStarPlanner planner(map, AStarConfig{});
  const Eigen::Vector3d goal(0.31, 0.33, -0.04);
  ASSERT_TRUE(map.inflatedAt(goal));
  const AStarResult r = planner.search(Eigen::Vector3d(-0.8, -0.7, 0.3), goal);
  ASSERT_EQ(r.status, SearchStatus::kGoalOccupied);
  EXPECT_TRUE(r.goal_relocated);
  const Voxel g = voxelOf(map, goal);
  EXPECT_FALSE(map.inflated(r.goal_voxel));
  EXPECT_NEAR((r.goal_voxel - g).cast<double>().norm(), nearestFreeDistance(map, g), 1e-12);
  expectValidGridPath(map, r);
  EXPECT_EQ(voxelOf(map, r.path.back()), r.goal_voxel);
}

TEST(AStarPlanner, StartInsideObstacleStartsFromNearestFreeVoxel) {
  const SlidingVoxelMap map = mapWithBlock();
  AStarPlanner planner(map, AStarConfig{});
  const Eigen::Vector3d start(0.25, 0.41, 0.05);
  ASSERT_TRUE(map.inflatedAt(start));
  const AStarResult r = planner.search(start, Eigen::Vector3d(-0.8, -0.7, 0.3));
  ASSERT_EQ(r.status, SearchStatus::kStartOccupied);
  const Voxel s = voxelOf(map, start);
  EXPECT_NEAR((r.start_voxel - s).cast<double>().norm(), nearestFreeDistance(map, s), 1e-12);
  expectValidGridPath(map, r);

  AStarConfig tight;
  tight.relocation_radius = 0.1;  // the block's centre is > 1 voxel from free space
  AStarPlanner stuck(map, tight);
  EXPECT_EQ(
      stuck.search(Eigen::Vector3d(0.35, 0.35, -0.05), Eigen::Vector3d(-0.8, -0.7, 0.3)).status,
      SearchStatus::kStartBlocked);
  EXPECT_EQ(
      stuck.search(Eigen::Vector3d(-0.8, -0.7, 0.3), Eigen::Vector3d(0.35, 0.35, -0.05)).status,
      SearchStatus::kGoalBlocked);
}

TEST(AStarPlanner, BudgetExhaustedReturnsBestPartialPath) {
  SlidingVoxelMap map(gridConfig(0.0));
  AStarConfig cfg;
  cfg.node_budget = 100;
  AStarPlanner planner(map, cfg);
  const Eigen::Vector3d start(-0.95, -0.95, -0.45), goal(0.95, 0.95, 0.45);
  const AStarResult r = planner.search(start, goal);
  ASSERT_EQ(r.status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(r.nodes_created, 100u);
  expectValidGridPath(map, r);
  // In free space A* heads straight for the goal: the partial path makes real progress.
  const double d0 = (start - goal).norm();
  const double d1 = (r.path.back() - goal).norm();
  EXPECT_LT(d1, d0 - 0.3);
  // And with enough budget the same query succeeds with the straight-diagonal length.
  AStarPlanner big(map, AStarConfig{});
  const AStarResult full = big.search(start, goal);
  ASSERT_EQ(full.status, SearchStatus::kFound);
  // 9 space diagonals + 10 planar diagonals (x, y) + 0: offsets (19,19,9) voxels.
  EXPECT_NEAR(full.length, 0.1 * (9 * std::sqrt(3.0) + 10 * std::sqrt(2.0)), 1e-9);
}

TEST(AStarPlanner, GoalOutsideWindowIsProjectedOntoTheSegment) {
  SlidingVoxelMap map(gridConfig(0.0));
  AStarPlanner planner(map, AStarConfig{});
  const Eigen::Vector3d start(-0.55, 0.05, 0.05), goal(30.0, 0.05, 0.05);
  AStarResult r = planner.search(start, goal);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_TRUE(r.goal_projected);
  EXPECT_EQ(r.goal_voxel, Voxel(map.windowMax().x(), 0, 0));  // last voxel before the face
  EXPECT_NEAR(r.length, (map.voxelCentre(r.goal_voxel) - map.voxelCentre(r.start_voxel)).norm(),
              1e-9);
  // Block the boundary voxels on the segment: the projection backs off to the closest free one.
  std::vector<Eigen::Vector3d> block = {{0.95, 0.05, 0.05}, {0.85, 0.05, 0.05}};
  map.insert(block);
  r = planner.search(start, goal);
  ASSERT_EQ(r.status, SearchStatus::kFound);
  EXPECT_EQ(r.goal_voxel, Voxel(map.windowMax().x() - 2, 0, 0));
}

TEST(AStarPlanner, InvalidInputAndStartOutsideWindow) {
  SlidingVoxelMap map(gridConfig(0.0));
  AStarPlanner planner(map, AStarConfig{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.search(Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero()).status,
            SearchStatus::kInvalidInput);
  EXPECT_EQ(planner.search(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, INFINITY)).status,
            SearchStatus::kInvalidInput);
  EXPECT_EQ(planner.search(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::Zero()).status,
            SearchStatus::kStartOutsideWindow);
  AStarConfig bad;
  bad.node_budget = 0;
  EXPECT_THROW(AStarPlanner(map, bad), std::invalid_argument);
  bad = AStarConfig{};
  bad.search_margin = nan;
  EXPECT_THROW(AStarPlanner(map, bad), std::invalid_argument);
  bad = AStarConfig{};
  bad.heuristic_weight = 0.5;
  EXPECT_THROW(AStarPlanner(map, bad), std::invalid_argument);
  EXPECT_STREQ(toString(SearchStatus::kBudgetExhausted), "budget-exhausted");
}

TEST(AStarPlanner, SearchRegionMarginBoundsTheSearch) {
  SlidingVoxelMap map(gridConfig(0.0));
  // Wall across x = 0 except a gap at y > 0.8: with a small margin around a start/goal pair
  // near y = -0.5 the gap is outside the region, so there is no path; a large margin finds it.
  std::vector<Eigen::Vector3d> wall;
  for (double y = -0.995; y < 0.8; y += 0.05)
    for (double z = -0.495; z < 0.5; z += 0.05) wall.emplace_back(0.05, y, z);
  map.insert(wall);
  AStarConfig small;
  small.search_margin = 0.5;
  const Eigen::Vector3d s(-0.45, -0.55, 0.05), g(0.55, -0.55, 0.05);
  EXPECT_EQ(AStarPlanner(map, small).search(s, g).status, SearchStatus::kNoPath);
  AStarConfig large;
  large.search_margin = 2.0;
  AStarPlanner planner(map, large);
  const AStarResult r = planner.search(s, g);
  EXPECT_EQ(r.status, SearchStatus::kFound);
  EXPECT_NEAR(r.length, referenceDijkstra(map, voxelOf(map, s), voxelOf(map, g)), 1e-9);
}

}  // namespace
}  // namespace loong::mapping

#include "loong/mapping/path_shortening.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "loong/mapping/astar_planner.hpp"
#include "mapping_test_oracles.hpp"

namespace loong::mapping {
namespace {

LocalMapConfig clutteredConfig() {
  LocalMapConfig cfg;
  cfg.resolution = 0.1;
  cfg.window_size = Eigen::Vector3d(4.0, 4.0, 1.6);
  cfg.inflation_radius = 0.2;
  return cfg;
}

// Adds vertical pillars (columns of points) at random places.
void addPillars(SlidingVoxelMap& map, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < count; ++i) {
    const double x = u(rng), y = u(rng);
    for (double z = -0.8; z < 0.8; z += 0.05) pts.emplace_back(x, y, z);
  }
  map.insert(pts);
}

TEST(PathShortener, ShortenedPathsAreCollisionFreeAndNeverLonger) {
  std::mt19937 rng(77);
  AStarConfig acfg;
  acfg.search_margin = 10.0;
  acfg.node_budget = 30000;  // > the 25600 voxels of the window
  int compared = 0, strictly_shorter = 0;
  for (int trial = 0; trial < 60; ++trial) {
    SlidingVoxelMap map(clutteredConfig());
    addPillars(map, 25, rng);
    map.insert(testing::randomPointsInWindow(map, 60, rng));
    AStarPlanner planner(map, acfg);
    PathShortener shortener(acfg.node_budget);
    const auto ends = testing::randomPointsInWindow(map, 2, rng, 0.3);
    const AStarResult r = planner.search(ends[0], ends[1]);
    if (r.path.size() < 2) continue;
    const auto s = shortener.shorten(map, r.path);
    ASSERT_GE(s.size(), 2u);
    EXPECT_EQ(s.front(), r.path.front());
    EXPECT_EQ(s.back(), r.path.back());
    EXPECT_LE(s.size(), r.path.size());
    const double len = polylineLength(s);
    EXPECT_LE(len, r.length + 1e-12);
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      EXPECT_FALSE(testing::segmentCollides(map, s[i], s[i + 1])) << "trial " << trial;
      EXPECT_FALSE(testing::segmentCollidesSampled(map, s[i], s[i + 1], 0.001))
          << "trial " << trial;
    }
    ++compared;
    if (len < r.length - 1e-6) ++strictly_shorter;
  }
  EXPECT_GE(compared, 40);
  EXPECT_GE(strictly_shorter, compared / 2);
}

TEST(PathShortener, StraightLineInFreeSpaceCollapsesToTwoVertices) {
  SlidingVoxelMap map(clutteredConfig());
  AStarPlanner planner(map, AStarConfig{});
  PathShortener shortener(1000);
  const AStarResult r =
      planner.search(Eigen::Vector3d(-1.55, -1.25, -0.35), Eigen::Vector3d(1.45, 0.95, 0.35));
  ASSERT_EQ(r.status, SearchStatus::kFound);
  const auto s = shortener.shorten(map, r.path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(polylineLength(s), (r.path.back() - r.path.front()).norm(), 1e-12);
  EXPECT_GT(r.length, polylineLength(s) + 0.1);  // the grid path was genuinely longer
}

TEST(PathShortener, GoesAroundAWallThroughItsEnd) {
  // Wall at x = 0 for y < 0.5; the shortest visible route bends near the wall's end.
  SlidingVoxelMap map(clutteredConfig());
  std::vector<Eigen::Vector3d> wall;
  for (double y = -1.995; y < 0.5; y += 0.05)
    for (double z = -0.795; z < 0.8; z += 0.05) wall.emplace_back(0.05, y, z);
  map.insert(wall);
  AStarPlanner planner(map, AStarConfig{});
  PathShortener shortener(200000);
  const AStarResult r =
      planner.search(Eigen::Vector3d(-1.05, -1.05, 0.05), Eigen::Vector3d(1.05, -1.05, 0.05));
  ASSERT_EQ(r.status, SearchStatus::kFound);
  const auto s = shortener.shorten(map, r.path);
  ASSERT_GE(s.size(), 3u);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    EXPECT_FALSE(testing::segmentCollides(map, s[i], s[i + 1]));
  }
  // Lower bound: the detour must clear the inflated wall end at y >= 0.5 + 0.2.
  const double lb = std::hypot(1.1, 1.05 + 0.7) * 2.0 - 0.4;
  EXPECT_GT(polylineLength(s), lb);
  EXPECT_LT(polylineLength(s), r.length);
}

TEST(PathShortener, RejectsOversizedAndNonFinitePaths) {
  SlidingVoxelMap map(clutteredConfig());
  PathShortener shortener(2);
  std::vector<Eigen::Vector3d> three(3, Eigen::Vector3d::Zero());
  EXPECT_THROW(shortener.shorten(map, three), std::invalid_argument);
  std::vector<Eigen::Vector3d> bad = {Eigen::Vector3d::Zero(), Eigen::Vector3d(NAN, 0, 0)};
  EXPECT_THROW(shortener.shorten(map, bad), std::invalid_argument);
  EXPECT_TRUE(shortener.shorten(map, std::span<const Eigen::Vector3d>()).empty());
  const std::vector<Eigen::Vector3d> one = {Eigen::Vector3d(0.1, 0.2, 0.3)};
  ASSERT_EQ(shortener.shorten(map, one).size(), 1u);
}

}  // namespace
}  // namespace loong::mapping

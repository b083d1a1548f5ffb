#include "loong/mapping/voxel_traversal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "loong/mapping/line_of_sight.hpp"
#include "mapping_test_oracles.hpp"

namespace loong::mapping {
namespace {

using Key = std::tuple<int, int, int>;
Key key(const Eigen::Vector3i& v) {
  return {v.x(), v.y(), v.z()};
}

std::vector<Eigen::Vector3i> traverse(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      double res) {
  std::vector<Eigen::Vector3i> out;
  traverseVoxels(a, b, res, [&](const Eigen::Vector3i& v) {
    out.push_back(v);
    return true;
  });
  return out;
}

TEST(VoxelTraversal, VisitsEveryCrossedVoxelAndOnlyVoxelsTouchingTheSegment) {
  std::mt19937 rng(5);
  const double res = 0.25;
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    Eigen::Vector3d b(u(rng), u(rng), u(rng));
    if (trial % 5 == 0) b.z() = a.z();                 // planar segments
    if (trial % 7 == 0) b.y() = a.y(), b.z() = a.z();  // axis-aligned segments
    const auto visited = traverse(a, b, res);
    ASSERT_FALSE(visited.empty());
    EXPECT_EQ(key(visited.front()),
              key(Eigen::Vector3i(static_cast<int>(std::floor(a.x() / res)),
                                  static_cast<int>(std::floor(a.y() / res)),
                                  static_cast<int>(std::floor(a.z() / res)))));
    EXPECT_EQ(key(visited.back()), key(Eigen::Vector3i(static_cast<int>(std::floor(b.x() / res)),
                                                       static_cast<int>(std::floor(b.y() / res)),
                                                       static_cast<int>(std::floor(b.z() / res)))));
    std::set<Key> seen;
    for (const auto& v : visited) {
      seen.insert(key(v));
      const Eigen::Vector3d lo = v.cast<double>() * res;
      EXPECT_TRUE(testing::segmentMeetsClosedBox(a, b, lo, lo.array() + res, 1e-9))
          << "visited voxel does not touch the segment";
    }
    EXPECT_EQ(seen.size(), visited.size()) << "a voxel was visited twice";
    // Brute force: every voxel whose interior the segment crosses is visited.
    for (int x = -7; x <= 6; ++x) {
      for (int y = -7; y <= 6; ++y) {
        for (int z = -7; z <= 6; ++z) {
          const Eigen::Vector3d lo = Eigen::Vector3d(x, y, z) * res;
          if (testing::segmentHitsOpenBox(a, b, lo, lo.array() + res, 1e-9)) {
            EXPECT_TRUE(seen.count({x, y, z})) << "missed voxel " << x << " " << y << " " << z;
          }
        }
      }
    }
  }
}

TEST(VoxelTraversal, ExactDiagonalThroughEdgesVisitsBothNeighbours) {
  // From the centre of voxel (0,0,0) to the centre of (2,2,0): the segment passes the edges at
  // (1,1) and (2,2); both voxels sharing each edge are visited: 3 + 2 + 2 = 7 voxels.
  const auto visited =
      traverse(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d(0.25, 0.25, 0.05), 0.1);
  const std::set<Key> want = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                              {2, 1, 0}, {1, 2, 0}, {2, 2, 0}};
  std::set<Key> got;
  for (const auto& v : visited) got.insert(key(v));
  EXPECT_EQ(got, want);
  EXPECT_EQ(visited.size(), 7u);
  // A space diagonal through one corner: all 8 voxels around the corner.
  EXPECT_EQ(
      traverse(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d(0.15, 0.15, 0.15), 0.1).size(),
      8u);
}

TEST(VoxelTraversal, StopsWhenVisitorSaysSoAndRejectsNonFinite) {
  int calls = 0;
  const bool done =
      traverseVoxels(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d(1.05, 0.05, 0.05), 0.1,
                     [&](const Eigen::Vector3i&) { return ++calls < 3; });
  EXPECT_FALSE(done);
  EXPECT_EQ(calls, 3);
  calls = 0;
  EXPECT_FALSE(traverseVoxels(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero(), 0.1,
                              [&](const Eigen::Vector3i&) { return ++calls > 0; }));
  EXPECT_EQ(calls, 0);
}

TEST(LineOfSight, AgreesWithBruteForceOnRandomMaps) {
  std::mt19937 rng(9);
  LocalMapConfig cfg;
  cfg.resolution = 0.1;
  cfg.window_size = Eigen::Vector3d(2.0, 2.0, 1.0);
  cfg.inflation_radius = 0.1;
  int visible = 0, blocked = 0;
  for (int m = 0; m < 20; ++m) {
    SlidingVoxelMap map(cfg);
    map.insert(testing::randomPointsInWindow(map, 25, rng));
    const auto ends = testing::randomPointsInWindow(map, 200, rng, 1e-6);
    for (std::size_t i = 0; i + 1 < ends.size(); i += 2) {
      const bool los = lineOfSight(map, ends[i], ends[i + 1]);
      const bool hit = testing::segmentCollides(map, ends[i], ends[i + 1]);
      // Line of sight implies no collision (exact). Conservative at exact edges only, which
      // random segments hit with probability zero, so the converse holds here too.
      EXPECT_EQ(los, !hit);
      (los ? visible : blocked)++;
    }
  }
  EXPECT_GT(visible, 100);
  EXPECT_GT(blocked, 100);
  SlidingVoxelMap empty(cfg);
  EXPECT_FALSE(lineOfSight(empty, Eigen::Vector3d::Zero(), Eigen::Vector3d(5.0, 0.0, 0.0)))
      << "leaving the window must block";
  EXPECT_FALSE(lineOfSight(empty, Eigen::Vector3d::Zero(), Eigen::Vector3d(std::nan(""), 0, 0)));
  EXPECT_TRUE(
      lineOfSight(empty, Eigen::Vector3d(-0.9, -0.9, -0.4), Eigen::Vector3d(0.9, 0.9, 0.4)));
}

}  // namespace
}  // namespace loong::mapping

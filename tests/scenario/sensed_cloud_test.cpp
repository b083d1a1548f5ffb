// Sensed-point store: one point per voxel, box queries equal to brute force; swept collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "scenario/sensed_cloud.hpp"
#include "scenario/swept_collision.hpp"
#include "sim/point_cloud_world.hpp"

namespace loong::scenario {
namespace {

TEST(SensedCloud, KeepsOnePointPerVoxelAndQueriesLikeBruteForce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20000; ++i) pts.emplace_back(u(rng), u(rng), 0.5 * u(rng));
  SensedCloud cloud(0.5, 2.0);
  const std::size_t added = cloud.insert(pts);
  EXPECT_EQ(added, cloud.size());
  EXPECT_EQ(cloud.insert(pts), 0u);  // the same frame again adds nothing
  // Every stored point has a distinct voxel; every input voxel is represented.
  std::set<std::tuple<long, long, long>> voxels_in, voxels_kept;
  const auto vox = [](const Eigen::Vector3d& p) {
    return std::make_tuple(long(std::floor(p.x() / 0.5)), long(std::floor(p.y() / 0.5)),
                           long(std::floor(p.z() / 0.5)));
  };
  for (const auto& p : pts) voxels_in.insert(vox(p));
  for (const auto& p : cloud.points()) voxels_kept.insert(vox(p));
  EXPECT_EQ(voxels_kept.size(), cloud.size());
  EXPECT_EQ(voxels_kept, voxels_in);

  const Eigen::Vector3d lo(-3.3, 1.1, -1.0), hi(2.7, 6.05, 2.0);
  std::vector<Eigen::Vector3d> got, want;
  cloud.query_box(lo, hi, got);
  for (const auto& p : cloud.points())
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) want.push_back(p);
  const auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(got.begin(), got.end(), less);
  std::sort(want.begin(), want.end(), less);
  EXPECT_GT(want.size(), 100u);
  EXPECT_EQ(got, want);
  // A box larger than the stored area takes the other path; same answer.
  cloud.query_box(Eigen::Vector3d::Constant(-1e4), Eigen::Vector3d::Constant(1e4), got);
  EXPECT_EQ(got.size(), cloud.size());
  EXPECT_THROW(SensedCloud(0.0, 1.0), std::invalid_argument);
}

// A wall one voxel (0.1 m) thick at y = 5: a 1 m step across it has both end points clear.
TEST(SweptCollision, CatchesAThinWallBetweenTicksAndCertifiesFreeSegments) {
  std::vector<Eigen::Vector3d> wall;
  for (double x = -2.0; x <= 2.0; x += 0.05)
    for (double z = 0.0; z <= 3.0; z += 0.05) wall.emplace_back(x, 5.05, z);
  sim::PointCloudWorld world(wall, 0.1);
  const Eigen::Vector3d a(0, 4.4, 1.5), b(0, 5.8, 1.5);
  const double da = world.distance(a), db = world.distance(b);
  ASSERT_GT(da, 0.2);
  ASSERT_GT(db, 0.2);
  const SweepResult hit = swept_collision(world, a, da, b, db, 0.2);
  EXPECT_TRUE(hit.collision);
  const Eigen::Vector3d c = a + hit.fraction * (b - a);
  EXPECT_LE(world.distance(c), 0.2);
  // Parallel to the wall at 0.5 m: free, and the reported clearance is the true minimum's bound.
  const Eigen::Vector3d p(-1, 4.5, 1.5), q(1, 4.5, 1.5);
  const SweepResult free = swept_collision(world, p, world.distance(p), q, world.distance(q), 0.2);
  EXPECT_FALSE(free.collision);
  EXPECT_GT(free.min_clearance, 0.2);
}

}  // namespace
}  // namespace loong::scenario

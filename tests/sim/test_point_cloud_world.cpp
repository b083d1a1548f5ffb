// Point-cloud world: exact voxel DDA and KD-tree distance against brute force over all cubes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "sim/pcd.hpp"
#include "sim/point_cloud_world.hpp"

namespace {

using loong::sim::PointCloudWorld;

// Independent oracle: slab test of the ray against every occupied cube.
std::optional<double> brute_ray(const PointCloudWorld& w, const Eigen::Vector3d& o,
                                const Eigen::Vector3d& d, double range) {
  const double h = 0.5 * w.resolution();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : w.occupied_centres()) {
    double t0 = 0.0, t1 = range;
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      const double lo = c[k] - h, hi = c[k] + h;
      if (d[k] == 0.0) {
        miss = o[k] < lo || o[k] > hi;
        continue;
      }
      double a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      miss = t0 > t1;
    }
    if (!miss) best = std::min(best, t0);
  }
  if (best <= range) return best;
  return std::nullopt;
}

double brute_distance(const PointCloudWorld& w, const Eigen::Vector3d& p) {
  const double h = 0.5 * w.resolution();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : w.occupied_centres())
    best = std::min(best, ((p - c).cwiseAbs().array() - h).cwiseMax(0.0).matrix().norm());
  return best;
}

// Random clutter: some blobs and a wall, 0.2 m voxels.
std::vector<Eigen::Vector3d> clutter(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> pts;
  for (int b = 0; b < 25; ++b) {
    const Eigen::Vector3d c(8 * u(rng), 8 * u(rng), 2 + 2 * u(rng));
    for (int k = 0; k < 80; ++k) pts.push_back(c + 0.6 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
  }
  for (double y = -6; y <= 6; y += 0.1)
    for (double z = 0; z <= 3; z += 0.1) pts.emplace_back(9.0, y, z);
  return pts;
}

TEST(PointCloudWorld, VoxelisationAndBounds) {
  const std::vector<Eigen::Vector3d> pts = {
      {0.05, 0.05, 0.05}, {0.06, 0.01, 0.09}, {1.01, -0.3, 0.5}};
  const PointCloudWorld w(pts, 0.1);
  EXPECT_EQ(w.occupied_count(), 2u);  // the first two share a voxel
  EXPECT_NEAR(w.bounds().min().x(), 0.0, 1e-12);
  EXPECT_NEAR(w.bounds().max().x(), 1.1, 1e-12);
  EXPECT_NEAR(w.bounds().min().y(), -0.3, 1e-12);
  EXPECT_NEAR(w.bounds().max().z(), 0.6, 1e-12);
  // Ray along +x at the first voxel's height: enters the cube [0, 0.1]^3 at x = 0.
  const auto t = w.raycast({-2.0, 0.05, 0.05}, {1, 0, 0}, 10);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0, 1e-12);
  EXPECT_NEAR(w.distance({0.05, 0.05, 1.1}), 1.0, 1e-12);
  EXPECT_EQ(w.distance({0.05, 0.05, 0.05}), 0.0);
  // A ray starting inside an occupied cube hits at 0, whatever its direction.
  const auto inside = w.raycast({0.02, 0.07, 0.03}, Eigen::Vector3d(-1, 2, 0.5).normalized(), 10);
  ASSERT_TRUE(inside);
  EXPECT_EQ(*inside, 0.0);
  // Range limit: the cube 2 m ahead is not reported with a 1.9 m range.
  EXPECT_FALSE(w.raycast({-2.0, 0.05, 0.05}, {1, 0, 0}, 1.9));
}

TEST(PointCloudWorld, RaycastEqualsBruteForce) {
  const PointCloudWorld w(clutter(1), 0.2);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int n = 0; n < 1500; ++n) {
    const Eigen::Vector3d o(12 * u(rng), 12 * u(rng), 2 + 3 * u(rng));
    Eigen::Vector3d d(u(rng), u(rng), 0.5 * u(rng));
    if (n % 7 == 0) d = Eigen::Vector3d(1, 0, 0);
    if (n % 7 == 1) d = Eigen::Vector3d(0, u(rng), u(rng));
    // Aim a share of the rays at (near) an occupied voxel so that hits are common.
    if (n % 7 >= 4) {
      const auto& c = w.occupied_centres()[rng() % w.occupied_count()];
      d = c + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)) - o;
    }
    if (d.norm() < 1e-6) continue;
    d.normalize();
    const double range = n % 3 == 0 ? 5.0 : 30.0;
    const auto got = w.raycast(o, d, range);
    const auto want = brute_ray(w, o, d, range);
    ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << n;
    if (want) {
      ++hits;
      EXPECT_NEAR(*got, *want, 1e-9) << "ray " << n;
    }
  }
  EXPECT_GT(hits, 300);
}

TEST(PointCloudWorld, DistanceEqualsBruteForce) {
  const PointCloudWorld w(clutter(3), 0.2);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 1500; ++n) {
    const double reach = n % 10 == 0 ? 40.0 : 10.0;
    const Eigen::Vector3d p(reach * u(rng), reach * u(rng), 2 + 3 * u(rng));
    EXPECT_NEAR(w.distance(p), brute_distance(w, p), 1e-12) << "point " << n;
  }
}

TEST(PointCloudWorld, SuperMapQueriesEqualBruteForce) {
  const std::string path =
      std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";
  // The shared data is part of the checkout CI gets: a missing map is a failure, not a skip.
  ASSERT_TRUE(std::filesystem::exists(path)) << "shared data file missing: " << path;
  const PointCloudWorld w(loong::sim::load_pcd(path), 0.1);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 12; ++n) {
    const Eigen::Vector3d o(6 * u(rng), 50 * u(rng), 1.5 + u(rng));
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
    const auto got = w.raycast(o, d, 70.0);
    const auto want = brute_ray(w, o, d, 70.0);
    ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << n;
    if (want) {
      EXPECT_NEAR(*got, *want, 1e-9);
    }
    EXPECT_NEAR(w.distance(o), brute_distance(w, o), 1e-12);
  }
}

TEST(PointCloudWorld, BadInputIsRejected) {
  EXPECT_THROW(PointCloudWorld({{0, 0, 0}}, 0.0), std::invalid_argument);
  EXPECT_THROW(PointCloudWorld({{0, 0, std::numeric_limits<double>::infinity()}}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(PointCloudWorld({{0, 0, 0}, {1e6, 1e6, 1e6}}, 0.01), std::invalid_argument);
  const PointCloudWorld empty({}, 0.1);
  EXPECT_TRUE(empty.bounds().isEmpty());
  EXPECT_FALSE(empty.raycast({0, 0, 0}, {1, 0, 0}, 10));
  EXPECT_TRUE(std::isinf(empty.distance({0, 0, 0})));
}

}  // namespace

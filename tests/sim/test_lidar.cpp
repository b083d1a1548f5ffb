// LiDAR model: returns are the nearest surface along each ray (brute force over every
// obstacle), the Mid-360 pattern fills its field of view, and configuration errors are named.
#include <gtest/gtest.h>
#include <algorithm>
#include <functional>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/lidar.hpp"
#include "sim/point_cloud_world.hpp"
#include "sim/procedural_worlds.hpp"

namespace {

using namespace loong::sim;
constexpr double kDeg = std::numbers::pi / 180.0;

// Nearest hit over all obstacles of a cylinder world, independent of its grid.
std::optional<double> brute_ray(const CylinderWorld& w, const Eigen::Vector3d& o,
                                const Eigen::Vector3d& d) {
  std::optional<double> best;
  if (w.has_ground_plane() && d.z() < 0) best = -o.z() / d.z();
  for (const auto& c : w.cylinders())
    if (auto t = intersect_ray(c, o, d); t && (!best || *t < *best)) best = t;
  return best;
}

// Checks every ray of one frame: a return lies at the brute-force nearest hit; a ray without
// return has no hit in [min_range, max_range] (either nothing or a blind-zone hit).
void check_frame_against_brute_force(const Lidar& lidar, const CylinderWorld& w,
                                     const Eigen::Vector3d& pos, const Eigen::Quaterniond& q,
                                     std::uint64_t frame) {
  const LidarFrame f = lidar.scan(w, pos, q, frame);
  const auto dirs = lidar.pattern(frame);
  ASSERT_EQ(f.rays, dirs.size());
  EXPECT_EQ(f.frame, frame);
  EXPECT_EQ((f.origin - pos).norm(), 0.0);
  EXPECT_EQ(f.orientation.coeffs(), q.coeffs());
  ASSERT_EQ(f.points.size(), f.ray.size());
  std::vector<char> returned(dirs.size(), 0);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  std::size_t blind = 0;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const Eigen::Vector3d d = (R * dirs[f.ray[i]]).normalized();
    returned[f.ray[i]] = 1;
    const auto want = brute_ray(w, pos, d);
    ASSERT_TRUE(want) << "return " << i << " where brute force finds no obstacle";
    const double range = (f.points[i] - pos).norm();
    EXPECT_NEAR(range, *want, 1e-9) << "return " << i << " is not the nearest surface";
    EXPECT_NEAR((f.points[i] - (pos + *want * d)).norm(), 0.0, 1e-9);
  }
  std::vector<char> in_blind(dirs.size(), 0);
  for (const std::uint32_t r : f.blind_ray) {
    ASSERT_LT(r, dirs.size());
    EXPECT_FALSE(returned[r]) << "ray " << r << " is both a return and blind";
    in_blind[r] = 1;
  }
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (returned[k]) continue;
    const auto want = brute_ray(w, pos, (R * dirs[k]).normalized());
    const bool is_blind = want && *want < lidar.config().min_range;
    if (is_blind) ++blind;
    EXPECT_EQ(is_blind, in_blind[k] != 0) << "ray " << k << " blind-zone flag";
    EXPECT_TRUE(!want || *want > lidar.config().max_range || *want < lidar.config().min_range)
        << "ray " << k << " missed a hit at " << *want;
  }
  EXPECT_EQ(blind, f.blind_ray.size());
}

TEST(Lidar, Mid360ReturnsAreNearestSurfacesInAForest) {
  ForestParams p;
  p.seed = 4;
  p.size_x = p.size_y = 40;
  p.density = 0.08;
  const auto w = make_forest_world(p);
  LidarConfig c;
  c.max_range = 25.0;
  const Lidar lidar(c);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  check_frame_against_brute_force(lidar, *w, {0.3, -1.2, 1.5}, q, 3);
}

TEST(Lidar, UniformPatternBlindZoneOccludes) {
  // Sensor 0.05 m from a thick trunk: rays towards it hit inside the 0.1 m blind zone, return
  // nothing and must not see the trunk behind it.
  const CylinderWorld w({Cylinder{{1.05, 0}, 1.0, 0, 5}, Cylinder{{5, 0}, 0.5, 0, 5}}, true, "two");
  LidarConfig c;
  c.pattern = LidarPattern::uniform360;
  c.rings = 16;
  c.columns = 360;
  c.elevation_min_deg = -15;
  c.elevation_max_deg = 15;
  const Lidar lidar(c);
  const LidarFrame f = lidar.scan(w, {0, 0, 1}, Eigen::Quaterniond::Identity(), 0);
  EXPECT_GT(f.blind_ray.size(), 100u);
  // The far trunk (5.7 deg wide) lies entirely behind the near one (72 deg wide).
  for (const auto& pt : f.points)
    EXPECT_GT(distance_to(w.cylinders()[1], pt), 1e-3) << "saw the far trunk through the near one";
  check_frame_against_brute_force(lidar, w, {0, 0, 1}, Eigen::Quaterniond::Identity(), 0);
}

// The frame's ray lists are strictly ascending pattern indices and disjoint (the front-end
// reference looks the no-return rays up in them by binary search): with a blind zone and a
// downsampling that drops most returns.
TEST(Lidar, FrameRayListsAreAscendingAndDisjoint) {
  const CylinderWorld w({Cylinder{{1.05, 0}, 1.0, 0, 5}, Cylinder{{-4, 2}, 0.5, 0, 5}}, true,
                        "two");
  LidarConfig c;
  c.pattern = LidarPattern::uniform360;
  c.rings = 60;
  c.columns = 720;
  c.elevation_min_deg = -89;
  c.elevation_max_deg = 89;
  c.downsample = 0.1;
  const Lidar lidar(c);
  const LidarFrame f = lidar.scan(w, {0, 0, 1}, Eigen::Quaterniond::Identity(), 0);
  EXPECT_GT(f.blind_ray.size(), 100u);
  EXPECT_GT(f.dropped_ray.size(), 100u);
  std::vector<int> kind(lidar.rays_per_frame(), 0);
  for (const auto* l : {&f.ray, &f.blind_ray, &f.dropped_ray}) {
    EXPECT_TRUE(std::adjacent_find(l->begin(), l->end(), std::greater_equal<>()) == l->end());
    for (const std::uint32_t r : *l) {
      ASSERT_LT(r, kind.size());
      EXPECT_EQ(kind[r]++, 0) << "ray " << r << " in two lists";
    }
  }
}

TEST(Lidar, ReturnsInWorldFrame) {
  // One pillar straight ahead along world +y; the sensor is yawed +90 deg so its x axis points
  // along world +y: the sensor-frame forward ray must land on the pillar's face at y = 4.
  const CylinderWorld w({Cylinder{{0, 5}, 1.0, 0, 10}}, false, "pillar");
  LidarConfig c;
  c.pattern = LidarPattern::uniform360;
  c.rings = 1;
  c.columns = 4;  // azimuths 0, 90, 180, 270 deg at elevation 0 (mid of -10..10)
  c.elevation_min_deg = -10;
  c.elevation_max_deg = 10;
  const Lidar lidar(c);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  const LidarFrame f = lidar.scan(w, {0, 0, 2}, yaw, 0);
  ASSERT_EQ(f.points.size(), 1u);
  EXPECT_EQ(f.ray[0], 0u);
  EXPECT_NEAR((f.points[0] - Eigen::Vector3d(0, 4, 2)).norm(), 0.0, 1e-9);
}

TEST(Lidar, Mid360NeverSeesThroughVoxels) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 3000; ++k) pts.emplace_back(6 * u(rng), 6 * u(rng), 1.5 + 1.5 * u(rng));
  const PointCloudWorld w(pts, 0.25);
  LidarConfig c;
  c.points_per_second = 20000;  // 2000 rays: brute force over every voxel stays quick under ASan
  const Lidar lidar(c);
  const Eigen::Vector3d pos(0.1, 0.2, 1.4);
  const LidarFrame f = lidar.scan(w, pos, Eigen::Quaterniond::Identity(), 1);
  ASSERT_GT(f.points.size(), 500u);
  const double h = 0.125;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const Eigen::Vector3d d = (f.points[i] - pos).normalized();
    const double range = (f.points[i] - pos).norm();
    // No voxel cube is entered before the return (slab test over all voxels).
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& cc : w.occupied_centres()) {
      double t0 = 0, t1 = 1e9;
      for (int k = 0; k < 3; ++k) {
        double a = (cc[k] - h - pos[k]) / d[k], b = (cc[k] + h - pos[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
      }
      if (t0 <= t1) nearest = std::min(nearest, t0);
    }
    EXPECT_NEAR(range, nearest, 1e-6) << "return " << i;
  }
}

TEST(Lidar, Mid360CoversItsFieldOfViewInOneSecond) {
  const Lidar lidar(LidarConfig{});
  EXPECT_EQ(lidar.rays_per_frame(), 20000u);  // 200,000 points/s at 10 Hz
  std::vector<int> el_hist(59, 0), az_hist(36, 0);
  std::vector<char> coarse_10(360 * 59, 0);  // 1 x 1 deg cells after ten frames
  std::vector<char> fine_1(1440 * 236, 0), fine_10(1440 * 236, 0);  // 0.25 deg cells
  std::size_t total = 0;
  for (std::uint64_t frame = 0; frame < 10; ++frame) {
    for (const auto& d : lidar.pattern(frame)) {
      ASSERT_NEAR(d.norm(), 1.0, 1e-12);
      const double el = std::asin(d.z()) / kDeg;
      double az = std::atan2(d.y(), d.x()) / kDeg;
      if (az < 0) az += 360;
      ASSERT_GE(el, -7.0 - 1e-9);
      ASSERT_LE(el, 52.0 + 1e-9);
      const int ei = std::clamp(static_cast<int>(el + 7.0), 0, 58);
      const int ai = std::clamp(static_cast<int>(az / 10.0), 0, 35);
      ++el_hist[ei];
      ++az_hist[ai];
      coarse_10[static_cast<std::size_t>(ei) * 360 + std::clamp(static_cast<int>(az), 0, 359)] = 1;
      const std::size_t fine =
          static_cast<std::size_t>(std::clamp(static_cast<int>((el + 7.0) * 4), 0, 235)) * 1440 +
          std::clamp(static_cast<int>(az * 4), 0, 1439);
      if (frame == 0) fine_1[fine] = 1;
      fine_10[fine] = 1;
      ++total;
    }
  }
  EXPECT_EQ(total, 200000u);
  const double el_mean = total / 59.0, az_mean = total / 36.0;
  for (int i = 0; i < 59; ++i)
    EXPECT_NEAR(el_hist[i], el_mean, 0.1 * el_mean) << "elevation bin " << i;
  for (int i = 0; i < 36; ++i)
    EXPECT_NEAR(az_hist[i], az_mean, 0.02 * az_mean) << "azimuth bin " << i;
  // Every 1 x 1 deg cell of the field of view is seen within one second.
  const auto count = [](const std::vector<char>& v) { return std::count(v.begin(), v.end(), 1); };
  EXPECT_EQ(count(coarse_10), 360 * 59);
  // Non-repetitive: ten frames fill several times more 0.25 deg cells than one frame (a
  // repeating pattern would fill exactly as many).
  EXPECT_GT(count(fine_10), 5 * count(fine_1));
}

TEST(Lidar, BadConfigAndPoseAreRejected) {
  LidarConfig c;
  c.max_range = 0.05;  // below the blind zone
  EXPECT_THROW(Lidar{c}, std::invalid_argument);
  c = LidarConfig{};
  c.elevation_min_deg = 60;
  EXPECT_THROW(Lidar{c}, std::invalid_argument);
  c = LidarConfig{};
  c.frame_rate = 0;
  EXPECT_THROW(Lidar{c}, std::invalid_argument);
  c = LidarConfig{};
  c.pattern = LidarPattern::uniform360;
  c.rings = 0;
  EXPECT_THROW(Lidar{c}, std::invalid_argument);
  const Lidar lidar(LidarConfig{});
  const EmptyWorld w;
  EXPECT_THROW(lidar.scan(w, {0, 0, 0}, Eigen::Quaterniond(2, 0, 0, 0), 0), std::invalid_argument);
  EXPECT_THROW(lidar.scan(w, {std::numeric_limits<double>::quiet_NaN(), 0, 0},
                          Eigen::Quaterniond::Identity(), 0),
               std::invalid_argument);
  EXPECT_TRUE(lidar.scan(w, {0, 0, 0}, Eigen::Quaterniond::Identity(), 0).points.empty());
}

}  // namespace

// Corridors along SUPER's benchmark mission on the real map (187k points, robot radius 0.2 m):
// every corridor is certified against every map point inside its box, and the waypoints between
// consecutive corridors lie in both.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "corridor/ciri.hpp"
#include "corridor/mission_seeds.hpp"
#include "corridor/overlap_waypoint.hpp"
#include "corridor/point_crop.hpp"
#include "corridor_check.hpp"
#include "sim/pcd.hpp"

namespace loong::corridor {
namespace {

const std::string kMap =
    std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";

TEST(SuperMap, MissionCorridorsAreCertified) {
  // The shared data is part of the checkout CI gets: a missing map is a failure, not a skip.
  ASSERT_TRUE(std::filesystem::exists(kMap)) << "shared data file missing: " << kMap;
  const std::vector<Eigen::Vector3d> cloud = sim::load_pcd(kMap);
  ASSERT_GT(cloud.size(), 180000u);  // the file has 187015 rows, 110 of them NaN

  const double r = 0.2;
  MissionSeedOptions so;
  so.min_clearance = r + 0.1;
  so.lateral_step = 0.5;
  const std::vector<Seed> seeds =
      mission_seeds(cloud, Eigen::Vector3d(0, -50, 1.5), Eigen::Vector3d(0, 50, 1.5), so);
  ASSERT_GE(seeds.size(), 30u);

  CorridorOptions opt;
  opt.robot_radius = r;
  opt.max_faces = 16;
  CorridorBuilder builder;
  OverlapWaypointFinder finder;
  Corridor prev, cur;
  std::vector<Eigen::Vector3d> local;
  int waypoints = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const Seed& s = seeds[i];
    const Eigen::Vector3d lo = s.a.cwiseMin(s.b).array() - 3.0;
    const Eigen::Vector3d hi = s.a.cwiseMax(s.b).array() + 3.0;
    crop_points(cloud, lo, hi, local);
    ASSERT_EQ(builder.build(s.a, s.b, local, lo, hi, opt, cur), CorridorStatus::kOk) << i;
    ASSERT_TRUE(test::certified(cur.full, s.a, s.b, local, r)) << "seed " << i;
    ASSERT_TRUE(test::certified(cur.mpcc, s.a, s.b, local, r)) << "seed " << i;
    EXPECT_LE(cur.mpcc.size(), opt.max_faces);
    // Not a degenerate sliver: the inscribed ellipsoid has real volume.
    EXPECT_GT(cur.ellipsoid.volume(), 0.05) << "seed " << i;
    if (s.joined) {
      const Seed& p = seeds[i - 1];
      for (WaypointMode mode :
           {WaypointMode::kChebyshevCenter, WaypointMode::kSeedOverlapMidpoint}) {
        const OverlapWaypoint w = finder.find(prev.full, cur.full, p.a, s.a, s.b, mode);
        ASSERT_EQ(w.status, WaypointStatus::kOk) << "seed " << i;
        EXPECT_LE(prev.full.max_excess(w.point), 1e-9);
        EXPECT_LE(cur.full.max_excess(w.point), 1e-9);
      }
      ++waypoints;
    }
    std::swap(prev, cur);
  }
  EXPECT_GE(waypoints, 20);
}

}  // namespace
}  // namespace loong::corridor

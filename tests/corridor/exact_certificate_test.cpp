// Exact safety certificates (issue 16, item 8): a corridor of `loong corridor --radius r` keeps
// every raw map point at least r away, and every corridor the front end builds keeps every raw
// point at least the vehicle's robot radius away -- checked by brute force over all raw points
// of the SUPER map (not only the points the builder was given), on seed segments drawn by a
// seeded generator (no test names them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"
#include "config/closed_loop_config.hpp"
#include "config/runtime_config.hpp"
#include "corridor/ciri.hpp"
#include "corridor/cloud_corridor.hpp"
#include "corridor/segment_clearance.hpp"
#include "frontend/front_end.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"
#include "scenario/frontend_reference.hpp"
#include "sim/pcd.hpp"

namespace loong::corridor {
namespace {

const std::string kMap =
    std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";

const std::vector<Eigen::Vector3d>& cloud() {
  static const std::vector<Eigen::Vector3d> c = [] {
    EXPECT_TRUE(std::filesystem::exists(kMap)) << "shared data file missing: " << kMap;
    std::vector<Eigen::Vector3d> all = sim::load_pcd(kMap), finite;
    for (const auto& p : all)
      if (p.allFinite()) finite.push_back(p);
    return finite;
  }();
  return c;
}

double min_certificate(const Polytope& poly, const std::vector<Eigen::Vector3d>& points) {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& p : points) m = std::min(m, poly.max_excess(p));
  return m;
}

// The smallest clearance certificate over every raw point: min over points of the largest
// excess a^T p - b over the faces (a point with excess >= r is at least r from the polytope).
double min_certificate(const Polytope& poly) {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& p : cloud()) m = std::min(m, poly.max_excess(p));
  return m;
}

// Random seed segments in the map's mission area whose clearance exceeds r + 0.05.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> random_seeds(unsigned seed, int n,
                                                                      double r) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-10, 10), y(-45, 45), z(0.8, 2.5), len(1.0, 6.0),
      ang(0, 6.283185307179586);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  while (static_cast<int>(out.size()) < n) {
    const Eigen::Vector3d a(x(rng), y(rng), z(rng));
    const double l = len(rng), t = ang(rng);
    const Eigen::Vector3d b =
        a + Eigen::Vector3d(l * std::cos(t), l * std::sin(t), 0.2 * (z(rng) - 1.6));
    if (segment_clearance(cloud(), a, b) > r + 0.05) out.emplace_back(a, b);
  }
  return out;
}

TEST(ExactCertificate, CloudCorridorKeepsEveryRawPointRAway) {
  ASSERT_GT(cloud().size(), 180000u);
  // Segments drawn by a seeded generator (reproducible), none chosen by hand.
  const unsigned seed = 20261222;
  SCOPED_TRACE(testing::Message() << "random seed " << seed);
  int built = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (double r : {0.2, 0.35}) {
    for (const auto& [a, b] : random_seeds(seed + static_cast<unsigned>(r * 100), 12, r)) {
      CorridorOptions opt;
      opt.robot_radius = r;
      opt.max_faces = 32;
      CorridorBuilder builder;
      Corridor c;
      std::vector<Eigen::Vector3d> local;
      const CorridorStatus st = build_cloud_corridor(builder, cloud(), a, b, 5.0, opt, c, local);
      if (!usable(st)) continue;
      ++built;
      const double full = min_certificate(c.full), mpcc = min_certificate(c.mpcc);
      EXPECT_GE(full, r) << a.transpose() << " -> " << b.transpose();
      EXPECT_GE(mpcc, r) << a.transpose() << " -> " << b.transpose();
      worst = std::min({worst, full - r, mpcc - r});
    }
  }
  EXPECT_GE(built, 18);
  std::printf("loong corridor: %d corridors, smallest margin beyond r: %.3g m\n", built, worst);
}

// The front end builds at radius R = robot radius + half a voxel diagonal + clearance margin
// on the map's points (one raw point per voxel, rounded to 1/256 of the voxel edge), so no
// corridor change is needed for an exact certificate at the vehicle's robot radius r: every raw
// point of the cloud inside the map window -- also those the map dropped because their voxel
// already held one -- is at least r from every corridor of the plan. Brute force over all of
// them, on missions drawn by a seeded generator.
TEST(ExactCertificate, FrontEndCorridorsKeepEveryRawPointTheRobotRadiusAway) {
  ASSERT_GT(cloud().size(), 180000u);
  const airframe::Airframe af = airframe::Airframe::paper_default();
  const config::RuntimeConfig rc;
  const scenario::FrontEndReferenceConfig fc =
      config::frontend_config(rc, config::shape_of(af), "");
  const double robot = rc.vehicle.robot_radius;
  const double R = fc.front_end.corridor.robot_radius;
  const unsigned seed = 16;
  SCOPED_TRACE(testing::Message() << "random seed " << seed << ", robot " << robot << ", R " << R);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-8, 8), y(-48, -30), gy(20, 48);
  int corridors = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::Vector3d from(x(rng), y(rng), 1.5), to(x(rng), gy(rng), 1.5);
    if (segment_clearance(cloud(), from, from) < 1.0 || segment_clearance(cloud(), to, to) < 1.0)
      continue;
    mapping::SlidingVoxelMap map(scenario::frontend_map_window(fc),
                                 config::frontend_map_centre(fc, from));
    map.insert(cloud());
    // The raw points inside the map's window (the others never were in the map).
    std::vector<Eigen::Vector3d> in_window;
    const Eigen::Vector3d wlo = map.windowMinCorner(), whi = map.windowMaxCorner();
    for (const auto& q : cloud())
      if ((q.array() >= wlo.array()).all() && (q.array() < whi.array()).all())
        in_window.push_back(q);
    frontend::FrontEnd fe(map, fc.front_end);
    frontend::FrontEndInput in;
    in.position = from;
    in.goal = to;
    const frontend::FrontEndResult res = fe.cycle(in);
    if (!res.plan) continue;
    const frontend::FrontEndPlan& p = *res.plan;
    std::vector<const Corridor*> all;
    for (int i = 0; i < p.num_segments; ++i) all.push_back(&p.corridors[i]);
    if (usable(p.local_corridor_status)) all.push_back(&p.local_corridor);
    for (const Corridor* c : all) {
      for (const Polytope* poly : {&c->full, &c->mpcc}) {
        if (poly->size() == 0) continue;
        ++corridors;
        const double m = min_certificate(*poly, in_window);
        EXPECT_GE(m, robot) << "trial " << trial;
        worst = std::min(worst, m);
      }
    }
  }
  EXPECT_GE(corridors, 6);
  std::printf(
      "front end: %d polytopes, smallest certificate over every raw point in the window: "
      "%.4f m (robot radius %.3f, build radius %.4f)\n",
      corridors, worst, robot, R);
}

}  // namespace
}  // namespace loong::corridor

// Overlap waypoints: closed-form boxes, both modes inside both polytopes on random chained
// corridors, and the no-overlap / bad-input statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "corridor/ciri.hpp"
#include "corridor/overlap_waypoint.hpp"

namespace loong::corridor {
namespace {

Polytope box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Polytope p;
  add_box_faces(lo, hi, p);
  return p;
}

TEST(OverlapWaypoint, BoxesClosedForm) {
  // Overlap [1,2] x [0,1] x [0,1]: largest ball radius 0.5 at (1.5, 0.5, 0.5).
  const Polytope p = box({0, 0, 0}, {2, 1, 1}), q = box({1, 0, 0}, {3, 1, 1});
  const Eigen::Vector3d a(0.2, 0.2, 0.5), b(1.2, 0.5, 0.5), c(2.8, 0.9, 0.5);
  OverlapWaypointFinder f;
  const OverlapWaypoint w = f.find(p, q, a, b, c, WaypointMode::kChebyshevCenter);
  ASSERT_EQ(w.status, WaypointStatus::kOk);
  EXPECT_NEAR((w.point - Eigen::Vector3d(1.5, 0.5, 0.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(w.clearance, 0.5, 1e-9);
  // Seed a->b enters q at x = 1 (y = 0.44); seed b->c leaves p at x = 2 (y = 0.7).
  const OverlapWaypoint m = f.find(p, q, a, b, c, WaypointMode::kSeedOverlapMidpoint);
  ASSERT_EQ(m.status, WaypointStatus::kOk);
  EXPECT_NEAR((m.point - Eigen::Vector3d(1.5, 0.57, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.clearance, 0.43, 1e-12);  // nearest face: y = 1
}

TEST(OverlapWaypoint, DisjointAndBadInput) {
  const Polytope p = box({0, 0, 0}, {1, 1, 1}), q = box({2, 0, 0}, {3, 1, 1});
  OverlapWaypointFinder f;
  const Eigen::Vector3d a(0.5, 0.5, 0.5), b(1.5, 0.5, 0.5), c(2.5, 0.5, 0.5);
  EXPECT_EQ(f.find(p, q, a, b, c, WaypointMode::kChebyshevCenter).status,
            WaypointStatus::kNoOverlap);
  EXPECT_EQ(f.find(p, q, a, b, c, WaypointMode::kSeedOverlapMidpoint).status,
            WaypointStatus::kNoOverlap);
  EXPECT_EQ(f.find(p, Polytope{}, a, b, c, WaypointMode::kChebyshevCenter).status,
            WaypointStatus::kInvalidInput);
  const Eigen::Vector3d nan_v(std::nan(""), 0, 0);
  EXPECT_EQ(f.find(p, q, nan_v, b, c, WaypointMode::kSeedOverlapMidpoint).status,
            WaypointStatus::kInvalidInput);
}

TEST(OverlapWaypoint, InsideBothCorridorsOnRandomChains) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Vector3d lo(-4, -4, -4), hi(4, 4, 4);
  CorridorBuilder builder;
  OverlapWaypointFinder finder;
  Corridor c1, c2;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 120; ++i) pts.push_back(4.0 * Eigen::Vector3d(U(rng), U(rng), U(rng)));
    const Eigen::Vector3d a(-2.5, U(rng), U(rng)), b(0, U(rng), U(rng)), c(2.5, U(rng), U(rng));
    CorridorOptions opt;
    opt.robot_radius = 0.15;
    if (builder.build(a, b, pts, lo, hi, opt, c1) != CorridorStatus::kOk) continue;
    if (builder.build(b, c, pts, lo, hi, opt, c2) != CorridorStatus::kOk) continue;
    for (WaypointMode mode : {WaypointMode::kChebyshevCenter, WaypointMode::kSeedOverlapMidpoint}) {
      const OverlapWaypoint w = finder.find(c1.full, c2.full, a, b, c, mode);
      // Both corridors contain b, so the overlap is never empty.
      ASSERT_EQ(w.status, WaypointStatus::kOk) << "trial " << trial;
      EXPECT_LE(c1.full.max_excess(w.point), 1e-9);
      EXPECT_LE(c2.full.max_excess(w.point), 1e-9);
      if (mode == WaypointMode::kChebyshevCenter) {
        // No point of the overlap is deeper than the Chebyshev centre: b is a candidate.
        const double depth_b = -std::max(c1.full.max_excess(b), c2.full.max_excess(b));
        EXPECT_GE(w.clearance, depth_b - 1e-9);
        EXPECT_NEAR(w.clearance,
                    -std::max(c1.full.max_excess(w.point), c2.full.max_excess(w.point)), 1e-7);
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace loong::corridor

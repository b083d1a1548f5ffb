// Checks shared by the front-end tests: every property the plan promises, asserted numerically.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "frontend/front_end.hpp"

namespace loong::frontend::test {

// Every stored point of the map window (the points the corridors were built from).
inline std::vector<Eigen::Vector3d> all_map_points(const mapping::SlidingVoxelMap& map) {
  std::vector<Eigen::Vector3d> pts;
  map.queryBox(map.windowMinCorner(), map.windowMaxCorner(), pts);
  return pts;
}

// Some face keeps the whole ball B(o, r) outside, for every map point o (exhaustive).
inline void expect_certified(const corridor::Polytope& p, const std::vector<Eigen::Vector3d>& pts,
                             double r, const char* what) {
  ASSERT_GT(p.size(), 0) << what;
  int bad = 0;
  for (const Eigen::Vector3d& o : pts)
    if (p.max_excess(o) < r - 1e-9) ++bad;
  EXPECT_EQ(bad, 0) << what << ": map points within r of the corridor";
}

inline void expect_valid_plan(const mapping::SlidingVoxelMap& map, const FrontEndConfig& cfg,
                              const FrontEndPlan& plan) {
  const std::vector<Eigen::Vector3d> pts = all_map_points(map);
  const double r = cfg.corridor.robot_radius;
  const int K = plan.num_segments;
  ASSERT_GE(K, 1);
  ASSERT_EQ(plan.path.size(), static_cast<std::size_t>(K) + 1);
  EXPECT_LE((plan.path.front() - plan.p_c).norm(), 0.0);
  for (int i = 0; i < K; ++i) {
    const corridor::Corridor& c = plan.corridors[i];
    for (const corridor::Polytope* p : {&c.full, &c.mpcc}) {
      // The seed segment is inside (convexity: both end points suffice).
      EXPECT_TRUE(p->contains(plan.path[i], 1e-9)) << "corridor " << i;
      EXPECT_TRUE(p->contains(plan.path[i + 1], 1e-9)) << "corridor " << i;
      expect_certified(*p, pts, r, "path corridor");
    }
  }
  // Waypoints lie in both adjacent polytopes.
  for (int i = 1; i < K; ++i) {
    EXPECT_TRUE(plan.corridors[i - 1].full.contains(plan.waypoints.col(i), 1e-9)) << i;
    EXPECT_TRUE(plan.corridors[i].full.contains(plan.waypoints.col(i), 1e-9)) << i;
  }
  // The MINCO passes its waypoints at the segment junctions.
  const trajectory::PiecewiseQuintic& traj = plan.trajectory;
  ASSERT_EQ(traj.num_segments(), K);
  for (int i = 0; i < K; ++i) {
    EXPECT_LE((traj.position(traj.start_time(i)) - plan.waypoints.col(i)).norm(), 1e-6) << i;
    EXPECT_NEAR(traj.duration(i), plan.durations(i), 1e-12);
  }
  EXPECT_LE((traj.position(traj.total_duration()) - plan.waypoints.col(K)).norm(), 1e-6);
  // Stage samples: on the polynomial, unit tangent along its velocity, progress non-decreasing
  // and equal to the arc length measured independently (fine polyline of the curve).
  ASSERT_EQ(plan.stages.size(), static_cast<std::size_t>(cfg.horizon_N) + 1);
  double prev_theta = -1.0;
  for (const trajectory::PathSample& s : plan.stages) {
    EXPECT_LE((traj.position(s.time) - s.position).norm(), 1e-6);
    EXPECT_NEAR(s.tangent.norm(), 1.0, 1e-9);
    const Eigen::Vector3d v = traj.velocity(s.time);
    if (v.norm() > 1e-3) {
      EXPECT_LE((v.normalized() - s.tangent).norm(), 1e-6);
    }
    EXPECT_GE(s.theta, prev_theta);
    prev_theta = s.theta;
    double length = 0.0;
    constexpr int kSteps = 4000;
    for (int j = 0; j < kSteps; ++j)
      length +=
          (traj.position(s.time * (j + 1) / kSteps) - traj.position(s.time * j / kSteps)).norm();
    EXPECT_NEAR(s.theta, length, 1e-4 * (1.0 + length));
  }
  // Local corridor of stages 1..G: contains p_c and p_G, certified.
  EXPECT_TRUE(corridor::usable(plan.local_corridor_status));
  EXPECT_TRUE(plan.local_corridor.mpcc.contains(plan.p_c, 1e-9));
  EXPECT_TRUE(plan.local_corridor.mpcc.contains(plan.p_G, 1e-9));
  expect_certified(plan.local_corridor.mpcc, pts, r, "local corridor");
}

// A safe plan: finite numbers everywhere, a non-empty local corridor containing the hold point.
inline void expect_finite_safe_plan(const FrontEndPlan& plan) {
  for (const trajectory::PathSample& s : plan.stages) {
    EXPECT_TRUE(s.position.allFinite());
    EXPECT_TRUE(s.tangent.allFinite());
    EXPECT_NEAR(s.tangent.norm(), 1.0, 1e-9);
  }
  ASSERT_GT(plan.local_corridor.mpcc.size(), 0);
  for (const corridor::Halfspace& h : plan.local_corridor.mpcc.faces) {
    EXPECT_TRUE(h.a.allFinite());
    EXPECT_TRUE(std::isfinite(h.b));
  }
  EXPECT_TRUE(plan.p_c.allFinite());
  EXPECT_TRUE(plan.local_corridor.mpcc.contains(plan.p_c, 1e-9));
}

}  // namespace loong::frontend::test

// Front end on a synthetic map: a wall across y = 0 with a gap at x in [2, 4], and pillars.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "frontend/front_end.hpp"
#include "plan_invariants.hpp"

namespace loong::frontend {
namespace {

constexpr double kGapLo = 2.0, kGapHi = 4.0;

mapping::LocalMapConfig map_config() {
  mapping::LocalMapConfig c;
  c.resolution = 0.1;
  c.window_size = Eigen::Vector3d(20.0, 20.0, 6.0);
  c.inflation_radius = 0.4;  // >= robot radius + resolution * sqrt(3) (see FrontEndConfig)
  return c;
}

// Wall over the full window height (so no path leads over it) plus three pillars.
std::vector<Eigen::Vector3d> wall_with_gap() {
  std::vector<Eigen::Vector3d> pts;
  for (double x = -10.0; x <= 10.0; x += 0.05)
    for (double z = -1.5; z <= 4.5; z += 0.05)
      if (x < kGapLo || x > kGapHi) pts.emplace_back(x, 0.0, z);
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(1.0, -2.5), Eigen::Vector2d(3.5, 2.5), Eigen::Vector2d(-2.0, 3.0)})
    for (int k = 0; k < 40; ++k)
      for (double z = -1.5; z <= 4.5; z += 0.05) {
        const double a = 2.0 * M_PI * k / 40.0;
        pts.emplace_back(c.x() + 0.3 * std::cos(a), c.y() + 0.3 * std::sin(a), z);
      }
  return pts;
}

struct Fixture : ::testing::Test {
  Fixture() : map(map_config(), Eigen::Vector3d(0.0, 0.0, 1.5)) {
    const std::vector<Eigen::Vector3d> pts = wall_with_gap();
    map.insert(pts);
  }
  FrontEndInput input() const {
    FrontEndInput in;
    in.position = Eigen::Vector3d(0.0, -5.0, 1.5);
    in.velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
    in.goal = Eigen::Vector3d(0.0, 5.0, 1.5);
    return in;
  }
  mapping::SlidingVoxelMap map;
  FrontEndConfig cfg;
};

// x where the polyline crosses y = 0 (NaN if it does not).
double crossing_x(const std::vector<Eigen::Vector3d>& path) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d &a = path[i], &b = path[i + 1];
    if ((a.y() < 0.0) != (b.y() < 0.0)) return a.x() + (b.x() - a.x()) * (-a.y()) / (b.y() - a.y());
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST_F(Fixture, FindsPathThroughGapAndPlanKeepsAllInvariants) {
  cfg.max_segments = 20;
  // Going around a 20 m wall needs more than the 20k-node cycle budget (with 20k the search
  // ends at the expanded voxel nearest the goal, in front of the wall: a receding-horizon plan).
  cfg.astar.node_budget = 400000;
  FrontEnd fe(map, cfg);
  const FrontEndResult r = fe.cycle(input());
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  ASSERT_EQ(r.astar_status, mapping::SearchStatus::kFound);
  ASSERT_FALSE(r.plan->braking);
  EXPECT_FALSE(r.holding_previous);
  const double x = crossing_x(r.plan->path);
  EXPECT_GT(x, kGapLo + 0.4);  // inflated gap edges
  EXPECT_LT(x, kGapHi - 0.4);
  test::expect_valid_plan(map, cfg, *r.plan);
  // The whole horizon reached the goal: the path ends at the goal voxel centre.
  EXPECT_LE((r.plan->path.back() - input().goal).norm(), 0.1);
  EXPECT_GT(r.timings.total_ms, 0.0);
  EXPECT_GE(r.timings.total_ms, r.timings.astar_ms + r.timings.corridors_ms - 1e-9);
}

TEST_F(Fixture, SeedMidpointAblationAndTrajectoryReuseKeepInvariants) {
  cfg.waypoint_mode = corridor::WaypointMode::kSeedOverlapMidpoint;
  FrontEnd fe(map, cfg);
  FrontEndInput in = input();
  const FrontEndResult first = fe.cycle(in);
  ASSERT_EQ(first.status, FrontEndStatus::kOk);
  const Eigen::Vector3d p_G = first.plan->stages[cfg.corridor_G].position;
  // Next cycle: the vehicle moved a little; A* restarts from the previous plan's p_G.
  in.position = first.plan->stages[1].position;
  in.previous_p_G = p_G;
  const FrontEndResult second = fe.cycle(in);
  ASSERT_EQ(second.status, FrontEndStatus::kOk);
  EXPECT_LE((second.plan->p_G - p_G).norm(), 0.0);  // seed p_c -> previous p_G was usable
  test::expect_valid_plan(map, cfg, *second.plan);
}

TEST_F(Fixture, ReuseSeedThroughAnObstaclePlansFromTheVehicle) {
  FrontEnd fe(map, cfg);
  FrontEndInput in = input();
  const FrontEndResult first = fe.cycle(in);
  ASSERT_EQ(first.status, FrontEndStatus::kOk);
  // The vehicle has strayed next to the pillar at (1, -2.5) and the previous p_G lies behind it:
  // the seed p_c -> p_G passes through the pillar, so no corridor of it exists.
  in.position = Eigen::Vector3d(1.0, -3.5, 1.5);
  in.previous_p_G = Eigen::Vector3d(1.0, -1.5, 1.5);
  const FrontEndResult r = fe.cycle(in);
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  EXPECT_TRUE(r.reuse_dropped);
  EXPECT_FALSE(r.holding_previous);
  EXPECT_LE((r.plan->p_c - in.position).norm(), 0.0);
  EXPECT_GT((r.plan->p_G - *in.previous_p_G).norm(), 0.3);  // not the unusable seed end
  test::expect_valid_plan(map, cfg, *r.plan);
  // The seed a reuse plan would have used is blocked: the pillar (radius 0.3) is on it.
  EXPECT_LT(std::abs(in.position.x() - 1.0), 0.3);
  // Without reuse the same cycle is the plan itself, not a fallback.
  FrontEndConfig no_reuse = cfg;
  no_reuse.trajectory_reuse = false;
  FrontEnd plain(map, no_reuse);
  const FrontEndResult p = plain.cycle(in);
  ASSERT_EQ(p.status, FrontEndStatus::kOk);
  EXPECT_FALSE(p.reuse_dropped);
  ASSERT_EQ(p.plan->path.size(), r.plan->path.size());
  for (std::size_t i = 0; i < p.plan->path.size(); ++i)
    EXPECT_LE((p.plan->path[i] - r.plan->path[i]).norm(), 1e-12) << i;
}

// A vehicle closer to an obstacle than even the fallback radius (a start beside a trunk): the
// first corridor is rebuilt from where the vehicle is, at 90 % of its own clearance, instead of
// "corridor failed" every cycle. The plan starts at the vehicle, the corridor contains it, and
// every point of the pillar is outside the corridor by at least that radius.
TEST_F(Fixture, VehicleInsideTheFallbackRadiusGetsACorridorFromWhereItIs) {
  cfg.corridor.robot_radius = 0.35;
  cfg.fallback_robot_radius = 0.3;
  cfg.trajectory_reuse = false;
  FrontEnd fe(map, cfg);
  FrontEndInput in = input();
  in.position = Eigen::Vector3d(1.0 - 0.3 - 0.25, -2.5, 1.5);  // 0.25 m from the pillar's surface
  in.velocity.setZero();                                       // at rest (a start)
  const FrontEndResult r = fe.cycle(in);
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  EXPECT_FALSE(r.plan->braking);
  const corridor::Polytope& first = r.plan->corridors[0].mpcc;
  ASSERT_GT(first.size(), 0);
  EXPECT_LE(first.max_excess(in.position), 1e-9);
  // The pillar's points (radius 0.3 about (1, -2.5)), each separated by some face by at least
  // 0.9 of the vehicle's clearance (0.25 m, less the points' 0.047 m spacing on the ring).
  for (int k = 0; k < 40; ++k)
    for (double z = 1.0; z <= 2.0; z += 0.05) {
      const double a = 2.0 * M_PI * k / 40.0;
      const Eigen::Vector3d o(1.0 + 0.3 * std::cos(a), -2.5 + 0.3 * std::sin(a), z);
      EXPECT_GE(first.max_excess(o), 0.9 * 0.24) << o.transpose();
    }
}

// The same vehicle in flight (faster than it can stop within the clearance margin at the
// allocation's acceleration): no corridor from where it is; the smaller radius is for a start.
TEST_F(Fixture, VehicleInsideTheFallbackRadiusInFlightGetsNoCorridorFromWhereItIs) {
  cfg.corridor.robot_radius = 0.35;
  cfg.fallback_robot_radius = 0.3;
  cfg.trajectory_reuse = false;
  cfg.allocation.max_acceleration = 10.0;  // stops within 0.05 m from below 1 m/s
  FrontEnd fe(map, cfg);
  FrontEndInput in = input();
  in.position = Eigen::Vector3d(1.0 - 0.3 - 0.25, -2.5, 1.5);
  in.velocity = Eigen::Vector3d(0.0, 0.9, 0.0);
  EXPECT_EQ(fe.cycle(in).status, FrontEndStatus::kOk);
  FrontEnd moving(map, cfg);
  in.velocity = Eigen::Vector3d(0.0, 1.1, 0.0);
  EXPECT_EQ(moving.cycle(in).status, FrontEndStatus::kCorridorFailed);
}

TEST_F(Fixture, NanPositionHoldsPreviousPlan) {
  FrontEnd fe(map, cfg);
  const FrontEndResult good = fe.cycle(input());
  ASSERT_EQ(good.status, FrontEndStatus::kOk);
  const Eigen::Vector3d stage5 = good.plan->stages[5].position;
  FrontEndInput bad = input();
  bad.position.x() = std::numeric_limits<double>::quiet_NaN();
  const FrontEndResult r = fe.cycle(bad);
  EXPECT_EQ(r.status, FrontEndStatus::kInvalidInput);
  EXPECT_TRUE(r.holding_previous);
  EXPECT_EQ(r.plan, good.plan);
  EXPECT_LE((r.plan->stages[5].position - stage5).norm(), 0.0);
  test::expect_finite_safe_plan(*r.plan);
}

TEST_F(Fixture, NanWithoutPreviousPlanBrakes) {
  FrontEnd fe(map, cfg);
  FrontEndInput bad = input();
  bad.velocity.z() = std::numeric_limits<double>::infinity();
  const FrontEndResult r = fe.cycle(bad);
  EXPECT_EQ(r.status, FrontEndStatus::kInvalidInput);
  EXPECT_TRUE(r.plan->braking);
  EXPECT_LE((r.plan->p_c - bad.position).norm(), 0.0);  // position itself was finite
  test::expect_finite_safe_plan(*r.plan);
}

TEST_F(Fixture, GoalInsideObstacleBrakes) {
  FrontEnd fe(map, cfg);
  FrontEndInput in = input();
  in.goal = Eigen::Vector3d(-3.0, 0.0, 1.5);  // in the wall
  const FrontEndResult r = fe.cycle(in);
  EXPECT_EQ(r.status, FrontEndStatus::kGoalInObstacle);
  EXPECT_TRUE(r.plan->braking);
  for (const trajectory::PathSample& s : r.plan->stages)
    EXPECT_LE((s.position - in.position).norm(), 0.0);
  test::expect_finite_safe_plan(*r.plan);
  // The braking corridor is certified against the map as well.
  test::expect_certified(r.plan->local_corridor.mpcc, test::all_map_points(map),
                         cfg.corridor.robot_radius, "braking corridor");
}

TEST(FrontEndNoPath, EnclosedStartGivesNoPathAndBrakes) {
  mapping::SlidingVoxelMap map(map_config(), Eigen::Vector3d(0.0, 0.0, 1.5));
  std::vector<Eigen::Vector3d> shell;  // closed cube shell of side 2 m around the start
  for (double u = -1.0; u <= 1.0; u += 0.05)
    for (double v = -1.0; v <= 1.0; v += 0.05)
      for (int axis = 0; axis < 3; ++axis)
        for (const double side : {-1.0, 1.0}) {
          Eigen::Vector3d p;
          p[axis] = side;
          p[(axis + 1) % 3] = u;
          p[(axis + 2) % 3] = v;
          shell.push_back(p + Eigen::Vector3d(0.0, -5.0, 1.5));
        }
  map.insert(shell);
  FrontEndConfig cfg;
  FrontEnd fe(map, cfg);
  FrontEndInput in;
  in.position = Eigen::Vector3d(0.0, -5.0, 1.5);
  in.goal = Eigen::Vector3d(0.0, 5.0, 1.5);
  const FrontEndResult r = fe.cycle(in);
  EXPECT_EQ(r.status, FrontEndStatus::kNoPath) << to_string(r.status);
  EXPECT_EQ(r.astar_status, mapping::SearchStatus::kNoPath);
  EXPECT_TRUE(r.plan->braking);
  test::expect_finite_safe_plan(*r.plan);
}

TEST(FrontEndConfigTest, BadConfigNamesTheField) {
  mapping::SlidingVoxelMap map(map_config());
  FrontEndConfig cfg;
  cfg.corridor_G = cfg.horizon_N + 1;
  try {
    FrontEnd fe(map, cfg);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("corridor_G"), std::string::npos) << e.what();
  }
}

// Corridor reuse: an unchanged scene reuses the previous plan's corridors; a new obstacle point
// inside a reused corridor must not slip through (re-certification on the current map), checked
// exhaustively against every map point.
TEST_F(Fixture, CorridorReuseIsReCertifiedOnTheCurrentMap) {
  cfg.max_segments = 20;
  cfg.astar.node_budget = 400000;
  FrontEnd fe(map, cfg);
  ASSERT_EQ(fe.cycle(input()).status, FrontEndStatus::kOk);
  const FrontEndResult second = fe.cycle(input());
  ASSERT_EQ(second.status, FrontEndStatus::kOk);
  EXPECT_GT(second.plan->reused_corridors, 0);
  test::expect_valid_plan(map, cfg, *second.plan);

  // A point strictly inside the first corridor, 0.6-1.2 m beside its seed.
  const FrontEndPlan& p2 = *second.plan;
  const corridor::Polytope old = p2.corridors[0].full;
  const Eigen::Vector3d mid = 0.5 * (p2.path[0] + p2.path[1]);
  const Eigen::Vector3d dir = (p2.path[1] - p2.path[0]).normalized();
  const Eigen::Vector3d side = dir.cross(Eigen::Vector3d::UnitZ()).normalized();
  std::vector<Eigen::Vector3d> obstacle;
  for (double off : {1.2, -1.2, 0.9, -0.9, 0.6, -0.6})
    if (old.max_excess(mid + off * side) < -0.05) {
      obstacle.push_back(mid + off * side);
      break;
    }
  ASSERT_EQ(obstacle.size(), 1u) << "no interior test point";
  map.insert(obstacle);
  ASSERT_LT(old.max_excess(obstacle[0]), cfg.corridor.robot_radius);  // old corridor now unsafe
  const FrontEndResult third = fe.cycle(input());
  ASSERT_EQ(third.status, FrontEndStatus::kOk) << to_string(third.status);
  test::expect_valid_plan(map, cfg, *third.plan);  // includes the new point
}

}  // namespace
}  // namespace loong::frontend

// Front end on the SUPER benchmark map: plan from (0,-50,1.5) toward (0,50,1.5).
#include <gtest/gtest.h>

#include <vector>

#include "frontend/front_end.hpp"
#include "plan_invariants.hpp"
#include "sim/pcd.hpp"

namespace loong::frontend {
namespace {

TEST(FrontEndSuperMap, PlansTowardGoalWithAllInvariants) {
  const std::vector<Eigen::Vector3d> cloud =
      sim::load_pcd(LOONG_SOURCE_DIR "/../shared/data/maps/super_random_map_24_6635.pcd");
  ASSERT_GT(cloud.size(), 1000u);
  mapping::LocalMapConfig mcfg;
  mcfg.inflation_radius = 0.4;
  const Eigen::Vector3d start(0.0, -50.0, 1.5), goal(0.0, 50.0, 1.5);
  mapping::SlidingVoxelMap map(mcfg, start);
  map.insert(cloud);
  FrontEndConfig cfg;
  FrontEnd fe(map, cfg);
  FrontEndInput in;
  in.position = start;
  in.goal = goal;
  const FrontEndResult r = fe.cycle(in);
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  ASSERT_FALSE(r.plan->braking);
  // The plan makes progress toward the goal (goal is outside the 40 m window: projected).
  EXPECT_GT(r.plan->path.back().y(), start.y() + 1.0);
  test::expect_valid_plan(map, cfg, *r.plan);
}

}  // namespace
}  // namespace loong::frontend

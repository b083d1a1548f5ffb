// The mission bench behind `loong bench --frontend`: warm-up passes are flown and dropped, the
// collected passes repeat identical work (counts scale with the passes, every cycle timed), the
// totals are thread CPU times that bound the module shares, and bad options are clear errors.
#include "frontend/mission_bench.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::frontend {
namespace {

// Three 0.4 m poles across a 12 m straight mission.
std::vector<Eigen::Vector3d> poles() {
  std::vector<Eigen::Vector3d> pts;
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(0.2, -3.0), Eigen::Vector2d(-0.8, 0.5), Eigen::Vector2d(0.6, 3.5)})
    for (int k = 0; k < 40; ++k)
      for (double z = 0.0; z <= 4.0; z += 0.05) {
        const double a = 2.0 * M_PI * k / 40.0;
        pts.emplace_back(c.x() + 0.4 * std::cos(a), c.y() + 0.4 * std::sin(a), z);
      }
  return pts;
}

MissionBenchOptions short_mission(int warmup, int passes) {
  MissionBenchOptions o;
  o.start = Eigen::Vector3d(0.0, -6.0, 1.5);
  o.goal = Eigen::Vector3d(0.0, 6.0, 1.5);
  o.warmup_passes = warmup;
  o.passes = passes;
  return o;
}

TEST(MissionBench, CollectsThePassesAfterTheWarmUp) {
  const std::vector<Eigen::Vector3d> cloud = poles();
  const MissionBenchTimes one = run_mission_bench(cloud, short_mission(0, 1));
  ASSERT_EQ(one.passes, 1);
  ASSERT_EQ(one.cycles, 12);  // s = 0, 1, ..., 11 m of the 12 m mission in 1 m steps
  ASSERT_GT(one.planned_ok, 0);
  const MissionBenchTimes three = run_mission_bench(cloud, short_mission(2, 3));
  EXPECT_EQ(three.passes, 3);
  EXPECT_EQ(three.cycles, 3 * one.cycles);
  // Each pass starts from a fresh map and front end: the same plans, three times.
  EXPECT_EQ(three.planned_ok, 3 * one.planned_ok);
  EXPECT_EQ(three.segments, 3 * one.segments);
  EXPECT_EQ(three.reused_corridors, 3 * one.reused_corridors);
  for (const std::vector<double>* v : {&three.astar, &three.corridors, &three.waypoints,
                                       &three.minco_alloc, &three.reference, &three.total})
    EXPECT_EQ(v->size(), static_cast<std::size_t>(three.cycles));
  for (int i = 0; i < three.cycles; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    EXPECT_GT(three.total[k], 0.0) << "cycle " << i;
    // The module shares add up to at most the cycle's thread CPU time.
    const double modules = three.astar[k] + three.corridors[k] + three.waypoints[k] +
                           three.minco_alloc[k] + three.reference[k];
    EXPECT_LE(modules, three.total[k] * (1.0 + 1e-9)) << "cycle " << i;
  }
}

TEST(MissionBench, BadPassCountsAreClearErrors) {
  const std::vector<Eigen::Vector3d> cloud = poles();
  const auto message = [&](int warmup, int passes) {
    try {
      run_mission_bench(cloud, short_mission(warmup, passes));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(1, 0).find("passes must be at least 1"), std::string::npos) << message(1, 0);
  EXPECT_NE(message(-1, 1).find("warmup_passes must be non-negative"), std::string::npos)
      << message(-1, 1);
}

}  // namespace
}  // namespace loong::frontend

// The front end with the shipped time-allocation MLP: its durations are used when the MINCO
// through them keeps the limits (within mlp_max_violation), the heuristic is the fallback when it
// does not (and the result says so), and a bad weights file is a clear construction error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontend/front_end.hpp"
#include "plan_invariants.hpp"
#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/time_allocation_weights.hpp"

namespace loong::frontend {
namespace {

const char* kWeights = LOONG_SOURCE_DIR "/runtime/trajectory/weights/timealloc_mlp.bin";

struct MlpFixture : ::testing::Test {
  MlpFixture() : map(map_config(), Eigen::Vector3d(0.0, 0.0, 1.5)) {
    std::vector<Eigen::Vector3d> pts;
    for (const Eigen::Vector2d& c :
         {Eigen::Vector2d(0.2, -1.5), Eigen::Vector2d(-1.0, 2.0), Eigen::Vector2d(1.5, 4.0)})
      for (int k = 0; k < 40; ++k)
        for (double z = -1.5; z <= 4.5; z += 0.05) {
          const double a = 2.0 * M_PI * k / 40.0;
          pts.emplace_back(c.x() + 0.4 * std::cos(a), c.y() + 0.4 * std::sin(a), z);
        }
    map.insert(pts);
    cfg.time_allocation_weights = kWeights;
  }
  static mapping::LocalMapConfig map_config() {
    mapping::LocalMapConfig c;
    c.window_size = Eigen::Vector3d(20.0, 20.0, 6.0);
    c.inflation_radius = 0.4;
    return c;
  }
  static FrontEndInput input() {
    FrontEndInput in;
    in.position = Eigen::Vector3d(0.0, -6.0, 1.5);
    in.velocity = Eigen::Vector3d(0.0, 3.0, 0.0);
    in.goal = Eigen::Vector3d(0.0, 7.0, 1.5);
    return in;
  }
  Eigen::VectorXd heuristic(const FrontEndPlan& p) const {
    Eigen::VectorXd d(p.num_segments);
    EXPECT_EQ(trajectory::heuristic_durations(p.waypoints.leftCols(p.num_segments + 1),
                                              cfg.allocation, d),
              trajectory::Status::kOk);
    return d;
  }
  mapping::SlidingVoxelMap map;
  FrontEndConfig cfg;
};

TEST_F(MlpFixture, UsesTheMlpWhenItKeepsTheLimits) {
  // With yaw free (the default limits) the shipped network's MINCO keeps every limit on this
  // scene with ~25 % to spare, at the default acceptance threshold.
  FrontEnd fe(map, cfg);
  const FrontEndInput in = input();
  const FrontEndResult r = fe.cycle(in);
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  ASSERT_EQ(r.allocation, AllocationSource::kMlp) << "violation " << r.mlp_violation;
  EXPECT_LE(r.mlp_violation, cfg.mlp_max_violation);
  EXPECT_GT(r.mlp_violation, -1.0);
  const FrontEndPlan& p = *r.plan;
  ASSERT_GE(p.num_segments, 2);
  const Eigen::VectorXd d = p.durations.head(p.num_segments);
  // Exactly the network's prediction for (v, a, waypoints relative to p_c).
  trajectory::TimeAllocationMlp net = trajectory::load_time_allocation_weights(kWeights);
  Eigen::VectorXd x(net.num_inputs()), expected(p.num_segments);
  const Eigen::Matrix3Xd rel =
      p.waypoints.middleCols(1, p.num_segments).colwise() - p.waypoints.col(0);
  ASSERT_EQ(net.features(in.velocity, in.acceleration, rel, x), trajectory::Status::kOk);
  ASSERT_EQ(net.predict(x, p.num_segments, expected), trajectory::Status::kOk);
  EXPECT_LE((d - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((d - heuristic(p)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(p.trajectory.total_duration(), d.sum(), 1e-9);
  test::expect_valid_plan(map, cfg, p);
}

TEST_F(MlpFixture, YawHeldAtZeroRejectsThisSceneAndSaysSo) {
  // Read with yaw held at 0, the same MINCO's body z rate exceeds the 0.3 rad/s limit by ~70 %
  // (the banked turn's -pitch' sin(roll)-like term): the fallback, as before the yaw-free check.
  cfg.limits = trajectory::DynamicLimits{};
  ASSERT_EQ(cfg.limits.yaw_mode, trajectory::YawMode::kHeld);
  FrontEnd fe(map, cfg);  // mlp_max_violation = 0.1
  const FrontEndResult r = fe.cycle(input());
  ASSERT_EQ(r.status, FrontEndStatus::kOk);
  EXPECT_GT(r.mlp_violation, cfg.mlp_max_violation);
  EXPECT_EQ(r.allocation, AllocationSource::kMlpFallback);
  EXPECT_LE((r.plan->durations.head(r.plan->num_segments) - heuristic(*r.plan)).norm(), 0.0);
}

TEST_F(MlpFixture, FallsBackToTheHeuristicWhenTheLimitsAreViolated) {
  cfg.limits.max_thrust = 10.5;  // barely above hover: the MLP was trained for 33 m/s^2
  FrontEnd fe(map, cfg);
  const FrontEndResult r = fe.cycle(input());
  ASSERT_EQ(r.status, FrontEndStatus::kOk) << to_string(r.status);
  EXPECT_EQ(r.allocation, AllocationSource::kMlpFallback);
  EXPECT_GT(r.mlp_violation, cfg.mlp_max_violation);
  EXPECT_STREQ(to_string(r.allocation), "heuristic (mlp fallback)");
  const FrontEndPlan& p = *r.plan;
  EXPECT_LE((p.durations.head(p.num_segments) - heuristic(p)).cwiseAbs().maxCoeff(), 0.0);
  test::expect_valid_plan(map, cfg, p);
}

TEST_F(MlpFixture, WithoutWeightsTheHeuristicIsUsed) {
  cfg.time_allocation_weights.clear();
  FrontEnd fe(map, cfg);
  const FrontEndResult r = fe.cycle(input());
  ASSERT_EQ(r.status, FrontEndStatus::kOk);
  EXPECT_EQ(r.allocation, AllocationSource::kHeuristic);
  EXPECT_LE((r.plan->durations.head(r.plan->num_segments) - heuristic(*r.plan)).norm(), 0.0);
}

TEST_F(MlpFixture, BadWeightsFileIsAClearError) {
  cfg.time_allocation_weights = "/nonexistent/timealloc.bin";
  try {
    FrontEnd fe(map, cfg);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/timealloc.bin"), std::string::npos);
  }
  cfg.time_allocation_weights = kWeights;
  cfg.mlp_max_violation = -1.0;
  EXPECT_THROW(FrontEnd(map, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace loong::frontend

// The shipped time-allocation MLP (runtime/trajectory/weights/timealloc_mlp.bin) against the
// Ipopt minimum-time allocation on problems it never saw (drawn here with seed 2027; the weights
// were trained on seed 1), the acceptance criterion:
//   - total time within 10 % of the optimiser's, on average (mean ratio) and in the median;
//   - thrust-limit violation max(0, c/c_max - 1) along the MINCO of the MLP durations at most
//     5 % in the median over the problems (checked on 64 samples per segment). The mean is not
//     asserted: a minority of problems (about one in five on the training run's test split) is
//     predicted too fast and violates far more; the front end catches those with its limit check
//     and falls back to the heuristic. At most a third of the problems may exceed 5 %.
// The problems follow the training distribution, limited to 1..6 segments so that the 30 Ipopt
// solves stay fast under the sanitiser build.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "trajectory/time_allocation_dataset.hpp"
#include "trajectory/time_allocation_weights.hpp"

namespace loong::trajectory {
namespace {

const char* kWeights = LOONG_SOURCE_DIR "/runtime/trajectory/weights/timealloc_mlp.bin";

TEST(ShippedTimeAllocationMlp, WithinTenPercentOfMinTimeAndThrustViolationAtMostFivePercent) {
  TimeAllocationMlp net = load_time_allocation_weights(kWeights);
  ASSERT_GE(net.max_segments(), 6);
  const SampledLimits limits(DynamicLimits{}, FlatnessMap());  // the limits it was trained for
  MinTimeOptions ipopt;
  ipopt.tolerance = 1e-5;  // as in the training data
  const MinTimeAllocator allocator(limits, ipopt);
  ProblemDistribution dist;
  dist.max_segments = 6;
  DatasetStats stats;
  const std::vector<TimeAllocationSample> held_out =
      make_time_allocation_dataset(dist, allocator, limits, 30, 2027, &stats);
  ASSERT_EQ(held_out.size(), 30u) << stats.attempted << " attempted";

  const ComparisonSummary s = summarise_comparison(net, held_out, limits, 64);
  std::printf(
      "held-out %d problems: T_mlp/T_opt mean %.4f median %.4f; thrust violation mean %.4f "
      "median %.4f max %.4f (%.0f %% over 5 %%); Ipopt %.1f s CPU\n",
      s.problems, s.mean_time_ratio, s.median_time_ratio, s.mean_thrust_violation,
      s.median_thrust_violation, s.max_thrust_violation, 100.0 * s.fraction_thrust_over_5pct,
      stats.cpu_seconds);
  EXPECT_EQ(s.failed, 0);
  EXPECT_NEAR(s.mean_time_ratio, 1.0, 0.10);
  EXPECT_NEAR(s.median_time_ratio, 1.0, 0.10);
  EXPECT_LE(s.median_thrust_violation, 0.05);
  EXPECT_LE(s.fraction_thrust_over_5pct, 1.0 / 3.0);
}

// The criterion can fail: the same network with every duration halved (its log-output bias
// lowered by log 2) misses the time criterion. (Thrust need not be violated then: on many of
// these problems the 0.3 rad/s yaw-rate limit, not thrust, bounds the minimum time.)
TEST(ShippedTimeAllocationMlp, CriterionRejectsAnAllocationThatIsTooFast) {
  TimeAllocationMlp net = load_time_allocation_weights(kWeights);
  TimeAllocationMlp fast = net;
  Eigen::VectorXd theta = fast.parameters();
  theta.tail(fast.num_outputs()).array() += std::log(0.5);  // b3: y = log T
  fast.set_parameters(theta);
  const SampledLimits limits(DynamicLimits{}, FlatnessMap());
  MinTimeOptions ipopt;
  ipopt.tolerance = 1e-5;
  const MinTimeAllocator allocator(limits, ipopt);
  ProblemDistribution dist;
  dist.max_segments = 4;
  const std::vector<TimeAllocationSample> held_out =
      make_time_allocation_dataset(dist, allocator, limits, 6, 99);
  ASSERT_EQ(held_out.size(), 6u);
  const ComparisonSummary ok = summarise_comparison(net, held_out, limits, 64);
  const ComparisonSummary bad = summarise_comparison(fast, held_out, limits, 64);
  EXPECT_NEAR(bad.mean_time_ratio, 0.5 * ok.mean_time_ratio, 1e-3 * ok.mean_time_ratio);
  EXPECT_GT(std::abs(bad.mean_time_ratio - 1.0), 0.10);
  EXPECT_GE(bad.mean_thrust_violation, ok.mean_thrust_violation);
}

}  // namespace
}  // namespace loong::trajectory

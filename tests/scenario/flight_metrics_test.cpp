// Flight metrics on synthetic logs, against hand computation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scenario/flight_metrics.hpp"

namespace loong::scenario {
namespace {

TrialSample sample(double t, Eigen::Vector3d p, Eigen::Vector3d v, double thrust, double clear,
                   double compute_ms) {
  TrialSample s;
  s.time = t;
  s.position = p;
  s.velocity = v;
  s.thrust_sum = thrust;
  s.clearance = clear;
  s.compute_ms = compute_ms;
  return s;
}

// A 3-4-5 flight: (0,0,0) -> (3,0,0) -> (3,4,0) in 2 s; speeds 0, 5, 2; thrusts 10, 30, 20 N.
TrialLog three_four_five() {
  TrialLog log;
  log.samples.push_back(sample(0.0, {0, 0, 0}, {0, 0, 0}, 10.0, 2.0, 0.0));
  log.samples.push_back(sample(1.0, {3, 0, 0}, {3, 4, 0}, 30.0, 0.5, 1.0));
  log.samples.push_back(sample(2.0, {3, 4, 0}, {0, 2, 0}, 20.0, 1.5, 3.0));
  log.samples[1].body_rate = {1.0, -2.0, 0.1};
  log.samples[2].body_rate = {-4.0, 0.5, -0.2};
  log.samples[1].has_corridor = true;
  log.samples[1].corridor_excess = 0.005;
  log.samples[2].has_corridor = true;
  log.samples[2].corridor_excess = 0.05;
  log.samples[2].fallback = true;
  log.outcome = TrialOutcome::kGoal;
  log.end_time = 2.0;
  return log;
}

MetricLimits limits() {
  MetricLimits l;
  l.mass = 2.0;
  l.thrust_sum_max = 40.0;
  l.body_rate_max = {10.0, 10.0, 0.5};
  l.corridor_tolerance = 0.01;
  return l;
}

TEST(FlightMetrics, TrialMetricsMatchHandComputation) {
  const TrialMetrics m = compute_trial_metrics(three_four_five(), limits());
  EXPECT_TRUE(m.success);
  EXPECT_DOUBLE_EQ(m.flight_time, 2.0);
  EXPECT_DOUBLE_EQ(m.path_length, 7.0);  // 3 + 4
  EXPECT_DOUBLE_EQ(m.avg_speed, 3.5);
  EXPECT_DOUBLE_EQ(m.peak_speed, 5.0);
  EXPECT_EQ(m.cycles, 2);
  EXPECT_DOUBLE_EQ(m.compute_ms_mean, 2.0);
  EXPECT_DOUBLE_EQ(m.compute_ms_p99, 3.0);
  EXPECT_DOUBLE_EQ(m.compute_ms_max, 3.0);
  EXPECT_DOUBLE_EQ(m.min_clearance, 0.5);
  EXPECT_DOUBLE_EQ(m.max_thrust_ratio, 30.0 / 40.0);
  EXPECT_DOUBLE_EQ(m.max_collective, 15.0);
  EXPECT_DOUBLE_EQ(m.max_body_rate.x(), 4.0);
  EXPECT_DOUBLE_EQ(m.max_body_rate.y(), 2.0);
  EXPECT_DOUBLE_EQ(m.max_body_rate.z(), 0.2);
  EXPECT_DOUBLE_EQ(m.max_body_rate_ratio, 0.4);  // max(4/10, 2/10, 0.2/0.5)
  EXPECT_EQ(m.corridor_cycles, 2);
  EXPECT_EQ(m.corridor_violations, 1);  // 0.05 > 0.01, 0.005 is within tolerance
  EXPECT_DOUBLE_EQ(m.max_corridor_excess, 0.05);
  EXPECT_EQ(m.fallback_cycles, 1);
}

TEST(FlightMetrics, PercentileIsNearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_DOUBLE_EQ(percentile(v, 0.99), 99.0);
  EXPECT_DOUBLE_EQ(percentile(v, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(percentile({7.0}, 0.99), 7.0);
  v.push_back(1000.0);  // 101 values: rank ceil(99.99) = 100 -> the 100th smallest
  EXPECT_DOUBLE_EQ(percentile(v, 0.99), 100.0);
  EXPECT_DOUBLE_EQ(percentile({}, 0.5), 0.0);
}

TEST(FlightMetrics, CampaignAveragesSuccessesAndPoolsCycles) {
  TrialLog ok = three_four_five();
  TrialLog crash = three_four_five();
  crash.outcome = TrialOutcome::kCollision;
  crash.end_time = 1.0;
  crash.samples.resize(2);
  crash.samples[1].compute_ms = 9.0;
  crash.samples[1].clearance = 0.1;
  const std::vector<TrialLog> logs{ok, crash, ok};
  std::vector<TrialMetrics> m;
  for (const auto& l : logs) m.push_back(compute_trial_metrics(l, limits()));
  const CampaignMetrics c = aggregate(logs, m);
  EXPECT_EQ(c.trials, 3);
  EXPECT_EQ(c.successes, 2);
  ASSERT_TRUE(c.avg_speed && c.avg_peak_speed && c.avg_flight_time);
  EXPECT_DOUBLE_EQ(*c.avg_speed, 3.5);  // the crash is not averaged in
  EXPECT_DOUBLE_EQ(*c.avg_peak_speed, 5.0);
  EXPECT_DOUBLE_EQ(*c.avg_flight_time, 2.0);
  // Cycles pooled: 1, 3, 9, 1, 3 -> mean 17/5, p99 = max = 9.
  EXPECT_DOUBLE_EQ(c.compute_ms_mean, 17.0 / 5.0);
  EXPECT_DOUBLE_EQ(c.compute_ms_p99, 9.0);
  EXPECT_DOUBLE_EQ(c.min_clearance, 0.1);
  EXPECT_EQ(c.corridor_violations, 2);
  EXPECT_DOUBLE_EQ(c.simulated_time, 5.0);
}

TEST(FlightMetrics, NoSuccessLeavesAveragesEmptyAndEmptyLogIsRejected) {
  TrialLog t = three_four_five();
  t.outcome = TrialOutcome::kTimeLimit;
  const CampaignMetrics c = aggregate({t}, {compute_trial_metrics(t, limits())});
  EXPECT_EQ(c.successes, 0);
  EXPECT_FALSE(c.avg_speed.has_value());
  EXPECT_THROW(compute_trial_metrics(TrialLog{}, limits()), std::invalid_argument);
  MetricLimits bad = limits();
  bad.mass = 0.0;
  EXPECT_THROW(compute_trial_metrics(three_four_five(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace loong::scenario

#include "scenario/flight_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace loong::scenario {

const char* to_string(TrialOutcome o) {
  switch (o) {
    case TrialOutcome::kGoal:
      return "goal";
    case TrialOutcome::kCollision:
      return "collision";
    case TrialOutcome::kSolverFailure:
      return "solver_failure";
    case TrialOutcome::kTimeLimit:
      return "time_limit";
    case TrialOutcome::kPlantFailure:
      return "plant_failure";
  }
  return "unknown";
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  if (!(q > 0.0 && q <= 1.0)) throw std::invalid_argument("percentile: q must be in (0, 1]");
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * double(values.size())));
  return values[std::max<std::size_t>(rank, 1) - 1];
}

TrialMetrics compute_trial_metrics(const TrialLog& log, const MetricLimits& lim) {
  if (log.samples.empty()) throw std::invalid_argument("trial metrics: the log has no samples");
  if (!(lim.mass > 0.0) || !(lim.thrust_sum_max > 0.0) || !(lim.body_rate_max.minCoeff() > 0.0))
    throw std::invalid_argument("trial metrics: mass, thrust_sum_max, body_rate_max must be > 0");
  TrialMetrics m;
  m.success = log.outcome == TrialOutcome::kGoal;
  m.flight_time = log.end_time;
  m.min_clearance = std::numeric_limits<double>::infinity();
  std::vector<double> compute;
  const auto& s = log.samples;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k > 0) {
      m.path_length += (s[k].position - s[k - 1].position).norm();
      compute.push_back(s[k].compute_ms);
      m.mapping_ms_max = std::max(m.mapping_ms_max, s[k].mapping_ms);
      if (s[k].fallback) ++m.fallback_cycles;
      if (s[k].has_corridor) {
        ++m.corridor_cycles;
        m.max_corridor_excess = std::max(m.max_corridor_excess, s[k].corridor_excess);
        if (s[k].corridor_excess > lim.corridor_tolerance) ++m.corridor_violations;
      }
    }
    m.peak_speed = std::max(m.peak_speed, s[k].velocity.norm());
    m.min_clearance = std::min(m.min_clearance, s[k].clearance);
    m.max_thrust_ratio = std::max(m.max_thrust_ratio, s[k].thrust_sum / lim.thrust_sum_max);
    m.max_collective = std::max(m.max_collective, s[k].thrust_sum / lim.mass);
    m.max_body_rate = m.max_body_rate.cwiseMax(s[k].body_rate.cwiseAbs());
  }
  m.max_body_rate_ratio = m.max_body_rate.cwiseQuotient(lim.body_rate_max).maxCoeff();
  m.avg_speed = m.flight_time > 0.0 ? m.path_length / m.flight_time : 0.0;
  m.cycles = static_cast<int>(compute.size());
  if (!compute.empty()) {
    double sum = 0.0;
    for (double c : compute) sum += c;
    m.compute_ms_mean = sum / double(compute.size());
    m.compute_ms_max = *std::max_element(compute.begin(), compute.end());
    m.compute_ms_p99 = percentile(std::move(compute), 0.99);
  }
  return m;
}

CampaignMetrics aggregate(const std::vector<TrialLog>& logs,
                          const std::vector<TrialMetrics>& metrics) {
  if (logs.size() != metrics.size())
    throw std::invalid_argument("aggregate: one metrics record per log is required");
  CampaignMetrics c;
  c.trials = static_cast<int>(logs.size());
  c.min_clearance = std::numeric_limits<double>::infinity();
  double speed = 0.0, peak = 0.0, time = 0.0;
  std::vector<double> compute;
  for (std::size_t t = 0; t < logs.size(); ++t) {
    const TrialMetrics& m = metrics[t];
    if (m.success) {
      ++c.successes;
      speed += m.avg_speed;
      peak += m.peak_speed;
      time += m.flight_time;
    }
    for (std::size_t k = 1; k < logs[t].samples.size(); ++k)
      compute.push_back(logs[t].samples[k].compute_ms);
    c.min_clearance = std::min(c.min_clearance, m.min_clearance);
    c.max_thrust_ratio = std::max(c.max_thrust_ratio, m.max_thrust_ratio);
    c.max_collective = std::max(c.max_collective, m.max_collective);
    c.max_body_rate_ratio = std::max(c.max_body_rate_ratio, m.max_body_rate_ratio);
    c.corridor_violations += m.corridor_violations;
    c.max_corridor_excess = std::max(c.max_corridor_excess, m.max_corridor_excess);
    c.compute_ms_max = std::max(c.compute_ms_max, m.compute_ms_max);
    c.mapping_ms_max = std::max(c.mapping_ms_max, m.mapping_ms_max);
    c.simulated_time += logs[t].end_time;
  }
  if (c.successes > 0) {
    c.avg_speed = speed / c.successes;
    c.avg_peak_speed = peak / c.successes;
    c.avg_flight_time = time / c.successes;
  }
  if (!compute.empty()) {
    double sum = 0.0;
    for (double v : compute) sum += v;
    c.compute_ms_mean = sum / double(compute.size());
    c.compute_ms_p99 = percentile(std::move(compute), 0.99);
  }
  return c;
}

}  // namespace loong::scenario

#include "trajectory/time_allocation_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numbers>
#include <stdexcept>

#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/minco_s3.hpp"

namespace loong::trajectory {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Initial guess for Ipopt: a fast trapezoid profile (the optimiser starts from its feasible
// uniform scaling, so only the shape matters).
constexpr HeuristicAllocationParams kInitialGuess{15.0, 15.0, 0.05};

}  // namespace

WaypointProblem random_frontend_problem(const ProblemDistribution& d, const DynamicLimits& limits,
                                        const FlatnessMap& flatness, std::mt19937& rng) {
  if (d.min_segments < 1 || d.max_segments < d.min_segments || !(d.min_length > 0.0) ||
      d.max_length < d.min_length) {
    throw std::invalid_argument(
        "ProblemDistribution: need 1 <= min_segments <= max_segments and "
        "0 < min_length <= max_length");
  }
  const double deg = std::numbers::pi / 180.0;
  std::uniform_int_distribution<int> count(d.min_segments, d.max_segments);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int k = count(rng);
  WaypointProblem p;
  p.waypoints.resize(3, k + 1);
  p.waypoints.col(0).setZero();
  double heading = 2.0 * std::numbers::pi * unit(rng);  // the net must not learn a direction
  double first_heading = heading;
  for (int i = 1; i <= k; ++i) {
    if (i > 1) {
      heading += std::clamp(d.turn_sigma_deg * normal(rng), -d.max_turn_deg, d.max_turn_deg) * deg;
    } else {
      first_heading = heading;
    }
    const double len = d.min_length * std::pow(d.max_length / d.min_length, unit(rng));
    const double slope = d.climb_sigma * normal(rng);
    const Eigen::Vector3d dir(std::cos(heading), std::sin(heading), slope);
    p.waypoints.col(i) = p.waypoints.col(i - 1) + len * dir.normalized();
  }
  const double speed = d.max_start_speed * unit(rng);
  const double vh = first_heading + d.start_heading_sigma_deg * deg * normal(rng);
  p.v0 = speed * Eigen::Vector3d(std::cos(vh), std::sin(vh), 0.2 * normal(rng)).normalized();
  // Start acceleration: redrawn until the hover-relative thrust is well inside the limits.
  const double lo = limits.min_thrust + 0.05 * (limits.max_thrust - limits.min_thrust);
  const double hi = limits.max_thrust - 0.05 * (limits.max_thrust - limits.min_thrust);
  for (int attempt = 0; attempt < 100; ++attempt) {
    Eigen::Vector3d dir(normal(rng), normal(rng), normal(rng));
    p.a0 = d.max_start_acceleration * unit(rng) * dir.normalized();
    FlatOutput f;
    f.velocity = p.v0;
    f.acceleration = p.a0;
    FlatState s;
    if (flatness.compute(f, &s) == Status::kOk && s.thrust >= lo && s.thrust <= hi) break;
    p.a0.setZero();  // hover thrust plus drag is inside the limits for these speeds
  }
  return p;
}

std::vector<TimeAllocationSample> make_time_allocation_dataset(
    const ProblemDistribution& dist, const MinTimeAllocator& allocator, const SampledLimits& limits,
    int count, unsigned seed, DatasetStats* stats,
    const std::function<void(const TimeAllocationSample&, int, int)>& on_sample) {
  if (count < 0) throw std::invalid_argument("make_time_allocation_dataset: count must be >= 0");
  const double t0 = thread_cpu_seconds();
  std::mt19937 rng(seed);
  std::vector<TimeAllocationSample> out;
  out.reserve(static_cast<std::size_t>(count));
  DatasetStats st;
  // Bounded: a distribution the optimiser cannot solve must not loop forever.
  while (static_cast<int>(out.size()) < count && st.attempted < 4 * count + 100) {
    ++st.attempted;
    TimeAllocationSample s;
    s.problem = random_frontend_problem(dist, limits.limits(), limits.flatness(), rng);
    Eigen::VectorXd guess(s.problem.num_segments());
    if (heuristic_durations(s.problem.waypoints, kInitialGuess, guess) != Status::kOk) continue;
    MinTimeResult r;
    if (allocator.optimize(s.problem, guess, &r) != Status::kOk) continue;
    s.durations = r.durations;
    out.push_back(std::move(s));
    ++st.solved;
    if (on_sample) on_sample(out.back(), static_cast<int>(out.size()), count);
  }
  st.cpu_seconds = thread_cpu_seconds() - t0;
  if (stats != nullptr) *stats = st;
  return out;
}

void dataset_matrices(const TimeAllocationMlp& net, const std::vector<TimeAllocationSample>& data,
                      Eigen::MatrixXd* inputs, Eigen::MatrixXd* log_targets,
                      Eigen::MatrixXd* mask) {
  const auto n = static_cast<Eigen::Index>(data.size());
  inputs->setZero(net.num_inputs(), n);
  log_targets->setZero(net.num_outputs(), n);
  mask->setZero(net.num_outputs(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Status s = net.training_sample(data[static_cast<std::size_t>(i)].problem,
                                         data[static_cast<std::size_t>(i)].durations,
                                         inputs->col(i), log_targets->col(i), mask->col(i));
    if (s != Status::kOk) {
      throw std::invalid_argument(std::string("dataset_matrices: sample ") + std::to_string(i) +
                                  ": " + describe(s));
    }
  }
}

AllocationComparison compare_with_optimum(TimeAllocationMlp& net,
                                          const TimeAllocationSample& sample,
                                          const SampledLimits& limits, int dense) {
  AllocationComparison c;
  const WaypointProblem& p = sample.problem;
  const int k = p.num_segments();
  Eigen::VectorXd x(net.num_inputs()), durations(k);
  const Eigen::Matrix3Xd rel = p.waypoints.rightCols(k).colwise() - p.waypoints.col(0);
  if (net.features(p.v0, p.a0, rel, x) != Status::kOk) return c;
  if (net.predict(x, k, durations) != Status::kOk) return c;
  MincoS3 minco(k);
  if (minco.solve(p.waypoints, durations, p.v0, p.a0, p.vf, p.af) != Status::kOk) return c;
  const PiecewiseQuintic& curve = minco.trajectory();
  double worst_thrust = 0.0;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j <= dense; ++j) {
      const double tau = curve.duration(i) * j / dense;
      FlatOutput f;
      f.velocity = curve.segment_derivative(i, tau, 1);
      f.acceleration = curve.segment_derivative(i, tau, 2);
      f.jerk = curve.segment_derivative(i, tau, 3);
      FlatState s;
      if (limits.flatness().compute(f, &s) != Status::kOk) return c;
      worst_thrust = std::max(worst_thrust, s.thrust / limits.limits().max_thrust - 1.0);
    }
  }
  if (limits.max_violation_dense(curve, dense, &c.max_violation) != Status::kOk) return c;
  c.thrust_violation = worst_thrust;
  c.time_ratio = durations.sum() / sample.durations.sum();
  c.ok = std::isfinite(c.time_ratio);
  return c;
}

ComparisonSummary summarise_comparison(TimeAllocationMlp& net,
                                       const std::vector<TimeAllocationSample>& data,
                                       const SampledLimits& limits, int dense) {
  ComparisonSummary s;
  std::vector<double> ratios, violations;
  for (const TimeAllocationSample& sample : data) {
    ++s.problems;
    const AllocationComparison c = compare_with_optimum(net, sample, limits, dense);
    if (!c.ok) {
      ++s.failed;
      continue;
    }
    ratios.push_back(c.time_ratio);
    violations.push_back(c.thrust_violation);
  }
  s.mean_time_ratio = mean(ratios);
  s.median_time_ratio = median(ratios);
  s.mean_thrust_violation = mean(violations);
  s.median_thrust_violation = median(violations);
  s.max_thrust_violation =
      violations.empty() ? 0.0 : *std::max_element(violations.begin(), violations.end());
  const auto over =
      std::count_if(violations.begin(), violations.end(), [](double v) { return v > 0.05; });
  s.fraction_thrust_over_5pct =
      violations.empty() ? 0.0 : static_cast<double>(over) / static_cast<double>(violations.size());
  return s;
}

}  // namespace loong::trajectory

// Timings of the per-cycle trajectory work (Release build):
//   build/rel/bench/trajectory/trajectory_bench
// Each benchmark runs 30 repetitions and reports the median and p99 of the per-repetition mean
// time per call (a 100 Hz planner cares about the tail, not only the mean).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "trajectory/arc_length_table.hpp"
#include "trajectory/flatness_map.hpp"
#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/min_time_allocation.hpp"
#include "trajectory/minco_s3.hpp"

namespace {

using namespace loong::trajectory;

constexpr int kSegments = 8;

WaypointProblem random_problem(int m) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  WaypointProblem p;
  p.waypoints.resize(3, m + 1);
  p.waypoints.col(0).setZero();
  for (int i = 1; i <= m; ++i) {
    p.waypoints.col(i) =
        p.waypoints.col(i - 1) + Eigen::Vector3d(3.0 + u(rng), 2.0 * u(rng), u(rng));
  }
  return p;
}

Eigen::VectorXd heuristic(const WaypointProblem& p) {
  Eigen::VectorXd d(p.num_segments());
  heuristic_durations(p.waypoints, {5.0, 10.0, 0.1}, d);
  return d;
}

double p99(const std::vector<double>& v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  return s[std::min(s.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(s.size())))];
}

void BM_MincoSolve(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  const Eigen::VectorXd d = heuristic(p);
  MincoS3 minco(16);
  for (auto _ : state) {
    benchmark::DoNotOptimize(minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af));
    benchmark::ClobberMemory();
  }
}

// Solve plus 100 evaluations of p, v, a, j (what the MPCC reference packing and checks need).
void BM_MincoSolveAndEvaluate(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  const Eigen::VectorXd d = heuristic(p);
  MincoS3 minco(16);
  for (auto _ : state) {
    minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af);
    const PiecewiseQuintic& c = minco.trajectory();
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int k = 0; k < 100; ++k) {
      const double t = c.total_duration() * k / 99.0;
      acc += c.position(t) + c.velocity(t) + c.acceleration(t) + c.jerk(t);
    }
    benchmark::DoNotOptimize(acc);
  }
}

void BM_MincoEnergyGradient(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  const Eigen::VectorXd d = heuristic(p);
  MincoS3 minco(16);
  Eigen::Matrix3Xd gq(3, kSegments - 1);
  Eigen::VectorXd gt(kSegments);
  for (auto _ : state) {
    minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af);
    benchmark::DoNotOptimize(minco.energy_gradient(gq, gt));
  }
}

void BM_ArcLengthTableBuild(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  MincoS3 minco(16);
  minco.solve(p.waypoints, heuristic(p), p.v0, p.a0, p.vf, p.af);
  ArcLengthTable table(16, 16);
  for (auto _ : state) benchmark::DoNotOptimize(table.build(minco.trajectory()));
}

// 21 MPCC stages (N = 20) sampled from a built table.
void BM_ArcLengthSampleStages(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  MincoS3 minco(16);
  minco.solve(p.waypoints, heuristic(p), p.v0, p.a0, p.vf, p.af);
  ArcLengthTable table(16, 16);
  table.build(minco.trajectory());
  double thetas[21];
  PathSample out[21];
  for (int k = 0; k < 21; ++k) thetas[k] = 0.5 + 0.45 * k;
  for (auto _ : state) benchmark::DoNotOptimize(table.sample_stages(thetas, 21, out));
}

void BM_HeuristicAllocation(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  Eigen::VectorXd d(kSegments);
  for (auto _ : state) {
    benchmark::DoNotOptimize(heuristic_durations(p.waypoints, {5.0, 10.0, 0.1}, d));
    benchmark::ClobberMemory();
  }
}

void BM_FlatnessMap(benchmark::State& state) {
  FlatnessMap map;
  FlatOutput f;
  f.velocity = Eigen::Vector3d(3.0, 1.0, 0.2);
  f.acceleration = Eigen::Vector3d(2.0, -4.0, 1.0);
  f.jerk = Eigen::Vector3d(10.0, 3.0, -2.0);
  FlatState s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.compute(f, &s));
    benchmark::ClobberMemory();
  }
}

// Offline reference: one Ipopt min-time allocation of 8 segments, 16 samples per segment.
void BM_MinTimeIpopt(benchmark::State& state) {
  const WaypointProblem p = random_problem(kSegments);
  const Eigen::VectorXd d = heuristic(p);
  SampledLimits limits(DynamicLimits{1.0, 25.0, Eigen::Vector3d(10, 10, 3)}, FlatnessMap());
  MinTimeAllocator allocator(limits);
  MinTimeResult r;
  for (auto _ : state) benchmark::DoNotOptimize(allocator.optimize(p, d, &r));
  state.counters["total_s"] = r.total_duration;
  state.counters["scaled_heuristic_s"] = r.initial_total;
  state.counters["ipopt_iter"] = r.iterations;
}

#define LOONG_TRAJ_BENCH(fn)                                                                \
  BENCHMARK(fn)->Repetitions(30)->ReportAggregatesOnly(true)->ComputeStatistics("p99", p99, \
                                                                                benchmark::kTime)

LOONG_TRAJ_BENCH(BM_MincoSolve);
LOONG_TRAJ_BENCH(BM_MincoSolveAndEvaluate);
LOONG_TRAJ_BENCH(BM_MincoEnergyGradient);
LOONG_TRAJ_BENCH(BM_ArcLengthTableBuild);
LOONG_TRAJ_BENCH(BM_ArcLengthSampleStages);
LOONG_TRAJ_BENCH(BM_HeuristicAllocation);
LOONG_TRAJ_BENCH(BM_FlatnessMap);
BENCHMARK(BM_MinTimeIpopt)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

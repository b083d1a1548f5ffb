#include "solver/rti_benchmark.hpp"

#include <algorithm>

namespace loong::solver {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

nlohmann::json RtiBenchmark::to_json() const {
  return {{"cycles", cycles},
          {"rti_median_ms", rti_median_ms},
          {"rti_p99_ms", rti_p99_ms},
          {"rti_max_ms", rti_max_ms},
          {"prep_median_ms", prep_median_ms},
          {"feedback_median_ms", feedback_median_ms},
          {"qp_iterations_median", qp_iterations_median},
          {"qp_iterations_p99", qp_iterations_p99},
          {"qp_iterations_mean", qp_iterations_mean},
          {"prep_share", prep_share},
          {"qp_ms_per_iteration", qp_ms_per_iteration},
          {"failures", failures},
          {"clock", "thread CPU time"}};
}

RtiBenchmark benchmark_rti(MpccSolver& solver, const CircleScenario& scenario, int repeats,
                           const std::vector<double>& x_lo, const std::vector<double>& x_hi,
                           const std::vector<double>& u_lo, const std::vector<double>& u_hi) {
  (void)run_circle(solver, scenario, x_lo, x_hi, u_lo, u_hi);  // warm caches and pages
  std::vector<double> rti, prep, fb, iters, per_iter;
  RtiBenchmark b;
  for (int r = 0; r < repeats; ++r) {
    const CircleRunLog log = run_circle(solver, scenario, x_lo, x_hi, u_lo, u_hi);
    b.failures += log.failures;
    for (std::size_t i = 0; i < log.rti_ms.size(); ++i) {
      rti.push_back(log.rti_ms[i]);
      prep.push_back(log.prep_ms[i]);
      fb.push_back(log.feedback_ms[i]);
      iters.push_back(log.qp_iterations[i]);
      if (log.qp_iterations[i] > 0) per_iter.push_back(log.feedback_ms[i] / log.qp_iterations[i]);
    }
  }
  b.cycles = static_cast<int>(rti.size());
  b.rti_median_ms = quantile(rti, 0.5);
  b.rti_p99_ms = quantile(rti, 0.99);
  b.rti_max_ms = quantile(rti, 1.0);
  b.prep_median_ms = quantile(prep, 0.5);
  b.feedback_median_ms = quantile(fb, 0.5);
  b.qp_iterations_median = quantile(iters, 0.5);
  b.qp_iterations_p99 = quantile(iters, 0.99);
  b.qp_ms_per_iteration = quantile(per_iter, 0.5);
  double sum = 0.0;
  for (const double n : iters) sum += n;
  b.qp_iterations_mean = iters.empty() ? 0.0 : sum / static_cast<double>(iters.size());
  const double step = b.prep_median_ms + b.feedback_median_ms;
  b.prep_share = step > 0.0 ? b.prep_median_ms / step : 0.0;
  return b;
}

}  // namespace loong::solver

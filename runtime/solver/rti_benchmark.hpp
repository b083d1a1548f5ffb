#pragma once
// Speed of one full RTI step (preparation + feedback) on the closed-loop circle workload with the
// corridor active on every corridor stage: the numbers `loong bench --airframe` and
// bench/solver/bench_rti report. Times are thread CPU time (a loaded machine inflates wall time,
// not CPU time), measured by the solver's own phase clock.
#include <nlohmann/json.hpp>

#include "solver/circle_scenario.hpp"

namespace loong::solver {

struct RtiBenchmark {
  int cycles = 0;
  double rti_median_ms = 0.0, rti_p99_ms = 0.0, rti_max_ms = 0.0;
  double prep_median_ms = 0.0, feedback_median_ms = 0.0;
  double qp_iterations_median = 0.0, qp_iterations_p99 = 0.0;
  double qp_iterations_mean = 0.0;  // finer than the median for comparing QP variants
  double prep_share = 0.0;  // preparation (linearisation) / (preparation + feedback), medians
  double qp_ms_per_iteration = 0.0;  // median of feedback time / QP iterations
  int failures = 0;
  nlohmann::json to_json() const;
};

// Runs `repeats` times the scenario (after one untimed warm-up run) and pools the cycles.
RtiBenchmark benchmark_rti(MpccSolver& solver, const CircleScenario& scenario, int repeats,
                           const std::vector<double>& x_lo, const std::vector<double>& x_hi,
                           const std::vector<double>& u_lo, const std::vector<double>& u_hi);

}  // namespace loong::solver

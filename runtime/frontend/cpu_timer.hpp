// Thread CPU time, for per-module timings on a shared machine (wall time includes preemption).
#pragma once

namespace loong::frontend {

// CPU time consumed by the calling thread [ms].
double thread_cpu_ms();

// Monotonic (wall) clock [ms]: a vDSO read, ~0.03 us here.
double monotonic_ms();

// Module timings of one cycle for 2 thread-CPU clock reads. A thread-CPU read is a system call on
// this VM (1.38 us of CPU each, measured, and with page-table isolation and no PCID each one
// also flushes the TLB; one per module boundary cost ~20 us per front-end cycle), a monotonic
// read is not (0.027 us). So the laps are monotonic, and finish() returns the cycle's exact
// thread CPU time together with the factor (CPU / wall over the whole cycle) that turns the laps
// into the modules' shares of it. Only a cycle that was preempted has a factor < 1; its module
// split then follows wall time (the preempted module looks larger), its total stays exact.
class LapTimer {
 public:
  LapTimer() : cpu_start_(thread_cpu_ms()), wall_start_(monotonic_ms()), last_(wall_start_) {}
  // Wall time since the previous lap (or construction) [ms].
  double lap() {
    const double now = monotonic_ms();
    const double d = now - last_;
    last_ = now;
    return d;
  }
  struct Totals {
    double cpu_ms;      // thread CPU time since construction
    double lap_to_cpu;  // multiply a lap by this to get its share of cpu_ms
  };
  Totals finish() const {
    const double cpu = thread_cpu_ms() - cpu_start_;
    const double wall = monotonic_ms() - wall_start_;
    return {cpu, wall > 0.0 ? cpu / wall : 1.0};
  }

 private:
  double cpu_start_, wall_start_, last_;
};

}  // namespace loong::frontend

// Thread CPU time, for per-module timings on a shared machine (wall time includes preemption).
#pragma once

namespace loong::frontend {

// CPU time consumed by the calling thread [ms].
double thread_cpu_ms();

// Consecutive module timings from one clock read per boundary: a thread-CPU clock read is a
// system call here (~1.3 us on this VM, measured), and a start and an end read per module cost
// ~20 us per front-end cycle. lap() returns the time since the previous lap (or construction).
class LapTimer {
 public:
  LapTimer() : last_(thread_cpu_ms()), start_(last_) {}
  double lap() {
    const double now = thread_cpu_ms();
    const double d = now - last_;
    last_ = now;
    return d;
  }
  // Time from construction to the last lap (no clock read).
  double total_at_last_lap() const { return last_ - start_; }

 private:
  double last_, start_;
};

}  // namespace loong::frontend

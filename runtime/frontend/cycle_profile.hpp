// Where a control cycle's time goes, per phase, for `loong sim --profile`. The scenario runner
// points the thread's active profile at a record before each controller step and reads it after;
// the modules add their phases' times to it. With no active profile (tests, `loong plan`, an
// embedder) recording is a branch on a null pointer: the modules need no profiling switch and
// no dependency on the runner.
//
// Phases are timed with the monotonic clock (a vDSO read; a thread-CPU read is a system call,
// see cpu_timer.hpp). The runner scales them by the step's CPU/wall ratio, like LapTimer, so
// a preempted cycle's phases add up to at most its thread CPU time. Header-only: the solver,
// front-end and scenario libraries record without linking each other.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>

namespace loong::frontend {

enum class CyclePhase : int {
  kMapInsert,  // sliding voxel map: re-centre and insert the frame
  kRayQueue,   // observed space: select the frame's rays
  kRayTrace,   // observed space: trace queued rays
  kAstar,      // front end modules (FrontEndTimings)
  kShorten,
  kCorridors,
  kWaypoints,
  kAllocation,
  kMinco,
  kReference,
  kObservedLength,  // path and observed-length walk of the reference source
  kPreparation,     // SQP-RTI preparation (linearisation, condensing)
  kFeedback,        // SQP-RTI feedback (the QP)
  kCount
};

inline constexpr std::array<const char*, static_cast<std::size_t>(CyclePhase::kCount)>
    kCyclePhaseNames{"map_insert", "ray_queue",  "ray_trace",  "astar", "shorten",
                     "corridors",  "waypoints",  "allocation", "minco", "reference",
                     "observed",   "qp_prepare", "qp_feedback"};

struct CycleProfile {
  std::array<double, static_cast<std::size_t>(CyclePhase::kCount)> ms{};  // wall ms per phase
  int qp_iterations = 0;     // IPM iterations of the cycle's QP
  int astar_expansions = 0;  // A* nodes expanded this cycle
  int rays_traced = 0;       // observed-space rays traced this cycle
  int corridors_built = 0;   // corridors inflated (not reused) this cycle
  void clear() { *this = CycleProfile{}; }
};

// The profile the calling thread's current cycle records into (nullptr: none).
inline thread_local CycleProfile* active_cycle_profile = nullptr;

inline double profile_clock_ms() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double, std::milli>(clock::now().time_since_epoch()).count();
}

inline void record_phase(CyclePhase p, double ms) {
  if (CycleProfile* c = active_cycle_profile) c->ms[static_cast<std::size_t>(p)] += ms;
}

// Adds the scope's wall time to a phase (no clock read without an active profile).
class PhaseScope {
 public:
  explicit PhaseScope(CyclePhase p)
      : phase_(p), start_(active_cycle_profile ? profile_clock_ms() : 0.0) {}
  ~PhaseScope() {
    if (active_cycle_profile) record_phase(phase_, profile_clock_ms() - start_);
  }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;

 private:
  CyclePhase phase_;
  double start_;
};

}  // namespace loong::frontend

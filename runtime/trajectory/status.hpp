// Status codes of the trajectory module. The hot-path functions (MINCO solve, arc-length table,
// flatness map) report bad input through these codes instead of throwing, so a planner running at
// 100 Hz can fall back to its previous plan without unwinding.
#pragma once

namespace loong::trajectory {

enum class Status {
  kOk = 0,
  kTooManySegments,      // more segments than the capacity given at construction
  kNoSegments,           // fewer than one segment
  kNonFiniteInput,       // NaN or Inf in waypoints, boundary conditions, durations or limits
  kNonPositiveDuration,  // a segment duration <= 0
  kZeroLengthSegment,    // two consecutive waypoints coincide (time allocation only)
  kInvalidLimits,        // non-positive speed/acceleration/thrust/rate limits
  kSingularSystem,       // zero pivot in the banded factorisation
  kFlatnessSingular,     // thrust direction degenerate (free fall or yaw axis parallel to thrust)
  kNotReady,             // query before a successful build/solve
  kOutOfRange,           // query outside the valid parameter range
  kInfeasible,           // no time scaling meets the limits
  kOptimizerFailed,      // Ipopt did not converge
};

// Human-readable description; static strings, so it never allocates.
const char* describe(Status s);

}  // namespace loong::trajectory

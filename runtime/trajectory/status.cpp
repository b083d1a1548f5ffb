#include "trajectory/status.hpp"

namespace loong::trajectory {

const char* describe(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kTooManySegments:
      return "more segments than the capacity given at construction";
    case Status::kNoSegments:
      return "at least one segment (two waypoints) is required";
    case Status::kNonFiniteInput:
      return "non-finite (NaN/Inf) waypoint, boundary condition, duration or limit";
    case Status::kNonPositiveDuration:
      return "segment durations must be strictly positive";
    case Status::kZeroLengthSegment:
      return "two consecutive waypoints coincide (zero-length segment)";
    case Status::kInvalidLimits:
      return "limits must be finite and strictly positive";
    case Status::kSingularSystem:
      return "singular MINCO system (zero pivot)";
    case Status::kFlatnessSingular:
      return "flatness map singular: thrust direction undefined or parallel to the heading axis";
    case Status::kNotReady:
      return "query before a successful solve/build";
    case Status::kOutOfRange:
      return "query outside the valid range";
    case Status::kInfeasible:
      return "no time scaling satisfies the limits";
    case Status::kOptimizerFailed:
      return "Ipopt failed to converge";
  }
  return "unknown status";
}

}  // namespace loong::trajectory

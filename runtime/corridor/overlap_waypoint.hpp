#pragma once
// Waypoints between consecutive corridors: a point inside both polytopes of adjacent seeds.
// Default (the LOONG front end): the Chebyshev centre of the intersection, i.e. the point of the
// overlap farthest from its boundary. Ablation: the midpoint of the seed overlap, the chord
// between the first point of seed i inside polytope i+1 and the last point of seed i+1 inside
// polytope i (both lie in the intersection, so by convexity does their midpoint).
#include <Eigen/Core>

#include "corridor/chebyshev_center.hpp"
#include "corridor/polytope.hpp"

namespace loong::corridor {

enum class WaypointMode { kChebyshevCenter, kSeedOverlapMidpoint };

enum class WaypointStatus { kOk, kNoOverlap, kInvalidInput };

const char* to_string(WaypointStatus s);

struct OverlapWaypoint {
  WaypointStatus status = WaypointStatus::kInvalidInput;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double clearance = 0.0;  // distance to the overlap's boundary (Chebyshev radius in that mode)
};

// Parameter interval [t0, t1] of s + t (e - s), t in [0, 1], inside p; false if empty.
bool clip_segment(const Polytope& p, const Eigen::Vector3d& s, const Eigen::Vector3d& e, double& t0,
                  double& t1);

class OverlapWaypointFinder {
 public:
  // Polytope p was built from seed a -> b, q from seed b -> c.
  OverlapWaypoint find(const Polytope& p, const Polytope& q, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, const Eigen::Vector3d& c, WaypointMode mode);

 private:
  ChebyshevSolver cheb_;
};

}  // namespace loong::corridor

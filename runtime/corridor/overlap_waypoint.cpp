#include "corridor/overlap_waypoint.hpp"

#include <algorithm>
#include <cmath>

namespace loong::corridor {

namespace {
constexpr double kInsideTol = 1e-9;

double clearance_in(const Polytope& p, const Polytope& q, const Eigen::Vector3d& x) {
  return -std::max(p.max_excess(x), q.max_excess(x));
}
}  // namespace

const char* to_string(WaypointStatus s) {
  switch (s) {
    case WaypointStatus::kOk:
      return "ok";
    case WaypointStatus::kNoOverlap:
      return "no_overlap";
    case WaypointStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

bool clip_segment(const Polytope& p, const Eigen::Vector3d& s, const Eigen::Vector3d& e, double& t0,
                  double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector3d dir = e - s;
  for (const Halfspace& h : p.faces) {
    const double num = h.b - h.a.dot(s);  // a^T (s + t dir) <= b  <=>  t (a^T dir) <= num
    const double den = h.a.dot(dir);
    if (std::abs(den) < 1e-15) {
      if (num < -kInsideTol) return false;
      continue;
    }
    if (den > 0) {
      t1 = std::min(t1, num / den);
    } else {
      t0 = std::max(t0, num / den);
    }
  }
  return t0 <= t1;
}

OverlapWaypoint OverlapWaypointFinder::find(const Polytope& p, const Polytope& q,
                                            const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            const Eigen::Vector3d& c, WaypointMode mode) {
  OverlapWaypoint out;
  if (p.size() == 0 || q.size() == 0 || !a.allFinite() || !b.allFinite() || !c.allFinite())
    return out;
  for (const Polytope* poly : {&p, &q})
    for (const Halfspace& h : poly->faces)
      if (!h.a.allFinite() || !std::isfinite(h.b)) return out;

  if (mode == WaypointMode::kChebyshevCenter) {
    const ChebyshevBall ball = cheb_.center_of_intersection(p, q);
    if (ball.status == ChebyshevStatus::kInvalidInput) return out;
    if (ball.status != ChebyshevStatus::kOk) {
      out.status = WaypointStatus::kNoOverlap;
      return out;
    }
    out.status = WaypointStatus::kOk;
    out.point = ball.center;
    out.clearance = ball.radius;
    return out;
  }

  double u0, u1, v0, v1;
  const bool first = clip_segment(q, a, b, u0, u1);   // part of seed a->b inside q
  const bool second = clip_segment(p, b, c, v0, v1);  // part of seed b->c inside p
  if (!first && !second) {
    out.status = WaypointStatus::kNoOverlap;
    return out;
  }
  const Eigen::Vector3d start =
      first ? Eigen::Vector3d(a + u0 * (b - a)) : Eigen::Vector3d(b + v0 * (c - b));
  const Eigen::Vector3d end =
      second ? Eigen::Vector3d(b + v1 * (c - b)) : Eigen::Vector3d(a + u1 * (b - a));
  out.point = 0.5 * (start + end);
  out.clearance = clearance_in(p, q, out.point);
  out.status = out.clearance >= -kInsideTol ? WaypointStatus::kOk : WaypointStatus::kNoOverlap;
  return out;
}

}  // namespace loong::corridor

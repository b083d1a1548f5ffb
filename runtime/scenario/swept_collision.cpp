#include "scenario/swept_collision.hpp"

#include <algorithm>

namespace loong::scenario {

SweepResult swept_collision(const sim::World& world, const Eigen::Vector3d& a, double da,
                            const Eigen::Vector3d& b, double db, double r) {
  SweepResult out;
  out.min_clearance = std::min(da, db);
  if (da <= r) {
    out.collision = true;
    out.fraction = 0.0;
    return out;
  }
  const double length = (b - a).norm();
  // Interval [s0, s1] of the segment with clearances d0, d1, searched depth-first from the start.
  struct Piece {
    double s0, d0, s1, d1;
  };
  Piece stack[64];
  int top = 0;
  stack[top++] = {0.0, da, 1.0, db};
  while (top > 0) {
    const Piece p = stack[--top];
    const double len = (p.s1 - p.s0) * length;
    if (0.5 * (p.d0 + p.d1 - len) > r) continue;  // certified free
    if (len < 1e-3 || top >= 62) {
      // Too short to split further: the end point decides (its clearance is known).
      if (p.d1 <= r) {
        out.collision = true;
        out.fraction = p.s1;
        return out;
      }
      continue;
    }
    const double sm = 0.5 * (p.s0 + p.s1);
    const double dm = world.distance(a + sm * (b - a));
    out.min_clearance = std::min(out.min_clearance, dm);
    if (dm <= r) {
      out.collision = true;
      out.fraction = sm;
      return out;
    }
    stack[top++] = {sm, dm, p.s1, p.d1};  // second half after the first (LIFO)
    stack[top++] = {p.s0, p.d0, sm, dm};
  }
  if (db <= r) {
    out.collision = true;
    out.fraction = 1.0;
  }
  return out;
}

}  // namespace loong::scenario

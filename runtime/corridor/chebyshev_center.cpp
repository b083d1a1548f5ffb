#include "chebyshev_center.hpp"

namespace loong::corridor {

const char* to_string(ChebyshevStatus s) {
  switch (s) {
    case ChebyshevStatus::kOk:
      return "ok";
    case ChebyshevStatus::kEmpty:
      return "empty";
    case ChebyshevStatus::kUnbounded:
      return "unbounded";
    case ChebyshevStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

void ChebyshevSolver::append(const Polytope& p) {
  for (const Halfspace& h : p.faces) {
    A_.push_back(h.a.x());
    A_.push_back(h.a.y());
    A_.push_back(h.a.z());
    A_.push_back(h.a.norm());
    b_.push_back(h.b);
  }
}

ChebyshevBall ChebyshevSolver::solve() {
  ChebyshevBall out;
  if (b_.empty()) return out;
  const double c[4] = {0.0, 0.0, 0.0, -1.0};  // maximise r
  double x[4];
  const LpStatus st =
      lp_.minimize(4, static_cast<int>(b_.size()), A_.data(), b_.data(), c, x, nullptr);
  if (st == LpStatus::kUnbounded) {
    out.status = ChebyshevStatus::kUnbounded;
    return out;
  }
  if (st != LpStatus::kOptimal) return out;  // r is free, so infeasible only on bad data
  out.center = Eigen::Vector3d(x[0], x[1], x[2]);
  out.radius = x[3];
  out.status = x[3] > 0.0 ? ChebyshevStatus::kOk : ChebyshevStatus::kEmpty;
  return out;
}

ChebyshevBall ChebyshevSolver::center(const Polytope& p) {
  A_.clear();
  b_.clear();
  append(p);
  return solve();
}

ChebyshevBall ChebyshevSolver::center_of_intersection(const Polytope& p, const Polytope& q) {
  A_.clear();
  b_.clear();
  append(p);
  append(q);
  return solve();
}

}  // namespace loong::corridor

#include "ocp/integrator.hpp"

#include <cmath>
#include <string>

#include "airframe/airframe.hpp"
#include "symbolic/substitute.hpp"

namespace loong::ocp {

const char* integrator_name(Integrator integrator) {
  return integrator == Integrator::Euler ? "euler" : "rk4";
}

sym::Mat discretise(const sym::Mat& xdot, const sym::Mat& x, const sym::Mat& u, double dt,
                    Integrator integrator, int steps) {
  (void)u;  // f already depends on u; u is held constant over the step (zero-order hold)
  if (xdot.size() != x.size() || !xdot.is_vector()) {
    throw sym::SymbolicError("discretise: dynamics has " + std::to_string(xdot.size()) +
                             " entries for " + std::to_string(x.size()) + " states");
  }
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw sym::SymbolicError("discretise: time step must be finite and positive, got " +
                             std::to_string(dt));
  }
  if (steps < 1 || steps > airframe::kMaxIntegratorSteps) {
    throw sym::SymbolicError("discretise: sub-steps must be in 1.." +
                             std::to_string(airframe::kMaxIntegratorSteps) + ", got " +
                             std::to_string(steps));
  }
  const sym::Mat xc = x.rows() == xdot.rows() ? x : x.transpose();
  const double h = dt / steps;
  sym::Mat one;  // one sub-step of length h as an expression of x
  if (integrator == Integrator::Euler) {
    one = xc + h * xdot;
  } else {
    const sym::Mat& k1 = xdot;
    sym::Mat k2 = substitute(xdot, x, xc + (0.5 * h) * k1);
    sym::Mat k3 = substitute(xdot, x, xc + (0.5 * h) * k2);
    sym::Mat k4 = substitute(xdot, x, xc + h * k3);
    one = xc + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  // Sub-step i + 1 starts where sub-step i ended: the one-step map composed with itself, still
  // one shared expression graph (u held over the whole stage).
  sym::Mat next = one;
  for (int i = 1; i < steps; ++i) next = substitute(one, x, next);
  return next;
}

}  // namespace loong::ocp

#include "ocp/integrator.hpp"

#include <cmath>
#include <string>

#include "symbolic/substitute.hpp"

namespace loong::ocp {

const char* integrator_name(Integrator integrator) {
  return integrator == Integrator::Euler ? "euler" : "rk4";
}

sym::Mat discretise(const sym::Mat& xdot, const sym::Mat& x, const sym::Mat& u, double dt,
                    Integrator integrator) {
  (void)u;  // f already depends on u; u is held constant over the step (zero-order hold)
  if (xdot.size() != x.size() || !xdot.is_vector()) {
    throw sym::SymbolicError("discretise: dynamics has " + std::to_string(xdot.size()) +
                             " entries for " + std::to_string(x.size()) + " states");
  }
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw sym::SymbolicError("discretise: time step must be finite and positive, got " +
                             std::to_string(dt));
  }
  const sym::Mat xc = x.rows() == xdot.rows() ? x : x.transpose();
  if (integrator == Integrator::Euler) return xc + dt * xdot;
  const sym::Mat& k1 = xdot;
  sym::Mat k2 = substitute(xdot, x, xc + (0.5 * dt) * k1);
  sym::Mat k3 = substitute(xdot, x, xc + (0.5 * dt) * k2);
  sym::Mat k4 = substitute(xdot, x, xc + dt * k3);
  return xc + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace loong::ocp

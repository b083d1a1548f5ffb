#pragma once
// Discretisation of continuous dynamics x' = f(x, u) with the symbolic engine.
//
// Euler: x+ = x + dt f(x, u) (the paper's choice). RK4: the classical four-stage scheme, each
// stage f evaluated at a shifted state by substitution into the one expression graph of f, so the
// model is built once and shared sub-expressions stay shared across the stages. Sub-steps compose
// the one-step map (an agile airframe's fast rotation needs them for RK4 at the MPCC's dt).
// discretise() composes them symbolically, so its graph grows with the steps: the generated
// solver instead emits one sub-step and composes it at run time (ocp/substep_composition.hpp);
// the symbolic composition is the reference of tests and of the validation's Ipopt NLP.
#include "symbolic/matrix.hpp"

namespace loong::ocp {

enum class Integrator { Euler, RK4 };

const char* integrator_name(Integrator integrator);

// x+ as an expression of the symbols x and u: `steps` sub-steps of the scheme, each of length
// dt / steps (RK4's one-step error falls like (dt / steps)^5). `xdot` must have x's size; dt must
// be finite and positive, steps in 1..16. Throws sym::SymbolicError otherwise.
sym::Mat discretise(const sym::Mat& xdot, const sym::Mat& x, const sym::Mat& u, double dt,
                    Integrator integrator, int steps = 1);

}  // namespace loong::ocp

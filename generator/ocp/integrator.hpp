#pragma once
// Discretisation of continuous dynamics x' = f(x, u) with the symbolic engine.
//
// Euler: x+ = x + dt f(x, u) (the paper's choice). RK4: the classical four-stage scheme, each
// stage f evaluated at a shifted state by substitution into the one expression graph of f, so the
// model is built once and shared sub-expressions stay shared across the stages.
#include "symbolic/matrix.hpp"

namespace loong::ocp {

enum class Integrator { Euler, RK4 };

const char* integrator_name(Integrator integrator);

// x+ as an expression of the symbols x and u. `xdot` must have x's size; dt must be finite and
// positive. Throws sym::SymbolicError otherwise.
sym::Mat discretise(const sym::Mat& xdot, const sym::Mat& x, const sym::Mat& u, double dt,
                    Integrator integrator);

}  // namespace loong::ocp

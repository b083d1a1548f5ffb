#pragma once
// The general constraints of the airframe's OCP (OcpProblem::constraints, from the optional
// airframe keys or any row added to the description) in the folder under test:
//
//   constraints.h_max_err         <name>_constr's h vs the rows of the OCP built fresh from the
//                                 same airframe file, evaluated by the interpreter on their
//                                 symbolic expressions (relative, max(1, |h|))
//   constraints.jacobian_max_err  <name>_constr's C = dh/dx, D = dh/du vs central differences of
//                                 the folder's own h (step 1e-6; relative to max(1, |J|))
//
// at every flight state (flight_states.hpp) with its input and zero parameters, plus a seeded
// random perturbation of each. Without constraints in the description: a note, no check.
#include <string>
#include <vector>

#include "ocp/ocp_problem.hpp"
#include "validation/check_report.hpp"
#include "validation/compiled_code.hpp"
#include "validation/flight_states.hpp"

namespace loong::validation {

struct ConstraintCheckTolerances {
  double h = 1e-12;
  double jacobian = 1e-6;  // central differences at step 1e-6: truncation ~1e-10 for these rows
};

// Adds the two checks to `report` (nothing when the problem has no constraints; a failed check
// when the folder lacks <name>_constr). Returns a note for the report.
std::string constraint_checks(const ocp::OcpProblem& problem, const CompiledCode& under,
                              const std::vector<FlightState>& states,
                              const ConstraintCheckTolerances& tol, Report& report);

}  // namespace loong::validation

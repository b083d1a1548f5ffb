#pragma once
// The optimisation half of `loong validate`: every MPCC case solved by the Ipopt reference and by
// the generated SQP (run to convergence), compared in states, inputs and cost; the generated QP
// checked against a UMFPACK KKT solve on the real linearisations. Adds the nlp.* and qp.* checks.
#include <filesystem>
#include <vector>

#include "airframe/airframe.hpp"
#include "validation/compiled_code.hpp"
#include "validation/mpcc_case.hpp"
#include "validation/reference_code.hpp"
#include "validation/validate.hpp"

namespace loong::validation {

void solver_checks(const airframe::Airframe& airframe, const ReferenceCode& ref,
                   const CompiledCode& under, const std::vector<MpccCase>& cases,
                   const ValidateOptions& options, ValidationResult& result);

}  // namespace loong::validation

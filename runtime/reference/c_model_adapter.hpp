#pragma once
// Adapts generated C model functions to the std::function interfaces of the reference tools.
// Generated code uses one calling convention for every function:
//   int f(const double* const* in, double* const* out, double* work)
// with in[0] = x, in[1] = u, in[2] = parameters, out[0] = result, and a non-zero return value
// meaning failure. Jacobians write their CSC values (pattern declared separately) to out[0].

#include <vector>

#include "reference/cvode_integrator.hpp"

namespace loong::reference {

using GeneratedFunction = int (*)(const double* const* in, double* const* out, double* work);

struct GeneratedModel {
  int nx = 0;
  int nu = 0;
  std::vector<double> parameters;  // in[2]
  int work_size = 0;               // doubles of scratch the generated function needs
};

// Each returned callable owns its scratch buffer, so it must not be called concurrently.
// A non-zero return code from the generated function is thrown as std::runtime_error naming it;
// the integrator reports that as a failure.
OdeRhs makeGeneratedRhs(GeneratedFunction f, const GeneratedModel& model);
SparseStateJacobian makeGeneratedSparseJacobian(GeneratedFunction f, const GeneratedModel& model);

}  // namespace loong::reference

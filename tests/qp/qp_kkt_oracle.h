// Independent checks of an OCP QP solution:
//  * solve_fixed_active_set: the full sparse KKT system of the QP with the active set taken from
//    a candidate solution (equalities + active inequalities + active slack bounds), factorised
//    by UMFPACK -- a general sparse LU that knows nothing of the stage structure;
//  * kkt_residuals: stationarity, feasibility, dual feasibility and complementarity evaluated
//    directly from the problem data and a primal-dual point.
#pragma once

#include <string>

#include "qp_problem.h"

namespace loong::qp_test {

struct OracleResult {
  bool ok = false;
  std::string message;
  int n_active = 0;
  Solution sol;  // primal, pi and multipliers of the active constraints (inactive ones 0)
};

OracleResult solve_fixed_active_set(const Problem& p, const Solution& candidate);

struct KktResiduals {
  double stat = 0, dyn = 0, primal = 0, dual = 0, comp = 0;
  double disabled_multiplier = 0;  // max |multiplier| on disabled rows (must be exactly 0)
  double max() const;
};

KktResiduals kkt_residuals(const Problem& p, const Solution& s);

// Max |a - b| over every primal and dual vector of two solutions.
double max_difference(const Solution& a, const Solution& b);
// Max |entry| over the same vectors.
double max_abs(const Solution& a);

}  // namespace loong::qp_test

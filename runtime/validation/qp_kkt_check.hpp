#pragma once
// Independent check of one QP the generated solver built and solved (its lrti_qp_view, delta
// form, conventions of templates/qp/ocp_qp.h):
//  * KKT residuals of the returned primal-dual point, computed from the problem data: stationarity,
//    dynamics, primal and dual feasibility, complementarity (inf-norms);
//  * the same QP solved by UMFPACK as one sparse KKT system with the active set taken from the
//    returned point (a general LU that knows nothing of the stage structure), and the largest
//    difference of the primal solutions (x, u, slacks).
#include <string>

#include "loong_solver_interface.h"

namespace loong::validation {

struct QpKktCheck {
  bool ok = false;                                           // the UMFPACK solve succeeded
  std::string failure;                                       // UMFPACK's status text otherwise
  double stat = 0, dyn = 0, primal = 0, dual = 0, comp = 0;  // absolute
  // max(1, largest |q_k|, |r_k|): stationarity and complementarity are in cost units, and the
  // generated solver stops its QPs relative to this scale (sqp_rti.c), as Ipopt scales its
  // optimality error; dynamics and feasibility are in SI units.
  double gradient_scale = 1.0;
  // max(stat / scale, dyn, primal, dual, comp / scale): the residual the QP's tolerance bounds.
  double max_residual() const;
  double max_solution_diff = 0.0;  // |primal IPM - primal UMFPACK|_inf / max(1, |primal|_inf)
  int n_active = 0;
  int n_dependent = 0;  // active constraints left out as linear combinations of the others
  int dimension = 0;    // of the KKT system
};

QpKktCheck check_qp(const lrti_qp_view& view);

}  // namespace loong::validation

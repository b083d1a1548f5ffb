/*
 * C-only embedding of a generated solver: the SQP-RTI MPCC of airframes/default.yaml (regenerated
 * at build time by loong_add_solver) flies a straight line in closed loop on its own discrete
 * model and prints the progress made.  Everything a flight computer needs is here: one static
 * solver struct, no heap, one RTI (shift, parameters, preparation, x0, feedback) per period.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "loong_default_solver.h"

static loong_default_solver solver; /* ~1 MB: static storage, never the stack */

/* The straight line p(theta) = start + theta * t (exact under linearisation at any stage). */
static void set_path(const double start[3], const double t[3]) {
  int k, i;
  for (k = 0; k <= LRTI_N; ++k) {
    double p[LRTI_NP] = {0};
    const double theta = solver.x[k][LRTI_IDX_THETA];
    p[LRTI_PAR_THETA_HAT] = theta;
    for (i = 0; i < 3; ++i) {
      p[LRTI_PAR_PATH_POINT + i] = start[i] + theta * t[i];
      p[LRTI_PAR_TANGENT + i] = t[i];
    }
    loong_default_set_params(&solver, k, p);
  }
}

/* The plant: one explicit Euler step of the generated continuous model (the MPCC's own
 * discretisation), input u_0 held over the period. */
static void plant_step(double x[LRTI_NX], const double u[LRTI_NU]) {
  double xdot[LRTI_NX];
  const double* in[2];
  double* out[1];
  int i;
  in[0] = x;
  in[1] = u;
  out[0] = xdot;
  loong_default_f(in, out, NULL);
  for (i = 0; i < LRTI_NX; ++i) x[i] += LRTI_DT * xdot[i];
}

int main(void) {
  const double start[3] = {0.0, -50.0, 1.5}, tangent[3] = {0.0, 1.0, 0.0};
  const int steps = 200; /* 6 s */
  double x[LRTI_NX];
  int step, failures = 0, qp_iter = 0;
  loong_default_init(&solver);
  memcpy(x, solver.x[0], sizeof(x)); /* hover */
  memcpy(&x[LRTI_IDX_P], start, sizeof(start));
  loong_default_reset(&solver, x);
  for (step = 0; step < steps; ++step) {
    int status;
    if (step > 0) loong_default_shift(&solver);
    set_path(start, tangent);
    loong_default_preparation(&solver);
    loong_default_set_x0(&solver, x);
    status = loong_default_feedback(&solver);
    if (status != LRTI_STATUS_SOLVED) ++failures;
    qp_iter += solver.stats.qp_iter;
    plant_step(x, solver.u[0]);
  }
  printf("progress %.2f m in %.2f s (final speed %.2f m/s, lateral error %.3f m)\n",
         x[LRTI_IDX_THETA], steps * LRTI_DT, x[LRTI_IDX_V + 1], fabs(x[LRTI_IDX_P]));
  printf("RTI steps not solved: %d, mean QP iterations %.1f\n", failures, (double)qp_iter / steps);
  return failures == 0 ? 0 : 1;
}

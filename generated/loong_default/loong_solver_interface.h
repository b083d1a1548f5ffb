/*
 * loong_solver_interface.h -- the airframe-independent face of a generated loong solver (C99).
 *
 * Every generated solver <name> exports one function
 *     const loong_solver_interface* <name>_interface(void);
 * returning its dimensions, the MPCC state/parameter layout and pointers to its API functions
 * (sqp_rti.h), all taking the solver struct as `void*`. A program that does not know the airframe
 * at compile time (the loong simulator, validation, benchmarks: they dlopen a solver generated
 * at run time) needs only this header; an embedder of one fixed solver uses <name>_solver.h.
 */
#ifndef LOONG_SOLVER_INTERFACE_H
#define LOONG_SOLVER_INTERFACE_H

#include <stddef.h>

#define LOONG_SOLVER_ABI_VERSION 3

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int qp_max_iter;   /* IPM iteration cap per QP (default 50; a warm start gets 2/5) */
  double qp_tol;     /* QP tolerance (default LQP_RTI_TOL): dynamics and inequalities in SI units,
                        and complementarity, stationarity relative to the largest gradient entry */
  int qp_tol_absolute; /* 1: qp_tol is absolute for all four residuals, not relative to the
                          gradient scale for stationarity and complementarity (default 0; the
                          validation's tight solves, where lam*t must be small in cost units) */
  int qp_warm_start; /* 1: warm-start the QP from the shifted multipliers (default 1) */
  double accept_tol; /* QP iterates at the iteration cap with dynamics/inequality residuals below
                        this are still applied (default 1e-4) */
  double slack_tol;  /* corridor slack above this -> SOFTENED (default 1e-6) */
  double kkt_tol;    /* solve(): stop when all four KKT residuals are below (default 1e-9) */
  int exact_hessian; /* solve() only: 1 = Newton SQP on the exact Hessian of the Lagrangian
                        (quadratic convergence, regularised when not convex, see sqp_rti.c),
                        0 = Gauss-Newton (default; feedback() is always Gauss-Newton) */
  int qp_polish;     /* 1: polish every QP solution on its active set (sqp_rti.c), so that it is
                        the QP's exact solution, not a central-path point (default 0) */
} lrti_options;

typedef struct {
  int status;        /* LRTI_STATUS_* of the last feedback()/solve() */
  int qp_status;     /* LQP_STATUS_* of the last QP */
  int qp_iter;       /* IPM iterations of the last QP */
  int qp_iter_total; /* summed over solve()'s SQP iterations */
  int sqp_iter;      /* SQP iterations of the last solve() (1 for feedback()) */
  /* NLP KKT residuals (inf-norms) at the linearisation point of the last preparation(), with
   * the multipliers of the QP before it: stationarity and complementarity divided by kkt_scale
   * (as Ipopt scales its optimality error), dynamics and inequalities absolute (SI units). */
  double kkt_stat, kkt_eq, kkt_ineq, kkt_comp;
  double kkt_scale; /* max(1, largest gradient entry |q_k|, |r_k|) at that point */
  double cost;        /* NLP objective at that point (slack penalties included) */
  double max_slack;   /* largest corridor slack of the last QP */
  int n_slack_active; /* corridor rows with slack > slack_tol */
  double step_inf;    /* inf-norm of the last applied primal step */
  double prep_time, feedback_time; /* seconds of the last phases (needs a clock, see sqp_rti.h) */
  double hess_reg; /* exact-Hessian mode: delta of the last QP's regularisation (0: none; -1 - delta:
                      not convex, the step fell back to the Gauss-Newton Hessian + delta I) */
  int qp_polished; /* 1: the last QP solution was polished on its active set (opts.qp_polish) */
} lrti_stats;

/* Zero-copy view of the QP the last preparation() built (delta form: variables are the steps
 * from the linearisation point) and of its last solution: every pointer addresses a contiguous
 * row-major array of the QP solver (templates/qp/ocp_qp.h) with the dimensions noted. nbx_a, ng_a,
 * ngc_a are max(1, nbx), max(1, ng), max(1, ng_cols) (C99 has no zero-sized arrays). For the
 * validation oracle (SuiteSparse KKT solve) of any generated solver. */
typedef struct {
  int nx, nu, n, nbx, nbx_a, ng, ng_a, ngc, ngc_a, g_first, g_last;
  const int* idxbx;                  /* nbx */
  const double *x0;                  /* nx */
  const double *A, *B, *c;           /* [n][nx][nx], [n][nx][nu], [n][nx] */
  const double *Q, *S, *R, *q, *r;   /* [n+1][nx][nx], [n][nu][nx], [n][nu][nu], [n+1][nx], [n][nu] */
  const double *lbu, *ubu;           /* [n][nu] */
  const unsigned char *mask_lbu, *mask_ubu;
  const double *lbx, *ubx;           /* [n+1][nbx_a] */
  const unsigned char *mask_lbx, *mask_ubx;
  const double *D, *d, *zl, *Zl;     /* [g_last-g_first+1][ng_a][ngc_a], [..][ng_a] x3 */
  const unsigned char* mask_g;
  /* solution */
  const double *x, *u, *pi;          /* [n+1][nx], [n][nu], [n][nx] */
  const double *lam_lbu, *lam_ubu, *lam_lbx, *lam_ubx, *lam_g, *s, *lam_s;
  /* General rows lg - sl <= Cg x + Dg u <= ug + su of every stage k = 0..n (ngen rows per stage,
   * 0: none; ngen_a = max(1, ngen); Dg of stage n unused, sl = su = 0 for a hard row), each side
   * enabled by its mask, soft rows with slack weights zl_gen s + 1/2 Zl_gen s^2 per side: */
  int ngen, ngen_a;
  const double *Cg, *Dg, *lg, *ug; /* [n+1][ngen_a][nx], [n+1][ngen_a][nu], [n+1][ngen_a] x2 */
  const unsigned char *mask_lg, *mask_ug, *soft_gen; /* [n+1][ngen_a] */
  const double *zl_gen, *Zl_gen;                     /* [n+1][ngen_a] */
  /* and their solution (multipliers >= 0, ocp_qp.h's sign convention) */
  const double *lam_lg, *lam_ug, *sl, *su, *lam_sl, *lam_su; /* [n+1][ngen_a] */
} lrti_qp_view;

typedef int (*loong_generated_fn)(const double* const* in, double* const* out, double* work);

typedef struct {
  int abi_version; /* LOONG_SOLVER_ABI_VERSION */
  const char* name;
  int nx, nu, n, np;                   /* states, inputs, horizon, parameters per stage */
  int ng, ng_cols, g_first, g_last;    /* soft rows per stage, their columns, stage range */
  int corridor_last;                   /* G: the corridor uses stages g_first..G of the rows */
  double dt;                           /* stage length [s] */
  size_t solver_size;                  /* bytes of the solver struct (caller allocates) */
  /* MPCC layout: state x = [p q v w f theta v_theta], input u = [df dv_theta],
   * parameters p = [theta_hat, path point (3), unit tangent (3)]. */
  int n_rotors;
  int idx_p, idx_q, idx_v, idx_w, idx_f, idx_theta, idx_vtheta; /* offsets in x */
  int idx_df, idx_dvtheta;                                      /* offsets in u */
  int par_theta_hat, par_path_point, par_tangent;               /* offsets in p */
  double mass, gravity;

  void (*init)(void* s);
  int (*reset)(void* s, const double* x);
  int (*set_x0)(void* s, const double* x0);
  int (*set_params)(void* s, int k, const double* p);
  int (*set_corridor)(void* s, int k, int rows, const double* D, const double* d);
  void (*clear_corridor)(void* s);
  int (*preparation)(void* s);
  int (*feedback)(void* s);
  int (*rti_step)(void* s);
  int (*solve)(void* s, int max_iter);
  void (*shift)(void* s);
  const double* (*x)(const void* s, int k); /* stage k = 0..n, nx values */
  const double* (*u)(const void* s, int k); /* stage k = 0..n-1, nu values */
  const double* (*slack)(const void* s, int k); /* corridor slacks of stage k (ng values) */
  lrti_options* (*options)(void* s);
  const lrti_stats* (*stats)(const void* s);
  void (*set_clock)(void* s, double (*clock)(void));
  void (*qp_view)(const void* s, lrti_qp_view* view);

  /* The continuous model x' = f(x, u) of the same airframe (<name>_model.h), for simulators. */
  loong_generated_fn model_f;      /* in {x, u}, out {xdot} */
  loong_generated_fn model_jac_x;  /* in {x, u}, out {df/dx CSC values} */
  const int* (*model_jac_x_sparsity)(int k); /* k = 0: {rows, cols, colptr[cols+1], rowind} */
  int model_work_size;             /* doubles of work either model function needs */
} loong_solver_interface;

#ifdef __cplusplus
}
#endif

#endif /* LOONG_SOLVER_INTERFACE_H */

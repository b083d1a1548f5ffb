/*
 * sqp_rti.h -- SQP real-time-iteration solver for a stage-wise OCP (C99, no heap, no globals).
 *
 * Include after a config header that defines (the generator writes <name>_config.h):
 *   LRTI_FN(name)          prefix of every public type and function, e.g. loong_default_##name
 *   LRTI_NX, LRTI_NU, LRTI_N, LRTI_NP        states, inputs, horizon, parameters per stage
 *   LRTI_STAGE_EVAL        int f(const double* const* in {x,u,p}, double* const* out
 *                          {F,A,B,Q,S,R,q,r,cost}, double* work)   (generator/ocp/stage_functions)
 *   LRTI_STAGE_WORK        doubles of work the stage function needs (>= 1)
 *   LRTI_TERMINAL_EVAL     int f(in {x,p}, out {Q,q,cost}, work)
 *   LRTI_TERMINAL_WORK
 *   LRTI_STAGE_HESS_EVAL   int f(in {x,u,p,lambda}, out {Q,S,R}, work): Hessian of the stage
 *                          Lagrangian l + lambda'F (exact-Hessian solve()), LRTI_STAGE_HESS_WORK
 *   LRTI_TERMINAL_HESS_EVAL  int f(in {x,p}, out {Q}, work), LRTI_TERMINAL_HESS_WORK
 *   LRTI_NBU, LRTI_IDXBU, LRTI_LBU, LRTI_UBU     input boxes (k = 0..N-1) as brace lists
 *   LRTI_NBX, LRTI_IDXBX, LRTI_LBX, LRTI_UBX     state boxes (k = 1..N), idx increasing
 *   LRTI_NG, LRTI_NG_COLS, LRTI_G_FIRST, LRTI_G_LAST   soft rows D x[0..cols) <= d (corridor)
 *   LRTI_SLACK_L1, LRTI_SLACK_L2                 their slack penalties
 *   LRTI_X_INIT            brace list of NX values: the state of init()'s trajectory (hover)
 *   LRTI_NAME_STRING, LRTI_DT, the MPCC layout LRTI_N_ROTORS, LRTI_IDX_{P,Q,V,W,F,THETA,VTHETA},
 *   LRTI_IDX_{DF,DVTHETA}, LRTI_PAR_{THETA_HAT,PATH_POINT,TANGENT}, LRTI_MASS, LRTI_GRAVITY and
 *   the continuous model LRTI_MODEL_F, LRTI_MODEL_JAC_X, LRTI_MODEL_JAC_X_SPARSITY,
 *   LRTI_MODEL_WORK (for the interface table only)
 *   and the LQP_* macros of ocp_qp.h (the QP solver instance; LQP_FN differs from LRTI_FN).
 *
 * The problem (the OCP of generator/ocp/ocp_problem.hpp, discretised):
 *   min  sum_k l(x_k, u_k, p_k) + l_N(x_N, p_N) + sum slack penalties
 *   s.t. x_0 = x0,  x_{k+1} = F(x_k, u_k),  boxes,  D_k x_k - s_k <= d_k (k in G_FIRST..G_LAST)
 *
 * One control cycle (RTI, Diehl et al.):
 *
 *   static my_solver s;           // large: static storage or caller-owned memory, not the stack
 *   my_init(&s);                  // once: options, hover trajectory, every corridor row off
 *   loop every control period:
 *     my_shift(&s);               // previous plan moved one stage ahead (warm start)
 *     my_set_params(&s, k, p_k);  // k = 0..N, e.g. the path linearised at s.x[k] (progress)
 *     my_set_corridor(&s, k, rows, D, d);   // k = G_FIRST..G_LAST (rows = 0 clears)
 *     my_preparation(&s);         // linearise and build the QP: everything but x0
 *     -- new state estimate arrives --
 *     my_set_x0(&s, x0);
 *     status = my_feedback(&s);   // one QP; s.x, s.u updated (the plan), u0 = s.u[0]
 *
 * my_solve(&s, max_iter) runs full SQP iterations to convergence instead (validation, warm-up).
 *
 * Status (LRTI_STATUS_*): SOLVED; MAX_ITER (QP iteration cap, plan still updated when the
 * iterate is finite and nearly feasible); SOFTENED (solved, but a corridor row or a soft general
 * row needed its slack above opts.slack_tol: the corridor was infeasible or contradictory for the dynamics);
 * NAN_INPUT (x0 or a parameter or corridor datum not finite: nothing is updated);
 * INVALID_ARGUMENT (also: a stage's path tangent LRTI_PAR_TANGENT is neither a unit vector nor
 * zero -- zero marks a fixed point, e.g. past the end of the path: nothing is updated);
 * QP_FAILED (factorisation failure or divergence: nothing is updated); INVALID_ARGUMENT.
 * Whenever the status is NAN_INPUT or QP_FAILED, s.x and s.u keep the previous (shifted) plan,
 * which is finite: the defined fallback output. Right after init it is the hover trajectory
 * LRTI_X_INIT with u = 0. No NaN ever reaches s.x / s.u.
 *
 * Phase times: set s.clock to a function returning seconds (e.g. clock_gettime wrapper); when
 * it is NULL, stats.prep_time / feedback_time stay 0 (the solver has no clock of its own).
 */

/* One solver instance per translation unit: the guard lets ocp_qp.c and sqp_rti.c both
 * include their headers after the config. */
#ifndef LRTI_SQP_RTI_H_INCLUDED
#define LRTI_SQP_RTI_H_INCLUDED

/* IEEE semantics are part of the contract: the data checks test NaN/Inf (v == v, bit patterns)
 * and the results are compared with oracles to 1e-10; -ffast-math breaks both. */
#if defined(__FAST_MATH__)
#error \
    "sqp_rti.h: do not compile with -ffast-math (the solver relies on IEEE NaN/Inf checks and unreordered sums)"
#endif

#if !defined(LRTI_FN) || !defined(LRTI_NX) || !defined(LRTI_NU) || !defined(LRTI_N) || \
    !defined(LRTI_NP) || !defined(LRTI_STAGE_EVAL) || !defined(LRTI_TERMINAL_EVAL)
#error "sqp_rti.h: include the generated <name>_config.h first"
#endif

#include "loong_solver_interface.h"
#include "ocp_qp.h"

#ifndef LRTI_STATUS_CODES_DEFINED
#define LRTI_STATUS_CODES_DEFINED
#define LRTI_STATUS_SOLVED 0
#define LRTI_STATUS_MAX_ITER 1
#define LRTI_STATUS_SOFTENED 2
#define LRTI_STATUS_NAN_INPUT 3
#define LRTI_STATUS_QP_FAILED 4
#define LRTI_STATUS_INVALID_ARGUMENT 5
#endif

/* General constraints lo <= h(x, u, p) <= hi (generator/ocp/constraint_functions.hpp), optional:
 *   LRTI_NGEN rows, LRTI_GEN_EVAL int f(in {x,u,p}, out {h, C, D}, work), LRTI_GEN_WORK,
 *   LRTI_GEN_HESS_EVAL int f(in {x,u,p,mu}, out {Q,S,R}, work) (Hessian of mu'h),
 *   LRTI_GEN_HESS_WORK, and per row (brace lists): LRTI_GEN_FIRST / _LAST (stage range),
 *   LRTI_GEN_HAS_LO / _LO, LRTI_GEN_HAS_HI / _HI (bounds; a side without a bound does not
 *   exist), LRTI_GEN_SOFT, LRTI_GEN_L1, LRTI_GEN_L2 (slack weights of a soft row),
 *   LRTI_GEN_RUNTIME_BOUNDS (1: set_constraint_bounds may change the row's bounds).
 * Model hooks, optional: LRTI_PROJECT_STATE(double* x) maps a stage's state back onto the
 * model's manifold after an RTI step; LRTI_PARAMS_VALID(const double* p) returns 0 for stage
 * parameters the model does not admit (preparation then returns INVALID_ARGUMENT). */
#ifndef LRTI_NGEN
#define LRTI_NGEN 0
#endif
#define LRTI_NGEN_A LQP_MAX1(LRTI_NGEN)
#if LRTI_NGEN > 0
#define LRTI_GEN_WORK_A \
  LQP_MAX1(LRTI_GEN_WORK > LRTI_GEN_HESS_WORK ? LRTI_GEN_WORK : LRTI_GEN_HESS_WORK)
#else
#define LRTI_GEN_WORK_A 1
#endif
#define LRTI_NGS (LRTI_G_LAST - LRTI_G_FIRST + 1)
#define LRTI_NG_A LQP_MAX1(LRTI_NG)
#define LRTI_NGC_A LQP_MAX1(LRTI_NG_COLS)

#ifdef __cplusplus
extern "C" {
#endif

typedef lrti_options LRTI_FN(options);
typedef lrti_stats LRTI_FN(stats);

typedef struct {
  /* The plan: linearisation point before feedback(), the updated solution after it. */
  double x[LRTI_N + 1][LRTI_NX];
  double u[LRTI_N][LRTI_NU];
  double p[LRTI_N + 1][LRTI_NP];             /* stage parameters (set_params) */
  double x0[LRTI_NX];                        /* measured state (set_x0) */
  double D[LRTI_NGS][LRTI_NG_A][LRTI_NGC_A]; /* corridor rows of stage G_FIRST + i */
  double d[LRTI_NGS][LRTI_NG_A];
  int rows[LRTI_NGS];                /* enabled rows per corridor stage */
  double slack[LRTI_NGS][LRTI_NG_A]; /* corridor slacks of the last QP */
  LRTI_FN(options) opts;
  LRTI_FN(stats) stats;
  double (*clock)(void); /* optional, seconds */
  /* Internal. */
  int prepared;         /* 1 after a successful preparation(), 0 after feedback() */
  int input_bad;        /* status of the bad input preparation() found (0: none) */
  int have_multipliers; /* the QP solution holds multipliers worth warm-starting from */
  double stage_work[LQP_MAX1(LRTI_STAGE_WORK)];
  double terminal_work[LQP_MAX1(LRTI_TERMINAL_WORK)];
  double
      hess_work[LQP_MAX1(LRTI_STAGE_HESS_WORK > LRTI_TERMINAL_HESS_WORK ? LRTI_STAGE_HESS_WORK
                                                                        : LRTI_TERMINAL_HESS_WORK)];
  double hess_reg_last; /* exact-Hessian mode: the last regularisation that worked (0: none) */
  /* Active-set polish (opts.qp_polish): the QP as built, the IPM solution, the active set
   * (rows: 1 active with s > 0, 2 active at s = 0) and the multiplier estimates. */
  LQP_FN(data) polish_data;
  LQP_FN(solution) polish_sol;
  unsigned char pa_lbu[LRTI_N][LRTI_NU], pa_ubu[LRTI_N][LRTI_NU];
  unsigned char pa_lbx[LRTI_N + 1][LQP_NBX_A], pa_ubx[LRTI_N + 1][LQP_NBX_A];
  unsigned char pa_g[LRTI_NGS][LRTI_NG_A];
  double py_lbu[LRTI_N][LRTI_NU], py_ubu[LRTI_N][LRTI_NU];
  double py_lbx[LRTI_N + 1][LQP_NBX_A], py_ubx[LRTI_N + 1][LQP_NBX_A];
  double py_g[LRTI_NGS][LRTI_NG_A];
  /* General rows, per stage, row and side (0 lower, 1 upper): 0 inactive, 1 active with its
   * slack > 0 (soft), 2 active at slack 0 (or hard); and the multiplier estimates. */
  unsigned char pa_gen[LRTI_N + 1][LRTI_NGEN_A][2];
  double py_gen[LRTI_N + 1][LRTI_NGEN_A][2];
  /* General constraints: bounds of each stage and row (set_constraint_bounds), the iterate's
   * slacks of soft rows, h at the linearisation point, scratch of the Hessian term. */
  double gen_lo[LRTI_N + 1][LRTI_NGEN_A], gen_hi[LRTI_N + 1][LRTI_NGEN_A];
  double gen_sl[LRTI_N + 1][LRTI_NGEN_A], gen_su[LRTI_N + 1][LRTI_NGEN_A];
  /* The slacks as the last step left them (before preparation() resets them to the smallest that
   * hold the rows): the iterate's, which the KKT measure uses. */
  double gen_kl[LRTI_N + 1][LRTI_NGEN_A], gen_ku[LRTI_N + 1][LRTI_NGEN_A];
  double gen_h[LRTI_N + 1][LRTI_NGEN_A];
  double gen_mu[LRTI_NGEN_A];
  double gen_hq[LRTI_NX][LRTI_NX], gen_hs[LRTI_NU][LRTI_NX], gen_hr[LRTI_NU][LRTI_NU];
  double gen_work[LRTI_GEN_WORK_A];
  double fx[LRTI_NX];             /* F(x_k, u_k) of the last preparation (scratch) */
  double xt[LRTI_N + 1][LRTI_NX]; /* line-search trial point of solve() */
  double ut[LRTI_N][LRTI_NU];
  LQP_FN(solver) qp;
} LRTI_FN(solver);

/* Default options, hover trajectory (LRTI_X_INIT, u = 0), zero parameters, corridor off. */
void LRTI_FN(init)(LRTI_FN(solver) * s);
/* Every stage at x (and u = 0), multipliers cleared: a cold start from a known state. */
int LRTI_FN(reset)(LRTI_FN(solver) * s, const double x[LRTI_NX]);
int LRTI_FN(set_x0)(LRTI_FN(solver) * s, const double x0[LRTI_NX]);
/* Parameters of stage k = 0..N. */
int LRTI_FN(set_params)(LRTI_FN(solver) * s, int k, const double p[LRTI_NP]);
/* Corridor of stage k = G_FIRST..G_LAST: rows <= LRTI_NG rows of D (row-major rows x NG_COLS)
 * and d, meaning D x[0..NG_COLS) <= d. rows = 0 turns the stage's corridor off. */
int LRTI_FN(set_corridor)(LRTI_FN(solver) * s, int k, int rows, const double* D, const double* d);
void LRTI_FN(clear_corridor)(LRTI_FN(solver) * s);
/* Bounds lo <= h_row <= hi of general constraint `row` on stage k (a row of
 * LRTI_GEN_RUNTIME_BOUNDS, k in its stage range; the side a row does not have is ignored).
 * INVALID_ARGUMENT for a constant row, a stage outside its range or lo > hi; NAN_INPUT for a
 * non-finite bound of an existing side. */
int LRTI_FN(set_constraint_bounds)(LRTI_FN(solver) * s, int k, int row, double lo, double hi);
/* Linearise at (s.x, s.u, s.p) and build the QP; computes stats.kkt_* and stats.cost. */
int LRTI_FN(preparation)(LRTI_FN(solver) * s);
/* Solve the prepared QP for s.x0 and apply the step (status above). */
int LRTI_FN(feedback)(LRTI_FN(solver) * s);
/* preparation() + feedback(). */
int LRTI_FN(rti_step)(LRTI_FN(solver) * s);
/* Full SQP: up to max_iter preparation/feedback pairs, stopping at the KKT tolerance (the
 * final preparation measures it). Unlike feedback(), each step is globalised by a backtracking
 * line search on the exact L1 merit function cost + rho * |dynamics residual|_1 (rho above the
 * largest multiplier), so a start far from the optimum does not diverge; after a cold start
 * (init/reset, no multipliers) the first step is taken in full, as an RTI step.
 * With opts.exact_hessian the QP's Q, S, R are the exact Hessian of the Lagrangian at the
 * iterate (multipliers of the previous QP; the first iteration after a cold start stays
 * Gauss-Newton), so the iteration is Newton's method on the KKT conditions and converges
 * quadratically near the solution; where that Hessian is not positive definite on the QP's
 * null space the step falls back to Gauss-Newton (see lrti_qp_solve_regularised in sqp_rti.c).
 * Returns SOLVED, SOFTENED or MAX_ITER (or a failure status). */
int LRTI_FN(solve)(LRTI_FN(solver) * s, int max_iter);
/* Plan one stage ahead: x_k <- x_{k+1}, u_k <- u_{k+1}, last input repeated, last state
 * F(x_{N-1}, u_{N-1}); multipliers and slacks shifted for the QP warm start; parameters and
 * corridor rows shifted as well (the caller usually overwrites them). */
void LRTI_FN(shift)(LRTI_FN(solver) * s);
/* Zero-copy view of the last QP and its solution (validation oracles). */
void LRTI_FN(qp_view)(const LRTI_FN(solver) * s, lrti_qp_view* view);
/* This solver behind the airframe-independent interface (loong_solver_interface.h). */
const loong_solver_interface* LRTI_FN(interface)(void);

#ifdef __cplusplus
}
#endif

#endif /* LRTI_SQP_RTI_H_INCLUDED */

/*
 * ocp_qp.h -- structure-exploiting interior-point solver for the stage-wise OCP QP (C99).
 *
 * Include this header AFTER a config header that defines the dimensions (compile-time macros):
 *
 *   #define LQP_NX 19              states per stage
 *   #define LQP_NU 5               inputs per stage
 *   #define LQP_N 20               horizon (stages 0..N, inputs on 0..N-1)
 *   #define LQP_NBX 5              number of boxed state components (may be 0)
 *   #define LQP_IDXBX {13, 14, 15, 16, 18}   their indices (use {0} when LQP_NBX is 0)
 *   #define LQP_NG 16              soft general rows per stage (may be 0)
 *   #define LQP_NG_COLS 3          D_k touches only the first LQP_NG_COLS state components
 *   #define LQP_G_FIRST 1          first and last stage with general rows (1 <= F <= L <= N)
 *   #define LQP_G_LAST 10
 *   #define LQP_FN(name) mysolver_qp_##name   prefix of every public type and function
 *
 * Build one instance: either a C file `#include "my_config.h"` then `#include "ocp_qp.c"`, or
 * `cc -std=c99 -DLQP_CONFIG_HEADER='"my_config.h"' -c ocp_qp.c`; link with -lm.
 * Optional: LQP_DEFAULT_TOL (default 1e-10), LQP_RTI_TOL (tolerance of rti_options, default
 * 1e-7), LQP_DEFAULT_MAX_ITER (default 50),
 * LQP_REFINE_STEPS (iterative-refinement steps of the corrector, default 2).
 * Optional general rows (default none), on every stage k = 0..N (stage N: the D part unused):
 *   #define LQP_NGEN 2             rows lg <= C_k x_k + D_k u_k <= ug per stage (each side and
 *                                  each row enabled by its mask; per row hard or soft)
 *   #define LQP_GEN_NZCOLS 4       optional: the columns of z = [u; x] any general row touches,
 *   #define LQP_GEN_ZCOLS {13, ...}  so the rows cost O(cols^2) per stage (default: all NU + NX)
 *   A soft row (soft_gen = 1) relaxes each side by its own slack, lg - sl <= C x + D u <= ug + su,
 *   sl, su >= 0, cost zl_gen s + 1/2 Zl_gen s^2 per side. An entry of C or D outside the declared
 *   columns makes solve return LQP_STATUS_INVALID_DATA.
 * Optional sparsity (what a code generator knows, e.g. A = I + dt*J for an Euler step):
 *   #define LQP_A_PATTERN { {0, 0}, {0, 3}, ... }   (row, col) of every nonzero of A_k
 *   #define LQP_B_PATTERN { {13, 0}, ... }          (row, col) of every nonzero of B_k
 *   #define LQP_BA_ENTRIES(E) E(0, 13, 0, 1, 1) ...  optional, with both patterns: the same
 *                                  nonzeros of [B A] (z = [u; x]) in column order, E(n, row,
 *                                  col, first_in_col, last_in_col); the Riccati products become
 *                                  straight-line code over them (what loong generate emits)
 * The same pattern holds on every stage; the Riccati products then cost O(nnz) per stage
 * instead of O(NX^2 (NX + NU)). Either macro may be given alone (the other matrix stays dense).
 * A nonzero data entry outside the pattern, or a pattern index out of range, makes solve return
 * LQP_STATUS_INVALID_DATA.
 * The header may be included once per translation unit; different prefixes let several solvers
 * be linked into one program.
 *
 * Problem (x_0 fixed, all matrices row-major, Q/R read from their LOWER triangle only):
 *
 *   min  sum_{k<N} 1/2 [x;u]' [Q_k S_k'; S_k R_k] [x;u] + q_k'x + r_k'u + 1/2 x_N'Q_N x_N + q_N'x_N
 *        + sum_{soft rows} zl*s + 1/2*Zl*s^2
 *   s.t. x_{k+1} = A_k x_k + B_k u_k + c_k                (multiplier pi_k, k = 0..N-1)
 *        lbu_k <= u_k <= ubu_k                            (k = 0..N-1)
 *        lbx_k <= x_k[IDXBX] <= ubx_k                     (k = 1..N)
 *        D_k x_k[0..NG_COLS) - s_k <= d_k, s_k >= 0       (k = G_FIRST..G_LAST)
 *        lg_k - sl_k <= Cg_k x_k + Dg_k u_k <= ug_k + su_k   (k = 0..N; sl = su = 0 if hard)
 *
 * Sign convention of the multipliers (all inequality multipliers are >= 0):
 *   L = cost + sum pi_k'(A_k x_k + B_k u_k + c_k - x_{k+1}) - lam_lbu'(u - lbu) - lam_ubu'(ubu - u)
 *       - lam_lbx'(x[idx] - lbx) - lam_ubx'(ubx - x[idx]) - lam_g'(d - D x + s) - lam_s's
 *       - lam_lg'(Cg x + Dg u - lg + sl) - lam_ug'(ug - Cg x - Dg u + su) - lam_sl'sl - lam_su'su
 *
 * Usage (one caller-owned struct, no heap, sizeof(LQP_FN(solver)) is a compile-time constant):
 *
 *   static mysolver_qp_solver qp;         // large (hundreds of kB): static or heap, not stack
 *   mysolver_qp_init(&qp);                // zero data, every bound/row disabled, default options
 *   qp.data.x0[i] = ...; qp.data.A[k][i][j] = ...; qp.data.Q[k][i][j] (i >= j) = ...;
 *   qp.data.lbu[k][i] = ...; qp.data.mask_lbu[k][i] = 1;   // masks: 1 enabled, 0 disabled
 *   qp.data.D[k - LQP_G_FIRST][row][col] = ...;            // general rows indexed from G_FIRST
 *   qp.opts.warm_start = 1;               // start from qp.sol (the previous solution)
 *   int status = mysolver_qp_solve(&qp);  // LQP_STATUS_*
 *   qp.sol.u[0][i], qp.sol.x[k][i], qp.sol.pi[k][i], qp.sol.lam_g[..][..], qp.stats.iter ...
 *
 * Disabled bounds/rows cost nothing numerically (their data, even Inf/NaN, is never used).
 * Constant bounds: a state bound of stage 1 on a component that u_0 does not enter (row i of
 * B_0 zero) bounds the constant (A_0 x_0 + c_0)[i]; it is left out (as if disabled: redundant
 * when it holds, unsatisfiable by any input when not) and stats.fixed_bound_violation is the
 * largest violation among such bounds (0 when they all hold).
 * Warm start: qp.sol of the previous solve is the starting point; slacks and multipliers are
 * pushed into the interior by the size of the new residuals (at most 0.1; the soft-row slack
 * s only as far as lam_s * s >= that squared), and if the warm run has not
 * converged after 2*max_iter/5 iterations the solver restarts cold (stats.iter counts both) --
 * unless it has come 1e3 times closer to convergence by then (largest residual in units of its
 * tolerance), in which case it goes on with the rest of the budget. A warm run that does not
 * progress restarts cold sooner (first two steps both < 0.05, or the distance from convergence
 * not down 5x over 5 iterations). Soft rows whose warm multipliers miss the slack weight
 * (lam_g + lam_s far from zl + Zl s: a row newly enabled or changed) get the missing weight first.
 * Tolerances: inf-norms of stationarity, dynamics, inequality residual and max lam*t; the
 * default 1e-10 (absolute) is for validation; an RTI loop runs with 1e-6..1e-8:
 * LQP_FN(rti_options) sets all four to LQP_RTI_TOL, turns the warm start on and makes the two
 * dual-side tolerances (stationarity, lam*t: cost units) relative to the gradient size
 * max(1, |H z + h|_inf) via opts.tol_scaled; dynamics and inequalities stay absolute.
 * On LQP_STATUS_NAN_DATA / _INVALID_DATA / _FACTORIZATION_FAILED, qp.sol is left untouched.
 * On LQP_STATUS_MAX_ITER, qp.sol holds the last iterate (constraints violated by up to
 * stats.res_ineq, dynamics by stats.res_eq).
 */

/* One solver instance per translation unit: the guard lets ocp_qp.c and sqp_rti.c both
 * include their headers after the config. */
#ifndef LQP_OCP_QP_H_INCLUDED
#define LQP_OCP_QP_H_INCLUDED

/* IEEE semantics are part of the contract: the data checks test NaN/Inf (v == v, bit patterns)
 * and the results are compared with oracles to 1e-10; -ffast-math breaks both. */
#if defined(__FAST_MATH__)
#error \
    "ocp_qp.h: do not compile with -ffast-math (the solver relies on IEEE NaN/Inf checks and unreordered sums)"
#endif

#if !defined(LQP_NX) || !defined(LQP_NU) || !defined(LQP_N) || !defined(LQP_NBX) ||              \
    !defined(LQP_IDXBX) || !defined(LQP_NG) || !defined(LQP_NG_COLS) || !defined(LQP_G_FIRST) || \
    !defined(LQP_G_LAST) || !defined(LQP_FN)
#error \
    "ocp_qp.h: define LQP_NX, LQP_NU, LQP_N, LQP_NBX, LQP_IDXBX, LQP_NG, LQP_NG_COLS, \
LQP_G_FIRST, LQP_G_LAST and LQP_FN(name) before including this header"
#endif

#ifndef LQP_STATUS_CODES_DEFINED
#define LQP_STATUS_CODES_DEFINED
#define LQP_STATUS_SOLVED 0               /* all four residuals below tolerance */
#define LQP_STATUS_MAX_ITER 1             /* iteration cap reached */
#define LQP_STATUS_NAN_DATA 2             /* NaN/Inf in the (enabled) data */
#define LQP_STATUS_FACTORIZATION_FAILED 3 /* Riccati Cholesky pivot <= 0 or non-finite */
#define LQP_STATUS_INVALID_DATA                                    \
  4 /* lb > ub on an enabled pair, zl < 0, Zl < 0, A/B off pattern \
     */
#endif

#ifndef LQP_DEFAULT_TOL
#define LQP_DEFAULT_TOL 1e-10
#endif
#ifndef LQP_RTI_TOL
#define LQP_RTI_TOL 1e-7
#endif
#ifndef LQP_DEFAULT_MAX_ITER
#define LQP_DEFAULT_MAX_ITER 50
#endif

/* Zero-sized arrays are not C99: dimensions that may be 0 are allocated with at least 1. */
#define LQP_MAX1(n) ((n) > 0 ? (n) : 1)
#define LQP_NZ (LQP_NU + LQP_NX)
#define LQP_NBX_A LQP_MAX1(LQP_NBX)
#define LQP_NG_A LQP_MAX1(LQP_NG)
#define LQP_NGC_A LQP_MAX1(LQP_NG_COLS)
#define LQP_NGS (LQP_G_LAST - LQP_G_FIRST + 1)
#ifndef LQP_NGEN
#define LQP_NGEN 0
#endif
#define LQP_NGEN_A LQP_MAX1(LQP_NGEN)
/* Inequalities of one stage, stored flat: [lbu | ubu | lbx | ubx | g | lg | ug | s>=0 | sl>=0 |
 * su>=0]; the general-row blocks have LQP_NGEN entries (none without general rows). */
#define LQP_NI (2 * LQP_NU + 2 * LQP_NBX_A + 2 * LQP_NG_A + 4 * LQP_NGEN)

#ifdef __cplusplus
extern "C" {
#endif

/* Problem data, filled by the caller. Row-major; Q, R: only the lower triangle is read.
 * Q[0], q[0] are unused (x_0 is fixed); lbx/ubx/mask_*x row 0 is unused. */
typedef struct {
  double x0[LQP_NX];
  double A[LQP_N][LQP_NX][LQP_NX];
  double B[LQP_N][LQP_NX][LQP_NU];
  double c[LQP_N][LQP_NX];
  double Q[LQP_N + 1][LQP_NX][LQP_NX];
  double S[LQP_N][LQP_NU][LQP_NX];
  double R[LQP_N][LQP_NU][LQP_NU];
  double q[LQP_N + 1][LQP_NX];
  double r[LQP_N][LQP_NU];
  double lbu[LQP_N][LQP_NU];
  double ubu[LQP_N][LQP_NU];
  unsigned char mask_lbu[LQP_N][LQP_NU];
  unsigned char mask_ubu[LQP_N][LQP_NU];
  double lbx[LQP_N + 1][LQP_NBX_A];
  double ubx[LQP_N + 1][LQP_NBX_A];
  unsigned char mask_lbx[LQP_N + 1][LQP_NBX_A];
  unsigned char mask_ubx[LQP_N + 1][LQP_NBX_A];
  /* General soft rows of stage k live at index k - LQP_G_FIRST. */
  double D[LQP_NGS][LQP_NG_A][LQP_NGC_A];
  double d[LQP_NGS][LQP_NG_A];
  double zl[LQP_NGS][LQP_NG_A]; /* L1 slack weight, >= 0 */
  double Zl[LQP_NGS][LQP_NG_A]; /* L2 slack weight, >= 0 */
  unsigned char mask_g[LQP_NGS][LQP_NG_A];
  /* General rows of stage k (k = 0..N; Dg of stage N unused). */
  double Cg[LQP_N + 1][LQP_NGEN_A][LQP_NX];
  double Dg[LQP_N + 1][LQP_NGEN_A][LQP_NU];
  double lg[LQP_N + 1][LQP_NGEN_A];
  double ug[LQP_N + 1][LQP_NGEN_A];
  unsigned char mask_lg[LQP_N + 1][LQP_NGEN_A];
  unsigned char mask_ug[LQP_N + 1][LQP_NGEN_A];
  unsigned char soft_gen[LQP_N + 1][LQP_NGEN_A]; /* 1: soft (slacks), 0: hard */
  double zl_gen[LQP_N + 1][LQP_NGEN_A];          /* L1 / L2 slack weights of a soft row, >= 0 */
  double Zl_gen[LQP_N + 1][LQP_NGEN_A];
} LQP_FN(data);

typedef struct {
  int max_iter;
  double tol_stat, tol_eq, tol_ineq, tol_comp; /* inf-norm tolerances of the four residuals */
  int warm_start;        /* 1: start from sol (pushed into the interior), 0: cold start */
  double warm_start_min; /* warm start pushes slacks/multipliers to at least this value */
  double tau_min;        /* fraction-to-boundary factor (step = tau * max step), e.g. 0.995 */
  int tol_scaled;        /* 1: tol_stat, tol_comp relative to max(1, |H z + h|_inf), 0: absolute */
} LQP_FN(options);

/* Primal-dual solution (also the warm-start point). Disabled entries read 0. */
typedef struct {
  double x[LQP_N + 1][LQP_NX];
  double u[LQP_N][LQP_NU];
  double pi[LQP_N][LQP_NX];
  double lam_lbu[LQP_N][LQP_NU];
  double lam_ubu[LQP_N][LQP_NU];
  double lam_lbx[LQP_N + 1][LQP_NBX_A];
  double lam_ubx[LQP_N + 1][LQP_NBX_A];
  double lam_g[LQP_NGS][LQP_NG_A];
  double s[LQP_NGS][LQP_NG_A];                                         /* slack of the soft rows */
  double lam_s[LQP_NGS][LQP_NG_A];                                     /* multiplier of s >= 0 */
  double lam_lg[LQP_N + 1][LQP_NGEN_A], lam_ug[LQP_N + 1][LQP_NGEN_A]; /* general rows */
  double sl[LQP_N + 1][LQP_NGEN_A], su[LQP_N + 1][LQP_NGEN_A];         /* their slacks */
  double lam_sl[LQP_N + 1][LQP_NGEN_A], lam_su[LQP_N + 1][LQP_NGEN_A];
} LQP_FN(solution);

typedef struct {
  int status;
  int iter;
  double res_stat, res_eq, res_ineq, res_comp; /* inf-norms at the returned point */
  double mu;                                   /* average complementarity */
  double fixed_bound_violation; /* largest violation of a left-out constant stage-1 bound */
} LQP_FN(stats);

/* Internal state; not for the caller. The x parts of the Riccati matrices are rows of LQP_NXP
 * (NX rounded up to a multiple of 4) with zero padding, so every row loop has a fixed length
 * without remainder and vectorises. */
#define LQP_NXP (((LQP_NX) + 3) / 4 * 4)
#define LQP_NZP (((LQP_NZ) + 3) / 4 * 4)
#define LQP_NGCP ((LQP_NGC_A + 3) / 4 * 4)
#define LQP_NGP ((LQP_NG_A + 3) / 4 * 4)
typedef struct {
  double Huu[LQP_N][LQP_NU][LQP_NU];      /* R_k, full symmetric */
  double Hux[LQP_N][LQP_NU][LQP_NXP];     /* S_k (stage 0 too: S_0 x_0 enters the gradient) */
  double Hxx[LQP_N + 1][LQP_NX][LQP_NXP]; /* Q_k, full symmetric (Q_0 unused, zero) */
  /* [B A] stored by columns of z = [u; x]: the entries of column c are ba_ptr[c] ..
   * ba_ptr[c + 1] - 1 with rows ba_row[]; values per stage in ba_val (dense: all
   * entries). */
  int ba_ptr[LQP_NZ + 1];
  int ba_row[LQP_NX * LQP_NZ];
  double ba_val[LQP_N][LQP_NX * LQP_NZ];
  /* [B A] dense for the matrix-vector products (SIMD over padded rows beats a loop of index
   * gathers over the sparse entries): bat[k][c] = column c of [B A] (a row of NXP), bar[k][i] =
   * row i (of LQP_NZP = NZ rounded up to 4), zero padding. */
  double bat[LQP_N][LQP_NZ][LQP_NXP];
  double bar[LQP_N][LQP_NX][LQP_NZP];
  /* Riccati factors of stage k: L11 (lower) and 1/diag, L21' by rows, P_k full symmetric. */
  double Luu[LQP_N][LQP_NU][LQP_NU];
  double Ldinv[LQP_N][LQP_NU];
  double Lxu[LQP_N][LQP_NU][LQP_NXP];
  double P[LQP_N + 1][LQP_NX][LQP_NXP];
  double Pe[LQP_N][LQP_NXP];   /* P_{k+1} e_k of the current iterate (shared by both solves) */
  double Ft[LQP_NZ][LQP_NXP];  /* scratch ([B A]' P_{k+1}) by rows */
  double Fu[LQP_NX][LQP_NU];   /* scratch P_{k+1} B */
  double Fx[LQP_NX][LQP_NXP];  /* scratch P_{k+1} A (padding columns stay zero) */
  double z[LQP_N + 1][LQP_NZ]; /* primal iterate (u_N part unused) */
  double pi[LQP_N][LQP_NX];
  double dz[LQP_N + 1][LQP_NZ];
  double pi_new[LQP_N][LQP_NX];
  double grad[LQP_N + 1][LQP_NZ]; /* gradient of the Newton QP */
  double lt[LQP_N][LQP_NU];
  double pv[LQP_N + 1][LQP_NXP];
  double e[LQP_N][LQP_NX];      /* dynamics residual */
  double h[LQP_N + 1][LQP_NZ];  /* linear cost [r; q]; S_0 x_0 enters via H z_0 */
  double hx[LQP_N + 1][LQP_NZ]; /* H z + h */
  double t[LQP_N + 1][LQP_NI];  /* slacks (s for the s>=0 block) */
  double lam[LQP_N + 1][LQP_NI];
  double m[LQP_N + 1][LQP_NI];   /* enable mask as 0.0 / 1.0 */
  double cst[LQP_N + 1][LQP_NI]; /* constant part of each constraint value c_i */
  double W[LQP_N + 1][LQP_NI];
  double tinv[LQP_N + 1][LQP_NI]; /* 1/t of the current iterate */
  double y[LQP_N + 1][LQP_NI];    /* Newton solve: lam + rc/t - W rp (masked) */
  double rp[LQP_N + 1][LQP_NI];
  double rc[LQP_N + 1][LQP_NI];
  double dt[LQP_N + 1][LQP_NI];
  double dlam[LQP_N + 1][LQP_NI];
  /* The soft rows' D_k of the enabled rows (zero rows for the disabled ones, so that products
   * over all rows need no test and never touch their data), padded to LQP_NGCP columns, and its
   * transpose padded to LQP_NGP rows: D' y and D x as SIMD row combinations. */
  double Dp[LQP_NGS][LQP_NG_A][LQP_NGCP];
  double Dt[LQP_NGS][LQP_NGC_A][LQP_NGP];
  double ga[LQP_NGS][LQP_NG_A]; /* soft-row elimination: a = Zl + W_g + W_s */
  double gb[LQP_NGS][LQP_NG_A]; /*                       b (see ocp_qp.c) */
  double gw[LQP_NGS][LQP_NG_A]; /*                       effective weight on D'D */
  /* General rows: the row [Dg Cg] over z = [u; x] (zero outside LQP_GEN_ZCOLS), the slack
   * elimination of each side (a, b as for the soft rows) and the combined weight on g g'. */
  double gz[LQP_N + 1][LQP_NGEN_A][LQP_NZ];
  double gea[LQP_N + 1][2 * LQP_NGEN_A];
  double geb[LQP_N + 1][2 * LQP_NGEN_A];
  double gew[LQP_N + 1][LQP_NGEN_A];
  double rg[LQP_N + 1][LQP_NZ]; /* iterative refinement: residuals and corrections */
  double re[LQP_N][LQP_NX];
  double ddz[LQP_N + 1][LQP_NZ];
  double dpi[LQP_N][LQP_NX];
  double n_active;   /* number of enabled complementarity pairs */
  double grad_scale; /* max(1, |H z + h|_inf): scale of the Newton right-hand sides */
  int ba_ready;      /* 1 once the [B A] structure (lists, zero padding) is set up */
  int ba_unrolled;   /* 1 when LQP_BA_ENTRIES matches the patterns (straight-line kernels) */
  int ba_empty_cols; /* 1 when some column of [B A] has no entry */
} LQP_FN(workspace);

typedef struct {
  LQP_FN(data) data;
  LQP_FN(options) opts;
  LQP_FN(solution) sol;
  LQP_FN(stats) stats;
  LQP_FN(workspace) ws;
} LQP_FN(solver);

/* Zero everything, disable all bounds/rows, set default options. */
void LQP_FN(init)(LQP_FN(solver) * qp);
/* Default options (tolerances LQP_DEFAULT_TOL, cold start). */
void LQP_FN(default_options)(LQP_FN(options) * opts);
/* Options for a real-time-iteration loop: defaults, tolerances LQP_RTI_TOL, warm start on. */
void LQP_FN(rti_options)(LQP_FN(options) * opts);
/* Solve; returns LQP_STATUS_* (also in qp->stats.status). */
int LQP_FN(solve)(LQP_FN(solver) * qp);

#ifdef __cplusplus
}
#endif

#endif /* LQP_OCP_QP_H_INCLUDED */

/*
 * sqp_rti.c -- SQP real-time iterations around the structured QP solver (see sqp_rti.h).
 *
 * The QP is built in delta form: its variables are the steps dx = x - xbar, du = u - ubar from
 * the linearisation point (xbar, ubar) = (s->x, s->u). Then the gradients the generated stage
 * function returns are the QP's linear terms as they are, c_k = F(xbar_k, ubar_k) - xbar_{k+1},
 * the bounds become lb - xbar and ub - xbar, and a corridor row D p <= d becomes
 * D dp - s <= d - D pbar. The QP's multipliers are then the NLP's multiplier estimates, which
 * is what the KKT measurement and the warm start use.
 *
 * Compile in one translation unit after the generated config header and ocp_qp.c (the
 * generated <name>_solver.c does exactly that).
 */
#include "sqp_rti.h"

#include <math.h>
#include <string.h>

#define RNX LRTI_NX
#define RNU LRTI_NU
#define RN LRTI_N
#define RNP LRTI_NP
#define RNG LRTI_NG
#define RNGC LRTI_NG_COLS
#define RGF LRTI_G_FIRST
#define RGL LRTI_G_LAST

typedef char LRTI_FN(config_check_qp)[(LQP_NX == RNX && LQP_NU == RNU && LQP_N == RN &&
                                       LQP_NG == RNG && LQP_G_FIRST == RGF &&
                                       LQP_G_LAST == RGL && LQP_NBX == LRTI_NBX)
                                          ? 1
                                          : -1];

static const int lrti_idxbu[LQP_MAX1(LRTI_NBU)] = LRTI_IDXBU;
static const double lrti_lbu[LQP_MAX1(LRTI_NBU)] = LRTI_LBU;
static const double lrti_ubu[LQP_MAX1(LRTI_NBU)] = LRTI_UBU;
static const int lrti_idxbx[LQP_MAX1(LRTI_NBX)] = LRTI_IDXBX;
static const double lrti_lbx[LQP_MAX1(LRTI_NBX)] = LRTI_LBX;
static const double lrti_ubx[LQP_MAX1(LRTI_NBX)] = LRTI_UBX;
static const double lrti_x_init[RNX] = LRTI_X_INIT;

#define RNGEN LRTI_NGEN
typedef char LRTI_FN(config_check_gen)[LQP_NGEN == RNGEN ? 1 : -1];
#if RNGEN > 0
static const int lrti_gen_first[RNGEN] = LRTI_GEN_FIRST;
static const int lrti_gen_last[RNGEN] = LRTI_GEN_LAST;
static const int lrti_gen_has_lo[RNGEN] = LRTI_GEN_HAS_LO;
static const int lrti_gen_has_hi[RNGEN] = LRTI_GEN_HAS_HI;
static const double lrti_gen_lo[RNGEN] = LRTI_GEN_LO;
static const double lrti_gen_hi[RNGEN] = LRTI_GEN_HI;
static const int lrti_gen_soft[RNGEN] = LRTI_GEN_SOFT;
static const double lrti_gen_l1[RNGEN] = LRTI_GEN_L1;
static const double lrti_gen_l2[RNGEN] = LRTI_GEN_L2;
static const int lrti_gen_runtime[RNGEN] = LRTI_GEN_RUNTIME_BOUNDS;
#endif

static int lrti_finite(double v) { return v - v == 0.0; }
static double lrti_fmax(double a, double b) { return a > b ? a : b; }
static double lrti_now(const LRTI_FN(solver) * s) { return s->clock ? s->clock() : 0.0; }

static int lrti_all_finite(const double* v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!lrti_finite(v[i])) return 0;
  return 1;
}

static void lrti_default_options(LRTI_FN(options) * o) {
  o->qp_max_iter = 50;
  o->qp_tol = LQP_RTI_TOL;
  o->qp_warm_start = 1;
  o->qp_tol_absolute = 0;
  o->accept_tol = 1e-4;
  o->slack_tol = 1e-6;
  o->kkt_tol = 1e-9;
  o->exact_hessian = 0;
  o->qp_polish = 0;
}

/* Fixed QP data: which bounds exist and the slack weights. */
static void lrti_setup_qp_masks(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  int k, j, i;
  for (k = 0; k < RN; ++k)
    for (j = 0; j < LRTI_NBU; ++j) {
      d->mask_lbu[k][lrti_idxbu[j]] = 1;
      d->mask_ubu[k][lrti_idxbu[j]] = 1;
    }
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < LRTI_NBX; ++j) {
      d->mask_lbx[k][j] = 1;
      d->mask_ubx[k][j] = 1;
    }
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < LRTI_NG_A; ++i) {
      d->zl[k][i] = LRTI_SLACK_L1;
      d->Zl[k][i] = LRTI_SLACK_L2;
    }
}

void LRTI_FN(init)(LRTI_FN(solver) * s) {
  /* Read once through a volatile view: GCC 12.2 with -mavx512f (-march=native on AVX-512 CPUs)
   * at -O1 and above folds memcpy of this constant into vector stores that broadcast one entry
   * over its neighbours (x_init[17..18] became the hover thrust), and every RTI step after
   * failed its QP. The volatile reads keep the 19 loads as written. */
  const volatile double* src = lrti_x_init;
  int k, i;
  memset(s, 0, sizeof(*s));
  lrti_default_options(&s->opts);
  LQP_FN(init)(&s->qp);
  LQP_FN(rti_options)(&s->qp.opts);
  lrti_setup_qp_masks(s);
#if RNGEN > 0
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      s->gen_lo[k][i] = lrti_gen_lo[i];
      s->gen_hi[k][i] = lrti_gen_hi[i];
    }
#endif
  for (i = 0; i < RNX; ++i) s->x0[i] = src[i];
  for (k = 0; k <= RN; ++k) memcpy(s->x[k], s->x0, sizeof(s->x0));
}

static void lrti_clear_multipliers(LRTI_FN(solver) * s) {
  LQP_FN(solution)* sol = &s->qp.sol;
  memset(sol, 0, sizeof(*sol));
  memset(s->slack, 0, sizeof(s->slack));
  memset(s->gen_sl, 0, sizeof(s->gen_sl));
  memset(s->gen_su, 0, sizeof(s->gen_su));
  memset(s->gen_kl, 0, sizeof(s->gen_kl));
  memset(s->gen_ku, 0, sizeof(s->gen_ku));
  s->have_multipliers = 0;
}

int LRTI_FN(reset)(LRTI_FN(solver) * s, const double x[LRTI_NX]) {
  int k;
  if (!x) return LRTI_STATUS_INVALID_ARGUMENT;
  if (!lrti_all_finite(x, RNX)) return LRTI_STATUS_NAN_INPUT;
  for (k = 0; k <= RN; ++k) memcpy(s->x[k], x, sizeof(double) * RNX);
  memset(s->u, 0, sizeof(s->u));
  memcpy(s->x0, x, sizeof(double) * RNX);
  lrti_clear_multipliers(s);
  s->prepared = 0;
  return LRTI_STATUS_SOLVED;
}

int LRTI_FN(set_x0)(LRTI_FN(solver) * s, const double x0[LRTI_NX]) {
  if (!x0) return LRTI_STATUS_INVALID_ARGUMENT;
  memcpy(s->x0, x0, sizeof(double) * RNX);
  return lrti_all_finite(x0, RNX) ? LRTI_STATUS_SOLVED : LRTI_STATUS_NAN_INPUT;
}

int LRTI_FN(set_params)(LRTI_FN(solver) * s, int k, const double p[LRTI_NP]) {
  if (k < 0 || k > RN || !p) return LRTI_STATUS_INVALID_ARGUMENT;
  memcpy(s->p[k], p, sizeof(double) * RNP);
  s->prepared = 0;
  return lrti_all_finite(p, RNP) ? LRTI_STATUS_SOLVED : LRTI_STATUS_NAN_INPUT;
}

int LRTI_FN(set_corridor)(LRTI_FN(solver) * s, int k, int rows, const double* D, const double* d) {
  int i, j;
  if (k < RGF || k > RGL || rows < 0 || rows > RNG || (rows > 0 && (!D || !d)))
    return LRTI_STATUS_INVALID_ARGUMENT;
  for (i = 0; i < rows; ++i) {
    for (j = 0; j < RNGC; ++j) s->D[k - RGF][i][j] = D[i * RNGC + j];
    s->d[k - RGF][i] = d[i];
  }
  s->rows[k - RGF] = rows;
  s->prepared = 0;
  for (i = 0; i < rows; ++i)
    if (!lrti_finite(d[i]) || !lrti_all_finite(D + i * RNGC, RNGC)) return LRTI_STATUS_NAN_INPUT;
  return LRTI_STATUS_SOLVED;
}

int LRTI_FN(set_constraint_bounds)(LRTI_FN(solver) * s, int k, int row, double lo, double hi) {
#if RNGEN > 0
  if (row < 0 || row >= RNGEN || !lrti_gen_runtime[row] || k < lrti_gen_first[row] ||
      k > lrti_gen_last[row])
    return LRTI_STATUS_INVALID_ARGUMENT;
  if ((lrti_gen_has_lo[row] && !lrti_finite(lo)) || (lrti_gen_has_hi[row] && !lrti_finite(hi)))
    return LRTI_STATUS_NAN_INPUT;
  if (lrti_gen_has_lo[row] && lrti_gen_has_hi[row] && lo > hi) return LRTI_STATUS_INVALID_ARGUMENT;
  s->gen_lo[k][row] = lrti_gen_has_lo[row] ? lo : 0.0;
  s->gen_hi[k][row] = lrti_gen_has_hi[row] ? hi : 0.0;
  s->prepared = 0;
  return LRTI_STATUS_SOLVED;
#else
  (void)s;
  (void)k;
  (void)row;
  (void)lo;
  (void)hi;
  return LRTI_STATUS_INVALID_ARGUMENT;
#endif
}

void LRTI_FN(clear_corridor)(LRTI_FN(solver) * s) {
  memset(s->rows, 0, sizeof(s->rows));
  s->prepared = 0;
}

static int lrti_inputs_finite(const LRTI_FN(solver) * s) {
  int k, i;
  if (!lrti_all_finite(&s->p[0][0], (RN + 1) * RNP)) return 0;
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < s->rows[k]; ++i)
      if (!lrti_finite(s->d[k][i]) || !lrti_all_finite(s->D[k][i], RNGC)) return 0;
  return 1;
}

/* max(1, largest entry of the QP's gradients q_k, r_k): the cost scale of the problem. */
static double lrti_gradient_scale(const LRTI_FN(solver) * s) {
  const LQP_FN(data)* d = &s->qp.data;
  double scale = 1.0;
  int k, j;
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < RNX; ++j) scale = lrti_fmax(scale, fabs(d->q[k][j]));
  for (k = 0; k < RN; ++k)
    for (j = 0; j < RNU; ++j) scale = lrti_fmax(scale, fabs(d->r[k][j]));
  return scale;
}

#if RNGEN > 0
/* h (and, when C is not NULL, C = dh/dx and D = dh/du) of every general row at (x, u, p) of
 * stage k; stage N has no input (u = 0: rows that reach stage N do not depend on u). */
static int lrti_gen_eval(LRTI_FN(solver) * s, int k, const double* x, const double* u,
                         double* h, double* C, double* D) {
  static const double zero_u[RNU] = {0};
  const double* in[3];
  double* out[3];
  in[0] = x;
  in[1] = k < RN ? u : zero_u;
  in[2] = s->p[k];
  out[0] = h;
  out[1] = C;
  out[2] = D;
  return LRTI_GEN_EVAL(in, out, s->gen_work);
}

static int lrti_gen_on(int k, int i) { return k >= lrti_gen_first[i] && k <= lrti_gen_last[i]; }

/* The L1 + L2 slack cost of the soft rows at slacks (sl, su) of stage k, row i. */
static double lrti_gen_penalty(int i, double sl, double su) {
  return lrti_gen_soft[i]
             ? lrti_gen_l1[i] * (sl + su) + 0.5 * lrti_gen_l2[i] * (sl * sl + su * su)
             : 0.0;
}

/* Violation of general row i of stage k with value h and slacks sl, su (0 for a hard row). */
static double lrti_gen_violation(const LRTI_FN(solver) * s, int k, int i, double h, double sl,
                                 double su) {
  double v = 0.0;
  if (lrti_gen_has_lo[i]) v += lrti_fmax(0.0, s->gen_lo[k][i] - sl - h);
  if (lrti_gen_has_hi[i]) v += lrti_fmax(0.0, h - s->gen_hi[k][i] - su);
  return v;
}
#endif

/* Every stage's parameters must be admissible for the model: the generated hook
 * LRTI_PARAMS_VALID (<name>_config.h). For the MPCC the path tangent must be a unit vector (to
 * 1e-3) or exactly zero. Zero means "no direction": the stage's path point is a fixed point
 * (past the end of a path, or a zero-length path), the lag term vanishes and the contour term
 * pulls to the point. Any other scale distorts the lag/contour split: INVALID_ARGUMENT, and the
 * caller keeps its plan. */
static int lrti_params_valid(const LRTI_FN(solver) * s) {
#ifdef LRTI_PARAMS_VALID
  int k;
  for (k = 0; k <= RN; ++k)
    if (!LRTI_PARAMS_VALID(s->p[k])) return 0;
#else
  (void)s;
#endif
  return 1;
}

/* NLP KKT residuals at the linearisation point, with the multipliers of the last QP (see the
 * multiplier sign convention in ocp_qp.h). At dz = 0 the QP's gradient is the NLP's, so these
 * are the NLP's residuals: the Gauss-Newton Hessian does not enter. */
static void lrti_kkt(LRTI_FN(solver) * s) {
  const LQP_FN(data)* d = &s->qp.data;
  const LQP_FN(solution)* m = &s->qp.sol;
  double st = 0.0, eq = 0.0, in = 0.0, cp = 0.0;
  int k, i, j;
  for (i = 0; i < RNX; ++i) eq = lrti_fmax(eq, fabs(s->x0[i] - s->x[0][i]));
  for (k = 0; k < RN; ++k) {
    for (i = 0; i < RNX; ++i) eq = lrti_fmax(eq, fabs(d->c[k][i]));
    for (j = 0; j < RNU; ++j) {
      double g = d->r[k][j];
      for (i = 0; i < RNX; ++i) g += d->B[k][i][j] * m->pi[k][i];
      if (d->mask_lbu[k][j]) {
        g -= m->lam_lbu[k][j];
        in = lrti_fmax(in, d->lbu[k][j]);
        cp = lrti_fmax(cp, fabs(m->lam_lbu[k][j] * d->lbu[k][j]));
      }
      if (d->mask_ubu[k][j]) {
        g += m->lam_ubu[k][j];
        in = lrti_fmax(in, -d->ubu[k][j]);
        cp = lrti_fmax(cp, fabs(m->lam_ubu[k][j] * d->ubu[k][j]));
      }
      for (i = 0; i < RNGEN; ++i) g += d->Dg[k][i][j] * (m->lam_ug[k][i] - m->lam_lg[k][i]);
      st = lrti_fmax(st, fabs(g));
    }
  }
  for (k = 1; k <= RN; ++k) {
    double g[RNX];
    for (i = 0; i < RNX; ++i) g[i] = d->q[k][i] - m->pi[k - 1][i];
    if (k < RN)
      for (i = 0; i < RNX; ++i)
        for (j = 0; j < RNX; ++j) g[j] += d->A[k][i][j] * m->pi[k][i];
    for (j = 0; j < LRTI_NBX; ++j) {
      const int ix = lrti_idxbx[j];
      g[ix] += -m->lam_lbx[k][j] + m->lam_ubx[k][j];
      in = lrti_fmax(in, lrti_fmax(d->lbx[k][j], -d->ubx[k][j]));
      cp = lrti_fmax(cp, fabs(m->lam_lbx[k][j] * d->lbx[k][j]));
      cp = lrti_fmax(cp, fabs(m->lam_ubx[k][j] * d->ubx[k][j]));
    }
    if (k >= RGF && k <= RGL) {
      const int kg = k - RGF;
      for (i = 0; i < RNG; ++i) {
        if (!d->mask_g[kg][i]) continue;
        for (j = 0; j < RNGC; ++j) g[j] += d->D[kg][i][j] * m->lam_g[kg][i];
        /* The iterate's slack, not the last QP's: after a line-search step alpha < 1 they
         * differ, and the QP's would report the row as violated by (1 - alpha) of the step. */
        const double sl = s->slack[kg][i];
        st = lrti_fmax(st, fabs(d->zl[kg][i] + d->Zl[kg][i] * sl - m->lam_g[kg][i] -
                                m->lam_s[kg][i]));
        in = lrti_fmax(in, lrti_fmax(-sl - d->d[kg][i], -sl));
        cp = lrti_fmax(cp, fabs(m->lam_g[kg][i] * (d->d[kg][i] + sl)));
        cp = lrti_fmax(cp, fabs(m->lam_s[kg][i] * sl));
      }
    }
    for (i = 0; i < RNGEN; ++i)
      for (j = 0; j < RNX; ++j) g[j] += d->Cg[k][i][j] * (m->lam_ug[k][i] - m->lam_lg[k][i]);
    for (i = 0; i < RNX; ++i) st = lrti_fmax(st, fabs(g[i]));
  }
#if RNGEN > 0
  /* General rows at dz = 0: lg - sl <= 0 <= ug + su (delta form), with the iterate's slacks as
   * the last step left them, not the smallest ones preparation() resets them to for the merit:
   * a soft row active at slack 0 whose h the step met to round-off (h - hi ~ 1e-11) would show
   * the reset slack 1e-11 times its multiplier lam_su ~ l1 = 1e6 as complementarity and
   * l2 * 1e-11 as stationarity (1.5e-9 relative, above kkt_tol, on every iteration: measured on
   * a hexarotor's 'curved' case with a 25 deg tilt bound), where it is an absolute row violation
   * of 1e-11 in the row's units. */
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const double sl = lrti_gen_soft[i] ? s->gen_kl[k][i] : 0.0;
      const double su = lrti_gen_soft[i] ? s->gen_ku[k][i] : 0.0;
      if (d->mask_lg[k][i]) {
        in = lrti_fmax(in, d->lg[k][i] - sl);
        cp = lrti_fmax(cp, fabs(m->lam_lg[k][i] * (sl - d->lg[k][i])));
        if (lrti_gen_soft[i]) {
          st = lrti_fmax(st, fabs(lrti_gen_l1[i] + lrti_gen_l2[i] * sl - m->lam_lg[k][i] -
                                  m->lam_sl[k][i]));
          cp = lrti_fmax(cp, fabs(m->lam_sl[k][i] * sl));
        }
      }
      if (d->mask_ug[k][i]) {
        in = lrti_fmax(in, -d->ug[k][i] - su);
        cp = lrti_fmax(cp, fabs(m->lam_ug[k][i] * (d->ug[k][i] + su)));
        if (lrti_gen_soft[i]) {
          st = lrti_fmax(st, fabs(lrti_gen_l1[i] + lrti_gen_l2[i] * su - m->lam_ug[k][i] -
                                  m->lam_su[k][i]));
          cp = lrti_fmax(cp, fabs(m->lam_su[k][i] * su));
        }
      }
    }
#endif
  /* Stationarity and complementarity relative to the gradient scale (as Ipopt scales its
   * optimality error); dynamics and inequality residuals absolute, in SI units. */
  s->stats.kkt_scale = lrti_gradient_scale(s);
  s->stats.kkt_stat = st / s->stats.kkt_scale;
  s->stats.kkt_eq = eq;
  s->stats.kkt_ineq = in;
  s->stats.kkt_comp = cp / s->stats.kkt_scale;
}

int LRTI_FN(preparation)(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  LQP_FN(solution)* sol = &s->qp.sol;
  const double t0 = lrti_now(s);
  double cost = 0.0, c;
  int k, i, j;
  s->prepared = 0;
  if (!lrti_inputs_finite(s)) {
    s->input_bad = LRTI_STATUS_NAN_INPUT;
    return LRTI_STATUS_NAN_INPUT;
  }
  if (!lrti_params_valid(s)) {
    s->input_bad = LRTI_STATUS_INVALID_ARGUMENT;
    return LRTI_STATUS_INVALID_ARGUMENT;
  }
  s->input_bad = 0;
  for (k = 0; k < RN; ++k) {
    const double* in[3];
    double* out[9];
    in[0] = s->x[k];
    in[1] = s->u[k];
    in[2] = s->p[k];
    out[0] = s->fx;
    out[1] = &d->A[k][0][0];
    out[2] = &d->B[k][0][0];
    out[3] = &d->Q[k][0][0];
    out[4] = &d->S[k][0][0];
    out[5] = &d->R[k][0][0];
    out[6] = d->q[k];
    out[7] = d->r[k];
    out[8] = &c;
    if (LRTI_STAGE_EVAL(in, out, s->stage_work) != 0) return LRTI_STATUS_QP_FAILED;
    cost += c;
    for (i = 0; i < RNX; ++i) d->c[k][i] = s->fx[i] - s->x[k + 1][i];
    for (j = 0; j < LRTI_NBU; ++j) {
      const int iu = lrti_idxbu[j];
      d->lbu[k][iu] = lrti_lbu[j] - s->u[k][iu];
      d->ubu[k][iu] = lrti_ubu[j] - s->u[k][iu];
    }
  }
  {
    const double* in[2];
    double* out[3];
    in[0] = s->x[RN];
    in[1] = s->p[RN];
    out[0] = &d->Q[RN][0][0];
    out[1] = d->q[RN];
    out[2] = &c;
    if (LRTI_TERMINAL_EVAL(in, out, s->terminal_work) != 0) return LRTI_STATUS_QP_FAILED;
    cost += c;
  }
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < LRTI_NBX; ++j) {
      d->lbx[k][j] = lrti_lbx[j] - s->x[k][lrti_idxbx[j]];
      d->ubx[k][j] = lrti_ubx[j] - s->x[k][lrti_idxbx[j]];
    }
  for (k = 0; k < LRTI_NGS; ++k) {
    const double* xk = s->x[k + RGF];
    for (i = 0; i < RNG; ++i) {
      if (i < s->rows[k]) {
        double v = s->d[k][i];
        for (j = 0; j < RNGC; ++j) {
          d->D[k][i][j] = s->D[k][i][j];
          v -= s->D[k][i][j] * xk[j];
        }
        d->d[k][i] = v;
        d->mask_g[k][i] = 1;
        cost += LRTI_SLACK_L1 * s->slack[k][i] + 0.5 * LRTI_SLACK_L2 * s->slack[k][i] * s->slack[k][i];
      } else {
        d->mask_g[k][i] = 0;
      }
    }
  }
#if RNGEN > 0
  for (k = 0; k <= RN; ++k) {
    double dscratch[RNGEN][RNU];
    if (lrti_gen_eval(s, k, s->x[k], s->u[k], s->gen_h[k], &d->Cg[k][0][0],
                      k < RN ? &d->Dg[k][0][0] : &dscratch[0][0]) != 0)
      return LRTI_STATUS_QP_FAILED;
    if (k == RN) memset(d->Dg[RN], 0, sizeof(d->Dg[RN]));
    for (i = 0; i < RNGEN; ++i) {
      const int on = lrti_gen_on(k, i);
      d->mask_lg[k][i] = (unsigned char)(on && lrti_gen_has_lo[i]);
      d->mask_ug[k][i] = (unsigned char)(on && lrti_gen_has_hi[i]);
      d->lg[k][i] = s->gen_lo[k][i] - s->gen_h[k][i];
      d->ug[k][i] = s->gen_hi[k][i] - s->gen_h[k][i];
      d->soft_gen[k][i] = (unsigned char)lrti_gen_soft[i];
      d->zl_gen[k][i] = lrti_gen_l1[i];
      d->Zl_gen[k][i] = lrti_gen_l2[i];
      /* A soft row's slacks are the smallest that hold it at this point: the slack is
       * eliminated from the NLP (its exact penalty is a function of h), so a nonlinear row
       * never makes the merit function see a violation that a larger slack would remove. */
      s->gen_sl[k][i] = on && lrti_gen_soft[i] && lrti_gen_has_lo[i]
                            ? lrti_fmax(0.0, s->gen_lo[k][i] - s->gen_h[k][i])
                            : 0.0;
      s->gen_su[k][i] = on && lrti_gen_soft[i] && lrti_gen_has_hi[i]
                            ? lrti_fmax(0.0, s->gen_h[k][i] - s->gen_hi[k][i])
                            : 0.0;
      if (on) cost += lrti_gen_penalty(i, s->gen_sl[k][i], s->gen_su[k][i]);
      sol->sl[k][i] = s->gen_sl[k][i];
      sol->su[k][i] = s->gen_su[k][i];
    }
  }
  if (!lrti_all_finite(&d->Cg[0][0][0], (RN + 1) * RNGEN * RNX) ||
      !lrti_all_finite(&d->Dg[0][0][0], (RN + 1) * RNGEN * RNU) ||
      !lrti_all_finite(&s->gen_h[0][0], (RN + 1) * RNGEN))
    return LRTI_STATUS_QP_FAILED;
#endif
  s->stats.cost = cost;
  lrti_kkt(s);
  /* The new QP's steps are expected near zero; its multipliers near the last ones. Its slacks
   * (absolute, not steps) start at the iterate's: after a line-search step alpha < 1 in solve()
   * the last QP's slacks are a full step ahead of the plan, the corridor rows' values at the warm
   * point are then clamped to ~0, and their barrier terms lam / t ~ 1e6 / 1e-8 swamp the inputs'
   * curvature (R ~ 1e-2): the Riccati factorisation failed at the first IPM iteration on every
   * SQP iteration of racer_5inch's corridor_slack case. */
  memset(sol->x, 0, sizeof(sol->x));
  memset(sol->u, 0, sizeof(sol->u));
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < LRTI_NG_A; ++i) sol->s[k][i] = s->slack[k][i];
  s->prepared = 1;
  s->stats.prep_time = lrti_now(s) - t0;
  return LRTI_STATUS_SOLVED;
}

/* Applies alpha times the QP step to the plan (and moves the slacks as far) when the step is
 * finite; returns 0 if it is not. */
static int lrti_apply_step(LRTI_FN(solver) * s, double alpha, int project) {
  const LQP_FN(solution)* sol = &s->qp.sol;
  double step = 0.0, max_slack = 0.0;
  int k, i, active = 0;
  if (!lrti_all_finite(&sol->x[0][0], (RN + 1) * RNX) ||
      !lrti_all_finite(&sol->u[0][0], RN * RNU) ||
      !lrti_all_finite(&sol->s[0][0], LRTI_NGS * LRTI_NG_A))
    return 0;
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNX; ++i) {
      step = lrti_fmax(step, fabs(alpha * sol->x[k][i]));
      s->x[k][i] += alpha * sol->x[k][i];
    }
  for (k = 0; k < RN; ++k)
    for (i = 0; i < RNU; ++i) {
      step = lrti_fmax(step, fabs(alpha * sol->u[k][i]));
      s->u[k][i] += alpha * sol->u[k][i];
    }
#if RNGEN > 0
  if (!lrti_all_finite(&sol->sl[0][0], (RN + 1) * RNGEN) ||
      !lrti_all_finite(&sol->su[0][0], (RN + 1) * RNGEN))
    return 0;
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const int on = lrti_gen_soft[i] && lrti_gen_on(k, i);
      const double vl = on ? s->gen_sl[k][i] + alpha * (sol->sl[k][i] - s->gen_sl[k][i]) : 0.0;
      const double vu = on ? s->gen_su[k][i] + alpha * (sol->su[k][i] - s->gen_su[k][i]) : 0.0;
      s->gen_sl[k][i] = s->gen_kl[k][i] = vl;
      s->gen_su[k][i] = s->gen_ku[k][i] = vu;
      max_slack = lrti_fmax(max_slack, lrti_fmax(vl, vu));
      if (vl > s->opts.slack_tol || vu > s->opts.slack_tol) ++active;
    }
#endif
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < LRTI_NG_A; ++i) {
      const double v =
          (i < s->rows[k]) ? s->slack[k][i] + alpha * (sol->s[k][i] - s->slack[k][i]) : 0.0;
      s->slack[k][i] = v;
      max_slack = lrti_fmax(max_slack, v);
      if (v > s->opts.slack_tol) ++active;
    }
  /* RTI only (project != 0): the generated hook LRTI_PROJECT_STATE maps every planned state
   * back onto the model's manifold. For the MPCC the attitude is a unit quaternion, a
   * linearised step leaves the sphere by O(|dq|^2), and R(q) of a non-unit q scales the thrust
   * by |q|^2; over many cycles of one step each, an agile airframe's plan drifts off the sphere
   * (x_0 is the measured state and stays). solve() does not project: it converges to the NLP's
   * own KKT point, whose discretised quaternions are not exactly unit. */
#ifdef LRTI_PROJECT_STATE
  for (k = 1; project && k <= RN; ++k) LRTI_PROJECT_STATE(s->x[k]);
#else
  (void)project;
#endif
  s->stats.step_inf = step;
  s->stats.max_slack = max_slack;
  s->stats.n_slack_active = active;
  return 1;
}

/* Objective and l1-norm of the dynamics and initial-state residuals at the point (xt, ut) with
 * slacks s + alpha (s_qp - s). Returns 0 if a stage function fails. */
static int lrti_trial_point(LRTI_FN(solver) * s, double alpha, double* cost, double* infeasibility) {
  const LQP_FN(solution)* sol = &s->qp.sol;
  double phi = 0.0, c, infeas = 0.0;
  int k, i;
  for (k = 0; k < RN; ++k) {
    const double* in[3];
    double* out[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    in[0] = s->xt[k];
    in[1] = s->ut[k];
    in[2] = s->p[k];
    out[0] = s->fx;
    out[8] = &c;
    if (LRTI_STAGE_EVAL(in, out, s->stage_work) != 0) return 0;
    phi += c;
    for (i = 0; i < RNX; ++i) infeas += fabs(s->fx[i] - s->xt[k + 1][i]);
  }
  {
    const double* in[2];
    double* out[3] = {0, 0, 0};
    in[0] = s->xt[RN];
    in[1] = s->p[RN];
    out[2] = &c;
    if (LRTI_TERMINAL_EVAL(in, out, s->terminal_work) != 0) return 0;
    phi += c;
  }
  for (i = 0; i < RNX; ++i) infeas += fabs(s->x0[i] - s->xt[0][i]);
#if RNGEN > 0
  for (k = 0; k <= RN; ++k) {
    double h[RNGEN];
    if (lrti_gen_eval(s, k, s->xt[k], k < RN ? s->ut[k] : s->ut[0], h, 0, 0) != 0) return 0;
    for (i = 0; i < RNGEN; ++i) {
      double sl = 0.0, su = 0.0;
      if (!lrti_gen_on(k, i)) continue;
      if (lrti_gen_soft[i]) { /* slacks as functions of h (see preparation) */
        sl = lrti_gen_has_lo[i] ? lrti_fmax(0.0, s->gen_lo[k][i] - h[i]) : 0.0;
        su = lrti_gen_has_hi[i] ? lrti_fmax(0.0, h[i] - s->gen_hi[k][i]) : 0.0;
        phi += lrti_gen_penalty(i, sl, su);
      } else {
        infeas += lrti_gen_violation(s, k, i, h[i], 0.0, 0.0);
      }
    }
  }
#endif
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < s->rows[k]; ++i) {
      const double v = s->slack[k][i] + alpha * (sol->s[k][i] - s->slack[k][i]);
      phi += LRTI_SLACK_L1 * v + 0.5 * LRTI_SLACK_L2 * v * v;
    }
  *cost = phi;
  *infeasibility = infeas;
  return lrti_finite(phi) && lrti_finite(infeas);
}

/* Backtracking step length along the QP step: Armijo on the exact L1 merit function
 * cost + rho |residual|_1, or (to avoid the Maratos effect close to the solution, where the full
 * step raises the merit by rho O(|d|^2) while it is the right step) a trial point that is
 * feasible to 1e-8 per stage and does not raise the objective. */
static double lrti_line_search(LRTI_FN(solver) * s) {
  const LQP_FN(data)* d = &s->qp.data;
  const LQP_FN(solution)* sol = &s->qp.sol;
  double rho = 0.0, infeas = 0.0, slope = 0.0, phi0, alpha = 1.0;
  int k, i, tries;
  for (k = 0; k < RN; ++k)
    for (i = 0; i < RNX; ++i) {
      rho = lrti_fmax(rho, fabs(sol->pi[k][i]));
      infeas += fabs(d->c[k][i]);
    }
  for (i = 0; i < RNX; ++i) infeas += fabs(s->x0[i] - s->x[0][i]);
#if RNGEN > 0
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const int soft = lrti_gen_soft[i];
      if (!lrti_gen_on(k, i)) continue;
      rho = lrti_fmax(rho, lrti_fmax(sol->lam_lg[k][i], sol->lam_ug[k][i]));
      infeas += lrti_gen_violation(s, k, i, s->gen_h[k][i], soft ? s->gen_sl[k][i] : 0.0,
                                   soft ? s->gen_su[k][i] : 0.0);
      if (soft)
        slope += (lrti_gen_l1[i] + lrti_gen_l2[i] * s->gen_sl[k][i]) *
                     (sol->sl[k][i] - s->gen_sl[k][i]) +
                 (lrti_gen_l1[i] + lrti_gen_l2[i] * s->gen_su[k][i]) *
                     (sol->su[k][i] - s->gen_su[k][i]);
    }
#endif
  rho = 2.0 * rho + 1.0;
  /* Directional derivative of the objective along the step (the QP's gradients are the NLP's). */
  for (k = 0; k < RN; ++k) {
    for (i = 0; i < RNX; ++i) slope += d->q[k][i] * sol->x[k][i];
    for (i = 0; i < RNU; ++i) slope += d->r[k][i] * sol->u[k][i];
  }
  for (i = 0; i < RNX; ++i) slope += d->q[RN][i] * sol->x[RN][i];
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < s->rows[k]; ++i)
      slope += (LRTI_SLACK_L1 + LRTI_SLACK_L2 * s->slack[k][i]) * (sol->s[k][i] - s->slack[k][i]);
  slope -= rho * infeas;
  phi0 = s->stats.cost + rho * infeas;
  for (tries = 0; tries < 30; ++tries, alpha *= 0.5) {
    double cost, viol;
    for (k = 0; k <= RN; ++k)
      for (i = 0; i < RNX; ++i) s->xt[k][i] = s->x[k][i] + alpha * sol->x[k][i];
    for (k = 0; k < RN; ++k)
      for (i = 0; i < RNU; ++i) s->ut[k][i] = s->u[k][i] + alpha * sol->u[k][i];
    if (!lrti_trial_point(s, alpha, &cost, &viol)) continue;
    if (cost + rho * viol <= phi0 + 1e-4 * alpha * (slope < 0.0 ? slope : 0.0)) break;
    if (viol <= 1e-8 * RN && cost <= s->stats.cost) break;
  }
  return alpha;
}

/* Exact-Hessian mode of solve(): Q_k, S_k, R_k <- the Hessian of the Lagrangian l_k + pi_k'F_k
 * at the linearisation point, with the dynamics multipliers pi_k of the last QP (the NLP's
 * multiplier estimates, see the top of this file), and Q_N <- the terminal cost's Hessian.
 * The QP's gradients stay the NLP's, so its step is the Newton step on the KKT conditions.
 * Returns 0 if a Hessian function fails or returns a non-finite entry. */
static int lrti_exact_hessian(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  int k;
  for (k = 0; k < RN; ++k) {
    const double* in[4];
    double* out[3];
    in[0] = s->x[k];
    in[1] = s->u[k];
    in[2] = s->p[k];
    in[3] = s->qp.sol.pi[k];
    out[0] = &d->Q[k][0][0];
    out[1] = &d->S[k][0][0];
    out[2] = &d->R[k][0][0];
    if (LRTI_STAGE_HESS_EVAL(in, out, s->hess_work) != 0) return 0;
  }
#if RNGEN > 0
  /* The general rows' curvature: + sum (lam_ug - lam_lg) d2h/dz2 (the QP's sign convention). */
  for (k = 0; k <= RN; ++k) {
    static const double zero_u[RNU] = {0};
    const double* in[4];
    double* out[3];
    int i, j, any = 0;
    for (i = 0; i < RNGEN; ++i) {
      s->gen_mu[i] = lrti_gen_on(k, i) ? s->qp.sol.lam_ug[k][i] - s->qp.sol.lam_lg[k][i] : 0.0;
      any |= s->gen_mu[i] != 0.0;
    }
    if (!any) continue;
    in[0] = s->x[k];
    in[1] = k < RN ? s->u[k] : zero_u;
    in[2] = s->p[k];
    in[3] = s->gen_mu;
    out[0] = &s->gen_hq[0][0];
    out[1] = &s->gen_hs[0][0];
    out[2] = &s->gen_hr[0][0];
    if (LRTI_GEN_HESS_EVAL(in, out, s->gen_work) != 0) return 0;
    if (k > 0)
      for (i = 0; i < RNX; ++i)
        for (j = 0; j < RNX; ++j) d->Q[k][i][j] += s->gen_hq[i][j];
    if (k < RN) {
      for (i = 0; i < RNU; ++i)
        for (j = 0; j < RNX; ++j) d->S[k][i][j] += s->gen_hs[i][j];
      for (i = 0; i < RNU; ++i)
        for (j = 0; j < RNU; ++j) d->R[k][i][j] += s->gen_hr[i][j];
    }
  }
#endif
  {
    const double* in[2];
    double* out[1];
    in[0] = s->x[RN];
    in[1] = s->p[RN];
    out[0] = &d->Q[RN][0][0];
    if (LRTI_TERMINAL_HESS_EVAL(in, out, s->hess_work) != 0) return 0;
  }
  return lrti_all_finite(&d->Q[0][0][0], (RN + 1) * RNX * RNX) &&
         lrti_all_finite(&d->S[0][0][0], RN * RNU * RNX) &&
         lrti_all_finite(&d->R[0][0][0], RN * RNU * RNU);
}

/* Q_k, S_k, R_k (and Q_N) <- the Gauss-Newton Hessian at the linearisation point again (the
 * stage functions' own outputs, as preparation() wrote them). Returns 0 if one fails. */
static int lrti_gauss_newton_hessian(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  int k;
  for (k = 0; k < RN; ++k) {
    const double* in[3];
    double* out[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    in[0] = s->x[k];
    in[1] = s->u[k];
    in[2] = s->p[k];
    out[3] = &d->Q[k][0][0];
    out[4] = &d->S[k][0][0];
    out[5] = &d->R[k][0][0];
    if (LRTI_STAGE_EVAL(in, out, s->stage_work) != 0) return 0;
  }
  {
    const double* in[2];
    double* out[3] = {0, 0, 0};
    in[0] = s->x[RN];
    in[1] = s->p[RN];
    out[0] = &d->Q[RN][0][0];
    if (LRTI_TERMINAL_EVAL(in, out, s->terminal_work) != 0) return 0;
  }
  return 1;
}

/* Adds delta to the diagonal of every Q_k (k = 1..N) and R_k: the Hessian H + delta I. */
static void lrti_add_diagonal(LRTI_FN(solver) * s, double delta) {
  LQP_FN(data)* d = &s->qp.data;
  int k, i;
  for (k = 0; k <= RN; ++k) {
    if (k > 0)
      for (i = 0; i < RNX; ++i) d->Q[k][i][i] += delta;
    if (k < RN)
      for (i = 0; i < RNU; ++i) d->R[k][i][i] += delta;
  }
}

/* One QP solve; in exact-Hessian mode (solve() only) a factorisation that broke down after
 * the first IPM iteration is retried at the tolerances relative to the gradient scale. Such a
 * late breakdown is numerical, not a non-convex QP: at the absolute tolerance the IPM drives the
 * corridor rows' barrier weights W = lam / t (lam ~1e6, t ~1e-8..1e-10) to 1e14..1e16, and the
 * round-off in P_k (eps W ~ 0.02..2 in cost units) swamps the input curvature (R_df = 0.04).
 * Measured on racer_5inch's corridor_slack with a 0.5 m/s drift: from the 9th SQP iteration on,
 * every Gauss-Newton fallback QP broke down at IPM iteration ~47, the delta loop below then took
 * the step on H_GN + delta I with delta 1..25, which damped it to |d| ~0.1 and the SQP crawled
 * (30 iterations, stationarity 1.5e-2). With this retry (10-12 IPM iterations, the polish
 * restores the accuracy on the active set): 13 SQP iterations, to Ipopt's point within 3e-13.
 * The relative tolerances then stay for the rest of this SQP iteration's attempts. */
static int lrti_qp_try(LRTI_FN(solver) * s, int exact, int* iterations) {
  LQP_FN(solver)* qp = &s->qp;
  const double relative = s->opts.qp_tol * s->stats.kkt_scale;
  int qst = LQP_FN(solve)(qp);
  *iterations += qp->stats.iter;
  if (exact && qst == LQP_STATUS_FACTORIZATION_FAILED && qp->stats.iter > 0 &&
      qp->opts.tol_stat < relative) {
    qp->opts.tol_stat = qp->opts.tol_comp = relative;
    qst = LQP_FN(solve)(qp);
    *iterations += qp->stats.iter;
  }
  return qst;
}

/* The QP solve; with an exact Hessian, inertia correction. The Riccati recursion factorises
 * R_k + B_k'P_{k+1}B_k (+ barrier terms) by Cholesky, and every pivot is positive exactly when
 * the QP's Hessian is positive definite on the null space of the dynamics (the state
 * elimination): a failed factorisation is the sign of a non-convex QP, whose "solution" would be
 * a saddle point. Then the QP is solved again on the Gauss-Newton Hessian (see below why not
 * H + delta I first; warm start untouched: on FACTORIZATION_FAILED the QP solver leaves its
 * solution as it was), and only if that fails too, with H_GN + delta I. The delta rule (Ipopt's,
 * Waechter & Biegler 2006, Alg. IC): the first delta is 1e-4 (cost units; the smallest weight
 * of the default airframe is 1e-2) or, if an earlier QP needed one, a third of the last delta
 * that worked (at least 1e-20); each further failure multiplies delta by 8 (by 100 after a
 * first trial from 1e-4); above 1e10 the QP fails. Near a strict local minimum of the NLP the
 * Hessian is positive definite on the null space, the exact QP factorises and the convergence
 * is quadratic. stats.hess_reg: delta, or -1 - delta when the step fell back to Gauss-Newton. */
static int lrti_qp_solve_regularised(LRTI_FN(solver) * s, int exact, int* iterations) {
  LQP_FN(solver)* qp = &s->qp;
  double delta = 0.0;
  int qst, tries = 0, fallback = 0;
  *iterations = 0;
  qst = lrti_qp_try(s, exact, iterations);
  if (exact && qst == LQP_STATUS_FACTORIZATION_FAILED) {
    /* Not convex here: take this step on the Gauss-Newton Hessian (convex, R > 0) instead of
     * H + delta I. Measured on racer_5inch: delta ~1..70 in cost units against R_df = 0.04
     * damped the thrust-rate steps 25..1000-fold, alpha fell to 1/16 and the SQP crawled (25..30+
     * iterations, 'straight' not converged in 30); with this fallback the Gauss-Newton steps
     * carry the iterate to where the exact Hessian is convex, then Newton finishes in 2-3
     * (8..10 iterations on the four cases without an infeasible corridor). */
    if (!lrti_gauss_newton_hessian(s)) return LQP_STATUS_FACTORIZATION_FAILED;
    qst = lrti_qp_try(s, exact, iterations);
    fallback = 1;
  }
  while (exact && qst == LQP_STATUS_FACTORIZATION_FAILED) {
    double next;
    if (delta == 0.0) {
      next = s->hess_reg_last > 0.0 ? lrti_fmax(1e-20, s->hess_reg_last / 3.0) : 1e-4;
    } else {
      next = (tries == 1 && s->hess_reg_last == 0.0) ? 100.0 * delta : 8.0 * delta;
    }
    if (next > 1e10) break;
    lrti_add_diagonal(s, next - delta);
    delta = next;
    ++tries;
    qst = LQP_FN(solve)(qp);
    *iterations += qp->stats.iter;
  }
  if (exact) {
    s->stats.hess_reg = fallback ? -1.0 - delta : delta;
    if (qst != LQP_STATUS_FACTORIZATION_FAILED) s->hess_reg_last = delta;
  }
  return qst;
}

/* ---- active-set polish of a QP solution ----------------------------------------------------
 * An interior-point solution sits on the central path: every inequality pair has lam * t ~ mu.
 * A constraint with a small multiplier (e.g. a thrust bound at the last stage, lam ~ 1e-4) then
 * stays t = mu / lam ~ 1e-5 off its bound, and along the flat thrust-rate direction (R_df =
 * 0.01, du = df / dt) that is 1e-4..1e-3 in the inputs, however small the residuals look in cost
 * units; mu cannot go much lower because the corridor rows' multipliers (~1e6) would need
 * t ~ 1e-16. The polish (as in OSQP) takes the active set of the IPM solution (lam > t, the
 * rule of the validation oracle), solves the QP with those constraints as equalities and the
 * others dropped, and keeps that solution if it is primal and dual feasible (else the IPM's).
 * The equality-constrained QP is solved by the same Riccati solver: active bounds and rows enter
 * as augmented-Lagrangian terms -y c + rho/2 c^2 (y <- y - rho c after each solve; rho = 1e6,
 * a few rounds make c ~ 1e-13), a corridor row active with a positive slack is eliminated
 * exactly (s = D x - d). */
#define LRTI_POLISH_RHO 1e6
#define LRTI_POLISH_ROUNDS 4

/* Adds -y c + rho/2 c^2 for c = sign * z_i - b (z_i = u_k[i] or x_k[i]) to H_ii, h_i. */
static void lrti_polish_box(double* hii, double* hi, double sign, double b, double y) {
  *hii += LRTI_POLISH_RHO;
  *hi -= sign * (y + LRTI_POLISH_RHO * b);
}

static double lrti_polish_row_value(const LQP_FN(data) * d, const LQP_FN(solution) * m, int kg,
                                    int i) {
  double v = d->d[kg][i];
  int j;
  for (j = 0; j < RNGC; ++j) v -= d->D[kg][i][j] * m->x[kg + RGF][j];
  return v; /* d - D x: the row's value at s = 0 */
}

#if RNGEN > 0
/* Cg x_k + Dg u_k of general row i at the solution m (stage N: no input). */
static double lrti_polish_gen_value(const LQP_FN(data) * d, const LQP_FN(solution) * m, int k,
                                    int i) {
  double v = 0.0;
  int j;
  for (j = 0; j < RNX; ++j) v += d->Cg[k][i][j] * m->x[k][j];
  if (k < RN)
    for (j = 0; j < RNU; ++j) v += d->Dg[k][i][j] * m->u[k][j];
  return v;
}

/* Adds w/2 (g'z)^2 + lin g'z to stage k's cost, g = [Dg_i; Cg_i] over z = [u; x] (S_0 acts on
 * the fixed x_0 in the QP's gradient, Q_0 is unused). */
static void lrti_polish_gen_term(LQP_FN(data) * d, const LQP_FN(data) * o, int k, int i, double w,
                                 double lin) {
  int a, b;
  for (a = 0; a < RNX; ++a) {
    const double ca = o->Cg[k][i][a];
    if (ca == 0.0) continue;
    d->q[k][a] += lin * ca;
    for (b = 0; b < RNX; ++b) d->Q[k][a][b] += w * ca * o->Cg[k][i][b];
  }
  if (k >= RN) return;
  for (a = 0; a < RNU; ++a) {
    const double da = o->Dg[k][i][a];
    if (da == 0.0) continue;
    d->r[k][a] += lin * da;
    for (b = 0; b < RNU; ++b) d->R[k][a][b] += w * da * o->Dg[k][i][b];
    for (b = 0; b < RNX; ++b) d->S[k][a][b] += w * da * o->Cg[k][i][b];
  }
}
#endif

/* Builds the equality-constrained QP for the active set s->pa_* around the saved data. */
static void lrti_polish_build(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  const LQP_FN(data)* o = &s->polish_data;
  int k, i, j, l;
  memcpy(d, o, sizeof(*d));
  memset(d->mask_lbu, 0, sizeof(d->mask_lbu));
  memset(d->mask_ubu, 0, sizeof(d->mask_ubu));
  memset(d->mask_lbx, 0, sizeof(d->mask_lbx));
  memset(d->mask_ubx, 0, sizeof(d->mask_ubx));
  memset(d->mask_g, 0, sizeof(d->mask_g));
  for (k = 0; k < RN; ++k)
    for (j = 0; j < RNU; ++j) {
      if (s->pa_lbu[k][j])
        lrti_polish_box(&d->R[k][j][j], &d->r[k][j], 1.0, o->lbu[k][j], s->py_lbu[k][j]);
      if (s->pa_ubu[k][j])
        lrti_polish_box(&d->R[k][j][j], &d->r[k][j], -1.0, -o->ubu[k][j], s->py_ubu[k][j]);
    }
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < LRTI_NBX; ++j) {
      const int ix = lrti_idxbx[j];
      if (s->pa_lbx[k][j])
        lrti_polish_box(&d->Q[k][ix][ix], &d->q[k][ix], 1.0, o->lbx[k][j], s->py_lbx[k][j]);
      if (s->pa_ubx[k][j])
        lrti_polish_box(&d->Q[k][ix][ix], &d->q[k][ix], -1.0, -o->ubx[k][j], s->py_ubx[k][j]);
    }
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < RNG; ++i) {
      const int st = s->pa_g[k][i];
      double w, lin;
      if (st == 0) continue;
      if (st == 1) { /* active, s = D x - d > 0: zl s + Zl/2 s^2 with s substituted */
        w = o->Zl[k][i];
        lin = o->zl[k][i] - o->Zl[k][i] * o->d[k][i];
      } else { /* active at s = 0: c = d - D x, -y c + rho/2 c^2 */
        w = LRTI_POLISH_RHO;
        lin = s->py_g[k][i] - LRTI_POLISH_RHO * o->d[k][i];
      }
      for (j = 0; j < RNGC; ++j) {
        d->q[k + RGF][j] += lin * o->D[k][i][j];
        for (l = 0; l < RNGC; ++l) d->Q[k + RGF][j][l] += w * o->D[k][i][j] * o->D[k][i][l];
      }
    }
#if RNGEN > 0
  /* General rows (the same two kinds of terms, on g'z = Cg x + Dg u): a soft side active with a
   * positive slack has it substituted (lower: sl = lg - g'z, upper: su = g'z - ug); a side
   * active at slack 0 (or a hard row) is an equality, -y c + rho/2 c^2 with c = g'z - lg
   * (lower) or ug - g'z (upper). */
  memset(d->mask_lg, 0, sizeof(d->mask_lg));
  memset(d->mask_ug, 0, sizeof(d->mask_ug));
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const unsigned char lo = s->pa_gen[k][i][0], hi = s->pa_gen[k][i][1];
      const double zl = o->zl_gen[k][i], Zl = o->Zl_gen[k][i];
      if (lo == 1)
        lrti_polish_gen_term(d, o, k, i, Zl, -zl - Zl * o->lg[k][i]);
      else if (lo == 2)
        lrti_polish_gen_term(d, o, k, i, LRTI_POLISH_RHO,
                             -s->py_gen[k][i][0] - LRTI_POLISH_RHO * o->lg[k][i]);
      if (hi == 1)
        lrti_polish_gen_term(d, o, k, i, Zl, zl - Zl * o->ug[k][i]);
      else if (hi == 2)
        lrti_polish_gen_term(d, o, k, i, LRTI_POLISH_RHO,
                             s->py_gen[k][i][1] - LRTI_POLISH_RHO * o->ug[k][i]);
    }
#endif
}

/* One solve of the polish QP (no inequalities: Newton steps on a linear system). */
static int lrti_polish_solve(LRTI_FN(solver) * s) {
  LQP_FN(solver)* qp = &s->qp;
  const LQP_FN(options) saved = qp->opts;
  int st;
  qp->opts.max_iter = 6;
  qp->opts.warm_start = 0;
  qp->opts.tol_scaled = 0;
  qp->opts.tol_eq = qp->opts.tol_ineq = qp->opts.tol_comp = 1e-14;
  qp->opts.tol_stat = 1e-14 * s->stats.kkt_scale;
  st = LQP_FN(solve)(qp);
  qp->opts = saved;
  return st == LQP_STATUS_SOLVED || st == LQP_STATUS_MAX_ITER;
}

/* Polishes s->qp.sol in place (see above); returns 1 if the polished solution was kept. */
static int lrti_qp_polish(LRTI_FN(solver) * s) {
  LQP_FN(data)* d = &s->qp.data;
  LQP_FN(solution)* m = &s->qp.sol;
  const LQP_FN(data)* o = &s->polish_data;
  double viol = 0.0, neg = 0.0, tol;
  int k, i, j, round, ok = 1;
  memcpy(&s->polish_data, d, sizeof(*d));
  memcpy(&s->polish_sol, m, sizeof(*m));
  /* Active set and first multiplier estimates from the IPM solution. */
  for (k = 0; k < RN; ++k)
    for (j = 0; j < RNU; ++j) {
      s->pa_lbu[k][j] = o->mask_lbu[k][j] && m->lam_lbu[k][j] > m->u[k][j] - o->lbu[k][j];
      s->pa_ubu[k][j] = o->mask_ubu[k][j] && m->lam_ubu[k][j] > o->ubu[k][j] - m->u[k][j];
      s->py_lbu[k][j] = m->lam_lbu[k][j];
      s->py_ubu[k][j] = m->lam_ubu[k][j];
    }
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < LRTI_NBX; ++j) {
      const double xv = m->x[k][lrti_idxbx[j]];
      s->pa_lbx[k][j] = o->mask_lbx[k][j] && m->lam_lbx[k][j] > xv - o->lbx[k][j];
      s->pa_ubx[k][j] = o->mask_ubx[k][j] && m->lam_ubx[k][j] > o->ubx[k][j] - xv;
      s->py_lbx[k][j] = m->lam_lbx[k][j];
      s->py_ubx[k][j] = m->lam_ubx[k][j];
    }
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < RNG; ++i) {
      const double row = lrti_polish_row_value(o, m, k, i) + m->s[k][i];
      s->pa_g[k][i] = 0;
      s->py_g[k][i] = m->lam_g[k][i];
      if (!o->mask_g[k][i] || !(m->lam_g[k][i] > row)) continue;
      s->pa_g[k][i] = m->s[k][i] > m->lam_s[k][i] ? 1 : 2;
    }
#if RNGEN > 0
  /* General rows: a side is active when its multiplier exceeds its value (the oracle's rule);
   * a soft side then with a positive slack when the slack exceeds its multiplier. */
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const double g = lrti_polish_gen_value(o, m, k, i);
      const int soft = o->soft_gen[k][i];
      const double vlo = g - o->lg[k][i] + (soft ? m->sl[k][i] : 0.0);
      const double vhi = o->ug[k][i] - g + (soft ? m->su[k][i] : 0.0);
      s->py_gen[k][i][0] = m->lam_lg[k][i];
      s->py_gen[k][i][1] = m->lam_ug[k][i];
      s->pa_gen[k][i][0] = s->pa_gen[k][i][1] = 0;
      if (o->mask_lg[k][i] && m->lam_lg[k][i] > vlo)
        s->pa_gen[k][i][0] = soft && m->sl[k][i] > m->lam_sl[k][i] ? 1 : 2;
      if (o->mask_ug[k][i] && m->lam_ug[k][i] > vhi)
        s->pa_gen[k][i][1] = soft && m->su[k][i] > m->lam_su[k][i] ? 1 : 2;
    }
#endif
  for (round = 0; round < LRTI_POLISH_ROUNDS && ok; ++round) {
    double cmax = 0.0;
    lrti_polish_build(s);
    if (!lrti_polish_solve(s)) {
      ok = 0;
      break;
    }
    /* y <- y - rho c on every active constraint with a penalty. */
    for (k = 0; k < RN; ++k)
      for (j = 0; j < RNU; ++j) {
        double c;
        if (s->pa_lbu[k][j]) {
          c = m->u[k][j] - o->lbu[k][j];
          s->py_lbu[k][j] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
        if (s->pa_ubu[k][j]) {
          c = o->ubu[k][j] - m->u[k][j];
          s->py_ubu[k][j] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
      }
    for (k = 1; k <= RN; ++k)
      for (j = 0; j < LRTI_NBX; ++j) {
        const double xv = m->x[k][lrti_idxbx[j]];
        double c;
        if (s->pa_lbx[k][j]) {
          c = xv - o->lbx[k][j];
          s->py_lbx[k][j] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
        if (s->pa_ubx[k][j]) {
          c = o->ubx[k][j] - xv;
          s->py_ubx[k][j] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
      }
    for (k = 0; k < LRTI_NGS; ++k)
      for (i = 0; i < RNG; ++i)
        if (s->pa_g[k][i] == 2) {
          const double c = lrti_polish_row_value(o, m, k, i);
          s->py_g[k][i] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
#if RNGEN > 0
    for (k = 0; k <= RN; ++k)
      for (i = 0; i < RNGEN; ++i) {
        const double g = lrti_polish_gen_value(o, m, k, i);
        if (s->pa_gen[k][i][0] == 2) {
          const double c = g - o->lg[k][i];
          s->py_gen[k][i][0] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
        if (s->pa_gen[k][i][1] == 2) {
          const double c = o->ug[k][i] - g;
          s->py_gen[k][i][1] -= LRTI_POLISH_RHO * c;
          cmax = lrti_fmax(cmax, fabs(c));
        }
      }
#endif
    if (cmax <= 1e-13) break;
  }
  memcpy(d, &s->polish_data, sizeof(*d)); /* the QP as it was (qp_view, the KKT measure) */
  if (!ok || !lrti_all_finite(&m->x[0][0], (RN + 1) * RNX) ||
      !lrti_all_finite(&m->u[0][0], RN * RNU)) {
    memcpy(m, &s->polish_sol, sizeof(*m));
    return 0;
  }
  /* Multipliers and slacks of the polished point; then check it is a KKT point of the QP:
   * dropped constraints hold, multipliers of the kept ones are >= 0 (to the IPM's accuracy). */
  tol = s->qp.opts.tol_ineq;
  for (k = 0; k < RN; ++k)
    for (j = 0; j < RNU; ++j) {
      m->lam_lbu[k][j] = s->pa_lbu[k][j] ? s->py_lbu[k][j] : 0.0;
      m->lam_ubu[k][j] = s->pa_ubu[k][j] ? s->py_ubu[k][j] : 0.0;
      if (o->mask_lbu[k][j] && !s->pa_lbu[k][j])
        viol = lrti_fmax(viol, o->lbu[k][j] - m->u[k][j]);
      if (o->mask_ubu[k][j] && !s->pa_ubu[k][j])
        viol = lrti_fmax(viol, m->u[k][j] - o->ubu[k][j]);
      neg = lrti_fmax(neg, lrti_fmax(-m->lam_lbu[k][j], -m->lam_ubu[k][j]));
    }
  for (k = 1; k <= RN; ++k)
    for (j = 0; j < LRTI_NBX; ++j) {
      const double xv = m->x[k][lrti_idxbx[j]];
      m->lam_lbx[k][j] = s->pa_lbx[k][j] ? s->py_lbx[k][j] : 0.0;
      m->lam_ubx[k][j] = s->pa_ubx[k][j] ? s->py_ubx[k][j] : 0.0;
      if (o->mask_lbx[k][j] && !s->pa_lbx[k][j]) viol = lrti_fmax(viol, o->lbx[k][j] - xv);
      if (o->mask_ubx[k][j] && !s->pa_ubx[k][j]) viol = lrti_fmax(viol, xv - o->ubx[k][j]);
      neg = lrti_fmax(neg, lrti_fmax(-m->lam_lbx[k][j], -m->lam_ubx[k][j]));
    }
  for (k = 0; k < LRTI_NGS; ++k)
    for (i = 0; i < RNG; ++i) {
      const double row = lrti_polish_row_value(o, m, k, i);
      if (!o->mask_g[k][i]) {
        m->s[k][i] = m->lam_g[k][i] = m->lam_s[k][i] = 0.0;
      } else if (s->pa_g[k][i] == 1) {
        m->s[k][i] = -row;
        m->lam_g[k][i] = o->zl[k][i] + o->Zl[k][i] * m->s[k][i];
        m->lam_s[k][i] = 0.0;
        viol = lrti_fmax(viol, row);
      } else if (s->pa_g[k][i] == 2) {
        m->s[k][i] = 0.0;
        m->lam_g[k][i] = s->py_g[k][i];
        m->lam_s[k][i] = o->zl[k][i] - m->lam_g[k][i];
        neg = lrti_fmax(neg, lrti_fmax(-m->lam_g[k][i], -m->lam_s[k][i]));
      } else {
        m->s[k][i] = 0.0;
        m->lam_g[k][i] = 0.0;
        m->lam_s[k][i] = o->zl[k][i];
        viol = lrti_fmax(viol, -row);
      }
    }
#if RNGEN > 0
  for (k = 0; k <= RN; ++k)
    for (i = 0; i < RNGEN; ++i) {
      const double g = lrti_polish_gen_value(o, m, k, i);
      const int soft = o->soft_gen[k][i];
      int side;
      for (side = 0; side < 2; ++side) {
        const int on = side == 0 ? o->mask_lg[k][i] : o->mask_ug[k][i];
        const int st = s->pa_gen[k][i][side];
        /* the row's value without its slack: >= 0 when it holds */
        const double row = side == 0 ? g - o->lg[k][i] : o->ug[k][i] - g;
        double lam = 0.0, sv = 0.0, lam_s = 0.0;
        if (on && st == 1) {
          sv = -row;
          lam = o->zl_gen[k][i] + o->Zl_gen[k][i] * sv;
          viol = lrti_fmax(viol, row);
        } else if (on && st == 2) {
          lam = s->py_gen[k][i][side];
          lam_s = soft ? o->zl_gen[k][i] - lam : 0.0;
          neg = lrti_fmax(neg, lrti_fmax(-lam, -lam_s));
        } else if (on) {
          lam_s = soft ? o->zl_gen[k][i] : 0.0;
          viol = lrti_fmax(viol, -row);
        }
        if (side == 0) {
          m->lam_lg[k][i] = lam;
          m->sl[k][i] = soft ? sv : 0.0;
          m->lam_sl[k][i] = soft ? lam_s : 0.0;
        } else {
          m->lam_ug[k][i] = lam;
          m->su[k][i] = soft ? sv : 0.0;
          m->lam_su[k][i] = soft ? lam_s : 0.0;
        }
      }
    }
#endif
  /* A multiplier below -tol_stat (cost units, like the stationarity residual it would leave)
   * means the active set was wrong: keep the IPM's solution. */
  if (viol > tol || neg > s->qp.opts.tol_stat) {
    memcpy(m, &s->polish_sol, sizeof(*m));
    return 0;
  }
  return 1;
}

/* feedback() with an optional line search (solve()). */
static int lrti_feedback(LRTI_FN(solver) * s, int line_search, int exact);

int LRTI_FN(feedback)(LRTI_FN(solver) * s) { return lrti_feedback(s, 0, 0); }

static int lrti_feedback(LRTI_FN(solver) * s, int line_search, int exact) {
  LQP_FN(solver)* qp = &s->qp;
  const double t0 = lrti_now(s);
  int i, qst, status;
  s->stats.sqp_iter = 1;
  s->stats.qp_iter = 0;
  if (!s->prepared) {
    status = s->input_bad ? s->input_bad : LRTI_FN(preparation)(s);
    if (status != LRTI_STATUS_SOLVED) {
      s->stats.status = status;
      return status;
    }
  }
  s->prepared = 0;
  if (!lrti_all_finite(s->x0, RNX)) {
    s->stats.status = LRTI_STATUS_NAN_INPUT;
    return LRTI_STATUS_NAN_INPUT;
  }
  for (i = 0; i < RNX; ++i) qp->data.x0[i] = s->x0[i] - s->x[0][i];
  qp->opts.max_iter = s->opts.qp_max_iter;
  {
    /* Stationarity and complementarity are in cost units (weights up to 1e4..1e6 here): their
     * tolerances scale with the largest gradient entry. Absolute ones would ask for 1e-15
     * relative accuracy: with multipliers ~1e4, lam * t <= 1e-10 needs slacks t ~ 1e-14 that
     * round-off in t = c(z) cannot represent, and the IPM breaks down. Feasibility is in SI
     * units and stays absolute. */
    const double scale = s->opts.qp_tol_absolute ? 1.0 : s->stats.kkt_scale;
    qp->opts.tol_eq = qp->opts.tol_ineq = s->opts.qp_tol;
    qp->opts.tol_stat = qp->opts.tol_comp = s->opts.qp_tol * scale;
  }
  /* Zero multipliers are no warm start: the first QP after init/reset/failure starts cold. */
  qp->opts.warm_start = s->opts.qp_warm_start && s->have_multipliers;
  qp->opts.tol_scaled = 0; /* scaled here, with the gradient scale of the whole problem */
  qst = lrti_qp_solve_regularised(s, exact, &s->stats.qp_iter);
  if (s->opts.qp_tol_absolute && qst != LQP_STATUS_SOLVED) {
    /* An absolute lam * t target can be out of reach of round-off when some multipliers are
     * large (corridor slacks, ~1e6): solve again, cold, at the tolerances relative to the
     * gradient scale (the polish then restores the accuracy on the active set). */
    int more = 0;
    qp->opts.tol_stat = qp->opts.tol_comp = s->opts.qp_tol * s->stats.kkt_scale;
    qp->opts.warm_start = 0;
    qst = lrti_qp_solve_regularised(s, exact, &more);
    s->stats.qp_iter += more;
  }
  s->stats.qp_status = qst;
  if (qst == LQP_STATUS_SOLVED ||
      (qst == LQP_STATUS_MAX_ITER && qp->stats.res_eq <= s->opts.accept_tol &&
       qp->stats.res_ineq <= s->opts.accept_tol)) {
    s->stats.qp_polished = s->opts.qp_polish ? lrti_qp_polish(s) : 0;
    if (!lrti_apply_step(s, line_search ? lrti_line_search(s) : 1.0, !line_search)) {
      lrti_clear_multipliers(s);
      status = LRTI_STATUS_QP_FAILED;
    } else {
      s->have_multipliers = 1;
      if (qst == LQP_STATUS_MAX_ITER) {
        status = LRTI_STATUS_MAX_ITER;
      } else {
        status = s->stats.n_slack_active > 0 ? LRTI_STATUS_SOFTENED : LRTI_STATUS_SOLVED;
      }
    }
  } else {
    /* NaN data (a stage function overflowed), factorisation failure, divergence: keep the
     * previous plan, clear the multipliers so the next QP starts cold. */
    lrti_clear_multipliers(s);
    status = LRTI_STATUS_QP_FAILED;
  }
  s->stats.status = status;
  s->stats.feedback_time = lrti_now(s) - t0;
  return status;
}

int LRTI_FN(rti_step)(LRTI_FN(solver) * s) {
  const int st = LRTI_FN(preparation)(s);
  if (st != LRTI_STATUS_SOLVED) {
    s->stats.status = st;
    return st;
  }
  return LRTI_FN(feedback)(s);
}

int LRTI_FN(solve)(LRTI_FN(solver) * s, int max_iter) {
  const int cold = !s->have_multipliers;
  int it, status = LRTI_STATUS_MAX_ITER, total = 0, last = LRTI_STATUS_SOLVED;
  for (it = 0;; ++it) {
    const int st = LRTI_FN(preparation)(s);
    if (st != LRTI_STATUS_SOLVED) {
      status = st;
      break;
    }
    if (it > 0 && s->stats.kkt_stat <= s->opts.kkt_tol && s->stats.kkt_eq <= s->opts.kkt_tol &&
        s->stats.kkt_ineq <= s->opts.kkt_tol && s->stats.kkt_comp <= s->opts.kkt_tol) {
      status = last == LRTI_STATUS_SOFTENED ? LRTI_STATUS_SOFTENED : LRTI_STATUS_SOLVED;
      break;
    }
    if (it >= max_iter) {
      status = LRTI_STATUS_MAX_ITER;
      break;
    }
    {
      /* Newton only with multipliers to weigh the dynamics' curvature: the first step after a
       * cold start is Gauss-Newton. */
      const int exact = s->opts.exact_hessian && s->have_multipliers;
      if (exact && !lrti_exact_hessian(s)) {
        status = LRTI_STATUS_QP_FAILED;
        break;
      }
      /* From a cold start (init/reset: every stage at one state, no multipliers) the first
       * step is taken in full, as an RTI step: the merit line search cut it to alpha = 1/64
       * on racer_5inch's hover case (rho from the first QP's multipliers, ~1e5, times the
       * dynamics residual the full step leaves) and 30 such steps did not reach the optimum;
       * with the full first step a cold solve() converges in 9-11 iterations on racer_5inch's
       * feasible validation cases, to the point reached after an external rti_step(). */
      last = lrti_feedback(s, it > 0 || !cold, exact);
      total += s->stats.qp_iter;
    }
    if (last == LRTI_STATUS_QP_FAILED || last == LRTI_STATUS_NAN_INPUT) {
      status = last;
      break;
    }
  }
  s->stats.sqp_iter = it;
  s->stats.qp_iter_total = total;
  s->stats.status = status;
  return status;
}

void LRTI_FN(shift)(LRTI_FN(solver) * s) {
  LQP_FN(solution)* m = &s->qp.sol;
  int k;
  {
    const double* in[3];
    double* out[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double xn[RNX];
    in[0] = s->x[RN - 1];
    in[1] = s->u[RN - 1];
    in[2] = s->p[RN - 1];
    out[0] = xn;
    if (LRTI_STAGE_EVAL(in, out, s->stage_work) != 0 || !lrti_all_finite(xn, RNX))
      memcpy(xn, s->x[RN], sizeof(xn));
    memmove(s->x[0], s->x[1], sizeof(double) * RN * RNX);
    memcpy(s->x[RN], xn, sizeof(xn));
  }
  if (RN > 1) memmove(s->u[0], s->u[1], sizeof(double) * (RN - 1) * RNU);
  memmove(s->p[0], s->p[1], sizeof(double) * RN * RNP);
  for (k = 0; k + 1 < LRTI_NGS; ++k) {
    memcpy(s->D[k], s->D[k + 1], sizeof(s->D[k]));
    memcpy(s->d[k], s->d[k + 1], sizeof(s->d[k]));
    s->rows[k] = s->rows[k + 1];
    memcpy(s->slack[k], s->slack[k + 1], sizeof(s->slack[k]));
    memcpy(m->lam_g[k], m->lam_g[k + 1], sizeof(m->lam_g[k]));
    memcpy(m->s[k], m->s[k + 1], sizeof(m->s[k]));
    memcpy(m->lam_s[k], m->lam_s[k + 1], sizeof(m->lam_s[k]));
  }
  if (RN > 1) {
    memmove(m->pi[0], m->pi[1], sizeof(double) * (RN - 1) * RNX);
    memmove(m->lam_lbu[0], m->lam_lbu[1], sizeof(double) * (RN - 1) * RNU);
    memmove(m->lam_ubu[0], m->lam_ubu[1], sizeof(double) * (RN - 1) * RNU);
  }
#if RNGEN > 0
  for (k = 0; k < RN; ++k) {
    memcpy(s->gen_lo[k], s->gen_lo[k + 1], sizeof(s->gen_lo[k]));
    memcpy(s->gen_hi[k], s->gen_hi[k + 1], sizeof(s->gen_hi[k]));
    memcpy(s->gen_sl[k], s->gen_sl[k + 1], sizeof(s->gen_sl[k]));
    memcpy(s->gen_su[k], s->gen_su[k + 1], sizeof(s->gen_su[k]));
    memcpy(s->gen_kl[k], s->gen_kl[k + 1], sizeof(s->gen_kl[k]));
    memcpy(s->gen_ku[k], s->gen_ku[k + 1], sizeof(s->gen_ku[k]));
    memcpy(m->lam_lg[k], m->lam_lg[k + 1], sizeof(m->lam_lg[k]));
    memcpy(m->lam_ug[k], m->lam_ug[k + 1], sizeof(m->lam_ug[k]));
    memcpy(m->sl[k], m->sl[k + 1], sizeof(m->sl[k]));
    memcpy(m->su[k], m->su[k + 1], sizeof(m->su[k]));
    memcpy(m->lam_sl[k], m->lam_sl[k + 1], sizeof(m->lam_sl[k]));
    memcpy(m->lam_su[k], m->lam_su[k + 1], sizeof(m->lam_su[k]));
  }
#endif
  memmove(m->lam_lbx[1], m->lam_lbx[2], sizeof(m->lam_lbx[0]) * (RN - 1));
  memmove(m->lam_ubx[1], m->lam_ubx[2], sizeof(m->lam_ubx[0]) * (RN - 1));
  s->prepared = 0;
}

/* ---- airframe-independent interface (loong_solver_interface.h) ---------------------------- */

static void lrti_if_init(void* s) { LRTI_FN(init)((LRTI_FN(solver)*)s); }
static int lrti_if_reset(void* s, const double* x) { return LRTI_FN(reset)((LRTI_FN(solver)*)s, x); }
static int lrti_if_set_x0(void* s, const double* x) {
  return LRTI_FN(set_x0)((LRTI_FN(solver)*)s, x);
}
static int lrti_if_set_params(void* s, int k, const double* p) {
  return LRTI_FN(set_params)((LRTI_FN(solver)*)s, k, p);
}
static int lrti_if_set_corridor(void* s, int k, int rows, const double* D, const double* d) {
  return LRTI_FN(set_corridor)((LRTI_FN(solver)*)s, k, rows, D, d);
}
static void lrti_if_clear_corridor(void* s) { LRTI_FN(clear_corridor)((LRTI_FN(solver)*)s); }
static int lrti_if_preparation(void* s) { return LRTI_FN(preparation)((LRTI_FN(solver)*)s); }
static int lrti_if_feedback(void* s) { return LRTI_FN(feedback)((LRTI_FN(solver)*)s); }
static int lrti_if_rti_step(void* s) { return LRTI_FN(rti_step)((LRTI_FN(solver)*)s); }
static int lrti_if_solve(void* s, int n) { return LRTI_FN(solve)((LRTI_FN(solver)*)s, n); }
static void lrti_if_shift(void* s) { LRTI_FN(shift)((LRTI_FN(solver)*)s); }
static const double* lrti_if_x(const void* s, int k) {
  return (k < 0 || k > RN) ? 0 : ((const LRTI_FN(solver)*)s)->x[k];
}
static const double* lrti_if_u(const void* s, int k) {
  return (k < 0 || k >= RN) ? 0 : ((const LRTI_FN(solver)*)s)->u[k];
}
static const double* lrti_if_slack(const void* s, int k) {
  return (k < RGF || k > RGL) ? 0 : ((const LRTI_FN(solver)*)s)->slack[k - RGF];
}
static lrti_options* lrti_if_options(void* s) { return &((LRTI_FN(solver)*)s)->opts; }
static const lrti_stats* lrti_if_stats(const void* s) {
  return &((const LRTI_FN(solver)*)s)->stats;
}
static void lrti_if_set_clock(void* s, double (*clock)(void)) {
  ((LRTI_FN(solver)*)s)->clock = clock;
}

void LRTI_FN(qp_view)(const LRTI_FN(solver) * s, lrti_qp_view* v) {
  const LQP_FN(data)* d = &s->qp.data;
  const LQP_FN(solution)* m = &s->qp.sol;
  v->nx = RNX;
  v->nu = RNU;
  v->n = RN;
  v->nbx = LRTI_NBX;
  v->nbx_a = LQP_NBX_A;
  v->ng = RNG;
  v->ng_a = LQP_NG_A;
  v->ngc = RNGC;
  v->ngc_a = LQP_NGC_A;
  v->g_first = RGF;
  v->g_last = RGL;
  v->idxbx = lrti_idxbx;
  v->x0 = d->x0;
  v->A = &d->A[0][0][0];
  v->B = &d->B[0][0][0];
  v->c = &d->c[0][0];
  v->Q = &d->Q[0][0][0];
  v->S = &d->S[0][0][0];
  v->R = &d->R[0][0][0];
  v->q = &d->q[0][0];
  v->r = &d->r[0][0];
  v->lbu = &d->lbu[0][0];
  v->ubu = &d->ubu[0][0];
  v->mask_lbu = &d->mask_lbu[0][0];
  v->mask_ubu = &d->mask_ubu[0][0];
  v->lbx = &d->lbx[0][0];
  v->ubx = &d->ubx[0][0];
  v->mask_lbx = &d->mask_lbx[0][0];
  v->mask_ubx = &d->mask_ubx[0][0];
  v->D = &d->D[0][0][0];
  v->d = &d->d[0][0];
  v->zl = &d->zl[0][0];
  v->Zl = &d->Zl[0][0];
  v->mask_g = &d->mask_g[0][0];
  v->x = &m->x[0][0];
  v->u = &m->u[0][0];
  v->pi = &m->pi[0][0];
  v->lam_lbu = &m->lam_lbu[0][0];
  v->lam_ubu = &m->lam_ubu[0][0];
  v->lam_lbx = &m->lam_lbx[0][0];
  v->lam_ubx = &m->lam_ubx[0][0];
  v->lam_g = &m->lam_g[0][0];
  v->s = &m->s[0][0];
  v->lam_s = &m->lam_s[0][0];
  v->ngen = RNGEN;
  v->ngen_a = LQP_NGEN_A;
  v->Cg = &d->Cg[0][0][0];
  v->Dg = &d->Dg[0][0][0];
  v->lg = &d->lg[0][0];
  v->ug = &d->ug[0][0];
  v->mask_lg = &d->mask_lg[0][0];
  v->mask_ug = &d->mask_ug[0][0];
  v->soft_gen = &d->soft_gen[0][0];
  v->zl_gen = &d->zl_gen[0][0];
  v->Zl_gen = &d->Zl_gen[0][0];
  v->lam_lg = &m->lam_lg[0][0];
  v->lam_ug = &m->lam_ug[0][0];
  v->sl = &m->sl[0][0];
  v->su = &m->su[0][0];
  v->lam_sl = &m->lam_sl[0][0];
  v->lam_su = &m->lam_su[0][0];
}

static void lrti_if_qp_view(const void* s, lrti_qp_view* v) {
  LRTI_FN(qp_view)((const LRTI_FN(solver)*)s, v);
}

static const int* lrti_if_model_jac_x_sparsity(int k) { return LRTI_MODEL_JAC_X_SPARSITY(k); }

static const loong_solver_interface LRTI_FN(interface_table) = {
    LOONG_SOLVER_ABI_VERSION,
    LRTI_NAME_STRING,
    RNX,
    RNU,
    RN,
    RNP,
    RNG,
    RNGC,
    RGF,
    RGL,
    LRTI_CORRIDOR_LAST,
    LRTI_DT,
    sizeof(LRTI_FN(solver)),
    LRTI_N_ROTORS,
    LRTI_IDX_P,
    LRTI_IDX_Q,
    LRTI_IDX_V,
    LRTI_IDX_W,
    LRTI_IDX_F,
    LRTI_IDX_THETA,
    LRTI_IDX_VTHETA,
    LRTI_IDX_DF,
    LRTI_IDX_DVTHETA,
    LRTI_PAR_THETA_HAT,
    LRTI_PAR_PATH_POINT,
    LRTI_PAR_TANGENT,
    LRTI_MASS,
    LRTI_GRAVITY,
    lrti_if_init,
    lrti_if_reset,
    lrti_if_set_x0,
    lrti_if_set_params,
    lrti_if_set_corridor,
    lrti_if_clear_corridor,
    lrti_if_preparation,
    lrti_if_feedback,
    lrti_if_rti_step,
    lrti_if_solve,
    lrti_if_shift,
    lrti_if_x,
    lrti_if_u,
    lrti_if_slack,
    lrti_if_options,
    lrti_if_stats,
    lrti_if_set_clock,
    lrti_if_qp_view,
    LRTI_MODEL_F,
    LRTI_MODEL_JAC_X,
    lrti_if_model_jac_x_sparsity,
    LRTI_MODEL_WORK};

const loong_solver_interface* LRTI_FN(interface)(void) { return &LRTI_FN(interface_table); }

#undef RNX
#undef RNU
#undef RN
#undef RNP
#undef RNG
#undef RNGC
#undef RGF
#undef RGL
#undef RNGEN

/*
 * ocp_qp.c -- primal-dual interior point (Mehrotra predictor-corrector) for the stage-wise OCP
 * QP of ocp_qp.h. Each Newton system is solved by a Riccati recursion over the stages, so one
 * iteration costs O(N (NX+NU)^3): one factorisation, two back/forward substitutions.
 *
 * Compile either with -DLQP_CONFIG_HEADER='"my_config.h"' or #include it from a file that has
 * defined the LQP_* macros first.
 *
 * Notation. Every inequality i is written c_i(z) >= 0 with a slack t_i >= 0 and a multiplier
 * lam_i >= 0 (the soft-row slack s >= 0 is its own "slack"). The Newton step eliminates
 * dt = rp + grad(c)'dz and dlam = rc/t - W dt, W = lam/t, which leaves an equality-constrained
 * QP in dz with the barrier terms W added to the Hessian: that QP is what the Riccati recursion
 * solves. The soft slack ds is eliminated in closed form per row (no extra stage variables).
 * Disabled entries have lam = 0, t = 1 and every contribution multiplied by the mask 0.0, so
 * they change no number in the recursion.
 */
#ifdef LQP_CONFIG_HEADER
#include LQP_CONFIG_HEADER
#endif
#include "ocp_qp.h"

#include <math.h>
#include <string.h>

#define NX LQP_NX
#define NU LQP_NU
#define NN LQP_N
#define NZ LQP_NZ
#define NI LQP_NI
#define NBX LQP_NBX
#define NG LQP_NG
#define NGC LQP_NG_COLS
#define GF LQP_G_FIRST
#define GL LQP_G_LAST
#define OFF_LBU 0
#define OFF_UBU (NU)
#define OFF_LBX (2 * NU)
#define OFF_UBX (2 * NU + LQP_NBX_A)
#define OFF_G (2 * NU + 2 * LQP_NBX_A)
#define OFF_S (2 * NU + 2 * LQP_NBX_A + LQP_NG_A)

/* Compile-time sanity of the configuration (negative array size = error). */
typedef char LQP_FN(config_check_g_range)[(GF >= 1 && GF <= GL && GL <= NN) ? 1 : -1];
typedef char LQP_FN(config_check_ng_cols)[(NGC >= 0 && NGC <= NX && NX >= 1 && NU >= 1) ? 1 : -1];

#ifndef LQP_REFINE_STEPS
#define LQP_REFINE_STEPS 2 /* iterative refinement of the corrector step, when needed */
#endif

#ifdef __cplusplus
#define LQP_RESTRICT __restrict__
#else
#define LQP_RESTRICT restrict
#endif

static const int lqp_idxbx[LQP_NBX_A] = LQP_IDXBX;

/* Optional compile-time sparsity of A and B (see ocp_qp.h): the Riccati products then loop
 * over the listed nonzeros of [B A] only. Without either macro the dense kernels are used. */
#if defined(LQP_A_PATTERN) || defined(LQP_B_PATTERN)
#define LQP_SPARSE_BA 1
#endif
#ifdef LQP_A_PATTERN
static const int lqp_a_pattern[][2] = LQP_A_PATTERN;
#define LQP_A_NNZ ((int)(sizeof(lqp_a_pattern) / sizeof(lqp_a_pattern[0])))
#endif
#ifdef LQP_B_PATTERN
static const int lqp_b_pattern[][2] = LQP_B_PATTERN;
#define LQP_B_NNZ ((int)(sizeof(lqp_b_pattern) / sizeof(lqp_b_pattern[0])))
#endif

static int lqp_finite(double v) {
  return v == v && v - v == 0.0;
}
static int lqp_in_g(int k) {
  return NG > 0 && k >= GF && k <= GL;
}
static double lqp_max(double a, double b) {
  return a > b ? a : b;
}

void LQP_FN(default_options)(LQP_FN(options) * opts) {
  opts->max_iter = LQP_DEFAULT_MAX_ITER;
  opts->tol_stat = LQP_DEFAULT_TOL;
  opts->tol_eq = LQP_DEFAULT_TOL;
  opts->tol_ineq = LQP_DEFAULT_TOL;
  opts->tol_comp = LQP_DEFAULT_TOL;
  opts->warm_start = 0;
  opts->warm_start_min = 1e-8;
  opts->tau_min = 0.995;
}

void LQP_FN(rti_options)(LQP_FN(options) * opts) {
  LQP_FN(default_options)(opts);
  opts->tol_stat = opts->tol_eq = opts->tol_ineq = opts->tol_comp = LQP_RTI_TOL;
  opts->warm_start = 1;
}

void LQP_FN(init)(LQP_FN(solver) * qp) {
  memset(qp, 0, sizeof(*qp));
  LQP_FN(default_options)(&qp->opts);
}

#ifdef LQP_SPARSE_BA
/* With a declared pattern, an entry of A or B outside it would be silently dropped by the
 * sparse products: reject it (and any pattern index out of range) instead. */
static int lqp_check_pattern(const LQP_FN(data) * d) {
  unsigned char on[LQP_NX][LQP_NZ];
  int k, i, j, n;
  memset(on, 0, sizeof(on));
#ifdef LQP_A_PATTERN
  for (n = 0; n < LQP_A_NNZ; ++n) {
    const int r = lqp_a_pattern[n][0], c = lqp_a_pattern[n][1];
    if (r < 0 || r >= NX || c < 0 || c >= NX) return 1;
    on[r][NU + c] = 1;
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NX; ++j) on[i][NU + j] = 1;
#endif
#ifdef LQP_B_PATTERN
  for (n = 0; n < LQP_B_NNZ; ++n) {
    const int r = lqp_b_pattern[n][0], c = lqp_b_pattern[n][1];
    if (r < 0 || r >= NX || c < 0 || c >= NU) return 1;
    on[r][c] = 1;
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NU; ++j) on[i][j] = 1;
#endif
  for (k = 0; k < NN; ++k)
    for (i = 0; i < NX; ++i) {
      for (j = 0; j < NU; ++j)
        if (!on[i][j] && d->B[k][i][j] != 0.0) return 1;
      for (j = 0; j < NX; ++j)
        if (!on[i][NU + j] && d->A[k][i][j] != 0.0) return 1;
    }
  (void)n;
  return 0;
}

/* The nonzeros of [B A] as (row, column of z = [u; x]) lists, B part first; dense parts are
 * listed entry by entry. Built once per solve. */
static void lqp_build_ba_list(LQP_FN(workspace) * w) {
  int n = 0, i, j;
#ifdef LQP_B_PATTERN
  for (j = 0; j < LQP_B_NNZ; ++j, ++n) {
    w->ba_row[n] = lqp_b_pattern[j][0];
    w->ba_col[n] = lqp_b_pattern[j][1];
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NU; ++j, ++n) {
      w->ba_row[n] = i;
      w->ba_col[n] = j;
    }
#endif
  w->n_ba_u = n; /* entries with column < NU: all that stage 0 needs */
#ifdef LQP_A_PATTERN
  for (j = 0; j < LQP_A_NNZ; ++j, ++n) {
    w->ba_row[n] = lqp_a_pattern[j][0];
    w->ba_col[n] = NU + lqp_a_pattern[j][1];
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NX; ++j, ++n) {
      w->ba_row[n] = i;
      w->ba_col[n] = NU + j;
    }
#endif
  w->n_ba = n;
  (void)i;
}
#endif

/* ---------------------------------------------------------------------------------------------
 * Data checks: NaN/Inf anywhere that is read, inconsistent bounds, negative slack weights. */
static int lqp_check_data(const LQP_FN(data) * d) {
  int bad = 0, k, i, j;
  for (i = 0; i < NX; ++i) bad |= !lqp_finite(d->x0[i]);
  for (k = 0; k < NN; ++k) {
    for (i = 0; i < NX; ++i) {
      for (j = 0; j < NX; ++j) bad |= !lqp_finite(d->A[k][i][j]);
      for (j = 0; j < NU; ++j) bad |= !lqp_finite(d->B[k][i][j]);
      bad |= !lqp_finite(d->c[k][i]);
    }
    for (i = 0; i < NU; ++i) {
      for (j = 0; j <= i; ++j) bad |= !lqp_finite(d->R[k][i][j]);
      for (j = 0; j < NX; ++j) bad |= !lqp_finite(d->S[k][i][j]);
      bad |= !lqp_finite(d->r[k][i]);
      if (d->mask_lbu[k][i]) bad |= !lqp_finite(d->lbu[k][i]);
      if (d->mask_ubu[k][i]) bad |= !lqp_finite(d->ubu[k][i]);
    }
  }
  for (k = 1; k <= NN; ++k) {
    for (i = 0; i < NX; ++i) {
      for (j = 0; j <= i; ++j) bad |= !lqp_finite(d->Q[k][i][j]);
      bad |= !lqp_finite(d->q[k][i]);
    }
    for (i = 0; i < NBX; ++i) {
      if (d->mask_lbx[k][i]) bad |= !lqp_finite(d->lbx[k][i]);
      if (d->mask_ubx[k][i]) bad |= !lqp_finite(d->ubx[k][i]);
    }
  }
  for (k = 0; k < LQP_NGS; ++k)
    for (i = 0; i < NG; ++i) {
      if (!d->mask_g[k][i]) continue;
      for (j = 0; j < NGC; ++j) bad |= !lqp_finite(d->D[k][i][j]);
      bad |= !lqp_finite(d->d[k][i]) | !lqp_finite(d->zl[k][i]) | !lqp_finite(d->Zl[k][i]);
    }
  if (bad) return LQP_STATUS_NAN_DATA;
#ifdef LQP_SPARSE_BA
  if (lqp_check_pattern(d) != 0) return LQP_STATUS_INVALID_DATA;
#endif

  for (k = 0; k < NN; ++k)
    for (i = 0; i < NU; ++i)
      if (d->mask_lbu[k][i] && d->mask_ubu[k][i] && d->lbu[k][i] > d->ubu[k][i])
        return LQP_STATUS_INVALID_DATA;
  for (k = 1; k <= NN; ++k)
    for (i = 0; i < NBX; ++i)
      if (d->mask_lbx[k][i] && d->mask_ubx[k][i] && d->lbx[k][i] > d->ubx[k][i])
        return LQP_STATUS_INVALID_DATA;
  for (k = 0; k < LQP_NGS; ++k)
    for (i = 0; i < NG; ++i)
      if (d->mask_g[k][i] && (d->zl[k][i] < 0.0 || d->Zl[k][i] < 0.0))
        return LQP_STATUS_INVALID_DATA;
  return LQP_STATUS_SOLVED;
}

/* ---------------------------------------------------------------------------------------------
 * Pack the data into the stage layout z = [u; x]: symmetric H from lower triangles, [B A],
 * the masks as 0.0/1.0 and the constant part of each constraint value. Done once per solve. */
static void lqp_setup(LQP_FN(solver) * qp) {
  const LQP_FN(data)* d = &qp->data;
  LQP_FN(workspace)* w = &qp->ws;
  int k, i, j;
  memset(w->H, 0, sizeof(w->H));
  memset(w->h, 0, sizeof(w->h));
  memset(w->m, 0, sizeof(w->m));
  memset(w->cst, 0, sizeof(w->cst));
  for (k = 0; k <= NN; ++k) {
    if (k < NN) {
      for (i = 0; i < NU; ++i) {
        for (j = 0; j <= i; ++j) w->H[k][i][j] = w->H[k][j][i] = d->R[k][i][j];
        for (j = 0; j < NX; ++j) w->H[k][NU + j][i] = w->H[k][i][NU + j] = d->S[k][i][j];
        w->h[k][i] = d->r[k][i];
      }
      for (i = 0; i < NX; ++i) {
        for (j = 0; j < NU; ++j) w->BA[k][i][j] = d->B[k][i][j];
        for (j = 0; j < NX; ++j) w->BA[k][i][NU + j] = d->A[k][i][j];
      }
      for (i = 0; i < NX; ++i)
        for (j = 0; j < NZ; ++j) w->BAt[k][j][i] = w->BA[k][i][j];
      for (i = 0; i < NU; ++i) {
        w->m[k][OFF_LBU + i] = d->mask_lbu[k][i] ? 1.0 : 0.0;
        w->m[k][OFF_UBU + i] = d->mask_ubu[k][i] ? 1.0 : 0.0;
        w->cst[k][OFF_LBU + i] = d->mask_lbu[k][i] ? -d->lbu[k][i] : 0.0;
        w->cst[k][OFF_UBU + i] = d->mask_ubu[k][i] ? d->ubu[k][i] : 0.0;
      }
    }
    if (k >= 1) { /* x_0 is fixed: Q_0, q_0 and state bounds of stage 0 do not exist */
      for (i = 0; i < NX; ++i) {
        for (j = 0; j <= i; ++j) w->H[k][NU + i][NU + j] = w->H[k][NU + j][NU + i] = d->Q[k][i][j];
        w->h[k][NU + i] = d->q[k][i];
      }
      for (i = 0; i < NBX; ++i) {
        w->m[k][OFF_LBX + i] = d->mask_lbx[k][i] ? 1.0 : 0.0;
        w->m[k][OFF_UBX + i] = d->mask_ubx[k][i] ? 1.0 : 0.0;
        w->cst[k][OFF_LBX + i] = d->mask_lbx[k][i] ? -d->lbx[k][i] : 0.0;
        w->cst[k][OFF_UBX + i] = d->mask_ubx[k][i] ? d->ubx[k][i] : 0.0;
      }
    }
    if (lqp_in_g(k)) {
      for (i = 0; i < NG; ++i) {
        const double mg = d->mask_g[k - GF][i] ? 1.0 : 0.0;
        w->m[k][OFF_G + i] = mg;
        w->m[k][OFF_S + i] = mg;
        w->cst[k][OFF_G + i] = mg > 0.0 ? d->d[k - GF][i] : 0.0;
      }
    }
  }
#ifdef LQP_SPARSE_BA
  lqp_build_ba_list(w);
#endif
  w->n_active = 0.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i) w->n_active += w->m[k][i];
}

/* Matrix-vector kernels written as row updates (y += row * scalar): with strict IEEE
 * semantics (no reassociation) the compiler vectorises these, not dot-product loops. */
static inline void lqp_symv_add(double (*LQP_RESTRICT H)[NZ], const double* LQP_RESTRICT z,
                                double* LQP_RESTRICT y) { /* y += H z, H symmetric */
  int i, j;
  for (j = 0; j < NZ; ++j) {
    const double zj = z[j];
    for (i = 0; i < NZ; ++i) y[i] += H[j][i] * zj;
  }
}
static inline void lqp_ba_mv_add(double (*LQP_RESTRICT BAt)[NX], const double* LQP_RESTRICT z,
                                 double* LQP_RESTRICT y) { /* y += [B A] z via [B A]' rows */
  int i, j;
  for (j = 0; j < NZ; ++j) {
    const double zj = z[j];
    for (i = 0; i < NX; ++i) y[i] += BAt[j][i] * zj;
  }
}
static inline void lqp_pv_add(double (*LQP_RESTRICT Mn)[NZ], const double* LQP_RESTRICT x,
                              double* LQP_RESTRICT y) { /* y += P x, P = trailing block of Mn */
  int i, j;
  for (j = 0; j < NX; ++j) {
    const double xj = x[j];
    for (i = 0; i < NX; ++i) y[i] += Mn[NU + j][NU + i] * xj;
  }
}

/* Constraint values c_i(z) of stage k (masked); s is read from t[OFF_S..]. */
static void lqp_constraint_values(const LQP_FN(solver) * qp, int k, double* cv) {
  const LQP_FN(workspace)* w = &qp->ws;
  const double* z = w->z[k];
  int i, j;
  for (i = 0; i < NU; ++i) {
    cv[OFF_LBU + i] = z[i] + w->cst[k][OFF_LBU + i];
    cv[OFF_UBU + i] = -z[i] + w->cst[k][OFF_UBU + i];
  }
  for (i = 0; i < NBX; ++i) {
    cv[OFF_LBX + i] = z[NU + lqp_idxbx[i]] + w->cst[k][OFF_LBX + i];
    cv[OFF_UBX + i] = -z[NU + lqp_idxbx[i]] + w->cst[k][OFF_UBX + i];
  }
  for (i = 0; i < NG; ++i) {
    double v = w->cst[k][OFF_G + i] + w->t[k][OFF_S + i];
    if (lqp_in_g(k) && w->m[k][OFF_G + i] > 0.0)
      for (j = 0; j < NGC; ++j) v -= qp->data.D[k - GF][i][j] * z[NU + j];
    cv[OFF_G + i] = v;
    cv[OFF_S + i] = w->t[k][OFF_S + i];
  }
  for (i = NBX; i < LQP_NBX_A; ++i) cv[OFF_LBX + i] = cv[OFF_UBX + i] = 0.0;
  for (i = NG; i < LQP_NG_A; ++i) cv[OFF_G + i] = cv[OFF_S + i] = 0.0;
  for (i = 0; i < NI; ++i) cv[i] *= w->m[k][i];
}

/* Starting point: cold (u at box midpoints, x by simulation, unit slacks/multipliers) or warm
 * (previous solution, slacks and multipliers pushed to >= warm_start_min). */
static void lqp_initial_point(LQP_FN(solver) * qp, int warm) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  const LQP_FN(solution)* sol = &qp->sol;
  const double floor_v = warm ? lqp_max(qp->opts.warm_start_min, 1e-14) : 1.0;
  double cv[NI];
  int k, i, j;
  memset(w->z, 0, sizeof(w->z));
  memset(w->pi, 0, sizeof(w->pi));
  for (i = 0; i < NX; ++i) w->z[0][NU + i] = d->x0[i];
  if (warm) {
    for (k = 0; k < NN; ++k)
      for (i = 0; i < NU; ++i) w->z[k][i] = sol->u[k][i];
    for (k = 1; k <= NN; ++k)
      for (i = 0; i < NX; ++i) w->z[k][NU + i] = sol->x[k][i];
    memcpy(w->pi, sol->pi, sizeof(w->pi));
  } else {
    for (k = 0; k < NN; ++k) {
      for (i = 0; i < NU; ++i) {
        const double ml = w->m[k][OFF_LBU + i], mu = w->m[k][OFF_UBU + i];
        if (ml > 0.0 && mu > 0.0) w->z[k][i] = 0.5 * (d->ubu[k][i] + d->lbu[k][i]);
      }
      for (i = 0; i < NX; ++i) {
        double v = d->c[k][i];
        for (j = 0; j < NZ; ++j) v += w->BA[k][i][j] * w->z[k][j];
        w->z[k + 1][NU + i] = v;
      }
    }
  }
  for (k = 0; k <= NN; ++k) {
    for (i = 0; i < NI; ++i) {
      w->t[k][i] = 1.0;
      w->lam[k][i] = 0.0;
    }
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i)
        if (w->m[k][OFF_S + i] > 0.0)
          w->t[k][OFF_S + i] = warm ? lqp_max(sol->s[k - GF][i], floor_v) : 1.0;
    lqp_constraint_values(qp, k, cv);
    for (i = 0; i < NI; ++i) {
      if (w->m[k][i] == 0.0) continue;
      if (i >= OFF_S) continue; /* s already set */
      w->t[k][i] = lqp_max(cv[i], floor_v);
    }
    for (i = 0; i < NI; ++i) {
      double l = 1.0;
      if (w->m[k][i] == 0.0) continue;
      if (warm) {
        if (i < OFF_UBU)
          l = sol->lam_lbu[k][i - OFF_LBU];
        else if (i < OFF_LBX)
          l = sol->lam_ubu[k][i - OFF_UBU];
        else if (i < OFF_UBX)
          l = sol->lam_lbx[k][i - OFF_LBX];
        else if (i < OFF_G)
          l = sol->lam_ubx[k][i - OFF_UBX];
        else if (i < OFF_S)
          l = sol->lam_g[k - GF][i - OFF_G];
        else
          l = sol->lam_s[k - GF][i - OFF_S];
        l = lqp_max(l, floor_v);
      }
      w->lam[k][i] = l;
    }
  }
}

/* ---------------------------------------------------------------------------------------------
 * Residuals at the current iterate. Fills hx = Hz + h, e (dynamics), rp (inequalities).
 * Returns the inf-norms and the average complementarity mu. */
typedef struct {
  double stat, eq, ineq, comp, mu;
} lqp_residuals;

static lqp_residuals lqp_compute_residuals(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  lqp_residuals res = {0.0, 0.0, 0.0, 0.0, 0.0};
  double rd[NZ], cv[NI], sum_comp = 0.0;
  int k, i, j;
  for (k = 0; k <= NN; ++k) {
    const double* z = w->z[k];
    for (i = 0; i < NZ; ++i) w->hx[k][i] = w->h[k][i];
    lqp_symv_add(w->H[k], z, w->hx[k]);
    if (k < NN) {
      for (i = 0; i < NX; ++i) w->e[k][i] = d->c[k][i] - w->z[k + 1][NU + i];
      lqp_ba_mv_add(w->BAt[k], z, w->e[k]);
      for (i = 0; i < NX; ++i) res.eq = lqp_max(res.eq, fabs(w->e[k][i]));
    }
    /* Stationarity w.r.t. z_k = [u_k; x_k]. */
    for (i = 0; i < NZ; ++i) rd[i] = w->hx[k][i];
    if (k < NN)
      for (j = 0; j < NX; ++j)
        for (i = 0; i < NZ; ++i) rd[i] += w->BA[k][j][i] * w->pi[k][j];
    if (k >= 1)
      for (i = 0; i < NX; ++i) rd[NU + i] -= w->pi[k - 1][i];
    for (i = 0; i < NU; ++i) rd[i] += w->lam[k][OFF_UBU + i] - w->lam[k][OFF_LBU + i];
    for (i = 0; i < NBX; ++i)
      rd[NU + lqp_idxbx[i]] += w->lam[k][OFF_UBX + i] - w->lam[k][OFF_LBX + i];
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        const double lg = w->lam[k][OFF_G + i];
        if (w->m[k][OFF_G + i] == 0.0) continue;
        for (j = 0; j < NGC; ++j) rd[NU + j] += d->D[k - GF][i][j] * lg;
        if (w->m[k][OFF_S + i] > 0.0) {
          const double rs = d->zl[k - GF][i] + d->Zl[k - GF][i] * w->t[k][OFF_S + i] -
                            w->lam[k][OFF_G + i] - w->lam[k][OFF_S + i];
          res.stat = lqp_max(res.stat, fabs(rs));
        }
      }
    if (k < NN)
      for (i = 0; i < NU; ++i) res.stat = lqp_max(res.stat, fabs(rd[i]));
    if (k >= 1)
      for (i = 0; i < NX; ++i) res.stat = lqp_max(res.stat, fabs(rd[NU + i]));
    /* Inequalities and complementarity. */
    lqp_constraint_values(qp, k, cv);
    for (i = 0; i < NI; ++i) {
      const double c = w->lam[k][i] * w->t[k][i] * w->m[k][i];
      w->rp[k][i] = (cv[i] - w->t[k][i]) * w->m[k][i];
      res.ineq = lqp_max(res.ineq, fabs(w->rp[k][i]));
      res.comp = lqp_max(res.comp, fabs(c));
      sum_comp += c;
    }
  }
  res.mu = w->n_active > 0.0 ? sum_comp / w->n_active : 0.0;
  return res;
}

/* ---------------------------------------------------------------------------------------------
 * Riccati factorisation of the barrier-augmented KKT matrix. For each stage, backwards:
 *   M_k = Hbar_k + [B A]' P_{k+1} [B A]   (NZ x NZ, z = [u; x])
 * then a partial Cholesky of the first NU columns: L11, L21 and, in the trailing block, the
 * Schur complement P_k = M_xx - L21 L21'. Returns 0 on success. */
static void lqp_add_barrier_hessian(LQP_FN(solver) * qp, int k, double (*Mk)[NZ]) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int i, a, b;
  for (i = 0; i < NU; ++i) Mk[i][i] += w->W[k][OFF_LBU + i] + w->W[k][OFF_UBU + i];
  for (i = 0; i < NBX; ++i) {
    const int ix = NU + lqp_idxbx[i];
    Mk[ix][ix] += w->W[k][OFF_LBX + i] + w->W[k][OFF_UBX + i];
  }
  if (lqp_in_g(k))
    for (i = 0; i < NG; ++i) {
      const double wg = w->W[k][OFF_G + i], ws = w->W[k][OFF_S + i];
      const double mg = w->m[k][OFF_G + i];
      if (mg == 0.0) { /* disabled: its data (maybe Inf/NaN) must not be touched */
        w->ga[k - GF][i] = 1.0;
        w->gw[k - GF][i] = 0.0;
        continue;
      }
      const double aa = d->Zl[k - GF][i] * mg + wg + ws + (1.0 - mg);
      /* Eliminating ds leaves the effective weight W_g (Zl + W_s) / a on D'D. */
      const double weff = mg * wg * (d->Zl[k - GF][i] * mg + ws) / aa;
      const double* Dr = d->D[k - GF][i];
      w->ga[k - GF][i] = aa;
      w->gw[k - GF][i] = weff;
      for (a = 0; a < NGC; ++a)
        for (b = 0; b < NGC; ++b) Mk[NU + a][NU + b] += weff * Dr[a] * Dr[b];
    }
}

#ifndef LQP_SPARSE_BA
/* Mk += [B A]' P [B A] over the first nc rows/columns, P = trailing block of Mn (full,
 * symmetric). F = P [B A] first: its rows are contiguous, so the inner loops are fixed-length
 * and vectorise. */
static inline void lqp_stage_product(double (*LQP_RESTRICT Mk)[NZ], double (*LQP_RESTRICT Mn)[NZ],
                                     double (*LQP_RESTRICT BA)[NZ], double (*LQP_RESTRICT F)[NZ],
                                     int nc) {
  int i, j, l;
  for (i = 0; i < NX; ++i) {
    for (j = 0; j < nc; ++j) F[i][j] = 0.0;
    for (l = 0; l < NX; ++l) {
      const double p = Mn[NU + i][NU + l];
      for (j = 0; j < nc; ++j) F[i][j] += p * BA[l][j];
    }
  }
  /* Full rows (not just the lower triangle): each row of Mk stays in registers over l and the
   * fixed-length inner loop vectorises, which beats halving the flops with ragged rows. */
  for (i = 0; i < nc; ++i) {
    double acc[NZ];
    for (j = 0; j < nc; ++j) acc[j] = Mk[i][j];
    for (l = 0; l < NX; ++l) {
      const double b = BA[l][i];
      for (j = 0; j < nc; ++j) acc[j] += b * F[l][j];
    }
    for (j = 0; j < nc; ++j) Mk[i][j] = acc[j];
  }
}
#endif

/* Cholesky of the input block and the Schur complement of stage k, in place in Mk (lower):
 *   L11 L11' = M_uu,  L21 = M_xu L11^{-T},  P_k = M_xx - L21 L21'  (P_k stored full).
 * Mk must be full and symmetric on entry (both products form full rows). The rank-NU downdate
 * runs over contiguous rows of L21' (kept in Lt), so it vectorises.
 * with_p = 0 skips P (stage 0: x_0 is fixed, P_0 is never used). Returns 0 on success. */
static int lqp_stage_cholesky(double (*LQP_RESTRICT Mk)[NZ], double (*LQP_RESTRICT Lt)[NX],
                              int with_p) {
  int c, i, j;
  for (c = 0; c < NU; ++c) {
    double piv = Mk[c][c];
    for (j = 0; j < c; ++j) piv -= Mk[c][j] * Mk[c][j];
    if (!(piv > 0.0) || !lqp_finite(piv)) return 1;
    Mk[c][c] = sqrt(piv);
    for (i = c + 1; i < NU; ++i) {
      double s = Mk[i][c];
      for (j = 0; j < c; ++j) s -= Mk[i][j] * Mk[c][j];
      Mk[i][c] = s / Mk[c][c];
    }
  }
  for (i = 0; i < NX; ++i) {
    double* LQP_RESTRICT row = Mk[NU + i];
    for (c = 0; c < NU; ++c) {
      double s = row[c];
      for (j = 0; j < c; ++j) s -= row[j] * Mk[c][j];
      row[c] = s / Mk[c][c];
      Lt[c][i] = row[c];
    }
  }
  if (!with_p) return 0;
  /* Full rows of P_k (M_xx is full and symmetric, and so is the downdate): fixed-length rows
   * vectorise better than the ragged triangle, and the next stage reads P by full rows. */
  for (i = 0; i < NX; ++i) {
    double prow[NX];
    for (j = 0; j < NX; ++j) prow[j] = Mk[NU + i][NU + j];
    for (c = 0; c < NU; ++c) {
      const double lic = Lt[c][i];
      for (j = 0; j < NX; ++j) prow[j] -= lic * Lt[c][j];
    }
    for (j = 0; j < NX; ++j) Mk[NU + i][NU + j] = prow[j];
  }
  return 0;
}

#ifdef LQP_SPARSE_BA
/* Sparse variant of lqp_stage_product over the first nnz entries of the [B A] list (all
 * entries with column < nc come first when nc = NU). Ft = ([B A]' P) row by row: one
 * fixed-length row update per nonzero; then F = Ft' and Mk += [B A]' F, again one row update
 * per nonzero. Cost O(nnz (NX + NZ)) instead of O(NX^2 NZ + NZ^2 NX). */
static inline void lqp_stage_product_sparse(LQP_FN(workspace) * w, double (*LQP_RESTRICT Mk)[NZ],
                                            double (*LQP_RESTRICT Mn)[NZ],
                                            double (*LQP_RESTRICT BA)[NZ], int nc, int nnz) {
  double(*LQP_RESTRICT Ft)[NX] = w->Ft;
  double(*LQP_RESTRICT F)[NZ] = w->F;
  int n, i, j;
  memset(Ft, 0, sizeof(w->Ft));
  for (n = 0; n < nnz; ++n) {
    const int r = w->ba_row[n], c = w->ba_col[n];
    const double a = BA[r][c];
    const double* LQP_RESTRICT prow = Mn[NU + r] + NU;
    double* LQP_RESTRICT frow = Ft[c];
    for (i = 0; i < NX; ++i) frow[i] += a * prow[i];
  }
  for (i = 0; i < NX; ++i)
    for (j = 0; j < nc; ++j) F[i][j] = Ft[j][i];
  for (n = 0; n < nnz; ++n) {
    const int r = w->ba_row[n], c = w->ba_col[n];
    const double a = BA[r][c];
    const double* LQP_RESTRICT frow = F[r];
    double* LQP_RESTRICT mrow = Mk[c];
    for (j = 0; j < nc; ++j) mrow[j] += a * frow[j];
  }
}
#endif

static int lqp_factorize(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  int k, i;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i) w->W[k][i] = w->m[k][i] * w->lam[k][i] / w->t[k][i];

  memcpy(w->M[NN], w->H[NN], sizeof(w->M[NN]));
  lqp_add_barrier_hessian(qp, NN, w->M[NN]);
  for (k = NN - 1; k >= 0; --k) {
    double(*Mk)[NZ] = w->M[k];
    double(*Mn)[NZ] = w->M[k + 1]; /* P_{k+1} = trailing block of M_{k+1} */
    double(*BA)[NZ] = w->BA[k];
    double(*F)[NZ] = w->F;
    memcpy(Mk, w->H[k], sizeof(w->M[k]));
    /* x_0 is fixed, so stage 0 needs only the input block B' P B. */
#ifdef LQP_SPARSE_BA
    (void)F;
    if (k == 0)
      lqp_stage_product_sparse(w, Mk, Mn, BA, NU, w->n_ba_u);
    else
      lqp_stage_product_sparse(w, Mk, Mn, BA, NZ, w->n_ba);
#else
    if (k == 0) /* two call sites with constant widths, so each loop nest is specialised */
      lqp_stage_product(Mk, Mn, BA, F, NU);
    else
      lqp_stage_product(Mk, Mn, BA, F, NZ);
#endif
    lqp_add_barrier_hessian(qp, k, Mk);
    if (lqp_stage_cholesky(Mk, w->Lt, k > 0) != 0) return 1;
  }
  return 0;
}

/* ---------------------------------------------------------------------------------------------
 * Backward/forward substitution with the factorisation in M for the equality-constrained QP
 *   Hbar dz + G' pi = -g,   dx_{k+1} = [B A] dz_k + e_k,   dx_0 = 0,
 * i.e. the Newton system after eliminating the inequalities. pi is the dynamics multiplier. */
static void lqp_riccati_solve(LQP_FN(workspace) * w, double (*g)[NZ], double (*e)[NX],
                              double (*dz)[NZ], double (*pi)[NX]) {
  int k, i, j;
  for (i = 0; i < NX; ++i) w->pv[NN][i] = g[NN][NU + i];
  for (k = NN - 1; k >= 0; --k) {
    double(*Mn)[NZ] = w->M[k + 1]; /* P_{k+1} = trailing block of M_{k+1} */
    double(*L)[NZ] = w->M[k];
    double v[NX], mv[NZ];
    for (i = 0; i < NX; ++i) v[i] = w->pv[k + 1][i];
    lqp_pv_add(Mn, e[k], v);
    for (i = 0; i < NZ; ++i) mv[i] = g[k][i];
    for (j = 0; j < NX; ++j)
      for (i = 0; i < NZ; ++i) mv[i] += w->BA[k][j][i] * v[j];
    for (i = 0; i < NU; ++i) { /* lt = L11^{-1} m_u */
      double s = mv[i];
      for (j = 0; j < i; ++j) s -= L[i][j] * w->lt[k][j];
      w->lt[k][i] = s / L[i][i];
    }
    for (i = 0; i < NX; ++i) {
      double s = mv[NU + i];
      for (j = 0; j < NU; ++j) s -= L[NU + i][j] * w->lt[k][j];
      w->pv[k][i] = s;
    }
  }
  /* du_k = -L11^{-T} (L21' dx_k + lt_k), dx_{k+1} = [B A] dz_k + e_k, pi_k = P dx_{k+1} + p. */
  memset(dz[0], 0, sizeof(dz[0]));
  for (k = 0; k < NN; ++k) {
    double(*L)[NZ] = w->M[k];
    double(*Mn)[NZ] = w->M[k + 1];
    double *z = dz[k], *zn = dz[k + 1];
    double tu[NU];
    for (i = 0; i < NU; ++i) tu[i] = w->lt[k][i];
    for (j = 0; j < NX; ++j) /* tu += L21' dx_k, row-wise so it vectorises */
      for (i = 0; i < NU; ++i) tu[i] += L[NU + j][i] * z[NU + j];
    for (i = NU - 1; i >= 0; --i) {
      double s = tu[i];
      for (j = i + 1; j < NU; ++j) s += L[j][i] * z[j];
      z[i] = -s / L[i][i];
    }
    for (i = 0; i < NU; ++i) zn[i] = 0.0;
    for (i = 0; i < NX; ++i) zn[NU + i] = e[k][i];
    lqp_ba_mv_add(w->BAt[k], z, zn + NU);
    for (i = 0; i < NX; ++i) pi[k][i] = w->pv[k + 1][i];
    lqp_pv_add(Mn, zn + NU, pi[k]);
  }
}

/* Residual of that linear system at (dz, pi), computed from the unfactored stage matrices.
 * With large barrier weights the Riccati recursion loses digits to cancellation; this residual
 * does not, so one refinement step restores the accuracy. Returns its inf-norm. */
static double lqp_reduced_residual(LQP_FN(solver) * qp, double (*g)[NZ], double (*e)[NX],
                                   double (*dz)[NZ], double (*pi)[NX]) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  double nrm = 0.0;
  int k, i, j;
  for (k = 0; k <= NN; ++k) {
    double* r = w->rg[k];
    const double *z = dz[k], *W = w->W[k];
    for (i = 0; i < NZ; ++i) r[i] = g[k][i];
    lqp_symv_add(w->H[k], z, r);
    for (i = 0; i < NU; ++i) r[i] += (W[OFF_LBU + i] + W[OFF_UBU + i]) * z[i];
    for (i = 0; i < NBX; ++i) {
      const int ix = NU + lqp_idxbx[i];
      r[ix] += (W[OFF_LBX + i] + W[OFF_UBX + i]) * z[ix];
    }
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        double ddx = 0.0;
        if (w->m[k][OFF_G + i] == 0.0) continue;
        for (j = 0; j < NGC; ++j) ddx += d->D[k - GF][i][j] * z[NU + j];
        ddx *= w->gw[k - GF][i];
        for (j = 0; j < NGC; ++j) r[NU + j] += d->D[k - GF][i][j] * ddx;
      }
    if (k < NN) {
      for (j = 0; j < NX; ++j)
        for (i = 0; i < NZ; ++i) r[i] += w->BA[k][j][i] * pi[k][j];
      for (i = 0; i < NX; ++i) w->re[k][i] = e[k][i] - dz[k + 1][NU + i];
      lqp_ba_mv_add(w->BAt[k], z, w->re[k]);
      for (i = 0; i < NX; ++i) nrm = lqp_max(nrm, fabs(w->re[k][i]));
    }
    if (k >= 1)
      for (i = 0; i < NX; ++i) r[NU + i] -= pi[k - 1][i];
    if (k == 0)
      for (i = 0; i < NX; ++i) r[NU + i] = 0.0; /* x_0 is not a variable */
    if (k == NN)
      for (i = 0; i < NU; ++i) r[i] = 0.0; /* nor is u_N */
    for (i = 0; i < NZ; ++i) nrm = lqp_max(nrm, fabs(r[i]));
  }
  return nrm;
}

/* ---------------------------------------------------------------------------------------------
 * One Newton solve with the current factorisation and complementarity target rc:
 * fills dz, pi_new, dt, dlam. Up to `refine` iterative-refinement steps while the residual of
 * the linear system exceeds refine_tol. */
static void lqp_newton_solve(LQP_FN(solver) * qp, int refine, double refine_tol) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int k, i, j;
  /* Gradient of the Newton QP: H z + h - sum grad(c_i) (lam + rc/t - W rp). */
  for (k = 0; k <= NN; ++k) {
    double* g = w->grad[k];
    const double *lam = w->lam[k], *t = w->t[k], *rc = w->rc[k], *rp = w->rp[k];
    const double *W = w->W[k], *m = w->m[k];
    double y[NI];
    for (i = 0; i < NI; ++i) y[i] = m[i] * (lam[i] + rc[i] / t[i] - W[i] * rp[i]);
    for (i = 0; i < NZ; ++i) g[i] = w->hx[k][i];
    for (i = 0; i < NU; ++i) g[i] += y[OFF_UBU + i] - y[OFF_LBU + i];
    for (i = 0; i < NBX; ++i) g[NU + lqp_idxbx[i]] += y[OFF_UBX + i] - y[OFF_LBX + i];
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        const int ig = OFF_G + i, is = OFF_S + i;
        if (m[ig] == 0.0) {
          w->gb[k - GF][i] = 0.0;
          continue;
        }
        const double s = t[is], rs = d->Zl[k - GF][i] * s + d->zl[k - GF][i] - lam[ig] - lam[is];
        const double b = m[ig] * (-rs + rc[ig] / t[ig] - W[ig] * rp[ig] + rc[is] / s);
        const double gam =
            m[ig] * (lam[ig] + rc[ig] / t[ig] - W[ig] * rp[ig] - W[ig] * b / w->ga[k - GF][i]);
        w->gb[k - GF][i] = b;
        for (j = 0; j < NGC; ++j) g[NU + j] += d->D[k - GF][i][j] * gam;
      }
  }
  lqp_riccati_solve(w, w->grad, w->e, w->dz, w->pi_new);
  for (; refine > 0; --refine) {
    const double r = lqp_reduced_residual(qp, w->grad, w->e, w->dz, w->pi_new);
    if (!(r > refine_tol)) break;
    lqp_riccati_solve(w, w->rg, w->re, w->ddz, w->dpi);
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NZ; ++i) w->dz[k][i] += w->ddz[k][i];
    for (k = 0; k < NN; ++k)
      for (i = 0; i < NX; ++i) w->pi_new[k][i] += w->dpi[k][i];
  }
  /* Recover the slack and multiplier steps. */
  for (k = 0; k <= NN; ++k) {
    const double *dz = w->dz[k], *rp = w->rp[k], *m = w->m[k];
    double* dt = w->dt[k];
    for (i = 0; i < NU; ++i) {
      dt[OFF_LBU + i] = m[OFF_LBU + i] * (rp[OFF_LBU + i] + dz[i]);
      dt[OFF_UBU + i] = m[OFF_UBU + i] * (rp[OFF_UBU + i] - dz[i]);
    }
    for (i = 0; i < LQP_NBX_A; ++i) {
      const double dv = i < NBX ? dz[NU + lqp_idxbx[i]] : 0.0;
      dt[OFF_LBX + i] = m[OFF_LBX + i] * (rp[OFF_LBX + i] + dv);
      dt[OFF_UBX + i] = m[OFF_UBX + i] * (rp[OFF_UBX + i] - dv);
    }
    for (i = 0; i < LQP_NG_A; ++i) {
      double ds = 0.0, ddx = 0.0;
      if (lqp_in_g(k) && i < NG && m[OFF_G + i] > 0.0) {
        for (j = 0; j < NGC; ++j) ddx += d->D[k - GF][i][j] * dz[NU + j];
        ds = (w->gb[k - GF][i] + w->W[k][OFF_G + i] * ddx) / w->ga[k - GF][i];
      }
      dt[OFF_G + i] = m[OFF_G + i] * (rp[OFF_G + i] - ddx + ds);
      dt[OFF_S + i] = m[OFF_S + i] * ds;
    }
    for (i = 0; i < NI; ++i) w->dlam[k][i] = m[i] * (w->rc[k][i] / w->t[k][i] - w->W[k][i] * dt[i]);
  }
}

/* Largest alpha in (0, 1] keeping t + alpha dt >= 0 and lam + alpha dlam >= 0. One flat,
 * branch-free loop over all stages so that it vectorises. */
static double lqp_max_step(const LQP_FN(workspace) * w) {
  const double *t = &w->t[0][0], *dt = &w->dt[0][0];
  const double *l = &w->lam[0][0], *dl = &w->dlam[0][0];
  double alpha = 1.0;
  int i;
  for (i = 0; i < (NN + 1) * NI; ++i) {
    const double at = dt[i] < 0.0 ? -t[i] / dt[i] : 1.0;
    const double al = dl[i] < 0.0 ? -l[i] / dl[i] : 1.0;
    const double a = at < al ? at : al;
    alpha = a < alpha ? a : alpha;
  }
  return alpha;
}

static void lqp_write_solution(LQP_FN(solver) * qp) {
  const LQP_FN(workspace)* w = &qp->ws;
  LQP_FN(solution)* sol = &qp->sol;
  int k, i;
  memset(sol, 0, sizeof(*sol));
  for (k = 0; k <= NN; ++k) {
    const double *lam = w->lam[k], *m = w->m[k];
    for (i = 0; i < NX; ++i) sol->x[k][i] = w->z[k][NU + i];
    if (k < NN) {
      for (i = 0; i < NU; ++i) {
        sol->u[k][i] = w->z[k][i];
        sol->lam_lbu[k][i] = m[OFF_LBU + i] * lam[OFF_LBU + i];
        sol->lam_ubu[k][i] = m[OFF_UBU + i] * lam[OFF_UBU + i];
      }
      for (i = 0; i < NX; ++i) sol->pi[k][i] = w->pi[k][i];
    }
    for (i = 0; i < NBX; ++i) {
      sol->lam_lbx[k][i] = m[OFF_LBX + i] * lam[OFF_LBX + i];
      sol->lam_ubx[k][i] = m[OFF_UBX + i] * lam[OFF_UBX + i];
    }
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        sol->lam_g[k - GF][i] = m[OFF_G + i] * lam[OFF_G + i];
        sol->s[k - GF][i] = m[OFF_S + i] * w->t[k][OFF_S + i];
        sol->lam_s[k - GF][i] = m[OFF_S + i] * lam[OFF_S + i];
      }
  }
}

/* Push every enabled slack and multiplier to at least the size of the residuals at a warm
 * point: a warm point of a changed QP sits on the boundary of the old active set, and this
 * gives the Newton steps room to change it, while a warm start from an optimum stays put. */
static void lqp_shift_warm_point(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  const lqp_residuals res = lqp_compute_residuals(qp);
  double shift = lqp_max(lqp_max(res.stat, res.eq), res.ineq);
  int k, i;
  if (!(shift < 1.0)) shift = 1.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i)
      if (w->m[k][i] > 0.0) {
        w->t[k][i] = lqp_max(w->t[k][i], shift);
        w->lam[k][i] = lqp_max(w->lam[k][i], shift);
      }
}

/* Interior-point iterations from the current point; returns the status, *iter the count. */
static int lqp_iterate(LQP_FN(solver) * qp, int max_iter, int* iter_out, lqp_residuals* res_out) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(options)* o = &qp->opts;
  int status = LQP_STATUS_MAX_ITER, iter = 0, k, i;
  lqp_residuals res;
  for (;;) {
    double alpha, alpha_aff, mu_aff, sigma, tau, target, refine_tol, sum = 0.0;
    res = lqp_compute_residuals(qp);
    if (!lqp_finite(res.stat + res.eq + res.ineq + res.comp)) {
      status = LQP_STATUS_FACTORIZATION_FAILED;
      break;
    }
    if (res.stat <= o->tol_stat && res.eq <= o->tol_eq && res.ineq <= o->tol_ineq &&
        res.comp <= o->tol_comp) {
      status = LQP_STATUS_SOLVED;
      break;
    }
    if (iter >= max_iter) break;
    if (lqp_factorize(qp) != 0) {
      status = LQP_STATUS_FACTORIZATION_FAILED;
      break;
    }
    /* Predictor (affine scaling): rc = -lam t. */
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NI; ++i) w->rc[k][i] = -w->m[k][i] * w->lam[k][i] * w->t[k][i];
    lqp_newton_solve(qp, 0, 0.0);
    alpha = lqp_max_step(w);
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NI; ++i)
        sum += w->m[k][i] * (w->lam[k][i] + alpha * w->dlam[k][i]) *
               (w->t[k][i] + alpha * w->dt[k][i]);
    mu_aff = w->n_active > 0.0 ? sum / w->n_active : 0.0;
    sigma = res.mu > 0.0 ? mu_aff / res.mu : 0.0;
    sigma = sigma * sigma * sigma;
    if (sigma > 1.0) sigma = 1.0;
    /* Corrector: rc = sigma mu - lam t - dlam_aff dt_aff. The centring target is kept above
     * a tenth of the complementarity tolerance: driving lam t far below it gains nothing and
     * makes W = lam/t so large that the Riccati recursion loses the stationarity accuracy. */
    /* Refine only when the linear-solve error could matter against the residual to be
     * removed (in practice: in the last iterations, where W = lam/t is large). */
    refine_tol = 1e-2 * lqp_max(res.stat, o->tol_stat);
    target = sigma * res.mu;
    if (target < 0.1 * o->tol_comp && res.mu > 0.1 * o->tol_comp) target = 0.1 * o->tol_comp;
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NI; ++i)
        w->rc[k][i] =
            w->m[k][i] * (target - w->lam[k][i] * w->t[k][i] - w->dlam[k][i] * w->dt[k][i]);
    lqp_newton_solve(qp, LQP_REFINE_STEPS, refine_tol);
    /* tau -> 1 as mu -> 0 for fast local convergence, but never so close to 1 that one step
     * can collapse a slack by more than 1e4 (which would blow up W in the next iteration). */
    tau = 1.0 - res.mu;
    if (tau < o->tau_min) tau = o->tau_min;
    if (tau > 0.9999) tau = 0.9999;
    alpha_aff = alpha;
    alpha = lqp_max_step(w);
    if (alpha < 0.5 * alpha_aff) {
      /* Safeguard: when the active set changes (typically after a warm start) Mehrotra's
       * second-order term can point into the boundary and the iterates cycle with tiny steps.
       * Take a plain centred Newton step instead. */
      target = lqp_max(sigma, 0.1) * res.mu;
      for (k = 0; k <= NN; ++k)
        for (i = 0; i < NI; ++i) w->rc[k][i] = w->m[k][i] * (target - w->lam[k][i] * w->t[k][i]);
      lqp_newton_solve(qp, LQP_REFINE_STEPS, refine_tol);
      alpha = lqp_max_step(w);
    }
    alpha *= tau;
    if (alpha > 1.0) alpha = 1.0;
    for (k = 0; k <= NN; ++k) {
      for (i = 0; i < NZ; ++i) w->z[k][i] += alpha * w->dz[k][i];
      for (i = 0; i < NI; ++i) {
        w->t[k][i] += alpha * w->dt[k][i];
        w->lam[k][i] += alpha * w->dlam[k][i];
      }
      if (k < NN)
        for (i = 0; i < NX; ++i) w->pi[k][i] += alpha * (w->pi_new[k][i] - w->pi[k][i]);
    }
    ++iter;
  }
  *iter_out = iter;
  *res_out = res;
  return status;
}

int LQP_FN(solve)(LQP_FN(solver) * qp) {
  LQP_FN(stats)* st = &qp->stats;
  const int max_iter = qp->opts.max_iter;
  int status = lqp_check_data(&qp->data);
  int iter = 0;
  lqp_residuals res = {0.0, 0.0, 0.0, 0.0, 0.0};
  st->iter = 0;
  if (status != LQP_STATUS_SOLVED) {
    st->status = status;
    return status;
  }
  lqp_setup(qp);
  if (qp->opts.warm_start) {
    /* Mehrotra's method can cycle from a warm point when the active set changes; after half
     * the iteration budget without convergence, restart cold with the rest of it. */
    int warm_iter = 0;
    lqp_initial_point(qp, 1);
    lqp_shift_warm_point(qp);
    status = lqp_iterate(qp, max_iter / 2 > 0 ? max_iter / 2 : 1, &warm_iter, &res);
    if (status == LQP_STATUS_SOLVED) {
      iter = warm_iter;
    } else {
      lqp_initial_point(qp, 0);
      status = lqp_iterate(qp, max_iter - warm_iter, &iter, &res);
      iter += warm_iter;
    }
  } else {
    lqp_initial_point(qp, 0);
    status = lqp_iterate(qp, max_iter, &iter, &res);
  }
  st->iter = iter;
  st->status = status;
  if (status == LQP_STATUS_SOLVED || status == LQP_STATUS_MAX_ITER) {
    st->res_stat = res.stat;
    st->res_eq = res.eq;
    st->res_ineq = res.ineq;
    st->res_comp = res.comp;
    st->mu = res.mu;
    lqp_write_solution(qp);
  }
  return status;
}

#undef NX
#undef NU
#undef NN
#undef NZ
#undef NI
#undef NBX
#undef NG
#undef NGC
#undef GF
#undef GL
#undef OFF_LBU
#undef OFF_UBU
#undef OFF_LBX
#undef OFF_UBX
#undef OFF_G
#undef OFF_S
#undef LQP_RESTRICT
#undef LQP_SPARSE_BA
#undef LQP_A_NNZ
#undef LQP_B_NNZ

/*
 * ocp_qp_ipm.c -- part of ocp_qp.c (the interior-point loop: set-up, starting point, residuals,
 * Newton steps, step length, stopping). Included by ocp_qp.c after its configuration and macros;
 * never compiled on its own.
 */
#ifndef LQP_OCP_QP_UNIT
#error \
    "ocp_qp_ipm.c is part of ocp_qp.c: compile ocp_qp.c (or the generated <name>_solver.c), not this file"
#endif

/* ---------------------------------------------------------------------------------------------
 * Pack the data into the stage layout z = [u; x]: symmetric R, S, Q blocks from lower
 * triangles (x rows padded with zeros), [B A] by columns, the masks as 0.0/1.0 and the
 * constant part of each constraint value. Done once per solve. */
static void lqp_setup(LQP_FN(solver) * qp) {
  const LQP_FN(data)* d = &qp->data;
  LQP_FN(workspace)* w = &qp->ws;
  int k, i, j;
  /* P, Lxu, Pe, Ft and pv are overwritten over their full padded rows before being read; only
   * the padding of the blocks built from the data (and of the scratch Fx) must be zero. */
  memset(w->Hxx[0], 0, sizeof(w->Hxx[0]));
  memset(w->Fx, 0, sizeof(w->Fx));
  memset(w->h, 0, sizeof(w->h));
  memset(w->m, 0, sizeof(w->m));
  memset(w->cst, 0, sizeof(w->cst));
  if (!w->ba_ready) {
    /* The structure of [B A] is a compile-time constant: the column lists and the zeros of the
     * dense copies are set up once (init zeroes ba_ready); each solve writes the stored entries
     * only. */
#ifdef LQP_SPARSE_BA
    lqp_build_ba_columns(w);
#endif
    memset(w->bat, 0, sizeof(w->bat));
    memset(w->bar, 0, sizeof(w->bar));
    w->ba_ready = 1;
  }
  for (k = 0; k <= NN; ++k) {
    if (k < NN) {
      for (i = 0; i < NU; ++i) {
        for (j = 0; j <= i; ++j) w->Huu[k][i][j] = w->Huu[k][j][i] = d->R[k][i][j];
        for (j = 0; j < NX; ++j) w->Hux[k][i][j] = d->S[k][i][j];
        for (j = NX; j < NXP; ++j) w->Hux[k][i][j] = 0.0;
        w->h[k][i] = d->r[k][i];
      }
      for (j = 0; j < NZ; ++j) {
        int n;
        for (n = LQP_COL_BEGIN(w, j); n < LQP_COL_END(w, j); ++n) {
          const int r = LQP_COL_ROW(w, n, j);
          w->ba_val[k][n] = j < NU ? d->B[k][r][j] : d->A[k][r][j - NU];
        }
      }
      for (j = 0; j < NZ; ++j) { /* the stored entries (with a pattern, the rest is zero) */
        int n;
        for (n = LQP_COL_BEGIN(w, j); n < LQP_COL_END(w, j); ++n) {
          const int r = LQP_COL_ROW(w, n, j);
          w->bat[k][j][r] = w->bar[k][r][j] = w->ba_val[k][n];
        }
      }
      for (i = 0; i < NU; ++i) {
        w->m[k][OFF_LBU + i] = d->mask_lbu[k][i] ? 1.0 : 0.0;
        w->m[k][OFF_UBU + i] = d->mask_ubu[k][i] ? 1.0 : 0.0;
        w->cst[k][OFF_LBU + i] = d->mask_lbu[k][i] ? -d->lbu[k][i] : 0.0;
        w->cst[k][OFF_UBU + i] = d->mask_ubu[k][i] ? d->ubu[k][i] : 0.0;
      }
    }
    if (k >= 1) { /* x_0 is fixed: Q_0, q_0 and state bounds of stage 0 do not exist */
      for (i = 0; i < NX; ++i) {
        for (j = 0; j <= i; ++j) w->Hxx[k][i][j] = w->Hxx[k][j][i] = d->Q[k][i][j];
        for (j = NX; j < NXP; ++j) w->Hxx[k][i][j] = 0.0;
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
      double(*Dp)[LQP_NGCP] = w->Dp[k - GF];
      double(*Dt)[LQP_NGP] = w->Dt[k - GF];
      memset(Dp, 0, sizeof(w->Dp[0]));
      memset(Dt, 0, sizeof(w->Dt[0]));
      for (i = 0; i < NG; ++i) {
        const double mg = d->mask_g[k - GF][i] ? 1.0 : 0.0;
        w->m[k][OFF_G + i] = mg;
        w->m[k][OFF_S + i] = mg;
        w->cst[k][OFF_G + i] = mg > 0.0 ? d->d[k - GF][i] : 0.0;
        if (mg > 0.0)
          for (j = 0; j < NGC; ++j) Dp[i][j] = Dt[j][i] = d->D[k - GF][i][j];
      }
    }
  }
#if NGEN > 0
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NGEN; ++i) {
      const double mlo = d->mask_lg[k][i] ? 1.0 : 0.0, mhi = d->mask_ug[k][i] ? 1.0 : 0.0;
      const double soft = d->soft_gen[k][i] ? 1.0 : 0.0;
      double* g = w->gz[k][i];
      w->m[k][OFF_GLO + i] = mlo;
      w->m[k][OFF_GUP + i] = mhi;
      w->m[k][OFF_SL + i] = mlo * soft;
      w->m[k][OFF_SU + i] = mhi * soft;
      w->cst[k][OFF_GLO + i] = mlo > 0.0 ? -d->lg[k][i] : 0.0;
      w->cst[k][OFF_GUP + i] = mhi > 0.0 ? d->ug[k][i] : 0.0;
      for (j = 0; j < NZ; ++j) g[j] = 0.0;
      if (mlo == 0.0 && mhi == 0.0) continue; /* its data (maybe NaN) is never read */
      for (j = 0; j < LQP_GEN_NZC; ++j) {
        const int c = lqp_gen_col(j);
        g[c] = c < NU ? (k < NN ? d->Dg[k][i][c] : 0.0) : d->Cg[k][i][c - NU];
      }
    }
#endif
  lqp_drop_constant_bounds(qp);
  w->n_active = 0.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i) w->n_active += w->m[k][i];
}

/* Constraint values c_i(z) of stage k (masked); s is read from t[OFF_S..]. */
static LQP_HOT void lqp_constraint_values(const LQP_FN(solver) * qp, int k, double* cv) {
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
  if (lqp_in_g(k)) {
    double dx[LQP_NGP];
    lqp_d_mv(w, k, z + NU, dx);
    for (i = 0; i < NG; ++i) {
      cv[OFF_G + i] = w->cst[k][OFF_G + i] + w->t[k][OFF_S + i] - dx[i];
      cv[OFF_S + i] = w->t[k][OFF_S + i];
    }
  } else {
    for (i = 0; i < NG; ++i) {
      cv[OFF_G + i] = w->cst[k][OFF_G + i] + w->t[k][OFF_S + i];
      cv[OFF_S + i] = w->t[k][OFF_S + i];
    }
  }
  for (i = 0; i < NGEN; ++i) {
    const double* g = w->gz[k][i];
    double v = 0.0;
    for (j = 0; j < LQP_GEN_NZC; ++j) {
      const int c = lqp_gen_col(j);
      v += g[c] * z[c];
    }
    cv[OFF_GLO + i] = v + w->cst[k][OFF_GLO + i] + w->m[k][OFF_SL + i] * w->t[k][OFF_SL + i];
    cv[OFF_GUP + i] = -v + w->cst[k][OFF_GUP + i] + w->m[k][OFF_SU + i] * w->t[k][OFF_SU + i];
    cv[OFF_SL + i] = w->t[k][OFF_SL + i];
    cv[OFF_SU + i] = w->t[k][OFF_SU + i];
  }
  for (i = NBX; i < LQP_NBX_A; ++i) cv[OFF_LBX + i] = cv[OFF_UBX + i] = 0.0;
  for (i = NG; i < LQP_NG_A; ++i) cv[OFF_G + i] = cv[OFF_S + i] = 0.0;
  for (i = 0; i < NI; ++i) cv[i] *= w->m[k][i];
}

/* Complementarity of the cold start: a tenth of the scale of the problem's multipliers. With
 * enabled soft rows that is their largest L1 slack weight (a soft row's multiplier lies in
 * [0, zl] at a solution; an active corridor row's is near zl, 1e6 in the MPCC); without, the
 * linear cost's largest entry (what a bound's multiplier balances); 1 at the least. Started at
 * t = lam = 1 the multipliers climbed six decades in short steps, and a fifth of the closed
 * loop's cold solves hit the iteration cap; with lam t = mu0 they start on the scale they end
 * on, and rows far from their bound (t large) start with small multipliers. The cost enters
 * only without soft rows: a huge finite cost (a path point at 1e300) would otherwise set
 * multipliers of 1e299 that the next warm starts inherit. */
static double lqp_cold_mu0(const LQP_FN(solver) * qp) {
  const LQP_FN(workspace)* w = &qp->ws;
  double scale = 0.0;
  int k, i;
  for (k = GF; k <= GL; ++k)
    for (i = 0; i < NG; ++i)
      if (w->m[k][OFF_S + i] > 0.0) scale = lqp_max(scale, qp->data.zl[k - GF][i]);
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NGEN; ++i)
      if (w->m[k][OFF_SL + i] > 0.0 || w->m[k][OFF_SU + i] > 0.0)
        scale = lqp_max(scale, qp->data.zl_gen[k][i]);
  if (scale == 0.0)
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NZ; ++i) scale = lqp_max(scale, fabs(w->h[k][i]));
  return lqp_max(1.0, 0.1 * scale);
}

/* Starting point: cold (u at box midpoints, x by simulation, slacks t = max(value, 1) and
 * multipliers mu0 / t) or warm (previous solution, slacks and multipliers pushed to
 * >= warm_start_min). */
static void lqp_initial_point(LQP_FN(solver) * qp, int warm) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  const LQP_FN(solution)* sol = &qp->sol;
  const double floor_v = warm ? lqp_max(qp->opts.warm_start_min, 1e-14) : 1.0;
  const double mu0 = warm ? 0.0 : lqp_cold_mu0(qp);
  double cv[NI];
  int k, i;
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
      for (i = 0; i < NX; ++i) w->z[k + 1][NU + i] = d->c[k][i];
      lqp_ba_mv_add(w, k, w->z[k], w->z[k + 1] + NU);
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
    for (i = 0; i < NGEN; ++i) {
      if (w->m[k][OFF_SL + i] > 0.0)
        w->t[k][OFF_SL + i] = warm ? lqp_max(sol->sl[k][i], floor_v) : 1.0;
      if (w->m[k][OFF_SU + i] > 0.0)
        w->t[k][OFF_SU + i] = warm ? lqp_max(sol->su[k][i], floor_v) : 1.0;
    }
    lqp_constraint_values(qp, k, cv);
    for (i = 0; i < NI; ++i) {
      if (w->m[k][i] == 0.0) continue;
      if (i >= OFF_S) continue; /* s, sl, su already set */
      w->t[k][i] = lqp_max(cv[i], floor_v);
    }
    for (i = 0; i < NI; ++i) {
      double l = mu0 / w->t[k][i]; /* cold: lam t = mu0, t >= 1 */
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
        else if (i < OFF_GLO)
          l = sol->lam_g[k - GF][i - OFF_G];
        else if (i < OFF_GUP)
          l = sol->lam_lg[k][i - OFF_GLO];
        else if (i < OFF_S)
          l = sol->lam_ug[k][i - OFF_GUP];
        else if (i < OFF_SL)
          l = sol->lam_s[k - GF][i - OFF_S];
        else if (i < OFF_SU)
          l = sol->lam_sl[k][i - OFF_SL];
        else
          l = sol->lam_su[k][i - OFF_SU];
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

static LQP_HOT lqp_residuals lqp_compute_residuals(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  lqp_residuals res = {0.0, 0.0, 0.0, 0.0, 0.0};
  double rd[NZ], sum_comp = 0.0;
  int k, i, j;
  for (k = 0; k <= NN; ++k) {
    const double* z = w->z[k];
    for (i = 0; i < NZ; ++i) w->hx[k][i] = w->h[k][i];
    lqp_hess_mv_add(w, k, z, w->hx[k]);
    if (k < NN) {
      for (i = 0; i < NX; ++i) w->e[k][i] = d->c[k][i] - w->z[k + 1][NU + i];
      lqp_ba_mv_add(w, k, z, w->e[k]);
      for (i = 0; i < NX; ++i) res.eq = lqp_max(res.eq, fabs(w->e[k][i]));
    }
    /* Stationarity w.r.t. z_k = [u_k; x_k]. */
    for (i = 0; i < NZ; ++i) rd[i] = w->hx[k][i];
    if (k < NN) lqp_bat_mv_add(w, k, w->pi[k], rd, NZ);
    if (k >= 1)
      for (i = 0; i < NX; ++i) rd[NU + i] -= w->pi[k - 1][i];
    for (i = 0; i < NU; ++i) rd[i] += w->lam[k][OFF_UBU + i] - w->lam[k][OFF_LBU + i];
    for (i = 0; i < NBX; ++i)
      rd[NU + lqp_idxbx[i]] += w->lam[k][OFF_UBX + i] - w->lam[k][OFF_LBX + i];
    if (lqp_in_g(k)) {
      double lg[LQP_NG_A];
      for (i = 0; i < NG; ++i) lg[i] = w->m[k][OFF_G + i] * w->lam[k][OFF_G + i];
      lqp_dt_mv_add(w, k, lg, rd + NU);
    }
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        if (w->m[k][OFF_G + i] == 0.0) continue;
        if (w->m[k][OFF_S + i] > 0.0) {
          const double rs = d->zl[k - GF][i] + d->Zl[k - GF][i] * w->t[k][OFF_S + i] -
                            w->lam[k][OFF_G + i] - w->lam[k][OFF_S + i];
          res.stat = lqp_max(res.stat, fabs(rs));
        }
      }
    for (i = 0; i < NGEN; ++i) {
      const double* g = w->gz[k][i];
      const double coef = w->m[k][OFF_GUP + i] * w->lam[k][OFF_GUP + i] -
                          w->m[k][OFF_GLO + i] * w->lam[k][OFF_GLO + i];
      if (w->m[k][OFF_GLO + i] == 0.0 && w->m[k][OFF_GUP + i] == 0.0) continue;
      for (j = 0; j < LQP_GEN_NZC; ++j) {
        const int c = lqp_gen_col(j);
        rd[c] += coef * g[c];
      }
      if (w->m[k][OFF_SL + i] > 0.0)
        res.stat = lqp_max(res.stat, fabs(d->zl_gen[k][i] + d->Zl_gen[k][i] * w->t[k][OFF_SL + i] -
                                          w->lam[k][OFF_GLO + i] - w->lam[k][OFF_SL + i]));
      if (w->m[k][OFF_SU + i] > 0.0)
        res.stat = lqp_max(res.stat, fabs(d->zl_gen[k][i] + d->Zl_gen[k][i] * w->t[k][OFF_SU + i] -
                                          w->lam[k][OFF_GUP + i] - w->lam[k][OFF_SU + i]));
    }
    if (k < NN)
      for (i = 0; i < NU; ++i) res.stat = lqp_max(res.stat, fabs(rd[i]));
    if (k >= 1)
      for (i = 0; i < NX; ++i) res.stat = lqp_max(res.stat, fabs(rd[NU + i]));
    /* Inequalities and complementarity: the values here, the residuals below in one pass. */
    lqp_constraint_values(qp, k, w->rp[k]);
  }
  {
    double* LQP_RESTRICT rp = &w->rp[0][0];
    const double* LQP_RESTRICT lam = &w->lam[0][0];
    const double* LQP_RESTRICT t = &w->t[0][0];
    const double* LQP_RESTRICT m = &w->m[0][0];
    for (i = 0; i < (NN + 1) * NI; ++i) {
      const double c = lam[i] * t[i] * m[i];
      rp[i] = (rp[i] - t[i]) * m[i];
      res.ineq = lqp_max(res.ineq, fabs(rp[i]));
      res.comp = lqp_max(res.comp, fabs(c));
      sum_comp += c;
    }
  }
  res.mu = w->n_active > 0.0 ? sum_comp / w->n_active : 0.0;
  w->grad_scale = 1.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NZ; ++i) w->grad_scale = lqp_max(w->grad_scale, fabs(w->hx[k][i]));
  return res;
}

/* ---------------------------------------------------------------------------------------------
 * One Newton solve with the current factorisation and complementarity target rc:
 * fills dz, pi_new, dt, dlam. Up to `refine` iterative-refinement steps while the residual of
 * the linear system exceeds refine_tol. */
static LQP_HOT void lqp_newton_solve(LQP_FN(solver) * qp, int refine, double refine_tol) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int k, i, j;
  /* Gradient of the Newton QP: H z + h - sum grad(c_i) (lam + rc/t - W rp). */
  {
    double* LQP_RESTRICT y = &w->y[0][0];
    const double *LQP_RESTRICT lam = &w->lam[0][0], *LQP_RESTRICT rc = &w->rc[0][0];
    const double *LQP_RESTRICT rp = &w->rp[0][0], *LQP_RESTRICT W = &w->W[0][0];
    const double *LQP_RESTRICT m = &w->m[0][0], *LQP_RESTRICT ti = &w->tinv[0][0];
    for (i = 0; i < (NN + 1) * NI; ++i) y[i] = m[i] * (lam[i] + rc[i] * ti[i] - W[i] * rp[i]);
  }
  for (k = 0; k <= NN; ++k) {
    double* g = w->grad[k];
    const double *lam = w->lam[k], *t = w->t[k], *rc = w->rc[k], *rp = w->rp[k];
    const double *W = w->W[k], *m = w->m[k], *ti = w->tinv[k];
    const double* y = w->y[k];
    for (i = 0; i < NZ; ++i) g[i] = w->hx[k][i];
    for (i = 0; i < NU; ++i) g[i] += y[OFF_UBU + i] - y[OFF_LBU + i];
    for (i = 0; i < NBX; ++i) g[NU + lqp_idxbx[i]] += y[OFF_UBX + i] - y[OFF_LBX + i];
    if (lqp_in_g(k)) {
      double gam[LQP_NG_A];
      for (i = 0; i < NG; ++i) {
        const int ig = OFF_G + i, is = OFF_S + i;
        gam[i] = 0.0;
        if (m[ig] == 0.0) {
          w->gb[k - GF][i] = 0.0;
          continue;
        }
        const double s = t[is], rs = d->Zl[k - GF][i] * s + d->zl[k - GF][i] - lam[ig] - lam[is];
        const double b = m[ig] * (-rs + rc[ig] * ti[ig] - W[ig] * rp[ig] + rc[is] * ti[is]);
        gam[i] =
            m[ig] * (lam[ig] + rc[ig] * ti[ig] - W[ig] * rp[ig] - W[ig] * b / w->ga[k - GF][i]);
        w->gb[k - GF][i] = b;
      }
      lqp_dt_mv_add(w, k, gam, g + NU);
    }
  }
#if NGEN > 0
  /* General rows: per side, the slack step eliminated as for the soft rows (a = Zl + W + W_s
   * from the factorisation, b here); a hard side has no slack. */
  for (k = 0; k <= NN; ++k) {
    double* g = w->grad[k];
    const double *lam = w->lam[k], *t = w->t[k], *rc = w->rc[k], *rp = w->rp[k];
    const double *W = w->W[k], *m = w->m[k], *ti = w->tinv[k];
    for (i = 0; i < NGEN; ++i) {
      double gam[2];
      int side;
      for (side = 0; side < 2; ++side) {
        const int ic = (side ? OFF_GUP : OFF_GLO) + i, is = (side ? OFF_SU : OFF_SL) + i;
        double b = 0.0;
        gam[side] = 0.0;
        if (m[ic] == 0.0) {
          w->geb[k][2 * i + side] = 0.0;
          continue;
        }
        if (m[is] > 0.0) {
          const double rs = d->Zl_gen[k][i] * t[is] + d->zl_gen[k][i] - lam[ic] - lam[is];
          b = -rs + rc[ic] * ti[ic] - W[ic] * rp[ic] + rc[is] * ti[is];
          gam[side] =
              lam[ic] + rc[ic] * ti[ic] - W[ic] * rp[ic] - W[ic] * b / w->gea[k][2 * i + side];
        } else {
          gam[side] = lam[ic] + rc[ic] * ti[ic] - W[ic] * rp[ic];
        }
        w->geb[k][2 * i + side] = b;
      }
      if (m[OFF_GLO + i] == 0.0 && m[OFF_GUP + i] == 0.0) continue;
      for (j = 0; j < LQP_GEN_NZC; ++j) {
        const int c = lqp_gen_col(j);
        g[c] += (gam[1] - gam[0]) * w->gz[k][i][c];
      }
    }
  }
#endif
  lqp_riccati_solve(w, w->grad, w->e, w->Pe, w->dz, w->pi_new);
  /* The Riccati solve is accurate to about eps * scale * cond; over the benchmark QPs the check
   * below only ever asked for refinement once the residual to remove (refine_tol / 1e-2) was
   * under 1e-8. Skip computing the check while refine_tol is far above that, relative to the
   * size of the gradient. */
  if (!(refine_tol < 1e-8 * w->grad_scale)) refine = 0;
  for (; refine > 0; --refine) {
    const double r = lqp_reduced_residual(qp, w->grad, w->e, w->dz, w->pi_new);
    if (!(r > refine_tol)) break;
    lqp_riccati_solve(w, w->rg, w->re, NULL, w->ddz, w->dpi);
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
    {
      double dx[LQP_NGP];
      if (lqp_in_g(k)) lqp_d_mv(w, k, dz + NU, dx);
      for (i = 0; i < LQP_NG_A; ++i) {
        double ds = 0.0, ddx = 0.0;
        if (lqp_in_g(k) && i < NG && m[OFF_G + i] > 0.0) {
          ddx = dx[i];
          ds = (w->gb[k - GF][i] + w->W[k][OFF_G + i] * ddx) / w->ga[k - GF][i];
        }
        dt[OFF_G + i] = m[OFF_G + i] * (rp[OFF_G + i] - ddx + ds);
        dt[OFF_S + i] = m[OFF_S + i] * ds;
      }
    }
    for (i = 0; i < NGEN; ++i) {
      const int il = OFF_GLO + i, iu = OFF_GUP + i, sl = OFF_SL + i, su = OFF_SU + i;
      double v = 0.0, dsl = 0.0, dsu = 0.0;
      for (j = 0; j < LQP_GEN_NZC; ++j) {
        const int c = lqp_gen_col(j);
        v += w->gz[k][i][c] * dz[c];
      }
      if (m[sl] > 0.0) dsl = (w->geb[k][2 * i] - w->W[k][il] * v) / w->gea[k][2 * i];
      if (m[su] > 0.0) dsu = (w->geb[k][2 * i + 1] + w->W[k][iu] * v) / w->gea[k][2 * i + 1];
      dt[il] = m[il] * (rp[il] + v + dsl);
      dt[iu] = m[iu] * (rp[iu] - v + dsu);
      dt[sl] = m[sl] * dsl;
      dt[su] = m[su] * dsu;
    }
  }
  {
    double* LQP_RESTRICT dlam = &w->dlam[0][0];
    const double *LQP_RESTRICT dt = &w->dt[0][0], *LQP_RESTRICT rc = &w->rc[0][0];
    const double *LQP_RESTRICT W = &w->W[0][0], *LQP_RESTRICT m = &w->m[0][0];
    const double* LQP_RESTRICT ti = &w->tinv[0][0];
    for (i = 0; i < (NN + 1) * NI; ++i) dlam[i] = m[i] * (rc[i] * ti[i] - W[i] * dt[i]);
  }
}

/* Largest alpha in (0, 1] keeping t + alpha dt >= 0 and lam + alpha dlam >= 0. Per stage, a
 * division-free pass first asks whether any entry would cross zero at the current alpha; only
 * such stages (few, once alpha has shrunk) pay for the ratios. Disabled entries (t = 1, lam = 0,
 * zero steps) never cross. */
static LQP_HOT double lqp_max_step(const LQP_FN(workspace) * w) {
  double alpha = 1.0;
  int k, i;
#if defined(LQP_SIMD_AVX) || defined(LQP_SIMD_SSE2)
  /* SSE2 (NI is even): the compare masks of the hit test are OR-ed as bit patterns, and the
   * ratio pass divides only where the step is negative (elsewhere by -1, masked out), so
   * that no lane divides by zero. */
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), minus_one = _mm_set1_pd(-1.0);
  for (k = 0; k <= NN; ++k) {
    const double *t = w->t[k], *dt = w->dt[k], *l = w->lam[k], *dl = w->dlam[k];
    const __m128d av = _mm_set1_pd(alpha);
    __m128d hit = zero, amin;
    for (i = 0; i < NI; i += 2) {
      const __m128d nt = _mm_add_pd(_mm_loadu_pd(t + i), _mm_mul_pd(av, _mm_loadu_pd(dt + i)));
      const __m128d nl = _mm_add_pd(_mm_loadu_pd(l + i), _mm_mul_pd(av, _mm_loadu_pd(dl + i)));
      hit = _mm_or_pd(hit, _mm_or_pd(_mm_cmplt_pd(nt, zero), _mm_cmplt_pd(nl, zero)));
    }
    if (_mm_movemask_pd(hit) == 0) continue;
    amin = _mm_set1_pd(alpha);
    for (i = 0; i < NI; i += 2) {
      const __m128d vdt = _mm_loadu_pd(dt + i), vdl = _mm_loadu_pd(dl + i);
      const __m128d nt = _mm_cmplt_pd(vdt, zero), nl = _mm_cmplt_pd(vdl, zero);
      const __m128d qt = _mm_div_pd(_mm_loadu_pd(t + i),
                                    _mm_or_pd(_mm_and_pd(nt, vdt), _mm_andnot_pd(nt, minus_one)));
      const __m128d ql = _mm_div_pd(_mm_loadu_pd(l + i),
                                    _mm_or_pd(_mm_and_pd(nl, vdl), _mm_andnot_pd(nl, minus_one)));
      /* -t/dt where dt < 0, else 1 (likewise for lam). */
      const __m128d at = _mm_or_pd(_mm_and_pd(nt, _mm_sub_pd(zero, qt)), _mm_andnot_pd(nt, one));
      const __m128d al = _mm_or_pd(_mm_and_pd(nl, _mm_sub_pd(zero, ql)), _mm_andnot_pd(nl, one));
      amin = _mm_min_pd(at, amin);
      amin = _mm_min_pd(al, amin);
    }
    amin = _mm_min_pd(_mm_unpackhi_pd(amin, amin), amin);
    alpha = _mm_cvtsd_f64(amin);
  }
#else
  for (k = 0; k <= NN; ++k) {
    const double *t = w->t[k], *dt = w->dt[k], *l = w->lam[k], *dl = w->dlam[k];
    int hit = 0;
    for (i = 0; i < NI; ++i) hit |= (t[i] + alpha * dt[i] < 0.0) | (l[i] + alpha * dl[i] < 0.0);
    if (!hit) continue;
    for (i = 0; i < NI; ++i) {
      const double at = dt[i] < 0.0 ? -t[i] / dt[i] : 1.0;
      const double al = dl[i] < 0.0 ? -l[i] / dl[i] : 1.0;
      const double a = at < al ? at : al;
      alpha = a < alpha ? a : alpha;
    }
  }
#endif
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
    for (i = 0; i < NGEN; ++i) {
      sol->lam_lg[k][i] = m[OFF_GLO + i] * lam[OFF_GLO + i];
      sol->lam_ug[k][i] = m[OFF_GUP + i] * lam[OFF_GUP + i];
      sol->sl[k][i] = m[OFF_SL + i] * w->t[k][OFF_SL + i];
      sol->su[k][i] = m[OFF_SU + i] * w->t[k][OFF_SU + i];
      sol->lam_sl[k][i] = m[OFF_SL + i] * lam[OFF_SL + i];
      sol->lam_su[k][i] = m[OFF_SU + i] * lam[OFF_SU + i];
    }
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        sol->lam_g[k - GF][i] = m[OFF_G + i] * lam[OFF_G + i];
        sol->s[k - GF][i] = m[OFF_S + i] * w->t[k][OFF_S + i];
        sol->lam_s[k - GF][i] = m[OFF_S + i] * lam[OFF_S + i];
      }
  }
}

/* Soft rows whose warm multipliers do not add up: at a solution lam_g + lam_s = zl + Zl s (the
 * slack's stationarity), but a row that the shift or the caller's new corridor enabled, or whose
 * data changed, arrives with (nearly) zero multipliers, and the row's stationarity residual is
 * then the full slack weight (1e6 in the MPCC). Started there, the interior point has to climb six
 * decades in short steps: half of the closed loop's warm solves took more iterations than a cold
 * start. The missing weight goes to the side the point says is slack: to lam_s (s >= 0 active)
 * when the row has room (t_g >= s), else to lam_g. The shift then floors s (or t_g) by the
 * product, so the pair starts near the central path. */
#ifndef LQP_WARM_REPAIR_FRAC
#define LQP_WARM_REPAIR_FRAC 0.1
#endif
static void lqp_warm_repair_soft_rows(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int k, i;
  for (k = GF; k <= GL; ++k) {
    if (!lqp_in_g(k)) continue;
    for (i = 0; i < NG; ++i) {
      const int ig = OFF_G + i, is = OFF_S + i;
      double z, rs;
      if (w->m[k][is] == 0.0) continue;
      z = d->zl[k - GF][i] + d->Zl[k - GF][i] * w->t[k][is];
      rs = z - w->lam[k][ig] - w->lam[k][is];
      if (!(fabs(rs) > LQP_WARM_REPAIR_FRAC * z)) continue;
      if (w->t[k][ig] >= w->t[k][is])
        w->lam[k][is] = lqp_max(z - w->lam[k][ig], w->lam[k][is]);
      else
        w->lam[k][ig] = lqp_max(z - w->lam[k][is], w->lam[k][ig]);
    }
  }
}

/* Push every enabled slack and multiplier to at least the size of the residuals at a warm
 * point (capped at LQP_WARM_SHIFT_MAX): a warm point of a changed QP sits on the boundary of the
 * old active set, and this gives the Newton steps room to change it, while a warm start from an
 * optimum stays put. The slack s >= 0 of a soft row is the exception: its multiplier is the slack
 * weight (1e6 for an exact penalty) whenever the row holds, and pushing s up as well would start
 * that pair with lam*s ~ 1e6 * shift, so far off the central path that the first iterations only
 * take tiny steps. It is pushed to lam*s >= shift^2 instead, like a pair with unit scale. */
#ifndef LQP_WARM_SHIFT_MAX
#define LQP_WARM_SHIFT_MAX 0.1
#endif
static void lqp_shift_warm_point(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  const lqp_residuals res = lqp_compute_residuals(qp);
  double shift = lqp_max(lqp_max(res.stat, res.eq), res.ineq);
  int k, i;
  if (!(shift < LQP_WARM_SHIFT_MAX)) shift = LQP_WARM_SHIFT_MAX;
  for (k = 0; k <= NN; ++k) {
    for (i = 0; i < OFF_S; ++i)
      if (w->m[k][i] > 0.0) {
        w->t[k][i] = lqp_max(w->t[k][i], shift);
        w->lam[k][i] = lqp_max(w->lam[k][i], shift);
      }
    for (i = OFF_S; i < NI; ++i)
      if (w->m[k][i] > 0.0) {
        w->lam[k][i] = lqp_max(w->lam[k][i], shift);
        w->t[k][i] = lqp_max(w->t[k][i], shift * shift / w->lam[k][i]);
      }
  }
}

/* Tolerances of the stopping test: stationarity and complementarity are in units of the cost
 * (gradient, gradient x distance); with tol_scaled they are relative to the size of the
 * gradient, max(1, |H z + h|_inf), so that a QP with weights of 1e4 is not asked for 1e-12
 * relative accuracy. Dynamics and inequality residuals are in the units of the states and
 * stay absolute (a bound is never violated by more than tol_ineq). */
static LQP_HOT void lqp_effective_tolerances(const LQP_FN(solver) * qp, double* tol_stat,
                                             double* tol_comp) {
  const double scale = qp->opts.tol_scaled ? qp->ws.grad_scale : 1.0;
  *tol_stat = qp->opts.tol_stat * scale;
  *tol_comp = qp->opts.tol_comp * scale;
}

/* Distance from convergence: the largest residual in units of its tolerance. */
static LQP_HOT double lqp_distance(const LQP_FN(options) * o, const lqp_residuals* r,
                                   double tol_stat, double tol_comp) {
  return lqp_max(lqp_max(r->stat / tol_stat, r->eq / o->tol_eq),
                 lqp_max(r->ineq / o->tol_ineq, r->comp / tol_comp));
}

/* The complementarity right-hand side of a Newton solve, all stages in one pass: kind 0 the
 * predictor's -lam t, 1 the corrector's target - lam t - dlam dt (affine steps), 2 the centred
 * target - lam t. */
static LQP_HOT void lqp_set_rc(LQP_FN(workspace) * w, double target, int kind) {
  double* LQP_RESTRICT rc = &w->rc[0][0];
  const double *LQP_RESTRICT m = &w->m[0][0], *LQP_RESTRICT lam = &w->lam[0][0];
  const double* LQP_RESTRICT t = &w->t[0][0];
  int i;
  if (kind == 0) {
    for (i = 0; i < (NN + 1) * NI; ++i) rc[i] = -m[i] * lam[i] * t[i];
  } else if (kind == 1) {
    const double *LQP_RESTRICT dlam = &w->dlam[0][0], *LQP_RESTRICT dt = &w->dt[0][0];
    for (i = 0; i < (NN + 1) * NI; ++i) rc[i] = m[i] * (target - lam[i] * t[i] - dlam[i] * dt[i]);
  } else {
    for (i = 0; i < (NN + 1) * NI; ++i) rc[i] = m[i] * (target - lam[i] * t[i]);
  }
}

/* A warm run that does not progress is given up early (the caller restarts cold): when its
 * first two steps are both shorter than LQP_WARM_STALL_ALPHA (the warm point is far off the
 * central path: a changed corridor whose rows carry multipliers of 1e6), or when its distance
 * from convergence has not fallen by LQP_WARM_PROGRESS over the last LQP_WARM_PERIOD iterations
 * (the late cycling of one pair). Warm solves that converge shrink it by 5 to 10 per iteration;
 * in the recorded circle and SUPER-map sequences the ones given up took 20 iterations before
 * the cold restart and 14 after it. */
#ifndef LQP_WARM_STALL_ALPHA
#define LQP_WARM_STALL_ALPHA 0.05
#endif
#ifndef LQP_WARM_PERIOD
#define LQP_WARM_PERIOD 5
#endif
#ifndef LQP_WARM_PROGRESS
#define LQP_WARM_PROGRESS 0.2
#endif

/* Interior-point iterations from the current point; returns the status, *iter the count,
 * *res the residuals and *dist0, *dist (optional) the distance from convergence at the first
 * and the last iterate. With dist0 (a warm run) the run stops early when it does not progress,
 * with status MAX_ITER and *dist = *dist0. */
static LQP_HOT int lqp_iterate_body(LQP_FN(solver) * qp, int max_iter, int* iter_out,
                                    lqp_residuals* res_out, double* dist0, double* dist) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(options)* o = &qp->opts;
  int status = LQP_STATUS_MAX_ITER, iter = 0, n_short = 0, k, i;
  double dist_prev = 0.0;
  lqp_residuals res;
  for (;;) {
    double alpha, alpha_aff, mu_aff, sigma, tau, target, refine_tol, sum = 0.0;
    double tol_stat, tol_comp;
    res = lqp_compute_residuals(qp);
    if (!lqp_finite(res.stat + res.eq + res.ineq + res.comp)) {
      status = LQP_STATUS_FACTORIZATION_FAILED;
      break;
    }
    lqp_effective_tolerances(qp, &tol_stat, &tol_comp);
    if (dist) *dist = lqp_distance(o, &res, tol_stat, tol_comp);
    if (dist0 && iter == 0) *dist0 = dist_prev = lqp_distance(o, &res, tol_stat, tol_comp);
    if (res.stat <= tol_stat && res.eq <= o->tol_eq && res.ineq <= o->tol_ineq &&
        res.comp <= tol_comp) {
      status = LQP_STATUS_SOLVED;
      break;
    }
    if (iter >= max_iter) break;
    if (dist0 && iter > 0) { /* a warm run: give up when it does not progress */
      const double dnow = lqp_distance(o, &res, tol_stat, tol_comp);
      int give_up = iter == 2 && n_short == 2;
      if (iter % LQP_WARM_PERIOD == 0) {
        give_up |= !(dnow <= LQP_WARM_PROGRESS * dist_prev);
        dist_prev = dnow;
      }
      if (give_up) {
        if (dist) *dist = *dist0;
        break;
      }
    }
    if (lqp_factorize(qp) != 0) {
      status = LQP_STATUS_FACTORIZATION_FAILED;
      break;
    }
    /* Predictor (affine scaling): rc = -lam t. */
    lqp_set_rc(w, 0.0, 0);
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
    refine_tol = 1e-2 * lqp_max(res.stat, tol_stat);
    target = sigma * res.mu;
    if (target < 0.1 * tol_comp && res.mu > 0.1 * tol_comp) target = 0.1 * tol_comp;
    lqp_set_rc(w, target, 1);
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
      lqp_set_rc(w, target, 2);
      lqp_newton_solve(qp, LQP_REFINE_STEPS, refine_tol);
      alpha = lqp_max_step(w);
    }
    alpha *= tau;
    if (alpha > 1.0) alpha = 1.0;
    if (alpha < LQP_WARM_STALL_ALPHA) ++n_short;
    {
      double *LQP_RESTRICT t = &w->t[0][0], *LQP_RESTRICT lam = &w->lam[0][0];
      const double *LQP_RESTRICT dt = &w->dt[0][0], *LQP_RESTRICT dlam = &w->dlam[0][0];
      for (i = 0; i < (NN + 1) * NI; ++i) {
        t[i] += alpha * dt[i];
        lam[i] += alpha * dlam[i];
      }
    }
    for (k = 0; k <= NN; ++k) {
      for (i = 0; i < NZ; ++i) w->z[k][i] += alpha * w->dz[k][i];
      if (k < NN)
        for (i = 0; i < NX; ++i) w->pi[k][i] += alpha * (w->pi_new[k][i] - w->pi[k][i]);
    }
    ++iter;
  }
  *iter_out = iter;
  *res_out = res;
  return status;
}

#ifdef LQP_IPM_AVX2
__attribute__((target("avx2,fma"))) static int lqp_iterate_avx2(LQP_FN(solver) * qp, int max_iter,
                                                                int* iter_out,
                                                                lqp_residuals* res_out,
                                                                double* dist0, double* dist) {
  return lqp_iterate_body(qp, max_iter, iter_out, res_out, dist0, dist);
}
#endif
static int lqp_iterate(LQP_FN(solver) * qp, int max_iter, int* iter_out, lqp_residuals* res_out,
                       double* dist0, double* dist) {
#ifdef LQP_IPM_AVX2
  if (lqp_cpu_has_avx2_fma()) return lqp_iterate_avx2(qp, max_iter, iter_out, res_out, dist0, dist);
#endif
  return lqp_iterate_body(qp, max_iter, iter_out, res_out, dist0, dist);
}

int LQP_FN(solve)(LQP_FN(solver) * qp) {
  LQP_FN(stats)* st = &qp->stats;
  const int max_iter = qp->opts.max_iter;
  int status = lqp_check_data(&qp->data);
  int iter = 0;
  lqp_residuals res = {0.0, 0.0, 0.0, 0.0, 0.0};
  st->iter = 0;
  st->fixed_bound_violation = 0.0;
  if (status != LQP_STATUS_SOLVED) {
    st->status = status;
    return status;
  }
  lqp_setup(qp);
  if (qp->opts.warm_start) {
    /* Mehrotra's method can cycle from a warm point when the active set changes; after two
     * fifths of the iteration budget without convergence, restart cold with the rest of it --
     * unless the warm run has come 1e3 times closer to convergence: then it is not cycling but
     * slow (an active-set change with multipliers of 1e5 takes many short steps), and a cold
     * start of such a QP takes longer still, so the warm run goes on. Two fifths, not half:
     * cold solves of the recorded closed-loop QPs take up to 28 iterations, which the 25 left
     * of 50 after half did not always cover (one of the forest QPs hit the
     * cap); the warm solves of the circle that converge take at most 20 either way. */
    const int warm_budget = 2 * max_iter / 5 > 0 ? 2 * max_iter / 5 : 1;
    int warm_iter = 0, more = 0;
    double dist0 = 0.0, dist = 0.0;
    lqp_initial_point(qp, 1);
    lqp_warm_repair_soft_rows(qp);
    lqp_shift_warm_point(qp);
    status = lqp_iterate(qp, warm_budget, &warm_iter, &res, &dist0, &dist);
    if (status == LQP_STATUS_SOLVED) {
      iter = warm_iter;
    } else if (status == LQP_STATUS_MAX_ITER && dist < 1e-3 * dist0) {
      status = lqp_iterate(qp, max_iter - warm_iter, &more, &res, NULL, NULL);
      iter = warm_iter + more;
    } else {
      lqp_initial_point(qp, 0);
      status = lqp_iterate(qp, max_iter - warm_iter, &more, &res, NULL, NULL);
      iter = warm_iter + more;
    }
  } else {
    lqp_initial_point(qp, 0);
    status = lqp_iterate(qp, max_iter, &iter, &res, NULL, NULL);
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

/*
 * ocp_qp_riccati.c -- part of ocp_qp.c (the Riccati factorisation of the barrier-augmented KKT
 * matrix and its solves). Included by ocp_qp.c after its configuration and macros; never compiled
 * on its own.
 */
#ifndef LQP_OCP_QP_UNIT
#error \
    "ocp_qp_riccati.c is part of ocp_qp.c: compile ocp_qp.c (or the generated <name>_solver.c), not this file"
#endif

/* ---------------------------------------------------------------------------------------------
 * Riccati factorisation of the barrier-augmented KKT matrix. For each stage, backwards:
 *   M_k = Hbar_k + [B A]' P_{k+1} [B A]   (z = [u; x])
 * then a partial Cholesky of the input block: L11 L11' = M_uu, L21 = M_xu L11^{-T}, and the
 * Schur complement P_k = M_xx - L21 L21'. M_uu goes straight into Luu, M_ux into Lxu and M_xx
 * into P_k, which are then factorised in place. Returns 0 on success. */

/* Barrier and soft-row terms of the x block: diagonal box weights and the eliminated slack
 * weight on D'D. Also stores the per-row elimination coefficients a (ga) and weight (gw). */
static LQP_HOT void lqp_add_state_barrier(LQP_FN(solver) * qp, int k,
                                          double (*LQP_RESTRICT Pk)[NXP]) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int i, a, b;
  for (i = 0; i < NBX; ++i) {
    const int ix = lqp_idxbx[i];
    Pk[ix][ix] += w->W[k][OFF_LBX + i] + w->W[k][OFF_UBX + i];
  }
  if (lqp_in_g(k)) {
    const double(*Dp)[LQP_NGCP] = (const double(*)[LQP_NGCP])w->Dp[k - GF];
    double wd[LQP_NG_A];
    for (i = 0; i < NG; ++i) {
      const double wg = w->W[k][OFF_G + i], ws = w->W[k][OFF_S + i];
      const double mg = w->m[k][OFF_G + i];
      if (mg == 0.0) { /* disabled: its data (maybe Inf/NaN) must not be touched */
        w->ga[k - GF][i] = 1.0;
        w->gw[k - GF][i] = 0.0;
        continue;
      }
      {
        const double aa = d->Zl[k - GF][i] + wg + ws;
        /* Eliminating ds leaves the effective weight W_g (Zl + W_s) / a on D'D. */
        w->ga[k - GF][i] = aa;
        w->gw[k - GF][i] = wg * (d->Zl[k - GF][i] + ws) / aa;
      }
    }
    /* Row a of D' diag(gw) D, a combination of the rows of D (padded, zero when disabled);
     * columns NGC..NGCP of Pk get exact zeros. */
    for (a = 0; a < NGC; ++a) {
      for (i = 0; i < NG; ++i) wd[i] = w->gw[k - GF][i] * Dp[i][a];
      lqp_combine_strided(Pk[a], Pk[a], &Dp[0][0], LQP_NGCP, wd, NG, LQP_NGCP);
    }
  }
  /* General rows: gew g_x g_x' (both triangles: P_N is used as it is, not mirrored). */
  for (i = 0; i < NGEN; ++i) {
    const double* g = w->gz[k][i];
    const double wt = w->gew[k][i];
    if (wt == 0.0) continue;
    for (a = 0; a < LQP_GEN_NZC; ++a) {
      const int ca = lqp_gen_col(a);
      if (ca < NU) continue;
      for (b = 0; b < LQP_GEN_NZC; ++b) {
        const int cb = lqp_gen_col(b);
        if (cb < NU) continue;
        Pk[ca - NU][cb - NU] += wt * g[ca] * g[cb];
      }
    }
  }
}

/* General rows of stage k: per side the slack elimination's a = Zl + W + W_s (soft) and the
 * effective weight on g g' (soft: W (Zl + W_s) / a, hard: W), summed over both sides. */
static LQP_HOT void lqp_gen_weights(LQP_FN(solver) * qp, int k) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int i, side;
  for (i = 0; i < NGEN; ++i) {
    double total = 0.0;
    for (side = 0; side < 2; ++side) {
      const int ic = (side ? OFF_GUP : OFF_GLO) + i, is = (side ? OFF_SU : OFF_SL) + i;
      const double wc = w->W[k][ic];
      w->gea[k][2 * i + side] = 1.0;
      if (w->m[k][ic] == 0.0) continue;
      if (w->m[k][is] > 0.0) {
        const double aa = d->Zl_gen[k][i] + wc + w->W[k][is];
        w->gea[k][2 * i + side] = aa;
        total += wc * (d->Zl_gen[k][i] + w->W[k][is]) / aa;
      } else {
        total += wc;
      }
    }
    w->gew[k][i] = total;
  }
}

/* dst[dr..dr+1][dc..dc+1] = transpose of src[sr..sr+1][sc..sc+1] (padded rows). Strided scalar
 * copies cost about five instructions each; the SSE2 2x2 block takes six for four. */
static LQP_HOT void lqp_transpose_2x2(double (*dst)[NXP], int dr, int dc, const double (*src)[NXP],
                                      int sr, int sc) {
#if defined(LQP_SIMD_AVX) || defined(LQP_SIMD_SSE2)
  const __m128d a = _mm_loadu_pd(&src[sr][sc]), b = _mm_loadu_pd(&src[sr + 1][sc]);
  _mm_storeu_pd(&dst[dr][dc], _mm_unpacklo_pd(a, b));
  _mm_storeu_pd(&dst[dr + 1][dc], _mm_unpackhi_pd(a, b));
#else
  dst[dr][dc] = src[sr][sc];
  dst[dr][dc + 1] = src[sr + 1][sc];
  dst[dr + 1][dc] = src[sr][sc + 1];
  dst[dr + 1][dc + 1] = src[sr + 1][sc + 1];
#endif
}

/* dst[i][j] = src[j][i] for i, j < NX (src and dst distinct). */
static LQP_HOT void lqp_transpose_x(double (*LQP_RESTRICT dst)[NXP],
                                    const double (*LQP_RESTRICT src)[NXP]) {
  int i, j;
  for (i = 0; i + 1 < NX; i += 2) {
    for (j = 0; j + 1 < NX; j += 2) lqp_transpose_2x2(dst, i, j, src, j, i);
    if (NX % 2) { /* last column */
      dst[i][NX - 1] = src[NX - 1][i];
      dst[i + 1][NX - 1] = src[NX - 1][i + 1];
    }
  }
  if (NX % 2) /* last row */
    for (j = 0; j < NX; ++j) dst[NX - 1][j] = src[j][NX - 1];
}

/* P[i][j] = P[j][i] for j > i: the strict upper triangle from the lower one. */
static LQP_HOT void lqp_mirror_lower(double (*P)[NXP]) {
  int i, j;
  for (i = 0; i + 1 < NX; i += 2) {
    P[i][i + 1] = P[i + 1][i];
    for (j = i + 2; j + 1 < NX; j += 2) lqp_transpose_2x2(P, i, j, (const double(*)[NXP])P, j, i);
    if (NX % 2 && i + 2 < NX) { /* last column (row NX - 1 is all lower triangle) */
      P[i][NX - 1] = P[NX - 1][i];
      P[i + 1][NX - 1] = P[NX - 1][i + 1];
    }
  }
}

/* Cholesky of the NU x NU block in Luu (lower, full rows on entry). Returns 0 on success. */
static LQP_HOT int lqp_input_cholesky(double (*LQP_RESTRICT L)[NU], double* LQP_RESTRICT dinv) {
  int c, i, j;
  for (c = 0; c < NU; ++c) {
    double piv = L[c][c];
    for (j = 0; j < c; ++j) piv -= L[c][j] * L[c][j];
    if (!(piv > 0.0) || !lqp_finite(piv)) return 1;
    L[c][c] = sqrt(piv);
    dinv[c] = 1.0 / L[c][c];
    for (i = c + 1; i < NU; ++i) {
      double s = L[i][c];
      for (j = 0; j < c; ++j) s -= L[i][j] * L[c][j];
      L[i][c] = s * dinv[c];
    }
  }
  return 0;
}

/* Stage k < N, with P_{k+1} ready: forms M_k into Luu/Lxu/P_k and factorises it. Stage 0
 * (x_0 fixed) needs only the input block. */
/* Columns 0..r of a padded row, rounded up to the SIMD block of 4. */
#define LQP_TRI_LEN(r) (((r) + 4) / 4 * 4)

static LQP_HOT int lqp_factor_stage(LQP_FN(solver) * qp, int k) {
  LQP_FN(workspace)* w = &qp->ws;
  const double(*LQP_RESTRICT P1)[NXP] = (const double(*)[NXP])w->P[k + 1];
  const double* LQP_RESTRICT v = w->ba_val[k];
  double(*LQP_RESTRICT Ft)[NXP] = w->Ft;
  double(*LQP_RESTRICT L)[NU] = w->Luu[k];
  double* LQP_RESTRICT dinv = w->Ldinv[k];
  const int ncol = k > 0 ? NZ : NU;
  int c, i, j, n;
  /* Ft row c = ([B A]' P)[c] = sum over column c of [B A] of a * P row (P symmetric). */
  double zero[NXP];
  for (i = 0; i < NXP; ++i) zero[i] = 0.0;
#ifdef LQP_BA_UNROLLED
  if (w->ba_unrolled && k > 0) {
    lqp_ft_unrolled(Ft, P1, v);
    if (w->ba_empty_cols)
      for (c = 0; c < NZ; ++c) /* columns without entries */
        if (w->ba_ptr[c] == w->ba_ptr[c + 1]) memcpy(Ft[c], zero, sizeof(zero));
  } else
#endif
    for (c = 0; c < ncol; ++c) {
      const int b0 = LQP_COL_BEGIN(w, c);
      lqp_combine(Ft[c], zero, &P1[0][0], LQP_COL_IDX(w, c), v + b0, LQP_COL_END(w, c) - b0, NXP);
    }
  for (i = 0; i < NX; ++i)
    for (c = 0; c < NU; ++c) w->Fu[i][c] = Ft[c][i];
  /* M_uu = R + W_u + B' (P B). */
  for (c = 0; c < NU; ++c) {
    double acc[NU];
    for (j = 0; j < NU; ++j) acc[j] = w->Huu[k][c][j];
    acc[c] += w->W[k][OFF_LBU + c] + w->W[k][OFF_UBU + c];
    for (n = LQP_COL_BEGIN(w, c); n < LQP_COL_END(w, c); ++n) {
      const double a = v[n];
      const double* LQP_RESTRICT frow = w->Fu[LQP_COL_ROW(w, n, c)];
      for (j = 0; j < NU; ++j) acc[j] += a * frow[j];
    }
    for (j = 0; j < NU; ++j) L[c][j] = acc[j];
  }
  for (n = 0; n < NGEN; ++n) { /* general rows: gew g_u g_u' */
    const double* g = w->gz[k][n];
    const double wt = w->gew[k][n];
    int a, b;
    if (wt == 0.0) continue;
    for (a = 0; a < LQP_GEN_NZC; ++a) {
      const int ca = lqp_gen_col(a);
      if (ca >= NU) continue;
      for (b = 0; b < LQP_GEN_NZC; ++b) {
        const int cb = lqp_gen_col(b);
        if (cb < NU) L[ca][cb] += wt * g[ca] * g[cb];
      }
    }
  }
  if (lqp_input_cholesky(L, dinv) != 0) return 1;
  if (k == 0) return 0;
  {
    double(*LQP_RESTRICT Fx)[NXP] = w->Fx;
    double(*LQP_RESTRICT Lx)[NXP] = w->Lxu[k];
    double(*LQP_RESTRICT Pk)[NXP] = w->P[k];
    lqp_transpose_x(Fx, (const double(*)[NXP])Ft[NU]);
    /* M_ux = S + B' (P A) and M_xx = Q + A' (P A), row by row over the columns of [B A]. M_xx
     * and P_k are symmetric: their rows are formed only up to the diagonal (in blocks of 4) and
     * mirrored once at the end, which saves about a quarter of the stage's flops. */
#ifdef LQP_BA_UNROLLED
    if (w->ba_unrolled) { /* full rows; the strict upper triangle is overwritten below */
      lqp_m_unrolled(Lx, Pk, (const double(*)[NXP])w->Hux[k], (const double(*)[NXP])w->Hxx[k],
                     (const double(*)[NXP])Fx, v);
      for (c = 0; w->ba_empty_cols && c < NZ; ++c) /* columns without entries: M = H */
        if (w->ba_ptr[c] == w->ba_ptr[c + 1])
          memcpy(c < NU ? Lx[c] : Pk[c - NU], c < NU ? w->Hux[k][c] : w->Hxx[k][c - NU],
                 sizeof(double) * NXP);
    } else
#endif
      for (c = 0; c < NZ; ++c) {
        const int b0 = LQP_COL_BEGIN(w, c);
        const double* h0 = c < NU ? w->Hux[k][c] : w->Hxx[k][c - NU];
        double* out = c < NU ? Lx[c] : Pk[c - NU];
        lqp_combine(out, h0, &Fx[0][0], LQP_COL_IDX(w, c), v + b0, LQP_COL_END(w, c) - b0,
                    c < NU ? NXP : LQP_TRI_LEN(c - NU));
      }
    for (n = 0; n < NGEN; ++n) { /* general rows: gew g_u g_x' into M_ux */
      const double* g = w->gz[k][n];
      const double wt = w->gew[k][n];
      int a, b;
      if (wt == 0.0) continue;
      for (a = 0; a < LQP_GEN_NZC; ++a) {
        const int ca = lqp_gen_col(a);
        if (ca >= NU) continue;
        for (b = 0; b < LQP_GEN_NZC; ++b) {
          const int cb = lqp_gen_col(b);
          if (cb >= NU) Lx[ca][cb - NU] += wt * g[ca] * g[cb];
        }
      }
    }
    lqp_add_state_barrier(qp, k, Pk);
    /* L21' rows: Lx[c] = (M_ux[c] - sum_{j<c} L[c][j] Lx[j]) / L[c][c], and P_k = M_xx -
     * L21 L21' on the lower triangle, then mirrored to full rows (the next stage and the solves
     * read P by rows; the padding columns stay zero). */
    lqp_schur(Lx, Pk, (const double(*)[NU])L, dinv);
    lqp_mirror_lower(Pk);
    for (i = 0; i < NX; ++i)
      for (j = NX; j < NXP; ++j) Pk[i][j] = 0.0;
  }
  return 0;
}

static LQP_HOT int lqp_factorize(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  int k, i;
  {
    double *LQP_RESTRICT ti = &w->tinv[0][0], *LQP_RESTRICT W = &w->W[0][0];
    const double *LQP_RESTRICT t = &w->t[0][0], *LQP_RESTRICT m = &w->m[0][0];
    const double* LQP_RESTRICT lam = &w->lam[0][0];
    for (i = 0; i < (NN + 1) * NI; ++i) {
      ti[i] = 1.0 / t[i];
      W[i] = m[i] * lam[i] * ti[i];
    }
  }
  if (NGEN > 0)
    for (k = 0; k <= NN; ++k) lqp_gen_weights(qp, k);
  memcpy(w->P[NN], w->Hxx[NN], sizeof(w->P[NN]));
  lqp_add_state_barrier(qp, NN, w->P[NN]);
  for (k = NN - 1; k >= 0; --k) {
    /* P_{k+1} e_k is the same in the predictor and the corrector solve. */
    for (i = 0; i < NXP; ++i) w->Pe[k][i] = 0.0;
    lqp_sym_mv_add((const double(*)[NXP])w->P[k + 1], w->e[k], w->Pe[k]);
    if (lqp_factor_stage(qp, k) != 0) return 1;
  }
  return 0;
}

/* ---------------------------------------------------------------------------------------------
 * Backward/forward substitution with the factorisation for the equality-constrained QP
 *   Hbar dz + G' pi = -g,   dx_{k+1} = [B A] dz_k + e_k,   dx_0 = 0,
 * i.e. the Newton system after eliminating the inequalities. pi is the dynamics multiplier.
 * Pe = P_{k+1} e_k when e is the iterate's dynamics residual, or NULL to compute it. */
static LQP_HOT void lqp_riccati_solve(LQP_FN(workspace) * w, double (*g)[NZ], double (*e)[NX],
                                      double (*Pe)[NXP], double (*dz)[NZ], double (*pi)[NX]) {
  int k, i, j;
  for (i = 0; i < NX; ++i) w->pv[NN][i] = g[NN][NU + i];
  for (i = NX; i < NXP; ++i) w->pv[NN][i] = 0.0;
  for (k = NN - 1; k >= 0; --k) {
    const double(*L)[NU] = (const double(*)[NU])w->Luu[k];
    const double* dinv = w->Ldinv[k];
    double vv[NXP], mv[NZ];
    double* lt = w->lt[k];
    if (Pe) {
      for (i = 0; i < NXP; ++i) vv[i] = w->pv[k + 1][i] + Pe[k][i];
    } else {
      for (i = 0; i < NXP; ++i) vv[i] = w->pv[k + 1][i];
      lqp_sym_mv_add((const double(*)[NXP])w->P[k + 1], e[k], vv);
    }
    for (i = 0; i < NZ; ++i) mv[i] = g[k][i];
    lqp_bat_mv_add(w, k, vv, mv, k > 0 ? NZ : NU);
    for (i = 0; i < NU; ++i) { /* lt = L11^{-1} m_u */
      double s = mv[i];
      for (j = 0; j < i; ++j) s -= L[i][j] * lt[j];
      lt[i] = s * dinv[i];
    }
    if (k > 0) { /* p_k = m_x - L21 lt */
      double acc[NXP], coef[NU];
      for (i = 0; i < NX; ++i) acc[i] = mv[NU + i];
      for (i = NX; i < NXP; ++i) acc[i] = 0.0;
      for (j = 0; j < NU; ++j) coef[j] = -lt[j];
      lqp_combine_rows(w->pv[k], acc, &w->Lxu[k][0][0], coef, NU, NXP);
    }
  }
  /* du_k = -L11^{-T} (L21' dx_k + lt_k), dx_{k+1} = [B A] dz_k + e_k, pi_k = P dx_{k+1} + p. */
  memset(dz[0], 0, sizeof(dz[0]));
  for (k = 0; k < NN; ++k) {
    const double(*L)[NU] = (const double(*)[NU])w->Luu[k];
    const double* dinv = w->Ldinv[k];
    double *z = dz[k], *zn = dz[k + 1];
    double tu[NU], pk[NXP];
    for (i = 0; i < NU; ++i) {
      double s = w->lt[k][i];
      if (k > 0) {
        const double* lx = w->Lxu[k][i];
        s += lqp_dot_nx(lx, z + NU);
      }
      tu[i] = s;
    }
    for (i = NU - 1; i >= 0; --i) {
      double s = tu[i];
      for (j = i + 1; j < NU; ++j) s += L[j][i] * z[j];
      z[i] = -s * dinv[i];
    }
    for (i = 0; i < NU; ++i) zn[i] = 0.0;
    for (i = 0; i < NX; ++i) zn[NU + i] = e[k][i];
    lqp_ba_mv_add(w, k, z, zn + NU);
    for (i = 0; i < NXP; ++i) pk[i] = w->pv[k + 1][i];
    lqp_sym_mv_add((const double(*)[NXP])w->P[k + 1], zn + NU, pk);
    for (i = 0; i < NX; ++i) pi[k][i] = pk[i];
  }
}

/* Residual of that linear system at (dz, pi), computed from the unfactored stage matrices.
 * With large barrier weights the Riccati recursion loses digits to cancellation; this residual
 * does not, so one refinement step restores the accuracy. Returns its inf-norm. */
static LQP_HOT double lqp_reduced_residual(LQP_FN(solver) * qp, double (*g)[NZ], double (*e)[NX],
                                           double (*dz)[NZ], double (*pi)[NX]) {
  LQP_FN(workspace)* w = &qp->ws;
  double nrm = 0.0;
  int k, i, j;
  for (k = 0; k <= NN; ++k) {
    double* r = w->rg[k];
    const double *z = dz[k], *W = w->W[k];
    for (i = 0; i < NZ; ++i) r[i] = g[k][i];
    lqp_hess_mv_add(w, k, z, r);
    for (i = 0; i < NU; ++i) r[i] += (W[OFF_LBU + i] + W[OFF_UBU + i]) * z[i];
    for (i = 0; i < NBX; ++i) {
      const int ix = NU + lqp_idxbx[i];
      r[ix] += (W[OFF_LBX + i] + W[OFF_UBX + i]) * z[ix];
    }
    if (lqp_in_g(k)) {
      double dx[LQP_NGP];
      lqp_d_mv(w, k, z + NU, dx);
      for (i = 0; i < NG; ++i) dx[i] *= w->gw[k - GF][i]; /* 0 for the disabled rows */
      lqp_dt_mv_add(w, k, dx, r + NU);
    }
    for (i = 0; i < NGEN; ++i) {
      const double* gr = w->gz[k][i];
      double v = 0.0;
      if (w->gew[k][i] == 0.0) continue;
      for (j = 0; j < LQP_GEN_NZC; ++j) v += gr[lqp_gen_col(j)] * z[lqp_gen_col(j)];
      v *= w->gew[k][i];
      for (j = 0; j < LQP_GEN_NZC; ++j) r[lqp_gen_col(j)] += gr[lqp_gen_col(j)] * v;
    }
    if (k < NN) {
      lqp_bat_mv_add(w, k, pi[k], r, NZ);
      for (i = 0; i < NX; ++i) w->re[k][i] = e[k][i] - dz[k + 1][NU + i];
      lqp_ba_mv_add(w, k, z, w->re[k]);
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

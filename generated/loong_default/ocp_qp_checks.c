/*
 * ocp_qp_checks.c -- part of ocp_qp.c (data checks: finiteness, consistency, the declared sparsity,
 * constant stage-1 bounds). Included by ocp_qp.c after its configuration and macros; never compiled
 * on its own.
 */
#ifndef LQP_OCP_QP_UNIT
#error \
    "ocp_qp_checks.c is part of ocp_qp.c: compile ocp_qp.c (or the generated <name>_solver.c), not this file"
#endif

/* IEEE double bit fields (finiteness tests on the bit patterns, see lqp_all_finite). */
#define LQP_EXP_BITS 0x7ff0000000000000ULL
#define LQP_EXP_LSB 0x0010000000000000ULL

#ifdef LQP_SPARSE_BA
static int lqp_all_finite(const double* v, int n);

/* With a declared pattern, an entry of A or B outside it would be silently dropped by the
 * sparse products: reject it (and any pattern index out of range) instead. The same pass over
 * A and B tells whether they are finite (*nonfinite). */
static int lqp_check_pattern(const LQP_FN(data) * d, int* nonfinite) {
  unsigned char on[LQP_NX][LQP_NZ];
  int k, i, j, n;
  /* Only for a pattern index out of range (a broken configuration), before returning early. */
#define LQP_BAD_PATTERN                                           \
  do {                                                            \
    *nonfinite = !lqp_all_finite(&d->A[0][0][0], NN * NX * NX) || \
                 !lqp_all_finite(&d->B[0][0][0], NN * NX * NU);   \
    return 1;                                                     \
  } while (0)
  memset(on, 0, sizeof(on));
#ifdef LQP_A_PATTERN
  for (n = 0; n < LQP_A_NNZ; ++n) {
    const int r = lqp_a_pattern[n][0], c = lqp_a_pattern[n][1];
    if (r < 0 || r >= NX || c < 0 || c >= NX) LQP_BAD_PATTERN;
    on[r][NU + c] = 1;
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NX; ++j) on[i][NU + j] = 1;
#endif
#ifdef LQP_B_PATTERN
  for (n = 0; n < LQP_B_NNZ; ++n) {
    const int r = lqp_b_pattern[n][0], c = lqp_b_pattern[n][1];
    if (r < 0 || r >= NX || c < 0 || c >= NU) LQP_BAD_PATTERN;
    on[r][c] = 1;
  }
#else
  for (i = 0; i < NX; ++i)
    for (j = 0; j < NU; ++j) on[i][j] = 1;
#endif
  {
    /* Outside the pattern an entry must be +-0.0: all bits but the sign zero. Masked integer
     * ORs over the bit patterns, branch-free so that they vectorise. */
    uint64_t offa[LQP_NX * LQP_NX], offb[LQP_NX * LQP_NU], bad = 0, fin = 0;
    for (i = 0; i < NX; ++i) {
      for (j = 0; j < NX; ++j) offa[i * NX + j] = on[i][NU + j] ? 0 : 0x7fffffffffffffffULL;
      for (j = 0; j < NU; ++j) offb[i * NU + j] = on[i][j] ? 0 : 0x7fffffffffffffffULL;
    }
    for (k = 0; k < NN; ++k) {
      const double* a = &d->A[k][0][0];
      const double* b = &d->B[k][0][0];
      for (i = 0; i < NX * NX; ++i) {
        uint64_t u;
        memcpy(&u, a + i, sizeof(u));
        bad |= u & offa[i];
        fin |= (u & LQP_EXP_BITS) + LQP_EXP_LSB; /* see lqp_all_finite */
      }
      for (i = 0; i < NX * NU; ++i) {
        uint64_t u;
        memcpy(&u, b + i, sizeof(u));
        bad |= u & offb[i];
        fin |= (u & LQP_EXP_BITS) + LQP_EXP_LSB;
      }
    }
    (void)n;
    *nonfinite = (int)(fin >> 63);
    return bad != 0;
  }
#undef LQP_BAD_PATTERN
}

/* Column lists of [B A] (z = [u; x]) from the patterns; a matrix without a pattern is listed
 * whole. Duplicate pattern entries collapse. Built once per solve. */
static void lqp_build_ba_columns(LQP_FN(workspace) * w) {
  unsigned char on[LQP_NX][LQP_NZ];
  int n = 0, i, c;
  memset(on, 0, sizeof(on));
#ifdef LQP_B_PATTERN
  for (c = 0; c < LQP_B_NNZ; ++c) on[lqp_b_pattern[c][0]][lqp_b_pattern[c][1]] = 1;
#else
  for (i = 0; i < NX; ++i)
    for (c = 0; c < NU; ++c) on[i][c] = 1;
#endif
#ifdef LQP_A_PATTERN
  for (c = 0; c < LQP_A_NNZ; ++c) on[lqp_a_pattern[c][0]][NU + lqp_a_pattern[c][1]] = 1;
#else
  for (i = 0; i < NX; ++i)
    for (c = 0; c < NX; ++c) on[i][NU + c] = 1;
#endif
  for (c = 0; c < NZ; ++c) {
    w->ba_ptr[c] = n;
    for (i = 0; i < NX; ++i)
      if (on[i][c]) w->ba_row[n++] = i;
  }
  w->ba_ptr[NZ] = n;
  w->ba_unrolled = 0;
  w->ba_empty_cols = 0;
  for (c = 0; c < NZ; ++c) w->ba_empty_cols |= w->ba_ptr[c] == w->ba_ptr[c + 1];
#ifdef LQP_BA_UNROLLED
  {
    /* The generated entry list must be these columns exactly (numbering, rows, first/last). */
    int ok = 1, count = 0;
#define LQP_CHECK_ENTRY(n_, r_, c_, f_, l_)                                                       \
  ok &= (n_) == count && (n_) < n && (c_) >= 0 && (c_) < NZ && (n_) >= w->ba_ptr[c_] &&           \
        (n_) < w->ba_ptr[(c_) + 1] && w->ba_row[n_] == (r_) && (f_) == ((n_) == w->ba_ptr[c_]) && \
        (l_) == ((n_) == w->ba_ptr[(c_) + 1] - 1);                                                \
  ++count;
    LQP_BA_ENTRIES(LQP_CHECK_ENTRY)
#undef LQP_CHECK_ENTRY
    w->ba_unrolled = ok && count == n;
  }
#endif
}
#endif

/* ---------------------------------------------------------------------------------------------
 * Data checks: NaN/Inf anywhere that is read, inconsistent bounds, negative slack weights. */
/* 1 when every entry is finite: an IEEE double is Inf/NaN iff its exponent bits are all ones.
 * Integer tests on the bit patterns vectorise (floating compares into an int flag do not), and
 * these whole-array checks run on every solve. */
/* The exponent field plus one unit carries into the sign bit exactly when it is all ones: an
 * and, an add and an or per entry, all plain 64-bit SIMD integer ops (a 64-bit compare is not
 * in SSE2, and with one the loop stayed scalar). */
static int lqp_all_finite(const double* v, int n) {
  uint64_t bad = 0;
  int i;
  for (i = 0; i < n; ++i) {
    uint64_t u;
    memcpy(&u, v + i, sizeof(u));
    bad |= (u & LQP_EXP_BITS) + LQP_EXP_LSB;
  }
  return (bad >> 63) == 0;
}

static int lqp_check_data(const LQP_FN(data) * d) {
  int bad = 0, k, i, j;
  bad |= !lqp_all_finite(d->x0, NX);
#ifdef LQP_SPARSE_BA
  int nonfinite_ba = 0;
  const int off_pattern = lqp_check_pattern(d, &nonfinite_ba);
  bad |= nonfinite_ba;
#else
  bad |= !lqp_all_finite(&d->A[0][0][0], NN * NX * NX);
  bad |= !lqp_all_finite(&d->B[0][0][0], NN * NX * NU);
#endif
  bad |= !lqp_all_finite(&d->c[0][0], NN * NX);
  bad |= !lqp_all_finite(&d->S[0][0][0], NN * NU * NX);
  bad |= !lqp_all_finite(&d->r[0][0], NN * NU);
  for (k = 0; k < NN; ++k) {
    for (i = 0; i < NU; ++i) {
      for (j = 0; j <= i; ++j) bad |= !lqp_finite(d->R[k][i][j]);
      if (d->mask_lbu[k][i]) bad |= !lqp_finite(d->lbu[k][i]);
      if (d->mask_ubu[k][i]) bad |= !lqp_finite(d->ubu[k][i]);
    }
  }
  for (k = 1; k <= NN; ++k) {
    for (i = 0; i < NX; ++i) bad |= !lqp_all_finite(d->Q[k][i], i + 1);
    bad |= !lqp_all_finite(d->q[k], NX);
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
#if NGEN > 0
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NGEN; ++i) {
      const int lo = d->mask_lg[k][i], hi = d->mask_ug[k][i];
      if (!lo && !hi) continue;
      bad |= !lqp_all_finite(d->Cg[k][i], NX);
      if (k < NN) bad |= !lqp_all_finite(d->Dg[k][i], NU);
      if (lo) bad |= !lqp_finite(d->lg[k][i]);
      if (hi) bad |= !lqp_finite(d->ug[k][i]);
      if (d->soft_gen[k][i]) bad |= !lqp_finite(d->zl_gen[k][i]) | !lqp_finite(d->Zl_gen[k][i]);
    }
#endif
  if (bad) return LQP_STATUS_NAN_DATA;
#ifdef LQP_SPARSE_BA
  if (off_pattern) return LQP_STATUS_INVALID_DATA;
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
#if NGEN > 0
  {
    /* General rows: lg <= ug, weights >= 0, no entry outside the declared columns. */
    unsigned char on[NZ];
    memset(on, 0, sizeof(on));
    for (j = 0; j < LQP_GEN_NZC; ++j) {
      const int c = lqp_gen_col(j);
      if (c < 0 || c >= NZ) return LQP_STATUS_INVALID_DATA;
      on[c] = 1;
    }
    for (k = 0; k <= NN; ++k)
      for (i = 0; i < NGEN; ++i) {
        const int lo = d->mask_lg[k][i], hi = d->mask_ug[k][i];
        if (!lo && !hi) continue;
        if (lo && hi && d->lg[k][i] > d->ug[k][i]) return LQP_STATUS_INVALID_DATA;
        if (d->soft_gen[k][i] && (d->zl_gen[k][i] < 0.0 || d->Zl_gen[k][i] < 0.0))
          return LQP_STATUS_INVALID_DATA;
        for (j = 0; j < NZ; ++j) {
          const double v = j < NU ? (k < NN ? d->Dg[k][i][j] : 0.0) : d->Cg[k][i][j - NU];
          if (!on[j] && v != 0.0) return LQP_STATUS_INVALID_DATA;
        }
      }
  }
#endif
  return LQP_STATUS_SOLVED;
}

/* ---------------------------------------------------------------------------------------------
 * State bounds of stage 1 on a component that u_0 does not enter (row of B_0 zero) bound a
 * constant of the QP, x_1[i] = (A_0 x_0 + c_0)[i]: when such a bound holds it is redundant, when
 * it does not no input can meet it, and the QP has no interior point. The interior-point
 * iterates of such an infeasible QP diverge (multipliers of that bound to 1e200 and more, then
 * a breakdown of the factorisation): measured on closed-loop forest flights, where the yaw rate
 * of stage 1 sat 1e-4..3e-3 rad/s beyond its bound for 21 cycles in a row and every QP failed.
 * These bounds are left out (disabled, their multipliers read 0); the largest violation among
 * them is stats.fixed_bound_violation, for the caller to judge. */
static void lqp_drop_constant_bounds(LQP_FN(solver) * qp) {
  const LQP_FN(data)* d = &qp->data;
  LQP_FN(workspace)* w = &qp->ws;
  double viol = 0.0;
  int b, j;
  for (b = 0; b < NBX; ++b) {
    const int ix = lqp_idxbx[b];
    double v;
    int actuated = 0;
    if (w->m[1][OFF_LBX + b] == 0.0 && w->m[1][OFF_UBX + b] == 0.0) continue;
    for (j = 0; j < NU; ++j) actuated |= d->B[0][ix][j] != 0.0;
    if (actuated) continue;
    v = d->c[0][ix];
    for (j = 0; j < NX; ++j) v += d->A[0][ix][j] * d->x0[j];
    if (w->m[1][OFF_LBX + b] > 0.0) viol = lqp_max(viol, d->lbx[1][b] - v);
    if (w->m[1][OFF_UBX + b] > 0.0) viol = lqp_max(viol, v - d->ubx[1][b]);
    w->m[1][OFF_LBX + b] = w->m[1][OFF_UBX + b] = 0.0;
    w->cst[1][OFF_LBX + b] = w->cst[1][OFF_UBX + b] = 0.0;
  }
#if NGEN > 0
  /* Hard general rows that x_0 alone decides (stage 0 without an input part; stage 1 without
   * an input part and only on components u_0 does not enter) are constants too: left out the
   * same way. Soft rows stay (their slack keeps them feasible, and their cost is the model's). */
  {
    int k;
    for (k = 0; k <= 1 && k <= NN; ++k)
      for (b = 0; b < NGEN; ++b) {
        double v = 0.0;
        int varies = 0;
        if (w->m[k][OFF_GLO + b] == 0.0 && w->m[k][OFF_GUP + b] == 0.0) continue;
        if (d->soft_gen[k][b]) continue;
        for (j = 0; j < NU; ++j) varies |= w->gz[k][b][j] != 0.0;
        if (k == 1)
          for (j = 0; j < NX; ++j)
            if (w->gz[1][b][NU + j] != 0.0) {
              int i;
              for (i = 0; i < NU; ++i) varies |= d->B[0][j][i] != 0.0;
            }
        if (varies) continue;
        for (j = 0; j < NX; ++j) {
          double xj = d->x0[j];
          if (k == 1) {
            int i;
            xj = d->c[0][j];
            for (i = 0; i < NX; ++i) xj += d->A[0][j][i] * d->x0[i];
          }
          v += w->gz[k][b][NU + j] * xj;
        }
        if (w->m[k][OFF_GLO + b] > 0.0) viol = lqp_max(viol, d->lg[k][b] - v);
        if (w->m[k][OFF_GUP + b] > 0.0) viol = lqp_max(viol, v - d->ug[k][b]);
        w->m[k][OFF_GLO + b] = w->m[k][OFF_GUP + b] = 0.0;
        w->cst[k][OFF_GLO + b] = w->cst[k][OFF_GUP + b] = 0.0;
      }
  }
#endif
  qp->stats.fixed_bound_violation = viol;
}

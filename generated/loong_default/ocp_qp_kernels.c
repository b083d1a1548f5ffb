/*
 * ocp_qp_kernels.c -- part of ocp_qp.c (SIMD row-combination kernels, their run-time AVX2 dispatch,
 * matrix-vector products). Included by ocp_qp.c after its configuration and macros; never compiled
 * on its own.
 */
#ifndef LQP_OCP_QP_UNIT
#error \
    "ocp_qp_kernels.c is part of ocp_qp.c: compile ocp_qp.c (or the generated <name>_solver.c), not this file"
#endif

/* out[0..len) = init[0..len) + sum_{j < cnt} coef[j] * row_j[0..len), row_j = base + NXP * idx[j]
 * (row list) or base + stride * j (consecutive rows; stride NXP for lqp_combine_rows); len is a
 * multiple of 4, at most the row length (NXP: whole padded rows). The accumulators stay
 * in registers over all rows; out may equal init. The body is instantiated twice (row list /
 * consecutive rows) so that the inner loop has no test. */
#ifdef LQP_DISPATCH_AVX2
/* The AVX2 + FMA body of both kernels below. One pass over up to 20 columns (5 registers of 4)
 * per row, and two sets of accumulators (even and odd rows, added at the end): the rows are
 * few (1..7 for a column of [B A], NU for the Schur complement), so a single chain of
 * multiply-adds per register would wait one FMA latency per row; this way two rows are in
 * flight. NB (the number of registers) is a constant in every expansion, so the loops over b
 * unroll and the accumulators stay in registers. */
#define LQP_AVX2_PASS(NB)                                                           \
  do {                                                                              \
    __m256d a_[NB], e_[NB];                                                         \
    int b_;                                                                         \
    for (b_ = 0; b_ < (NB); ++b_) {                                                 \
      a_[b_] = _mm256_loadu_pd(init + i0 + 4 * b_);                                 \
      e_[b_] = _mm256_setzero_pd();                                                 \
    }                                                                               \
    for (j = 0; j + 2 <= cnt; j += 2) {                                             \
      const double* p_ = base + LQP_ROW_OFFSET(j) + i0;                             \
      const double* q_ = base + LQP_ROW_OFFSET(j + 1) + i0;                         \
      const __m256d c_ = _mm256_set1_pd(coef[j]), d_ = _mm256_set1_pd(coef[j + 1]); \
      for (b_ = 0; b_ < (NB); ++b_) {                                               \
        a_[b_] = _mm256_fmadd_pd(c_, _mm256_loadu_pd(p_ + 4 * b_), a_[b_]);         \
        e_[b_] = _mm256_fmadd_pd(d_, _mm256_loadu_pd(q_ + 4 * b_), e_[b_]);         \
      }                                                                             \
    }                                                                               \
    if (j < cnt) {                                                                  \
      const double* p_ = base + LQP_ROW_OFFSET(j) + i0;                             \
      const __m256d c_ = _mm256_set1_pd(coef[j]);                                   \
      for (b_ = 0; b_ < (NB); ++b_)                                                 \
        a_[b_] = _mm256_fmadd_pd(c_, _mm256_loadu_pd(p_ + 4 * b_), a_[b_]);         \
    }                                                                               \
    for (b_ = 0; b_ < (NB); ++b_)                                                   \
      _mm256_storeu_pd(out + i0 + 4 * b_, _mm256_add_pd(a_[b_], e_[b_]));           \
  } while (0)
#define LQP_COMBINE_AVX2_BODY                            \
  int i0 = 0, j;                                         \
  for (; i0 + 20 <= len; i0 += 20) LQP_AVX2_PASS(5);     \
  switch ((len - i0) / 4) { /* len is a multiple of 4 */ \
    case 4:                                              \
      LQP_AVX2_PASS(4);                                  \
      break;                                             \
    case 3:                                              \
      LQP_AVX2_PASS(3);                                  \
      break;                                             \
    case 2:                                              \
      LQP_AVX2_PASS(2);                                  \
      break;                                             \
    case 1:                                              \
      LQP_AVX2_PASS(1);                                  \
      break;                                             \
    default:                                             \
      break;                                             \
  }

#define LQP_ROW_OFFSET(j) (NXP * idx[j])
__attribute__((target("avx2,fma"))) static void lqp_combine_idx_avx2(
    double* out, const double* init, const double* LQP_RESTRICT base, const int* LQP_RESTRICT idx,
    const double* LQP_RESTRICT coef, int cnt, int len) {
  LQP_COMBINE_AVX2_BODY
}
#undef LQP_ROW_OFFSET
#define LQP_ROW_OFFSET(j) (stride * (j))
__attribute__((target("avx2,fma"))) static void lqp_combine_strided_avx2(
    double* out, const double* init, const double* LQP_RESTRICT base, int stride,
    const double* LQP_RESTRICT coef, int cnt, int len) {
  LQP_COMBINE_AVX2_BODY
}
#undef LQP_ROW_OFFSET
#undef LQP_COMBINE_AVX2_BODY
#undef LQP_AVX2_PASS
static int lqp_cpu_has_avx2_fma(void) {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#endif

#define LQP_ROW_OFFSET(j) (NXP * idx[j])
static void lqp_combine_idx(double* out, const double* init, const double* LQP_RESTRICT base,
                            const int* LQP_RESTRICT idx, const double* LQP_RESTRICT coef, int cnt,
                            int len) {
  int i0 = 0, j;
#ifdef LQP_DISPATCH_AVX2
  if (lqp_cpu_has_avx2_fma()) {
    lqp_combine_idx_avx2(out, init, base, idx, coef, cnt, len);
    return;
  }
#endif
#if defined(LQP_SIMD_AVX)
  for (; i0 + 8 <= len; i0 += 8) {
    __m256d a0 = _mm256_loadu_pd(init + i0), a1 = _mm256_loadu_pd(init + i0 + 4);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m256d c = _mm256_set1_pd(coef[j]);
      a0 = _mm256_add_pd(a0, _mm256_mul_pd(c, _mm256_loadu_pd(p)));
      a1 = _mm256_add_pd(a1, _mm256_mul_pd(c, _mm256_loadu_pd(p + 4)));
    }
    _mm256_storeu_pd(out + i0, a0);
    _mm256_storeu_pd(out + i0 + 4, a1);
  }
  for (; i0 < len; i0 += 4) {
    __m256d a0 = _mm256_loadu_pd(init + i0);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      a0 = _mm256_add_pd(a0, _mm256_mul_pd(_mm256_set1_pd(coef[j]), _mm256_loadu_pd(p)));
    }
    _mm256_storeu_pd(out + i0, a0);
  }
#elif defined(LQP_SIMD_SSE2)
  for (; i0 + 8 <= len; i0 += 8) {
    __m128d a0 = _mm_loadu_pd(init + i0), a1 = _mm_loadu_pd(init + i0 + 2);
    __m128d a2 = _mm_loadu_pd(init + i0 + 4), a3 = _mm_loadu_pd(init + i0 + 6);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m128d c = _mm_set1_pd(coef[j]);
      a0 = _mm_add_pd(a0, _mm_mul_pd(c, _mm_loadu_pd(p)));
      a1 = _mm_add_pd(a1, _mm_mul_pd(c, _mm_loadu_pd(p + 2)));
      a2 = _mm_add_pd(a2, _mm_mul_pd(c, _mm_loadu_pd(p + 4)));
      a3 = _mm_add_pd(a3, _mm_mul_pd(c, _mm_loadu_pd(p + 6)));
    }
    _mm_storeu_pd(out + i0, a0);
    _mm_storeu_pd(out + i0 + 2, a1);
    _mm_storeu_pd(out + i0 + 4, a2);
    _mm_storeu_pd(out + i0 + 6, a3);
  }
  for (; i0 < len; i0 += 4) { /* NXP is a multiple of 4 */
    __m128d a0 = _mm_loadu_pd(init + i0), a1 = _mm_loadu_pd(init + i0 + 2);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m128d c = _mm_set1_pd(coef[j]);
      a0 = _mm_add_pd(a0, _mm_mul_pd(c, _mm_loadu_pd(p)));
      a1 = _mm_add_pd(a1, _mm_mul_pd(c, _mm_loadu_pd(p + 2)));
    }
    _mm_storeu_pd(out + i0, a0);
    _mm_storeu_pd(out + i0 + 2, a1);
  }
#else
  for (; i0 < len; i0 += 4) {
    double a0 = init[i0], a1 = init[i0 + 1], a2 = init[i0 + 2], a3 = init[i0 + 3];
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const double c = coef[j];
      a0 += c * p[0];
      a1 += c * p[1];
      a2 += c * p[2];
      a3 += c * p[3];
    }
    out[i0] = a0;
    out[i0 + 1] = a1;
    out[i0 + 2] = a2;
    out[i0 + 3] = a3;
  }
#endif
}

#undef LQP_ROW_OFFSET
#define LQP_ROW_OFFSET(j) (stride * (j))
/* Rows stride apart (not only NXP): row j = base + stride * j. */
static void lqp_combine_strided(double* out, const double* init, const double* LQP_RESTRICT base,
                                int stride, const double* LQP_RESTRICT coef, int cnt, int len) {
  int i0 = 0, j;
#ifdef LQP_DISPATCH_AVX2
  if (lqp_cpu_has_avx2_fma()) {
    lqp_combine_strided_avx2(out, init, base, stride, coef, cnt, len);
    return;
  }
#endif
#if defined(LQP_SIMD_AVX)
  for (; i0 + 8 <= len; i0 += 8) {
    __m256d a0 = _mm256_loadu_pd(init + i0), a1 = _mm256_loadu_pd(init + i0 + 4);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m256d c = _mm256_set1_pd(coef[j]);
      a0 = _mm256_add_pd(a0, _mm256_mul_pd(c, _mm256_loadu_pd(p)));
      a1 = _mm256_add_pd(a1, _mm256_mul_pd(c, _mm256_loadu_pd(p + 4)));
    }
    _mm256_storeu_pd(out + i0, a0);
    _mm256_storeu_pd(out + i0 + 4, a1);
  }
  for (; i0 < len; i0 += 4) {
    __m256d a0 = _mm256_loadu_pd(init + i0);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      a0 = _mm256_add_pd(a0, _mm256_mul_pd(_mm256_set1_pd(coef[j]), _mm256_loadu_pd(p)));
    }
    _mm256_storeu_pd(out + i0, a0);
  }
#elif defined(LQP_SIMD_SSE2)
  for (; i0 + 8 <= len; i0 += 8) {
    __m128d a0 = _mm_loadu_pd(init + i0), a1 = _mm_loadu_pd(init + i0 + 2);
    __m128d a2 = _mm_loadu_pd(init + i0 + 4), a3 = _mm_loadu_pd(init + i0 + 6);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m128d c = _mm_set1_pd(coef[j]);
      a0 = _mm_add_pd(a0, _mm_mul_pd(c, _mm_loadu_pd(p)));
      a1 = _mm_add_pd(a1, _mm_mul_pd(c, _mm_loadu_pd(p + 2)));
      a2 = _mm_add_pd(a2, _mm_mul_pd(c, _mm_loadu_pd(p + 4)));
      a3 = _mm_add_pd(a3, _mm_mul_pd(c, _mm_loadu_pd(p + 6)));
    }
    _mm_storeu_pd(out + i0, a0);
    _mm_storeu_pd(out + i0 + 2, a1);
    _mm_storeu_pd(out + i0 + 4, a2);
    _mm_storeu_pd(out + i0 + 6, a3);
  }
  for (; i0 < len; i0 += 4) { /* NXP is a multiple of 4 */
    __m128d a0 = _mm_loadu_pd(init + i0), a1 = _mm_loadu_pd(init + i0 + 2);
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const __m128d c = _mm_set1_pd(coef[j]);
      a0 = _mm_add_pd(a0, _mm_mul_pd(c, _mm_loadu_pd(p)));
      a1 = _mm_add_pd(a1, _mm_mul_pd(c, _mm_loadu_pd(p + 2)));
    }
    _mm_storeu_pd(out + i0, a0);
    _mm_storeu_pd(out + i0 + 2, a1);
  }
#else
  for (; i0 < len; i0 += 4) {
    double a0 = init[i0], a1 = init[i0 + 1], a2 = init[i0 + 2], a3 = init[i0 + 3];
    for (j = 0; j < cnt; ++j) {
      const double* p = base + LQP_ROW_OFFSET(j) + i0;
      const double c = coef[j];
      a0 += c * p[0];
      a1 += c * p[1];
      a2 += c * p[2];
      a3 += c * p[3];
    }
    out[i0] = a0;
    out[i0 + 1] = a1;
    out[i0 + 2] = a2;
    out[i0 + 3] = a3;
  }
#endif
}

#undef LQP_ROW_OFFSET
static LQP_HOT void lqp_combine_rows(double* out, const double* init,
                                     const double* LQP_RESTRICT base,
                                     const double* LQP_RESTRICT coef, int cnt, int len) {
  lqp_combine_strided(out, init, base, NXP, coef, cnt, len);
}

static void lqp_combine(double* out, const double* init, const double* LQP_RESTRICT base,
                        const int* LQP_RESTRICT idx, const double* LQP_RESTRICT coef, int cnt,
                        int len) {
  if (idx)
    lqp_combine_idx(out, init, base, idx, coef, cnt, len);
  else
    lqp_combine_rows(out, init, base, coef, cnt, len);
}

/* Matrix-vector kernels. Dense products are written as row updates (y += row * scalar) over
 * padded rows: with strict IEEE semantics (no reassociation) the compiler vectorises these,
 * not dot-product loops. */

/* a[0..NX) . b[0..NX). Under strict IEEE semantics the compiler keeps a dot product scalar (one
 * dependent add per entry); two SSE2 lanes halve the chain. */
static LQP_HOT double lqp_dot_nx(const double* LQP_RESTRICT a, const double* LQP_RESTRICT b) {
#if defined(LQP_SIMD_AVX) || defined(LQP_SIMD_SSE2)
  __m128d acc0 = _mm_setzero_pd(), acc1 = _mm_setzero_pd();
  double r;
  int j = 0;
  for (; j + 4 <= NX; j += 4) {
    acc0 = _mm_add_pd(acc0, _mm_mul_pd(_mm_loadu_pd(a + j), _mm_loadu_pd(b + j)));
    acc1 = _mm_add_pd(acc1, _mm_mul_pd(_mm_loadu_pd(a + j + 2), _mm_loadu_pd(b + j + 2)));
  }
  for (; j + 2 <= NX; j += 2)
    acc0 = _mm_add_pd(acc0, _mm_mul_pd(_mm_loadu_pd(a + j), _mm_loadu_pd(b + j)));
  acc0 = _mm_add_pd(acc0, acc1);
  r = _mm_cvtsd_f64(_mm_add_sd(acc0, _mm_unpackhi_pd(acc0, acc0)));
  for (; j < NX; ++j) r += a[j] * b[j];
  return r;
#else
  double r = 0.0;
  int j;
  for (j = 0; j < NX; ++j) r += a[j] * b[j];
  return r;
#endif
}

/* y[0..NXP) += P x for a full symmetric padded P (row j of P = column j). */
static LQP_HOT void lqp_sym_mv_add(const double (*LQP_RESTRICT P)[NXP],
                                   const double* LQP_RESTRICT x, double* y) {
  lqp_combine_rows(y, y, &P[0][0], x, NX, NXP);
}

/* y[0..NX) += [B A]_k z, a combination of the columns of [B A]. */
static LQP_HOT void lqp_ba_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT z,
                                  double* LQP_RESTRICT y) {
  double acc[NXP];
  int i;
  for (i = 0; i < NX; ++i) acc[i] = y[i];
  for (i = NX; i < NXP; ++i) acc[i] = 0.0;
  lqp_combine_rows(acc, acc, &w->bat[k][0][0], z, NZ, NXP);
  for (i = 0; i < NX; ++i) y[i] = acc[i];
}

/* y[0..nc) += ([B A]_k' x)[0..nc), a combination of the rows of [B A]. */
static LQP_HOT void lqp_bat_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT x,
                                   double* LQP_RESTRICT y, int nc) {
  double acc[LQP_NZP];
  int i;
  for (i = 0; i < nc; ++i) acc[i] = y[i];
  for (i = nc; i < LQP_NZP; ++i) acc[i] = 0.0;
  lqp_combine_strided(acc, acc, &w->bar[k][0][0], LQP_NZP, x, NX, (nc + 3) / 4 * 4);
  for (i = 0; i < nc; ++i) y[i] = acc[i];
}

/* The soft rows of stage k (lqp_in_g(k)): y[0..NGC) += D_k' c (c: one coefficient per row,
 * LQP_NG_A entries, zero or finite for the disabled rows, whose D rows are zero). */
static LQP_HOT void lqp_dt_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT c,
                                  double* LQP_RESTRICT y) {
  double acc[LQP_NGCP];
  int j;
  for (j = 0; j < LQP_NGCP; ++j) acc[j] = 0.0;
  lqp_combine_strided(acc, acc, &w->Dp[k - LQP_G_FIRST][0][0], LQP_NGCP, c, LQP_NG, LQP_NGCP);
  for (j = 0; j < LQP_NG_COLS; ++j) y[j] += acc[j];
}
/* out[0..NGP) = D_k x[0..NGC) (zero for the disabled rows). */
static LQP_HOT void lqp_d_mv(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT x,
                             double* LQP_RESTRICT out) {
  int i;
  for (i = 0; i < LQP_NGP; ++i) out[i] = 0.0;
  lqp_combine_strided(out, out, &w->Dt[k - LQP_G_FIRST][0][0], LQP_NGP, x, LQP_NG_COLS, LQP_NGP);
}

/* y += H_k z, H_k = [R S; S' Q] (stage N: Q only; stage 0: Q_0 does not exist). */
static LQP_HOT void lqp_hess_mv_add(const LQP_FN(workspace) * w, int k,
                                    const double* LQP_RESTRICT z, double* LQP_RESTRICT y) {
  const double* LQP_RESTRICT zx = z + NU;
  double yx[NXP];
  int i, j;
  for (i = 0; i < NXP; ++i) yx[i] = 0.0;
  if (k < NN) {
    for (i = 0; i < NU; ++i) {
      const double* LQP_RESTRICT hu = w->Hux[k][i];
      double s = 0.0;
      for (j = 0; j < NU; ++j) s += w->Huu[k][i][j] * z[j];
      s += lqp_dot_nx(hu, zx);
      y[i] += s;
    }
    lqp_combine_rows(yx, yx, &w->Hux[k][0][0], z, NU, NXP);
  }
  if (k > 0) lqp_sym_mv_add((const double(*)[NXP])w->Hxx[k], zx, yx);
  for (i = 0; i < NX; ++i) y[NU + i] += yx[i];
}

#ifdef LQP_BA_UNROLLED
/* Straight-line Riccati products over the generated nonzeros of [B A] (LQP_BA_ENTRIES): one
 * loop over the padded row index with every entry of every column in its body, so each entry is
 * one load and one multiply-add per lane and each column one store, with no index lists, calls
 * or loop set-up per column. The loop vectorises over the row index (no reassociation: every
 * lane sums the same entries in the same order), with SSE2 in a baseline build and AVX2 in the
 * copy the CPU dispatch picks. Padding lanes read and write zeros.
 *   ft:  Ft[c][i] = sum over column c of [B A] of v[n] * P[row][i]       (([B A]' P) by rows)
 *   m:   out_c[j] = H_c[j] + sum over column c of v[n] * Fx[row][j]      (M_ux rows into Lx,
 *        M_xx rows into Pk; Fx = P A by rows), for the columns with entries. */
#define LQP_FT_ENTRY(n_, r_, c_, f_, l_)                  \
  acc = (f_) ? v[n_] * P[r_][i] : acc + v[n_] * P[r_][i]; \
  if (l_) Ft[c_][i] = acc;
#define LQP_FT_BODY              \
  int i;                         \
  for (i = 0; i < NXP; ++i) {    \
    double acc = 0.0;            \
    LQP_BA_ENTRIES(LQP_FT_ENTRY) \
    (void)acc;                   \
  }
/* Column c's output row and first term (c is a constant in every expansion). */
#define LQP_M_OUT(c_) ((c_) < NU ? Lx[(c_) < NU ? (c_) : 0] : Pk[(c_) >= NU ? (c_)-NU : 0])
#define LQP_M_H(c_) ((c_) < NU ? Hux[(c_) < NU ? (c_) : 0] : Hxx[(c_) >= NU ? (c_)-NU : 0])
#define LQP_M_ENTRY(n_, r_, c_, f_, l_)                                      \
  acc = (f_) ? LQP_M_H(c_)[j] + v[n_] * Fx[r_][j] : acc + v[n_] * Fx[r_][j]; \
  if (l_) LQP_M_OUT(c_)[j] = acc;
#define LQP_M_BODY              \
  int j;                        \
  for (j = 0; j < NXP; ++j) {   \
    double acc = 0.0;           \
    LQP_BA_ENTRIES(LQP_M_ENTRY) \
    (void)acc;                  \
  }
#define LQP_FT_ARGS \
  double(*LQP_RESTRICT Ft)[NXP], const double(*LQP_RESTRICT P)[NXP], const double* LQP_RESTRICT v
#define LQP_M_ARGS                                                                \
  double(*LQP_RESTRICT Lx)[NXP], double(*LQP_RESTRICT Pk)[NXP],                   \
      const double(*LQP_RESTRICT Hux)[NXP], const double(*LQP_RESTRICT Hxx)[NXP], \
      const double(*LQP_RESTRICT Fx)[NXP], const double* LQP_RESTRICT v
static void lqp_ft_unrolled_base(LQP_FT_ARGS) {
  LQP_FT_BODY
}
static void lqp_m_unrolled_base(LQP_M_ARGS) {
  LQP_M_BODY
}
#ifdef LQP_DISPATCH_AVX2
__attribute__((target("avx2,fma"))) static void lqp_ft_unrolled_avx2(LQP_FT_ARGS) {
  LQP_FT_BODY
}
__attribute__((target("avx2,fma"))) static void lqp_m_unrolled_avx2(LQP_M_ARGS) {
  LQP_M_BODY
}
#endif
static void lqp_ft_unrolled(LQP_FT_ARGS) {
#ifdef LQP_DISPATCH_AVX2
  if (lqp_cpu_has_avx2_fma()) {
    lqp_ft_unrolled_avx2(Ft, P, v);
    return;
  }
#endif
  lqp_ft_unrolled_base(Ft, P, v);
}
static void lqp_m_unrolled(LQP_M_ARGS) {
#ifdef LQP_DISPATCH_AVX2
  if (lqp_cpu_has_avx2_fma()) {
    lqp_m_unrolled_avx2(Lx, Pk, Hux, Hxx, Fx, v);
    return;
  }
#endif
  lqp_m_unrolled_base(Lx, Pk, Hux, Hxx, Fx, v);
}
#undef LQP_FT_ENTRY
#undef LQP_FT_BODY
#undef LQP_M_OUT
#undef LQP_M_H
#undef LQP_M_ENTRY
#undef LQP_M_BODY
#undef LQP_FT_ARGS
#undef LQP_M_ARGS
#endif

/* The end of a stage's factorisation in one call: the rows of L21' from those of M_ux (in Lx,
 * in place: Lx[c] = (M_ux[c] - sum_{j<c} L[c][j] Lx[j]) / L[c][c]) and the Schur complement
 * P_k = M_xx - L21 L21' over whole padded rows (lqp_factor_stage then mirrors the lower
 * triangle, so P stays exactly symmetric). Every loop has a compile-time trip count and
 * vectorises; the triangle-only rows (variable length) and a fused loop over the row index
 * with the NU-term recurrences inside took fewer instructions but more time. The column-list
 * kernel took NU + NX calls. */
#define LQP_SCHUR_BODY                                    \
  int i, j, c, q;                                         \
  for (c = 0; c < NU; ++c) {                              \
    for (q = 0; q < c; ++q) {                             \
      const double l = L[c][q];                           \
      for (i = 0; i < NXP; ++i) Lx[c][i] -= l * Lx[q][i]; \
    }                                                     \
    for (i = 0; i < NXP; ++i) Lx[c][i] *= dinv[c];        \
  }                                                       \
  for (i = 0; i < NX; ++i) {                              \
    double co[NU];                                        \
    for (c = 0; c < NU; ++c) co[c] = Lx[c][i];            \
    for (j = 0; j < NXP; ++j) {                           \
      double s = Pk[i][j];                                \
      for (c = 0; c < NU; ++c) s -= co[c] * Lx[c][j];     \
      Pk[i][j] = s;                                       \
    }                                                     \
  }
#define LQP_SCHUR_ARGS                                                                             \
  double(*LQP_RESTRICT Lx)[NXP], double(*LQP_RESTRICT Pk)[NXP], const double(*LQP_RESTRICT L)[NU], \
      const double* LQP_RESTRICT dinv
static void lqp_schur_base(LQP_SCHUR_ARGS) {
  LQP_SCHUR_BODY
}
#ifdef LQP_DISPATCH_AVX2
__attribute__((target("avx2,fma"))) static void lqp_schur_avx2(LQP_SCHUR_ARGS) {
  LQP_SCHUR_BODY
}
#endif
static void lqp_schur(LQP_SCHUR_ARGS) {
#ifdef LQP_DISPATCH_AVX2
  if (lqp_cpu_has_avx2_fma()) {
    lqp_schur_avx2(Lx, Pk, L, dinv);
    return;
  }
#endif
  lqp_schur_base(Lx, Pk, L, dinv);
}
#undef LQP_SCHUR_BODY
#undef LQP_SCHUR_ARGS

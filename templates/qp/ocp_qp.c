/*
 * ocp_qp.c -- primal-dual interior point (Mehrotra predictor-corrector) for the stage-wise OCP
 * QP of ocp_qp.h. Each Newton system is solved by a Riccati recursion over the stages, so one
 * iteration costs O(N (NX+NU)^3): one factorisation, two back/forward substitutions.
 * [B A] is kept by columns (all entries, or only the LQP_A/B_PATTERN nonzeros), so the Riccati
 * products accumulate each row of ([B A]' P) and of [B A]' (P [B A]) in registers over the
 * nonzeros of one column; rows of the x parts are padded to LQP_NXP and vectorise.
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
#include <stdint.h>
#include <string.h>

/* The row-combination kernel below is the hot loop of the factorisation and the solves. Plain
 * C loops over it are not reliably vectorised (GCC's -O3 unroll-and-jam turns them scalar), so
 * on x86-64 it is written with SSE2 (part of the x86-64 baseline, no -march needed) or AVX
 * when the compiler targets it; LQP_NO_SIMD or any other target uses the portable C loop. */
#if !defined(LQP_NO_SIMD) && defined(__AVX__)
#define LQP_SIMD_AVX 1
#include <immintrin.h>
#elif !defined(LQP_NO_SIMD) && (defined(__SSE2__) || defined(_M_X64))
#define LQP_SIMD_SSE2 1
#include <emmintrin.h>
#endif
/* A baseline (SSE2) build of the generated C still runs the row-combination kernel with AVX2 +
 * FMA when the CPU it runs on has them: GCC and Clang compile a second copy for that target
 * (function attribute, no -march needed) and the kernel picks one by the CPU feature bits the
 * compiler runtime reads at program start (__builtin_cpu_supports: two loads, no state of
 * ours). The kernel is about a third of an interior-point iteration; the FMA copy takes one
 * instruction per multiply-add on 4 lanes instead of two on 2. LQP_NO_DISPATCH keeps SSE2. */
#if defined(LQP_SIMD_SSE2) && !defined(LQP_NO_DISPATCH) && defined(__GNUC__) && defined(__x86_64__)
#define LQP_DISPATCH_AVX2 1
#include <immintrin.h>
#endif

#define NX LQP_NX
#define NU LQP_NU
#define NN LQP_N
#define NZ LQP_NZ
#define NXP LQP_NXP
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

/* Entries n of column c of [B A] and their rows. Dense: column-major, every row. */
#ifdef LQP_SPARSE_BA
#define LQP_COL_BEGIN(w, c) ((w)->ba_ptr[c])
#define LQP_COL_END(w, c) ((w)->ba_ptr[(c) + 1])
#define LQP_COL_ROW(w, n, c) ((w)->ba_row[n])
#define LQP_COL_IDX(w, c) ((w)->ba_row + (w)->ba_ptr[c])
#else
#define LQP_COL_BEGIN(w, c) ((c)*NX)
#define LQP_COL_END(w, c) (((c) + 1) * NX)
#define LQP_COL_ROW(w, n, c) ((n) - (c)*NX)
#define LQP_COL_IDX(w, c) ((const int*)0)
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
  opts->tol_scaled = 0;
}

void LQP_FN(rti_options)(LQP_FN(options) * opts) {
  LQP_FN(default_options)(opts);
  opts->tol_stat = opts->tol_eq = opts->tol_ineq = opts->tol_comp = LQP_RTI_TOL;
  opts->warm_start = 1;
  opts->tol_scaled = 1;
}

void LQP_FN(init)(LQP_FN(solver) * qp) {
  memset(qp, 0, sizeof(*qp));
  LQP_FN(default_options)(&qp->opts);
}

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
  qp->stats.fixed_bound_violation = viol;
}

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
      for (i = 0; i < NG; ++i) {
        const double mg = d->mask_g[k - GF][i] ? 1.0 : 0.0;
        w->m[k][OFF_G + i] = mg;
        w->m[k][OFF_S + i] = mg;
        w->cst[k][OFF_G + i] = mg > 0.0 ? d->d[k - GF][i] : 0.0;
      }
    }
  }
  lqp_drop_constant_bounds(qp);
  w->n_active = 0.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i) w->n_active += w->m[k][i];
}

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
static inline void lqp_combine_rows(double* out, const double* init,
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
static inline double lqp_dot_nx(const double* LQP_RESTRICT a, const double* LQP_RESTRICT b) {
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
static inline void lqp_sym_mv_add(const double (*LQP_RESTRICT P)[NXP], const double* LQP_RESTRICT x,
                                  double* y) {
  lqp_combine_rows(y, y, &P[0][0], x, NX, NXP);
}

/* y[0..NX) += [B A]_k z, a combination of the columns of [B A]. */
static inline void lqp_ba_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT z,
                                 double* LQP_RESTRICT y) {
  double acc[NXP];
  int i;
  for (i = 0; i < NX; ++i) acc[i] = y[i];
  for (i = NX; i < NXP; ++i) acc[i] = 0.0;
  lqp_combine_rows(acc, acc, &w->bat[k][0][0], z, NZ, NXP);
  for (i = 0; i < NX; ++i) y[i] = acc[i];
}

/* y[0..nc) += ([B A]_k' x)[0..nc), a combination of the rows of [B A]. */
static inline void lqp_bat_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT x,
                                  double* LQP_RESTRICT y, int nc) {
  double acc[LQP_NZP];
  int i;
  for (i = 0; i < nc; ++i) acc[i] = y[i];
  for (i = nc; i < LQP_NZP; ++i) acc[i] = 0.0;
  lqp_combine_strided(acc, acc, &w->bar[k][0][0], LQP_NZP, x, NX, (nc + 3) / 4 * 4);
  for (i = 0; i < nc; ++i) y[i] = acc[i];
}

/* y += H_k z, H_k = [R S; S' Q] (stage N: Q only; stage 0: Q_0 does not exist). */
static void lqp_hess_mv_add(const LQP_FN(workspace) * w, int k, const double* LQP_RESTRICT z,
                            double* LQP_RESTRICT y) {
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

/* Complementarity of the cold start: a tenth of the scale of the problem's multipliers, which is
 * the larger of the enabled soft rows' L1 slack weights (a soft row's multiplier lies in
 * [0, zl] at a solution; an active corridor row's is near zl, 1e6 in the MPCC) and the linear
 * cost's largest entry (what a bound's multiplier balances); 1 at the least. Started at
 * t = lam = 1 the multipliers climbed six decades in short steps, and a fifth of the closed
 * loop's cold solves hit the iteration cap; with lam t = mu0 they start on the scale they end
 * on, and rows far from their bound (t large) start with small multipliers. */
static double lqp_cold_mu0(const LQP_FN(solver) * qp) {
  const LQP_FN(workspace)* w = &qp->ws;
  double scale = 0.0;
  int k, i;
  for (k = GF; k <= GL; ++k)
    for (i = 0; i < NG; ++i)
      if (w->m[k][OFF_S + i] > 0.0) scale = lqp_max(scale, qp->data.zl[k - GF][i]);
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
    lqp_constraint_values(qp, k, cv);
    for (i = 0; i < NI; ++i) {
      if (w->m[k][i] == 0.0) continue;
      if (i >= OFF_S) continue; /* s already set */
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
  w->grad_scale = 1.0;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NZ; ++i) w->grad_scale = lqp_max(w->grad_scale, fabs(w->hx[k][i]));
  return res;
}

/* ---------------------------------------------------------------------------------------------
 * Riccati factorisation of the barrier-augmented KKT matrix. For each stage, backwards:
 *   M_k = Hbar_k + [B A]' P_{k+1} [B A]   (z = [u; x])
 * then a partial Cholesky of the input block: L11 L11' = M_uu, L21 = M_xu L11^{-T}, and the
 * Schur complement P_k = M_xx - L21 L21'. M_uu goes straight into Luu, M_ux into Lxu and M_xx
 * into P_k, which are then factorised in place. Returns 0 on success. */

/* Barrier and soft-row terms of the x block: diagonal box weights and the eliminated slack
 * weight on D'D. Also stores the per-row elimination coefficients a (ga) and weight (gw). */
static void lqp_add_state_barrier(LQP_FN(solver) * qp, int k, double (*LQP_RESTRICT Pk)[NXP]) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(data)* d = &qp->data;
  int i, a, b;
  for (i = 0; i < NBX; ++i) {
    const int ix = lqp_idxbx[i];
    Pk[ix][ix] += w->W[k][OFF_LBX + i] + w->W[k][OFF_UBX + i];
  }
  if (lqp_in_g(k)) {
    double dd[LQP_NGC_A][LQP_NGC_A];
    for (a = 0; a < NGC; ++a)
      for (b = 0; b < NGC; ++b) dd[a][b] = 0.0;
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
        const double weff = wg * (d->Zl[k - GF][i] + ws) / aa;
        const double* Dr = d->D[k - GF][i];
        w->ga[k - GF][i] = aa;
        w->gw[k - GF][i] = weff;
        for (a = 0; a < NGC; ++a) {
          const double wa = weff * Dr[a];
          for (b = 0; b < NGC; ++b) dd[a][b] += wa * Dr[b];
        }
      }
    }
    for (a = 0; a < NGC; ++a)
      for (b = 0; b < NGC; ++b) Pk[a][b] += dd[a][b];
  }
}

/* dst[dr..dr+1][dc..dc+1] = transpose of src[sr..sr+1][sc..sc+1] (padded rows). Strided scalar
 * copies cost about five instructions each; the SSE2 2x2 block takes six for four. */
static inline void lqp_transpose_2x2(double (*dst)[NXP], int dr, int dc, const double (*src)[NXP],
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
static void lqp_transpose_x(double (*LQP_RESTRICT dst)[NXP],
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
static void lqp_mirror_lower(double (*P)[NXP]) {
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
static int lqp_input_cholesky(double (*LQP_RESTRICT L)[NU], double* LQP_RESTRICT dinv) {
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

static int lqp_factor_stage(LQP_FN(solver) * qp, int k) {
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
    for (c = 0; c < NZ; ++c) {
      const int b0 = LQP_COL_BEGIN(w, c);
      const double* h0 = c < NU ? w->Hux[k][c] : w->Hxx[k][c - NU];
      double* out = c < NU ? Lx[c] : Pk[c - NU];
      lqp_combine(out, h0, &Fx[0][0], LQP_COL_IDX(w, c), v + b0, LQP_COL_END(w, c) - b0,
                  c < NU ? NXP : LQP_TRI_LEN(c - NU));
    }
    lqp_add_state_barrier(qp, k, Pk);
    /* L21' rows: Lx[c] = (M_ux[c] - sum_{j<c} L[c][j] Lx[j]) / L[c][c]. */
    for (c = 0; c < NU; ++c) {
      double coef[NU];
      for (j = 0; j < c; ++j) coef[j] = -L[c][j];
      if (c > 0) lqp_combine_rows(Lx[c], Lx[c], &Lx[0][0], coef, c, NXP);
      for (i = 0; i < NXP; ++i) Lx[c][i] *= dinv[c];
    }
    /* P_k = M_xx - L21 L21' on the lower triangle, then mirrored to full rows (the next stage
     * and the solves read P by rows; the padding columns stay zero). */
    for (i = 0; i < NX; ++i) {
      double coef[NU];
      for (c = 0; c < NU; ++c) coef[c] = -Lx[c][i];
      lqp_combine_rows(Pk[i], Pk[i], &Lx[0][0], coef, NU, LQP_TRI_LEN(i));
    }
    lqp_mirror_lower(Pk);
    for (i = 0; i < NX; ++i)
      for (j = NX; j < NXP; ++j) Pk[i][j] = 0.0;
  }
  return 0;
}

static int lqp_factorize(LQP_FN(solver) * qp) {
  LQP_FN(workspace)* w = &qp->ws;
  int k, i;
  for (k = 0; k <= NN; ++k)
    for (i = 0; i < NI; ++i) {
      w->tinv[k][i] = 1.0 / w->t[k][i];
      w->W[k][i] = w->m[k][i] * w->lam[k][i] * w->tinv[k][i];
    }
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
static void lqp_riccati_solve(LQP_FN(workspace) * w, double (*g)[NZ], double (*e)[NX],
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
    lqp_hess_mv_add(w, k, z, r);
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
    const double *W = w->W[k], *m = w->m[k], *ti = w->tinv[k];
    double y[NI];
    for (i = 0; i < NI; ++i) y[i] = m[i] * (lam[i] + rc[i] * ti[i] - W[i] * rp[i]);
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
        const double b = m[ig] * (-rs + rc[ig] * ti[ig] - W[ig] * rp[ig] + rc[is] * ti[is]);
        const double gam =
            m[ig] * (lam[ig] + rc[ig] * ti[ig] - W[ig] * rp[ig] - W[ig] * b / w->ga[k - GF][i]);
        w->gb[k - GF][i] = b;
        for (j = 0; j < NGC; ++j) g[NU + j] += d->D[k - GF][i][j] * gam;
      }
  }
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
    for (i = 0; i < LQP_NG_A; ++i) {
      double ds = 0.0, ddx = 0.0;
      if (lqp_in_g(k) && i < NG && m[OFF_G + i] > 0.0) {
        for (j = 0; j < NGC; ++j) ddx += d->D[k - GF][i][j] * dz[NU + j];
        ds = (w->gb[k - GF][i] + w->W[k][OFF_G + i] * ddx) / w->ga[k - GF][i];
      }
      dt[OFF_G + i] = m[OFF_G + i] * (rp[OFF_G + i] - ddx + ds);
      dt[OFF_S + i] = m[OFF_S + i] * ds;
    }
    for (i = 0; i < NI; ++i)
      w->dlam[k][i] = m[i] * (w->rc[k][i] * w->tinv[k][i] - w->W[k][i] * dt[i]);
  }
}

/* Largest alpha in (0, 1] keeping t + alpha dt >= 0 and lam + alpha dlam >= 0. Per stage, a
 * division-free pass first asks whether any entry would cross zero at the current alpha; only
 * such stages (few, once alpha has shrunk) pay for the ratios. Disabled entries (t = 1, lam = 0,
 * zero steps) never cross. */
static double lqp_max_step(const LQP_FN(workspace) * w) {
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
    if (lqp_in_g(k))
      for (i = 0; i < NG; ++i) {
        sol->lam_g[k - GF][i] = m[OFF_G + i] * lam[OFF_G + i];
        sol->s[k - GF][i] = m[OFF_S + i] * w->t[k][OFF_S + i];
        sol->lam_s[k - GF][i] = m[OFF_S + i] * lam[OFF_S + i];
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
static void lqp_effective_tolerances(const LQP_FN(solver) * qp, double* tol_stat,
                                     double* tol_comp) {
  const double scale = qp->opts.tol_scaled ? qp->ws.grad_scale : 1.0;
  *tol_stat = qp->opts.tol_stat * scale;
  *tol_comp = qp->opts.tol_comp * scale;
}

/* Distance from convergence: the largest residual in units of its tolerance. */
static double lqp_distance(const LQP_FN(options) * o, const lqp_residuals* r, double tol_stat,
                           double tol_comp) {
  return lqp_max(lqp_max(r->stat / tol_stat, r->eq / o->tol_eq),
                 lqp_max(r->ineq / o->tol_ineq, r->comp / tol_comp));
}

/* Interior-point iterations from the current point; returns the status, *iter the count,
 * *res the residuals and *dist0, *dist (optional) the distance from convergence at the first
 * and the last iterate. */
static int lqp_iterate(LQP_FN(solver) * qp, int max_iter, int* iter_out, lqp_residuals* res_out,
                       double* dist0, double* dist) {
  LQP_FN(workspace)* w = &qp->ws;
  const LQP_FN(options)* o = &qp->opts;
  int status = LQP_STATUS_MAX_ITER, iter = 0, k, i;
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
    if (dist0 && iter == 0) *dist0 = lqp_distance(o, &res, tol_stat, tol_comp);
    if (res.stat <= tol_stat && res.eq <= o->tol_eq && res.ineq <= o->tol_ineq &&
        res.comp <= tol_comp) {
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
    refine_tol = 1e-2 * lqp_max(res.stat, tol_stat);
    target = sigma * res.mu;
    if (target < 0.1 * tol_comp && res.mu > 0.1 * tol_comp) target = 0.1 * tol_comp;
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

#undef NX
#undef NU
#undef NN
#undef NZ
#undef NXP
#undef LQP_COL_BEGIN
#undef LQP_COL_END
#undef LQP_COL_ROW
#undef LQP_COL_IDX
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
#undef LQP_TRI_LEN
#undef LQP_EXP_BITS
#undef LQP_EXP_LSB
#undef LQP_SIMD_AVX
#undef LQP_SIMD_SSE2
#undef LQP_DISPATCH_AVX2
#undef LQP_SPARSE_BA
#undef LQP_A_NNZ
#undef LQP_B_NNZ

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

/* With the dispatch, the interior-point iteration is compiled twice, for the baseline ISA and for
 * AVX2 (lqp_iterate in ocp_qp_ipm.c); the functions it calls are inlined into both copies
 * (LQP_HOT), so that all its loops, not only the row kernels, use the CPU's vector width. Only
 * in optimised builds: at -O0 (Debug, sanitizers) the forced inlining multiplied the compile
 * time of each instance by 15 and bought nothing. */
#if defined(LQP_DISPATCH_AVX2) && defined(__OPTIMIZE__)
#define LQP_IPM_AVX2 1
#define LQP_HOT __attribute__((always_inline)) inline
#else
#define LQP_HOT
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
#define NGEN LQP_NGEN
#define OFF_GLO (OFF_G + LQP_NG_A)
#define OFF_GUP (OFF_GLO + NGEN)
#define OFF_S (OFF_GUP + NGEN)
#define OFF_SL (OFF_S + LQP_NG_A)
#define OFF_SU (OFF_SL + NGEN)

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

/* Columns of z = [u; x] the general rows touch (all of them unless the config lists them). */
#if NGEN > 0 && defined(LQP_GEN_ZCOLS)
#define LQP_GEN_NZC LQP_GEN_NZCOLS
static const int lqp_gen_zcols[LQP_GEN_NZCOLS] = LQP_GEN_ZCOLS;
static inline int lqp_gen_col(int j) {
  return lqp_gen_zcols[j];
}
#else
#define LQP_GEN_NZC NZ
static inline int lqp_gen_col(int j) {
  return j;
}
#endif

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

/* With both patterns, a generated config may also list the nonzeros of [B A] as the X-macro
 * LQP_BA_ENTRIES(E), E(n, row, col, first, last) in column order: the Riccati products are then
 * straight-line code over them (ocp_qp_kernels.c), vectorised over the padded rows. The list is
 * checked once against the patterns; on any difference the column-list kernels are used. */
#if defined(LQP_A_PATTERN) && defined(LQP_B_PATTERN) && defined(LQP_BA_ENTRIES) && \
    !defined(LQP_NO_UNROLLED_BA)
#define LQP_BA_UNROLLED 1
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

/* The solver by concern, one compile unit: data checks, kernels (SIMD and dispatch), Riccati,
 * interior-point loop. */
#define LQP_OCP_QP_UNIT 1
/* In dependency order, not the alphabet's. */
/* clang-format off */
#include "ocp_qp_checks.c"
#include "ocp_qp_kernels.c"
#include "ocp_qp_riccati.c"
#include "ocp_qp_ipm.c"
/* clang-format on */
#undef LQP_OCP_QP_UNIT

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
#undef NGEN
#undef OFF_GLO
#undef OFF_GUP
#undef OFF_SL
#undef OFF_SU
#undef LQP_GEN_NZC
#undef LQP_RESTRICT
#undef LQP_TRI_LEN
#undef LQP_EXP_BITS
#undef LQP_EXP_LSB
#undef LQP_SIMD_AVX
#undef LQP_SIMD_SSE2
#undef LQP_DISPATCH_AVX2
#undef LQP_HOT
#undef LQP_IPM_AVX2
#undef LQP_SPARSE_BA
#undef LQP_BA_UNROLLED
#undef LQP_A_NNZ
#undef LQP_B_NNZ

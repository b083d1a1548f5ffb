/* Run-time view of a compile-time QP instance, so one C++ test harness can drive solvers built
 * with different LQP_* configurations. Arrays are the solver struct's own row-major arrays. */
#ifndef LOONG_TESTS_QP_INSTANCE_H
#define LOONG_TESTS_QP_INSTANCE_H
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double *x0, *A, *B, *c, *Q, *S, *R, *q, *r, *lbu, *ubu, *lbx, *ubx, *D, *d, *zl, *Zl;
  unsigned char *mask_lbu, *mask_ubu, *mask_lbx, *mask_ubx, *mask_g;
  double *x, *u, *pi, *lam_lbu, *lam_ubu, *lam_lbx, *lam_ubx, *lam_g, *s, *lam_s;
  int *max_iter, *warm_start;
  double *tol_stat, *tol_eq, *tol_ineq, *tol_comp, *warm_start_min;
  int *status, *iter;
  double *res_stat, *res_eq, *res_ineq, *res_comp, *mu;
} qp_view;

typedef struct {
  const char* name;
  int nx, nu, n, nbx, ng, ngc, g_first, g_last;
  int nbx_a, ng_a, ngc_a; /* allocated sizes (>= 1) = row strides in the arrays */
  int idxbx[32];
  size_t size; /* sizeof the solver struct */
  void (*init)(void* mem);
  int (*solve)(void* mem);
  void (*view)(void* mem, qp_view* v);
  /* Declared sparsity (LQP_A_PATTERN / LQP_B_PATTERN) as (row, col) lists; NULL when dense. */
  int a_nnz;
  const int (*a_pattern)[2];
  int b_nnz;
  const int (*b_pattern)[2];
  void (*rti_options)(void* mem); /* LQP_FN(rti_options) on the solver's opts */
  double rti_tol;                 /* LQP_RTI_TOL */
} qp_instance;

const qp_instance* qp_real_instance(void);
const qp_instance* qp_small_instance(void);
const qp_instance* qp_fewer_instance(void);
const qp_instance* qp_mid_instance(void);
const qp_instance* qp_tiny_instance(void);
const qp_instance* qp_nog_instance(void);
const qp_instance* qp_sparse_instance(void);

#ifdef __cplusplus
}
#endif
#endif

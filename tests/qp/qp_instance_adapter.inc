/* Included by every inst_*.c after ocp_qp.c: exposes the instance through qp_instance.h. */
#include "qp_instance.h"

static void LQP_FN(adapter_init)(void *mem) { LQP_FN(init)((LQP_FN(solver) *)mem); }
static int LQP_FN(adapter_solve)(void *mem) { return LQP_FN(solve)((LQP_FN(solver) *)mem); }
static void LQP_FN(adapter_rti_options)(void *mem) {
  LQP_FN(rti_options)(&((LQP_FN(solver) *)mem)->opts);
}
static void LQP_FN(adapter_view)(void *mem, qp_view *v) {
  LQP_FN(solver) *qp = (LQP_FN(solver) *)mem;
  v->x0 = qp->data.x0;
  v->A = &qp->data.A[0][0][0];
  v->B = &qp->data.B[0][0][0];
  v->c = &qp->data.c[0][0];
  v->Q = &qp->data.Q[0][0][0];
  v->S = &qp->data.S[0][0][0];
  v->R = &qp->data.R[0][0][0];
  v->q = &qp->data.q[0][0];
  v->r = &qp->data.r[0][0];
  v->lbu = &qp->data.lbu[0][0];
  v->ubu = &qp->data.ubu[0][0];
  v->lbx = &qp->data.lbx[0][0];
  v->ubx = &qp->data.ubx[0][0];
  v->D = &qp->data.D[0][0][0];
  v->d = &qp->data.d[0][0];
  v->zl = &qp->data.zl[0][0];
  v->Zl = &qp->data.Zl[0][0];
  v->mask_lbu = &qp->data.mask_lbu[0][0];
  v->mask_ubu = &qp->data.mask_ubu[0][0];
  v->mask_lbx = &qp->data.mask_lbx[0][0];
  v->mask_ubx = &qp->data.mask_ubx[0][0];
  v->mask_g = &qp->data.mask_g[0][0];
  v->x = &qp->sol.x[0][0];
  v->u = &qp->sol.u[0][0];
  v->pi = &qp->sol.pi[0][0];
  v->lam_lbu = &qp->sol.lam_lbu[0][0];
  v->lam_ubu = &qp->sol.lam_ubu[0][0];
  v->lam_lbx = &qp->sol.lam_lbx[0][0];
  v->lam_ubx = &qp->sol.lam_ubx[0][0];
  v->lam_g = &qp->sol.lam_g[0][0];
  v->s = &qp->sol.s[0][0];
  v->lam_s = &qp->sol.lam_s[0][0];
  v->max_iter = &qp->opts.max_iter;
  v->warm_start = &qp->opts.warm_start;
  v->tol_stat = &qp->opts.tol_stat;
  v->tol_eq = &qp->opts.tol_eq;
  v->tol_ineq = &qp->opts.tol_ineq;
  v->tol_comp = &qp->opts.tol_comp;
  v->warm_start_min = &qp->opts.warm_start_min;
  v->status = &qp->stats.status;
  v->iter = &qp->stats.iter;
  v->res_stat = &qp->stats.res_stat;
  v->res_eq = &qp->stats.res_eq;
  v->res_ineq = &qp->stats.res_ineq;
  v->res_comp = &qp->stats.res_comp;
  v->mu = &qp->stats.mu;
}

#ifdef LQP_A_PATTERN
static const int LQP_FN(adapter_a_pattern)[][2] = LQP_A_PATTERN;
#define LQP_ADAPTER_A \
  (int)(sizeof(LQP_FN(adapter_a_pattern)) / sizeof(LQP_FN(adapter_a_pattern)[0])), LQP_FN(adapter_a_pattern)
#else
#define LQP_ADAPTER_A 0, NULL
#endif
#ifdef LQP_B_PATTERN
static const int LQP_FN(adapter_b_pattern)[][2] = LQP_B_PATTERN;
#define LQP_ADAPTER_B \
  (int)(sizeof(LQP_FN(adapter_b_pattern)) / sizeof(LQP_FN(adapter_b_pattern)[0])), LQP_FN(adapter_b_pattern)
#else
#define LQP_ADAPTER_B 0, NULL
#endif

const qp_instance *LQP_FN(instance)(void) {
  static const qp_instance inst = {
      LQP_INSTANCE_NAME, LQP_NX,  LQP_NU, LQP_N, LQP_NBX, LQP_NG, LQP_NG_COLS, LQP_G_FIRST,
      LQP_G_LAST,        LQP_NBX_A, LQP_NG_A, LQP_NGC_A, LQP_IDXBX, sizeof(LQP_FN(solver)),
      LQP_FN(adapter_init), LQP_FN(adapter_solve), LQP_FN(adapter_view),
      LQP_ADAPTER_A, LQP_ADAPTER_B, LQP_FN(adapter_rti_options), LQP_RTI_TOL};
  return &inst;
}

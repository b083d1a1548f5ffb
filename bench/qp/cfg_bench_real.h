/* Real dimensions of the quadrotor MPCC QP (see tests/qp/cfg_real.h). */
#define LQP_NX 19
#define LQP_NU 5
#define LQP_N 20
#define LQP_NBX 5
#define LQP_IDXBX \
  { 13, 14, 15, 16, 18 }
#define LQP_NG 16
#define LQP_NG_COLS 3
#define LQP_G_FIRST 1
#define LQP_G_LAST 10
#define LQP_FN(name) bench_qp_##name

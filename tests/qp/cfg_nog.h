/* No general rows (LQP_NG = 0) to exercise that zero-size path. */
#define LQP_NX 2
#define LQP_NU 1
#define LQP_N 5
#define LQP_NBX 2
#define LQP_IDXBX \
  { 0, 1 }
#define LQP_NG 0
#define LQP_NG_COLS 0
#define LQP_G_FIRST 1
#define LQP_G_LAST 1
#define LQP_FN(name) qp_nog_##name

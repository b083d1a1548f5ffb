/* Small random-test dimensions; general rows on interior stages only. */
#define LQP_NX 3
#define LQP_NU 2
#define LQP_N 6
#define LQP_NBX 2
#define LQP_IDXBX \
  { 0, 2 }
#define LQP_NG 2
#define LQP_NG_COLS 2
#define LQP_G_FIRST 1
#define LQP_G_LAST 4
#define LQP_FN(name) qp_small_##name

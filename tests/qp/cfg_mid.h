/* Medium dimensions, general rows up to and including the terminal stage, D uses all states. */
#define LQP_NX 4
#define LQP_NU 1
#define LQP_N 10
#define LQP_NBX 1
#define LQP_IDXBX \
  { 3 }
#define LQP_NG 3
#define LQP_NG_COLS 4
#define LQP_G_FIRST 2
#define LQP_G_LAST 10
#define LQP_FN(name) qp_mid_##name

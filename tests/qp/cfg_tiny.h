/* 1-D example (no state bounds: LQP_NBX = 0 exercises the zero-size paths), one soft row on the
 * terminal stage. */
#define LQP_NX 1
#define LQP_NU 1
#define LQP_N 1
#define LQP_NBX 0
#define LQP_IDXBX \
  { 0 }
#define LQP_NG 1
#define LQP_NG_COLS 1
#define LQP_G_FIRST 1
#define LQP_G_LAST 1
#define LQP_FN(name) qp_tiny_##name

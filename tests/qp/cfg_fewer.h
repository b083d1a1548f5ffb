/* cfg_small minus the second state bound (index 2) and the second general row: the oracle for
 * "disabled rows have no effect". */
#define LQP_NX 3
#define LQP_NU 2
#define LQP_N 6
#define LQP_NBX 1
#define LQP_IDXBX \
  { 0 }
#define LQP_NG 1
#define LQP_NG_COLS 2
#define LQP_G_FIRST 1
#define LQP_G_LAST 4
#define LQP_FN(name) qp_fewer_##name

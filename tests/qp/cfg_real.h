/* Real dimensions of the quadrotor MPCC QP: 19 states, 5 inputs, 20 stages, rotor thrusts
 * (13..16) and progress speed (18) boxed, 16 corridor rows on stages 1..10 touching x[0..2]. */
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
#define LQP_FN(name) qp_real_##name

/* Real dimensions plus the A/B sparsity pattern. Real dimensions: 19 states, 5 inputs, 20 stages,
 * rotor thrusts (13..16) and progress speed (18) boxed, 16 corridor rows on stages 1..10 touching
 * x[0..2]. */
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
#define LQP_FN(name) qp_sparse_##name
/* Sparsity of the quadrotor Euler step A = I + dt*J, B = dt*dF/du, with
 * x = [p(3) v(3) q(4) w(3) T(4) theta v_theta] and u = [dT(4) dv]: p' = v, v' = f(q, T),
 * q' = f(q, w), w' = f(w, T), T' = dT, theta' = v_theta, v_theta' = dv (89 + 5 nonzeros). */
#define LQP_A_PATTERN                                                                             \
  {                                                                                               \
    {0, 0}, {0, 3}, {1, 1}, {1, 4}, {2, 2}, {2, 5}, {3, 3}, {3, 6}, {3, 7}, {3, 8}, {3, 9},       \
        {3, 13}, {3, 14}, {3, 15}, {3, 16}, {4, 4}, {4, 6}, {4, 7}, {4, 8}, {4, 9}, {4, 13},      \
        {4, 14}, {4, 15}, {4, 16}, {5, 5}, {5, 6}, {5, 7}, {5, 8}, {5, 9}, {5, 13}, {5, 14},      \
        {5, 15}, {5, 16}, {6, 6}, {6, 7}, {6, 8}, {6, 9}, {6, 10}, {6, 11}, {6, 12}, {7, 6},      \
        {7, 7}, {7, 8}, {7, 9}, {7, 10}, {7, 11}, {7, 12}, {8, 6}, {8, 7}, {8, 8}, {8, 9},        \
        {8, 10}, {8, 11}, {8, 12}, {9, 6}, {9, 7}, {9, 8}, {9, 9}, {9, 10}, {9, 11}, {9, 12},     \
        {10, 10}, {10, 11}, {10, 12}, {10, 13}, {10, 14}, {10, 15}, {10, 16}, {11, 10}, {11, 11}, \
        {11, 12}, {11, 13}, {11, 14}, {11, 15}, {11, 16}, {12, 10}, {12, 11}, {12, 12}, {12, 13}, \
        {12, 14}, {12, 15}, {12, 16}, {13, 13}, {14, 14}, {15, 15}, {16, 16}, {17, 17}, {17, 18}, \
    {                                                                                             \
      18, 18                                                                                      \
    }                                                                                             \
  }
#define LQP_B_PATTERN                     \
  {                                       \
    {13, 0}, {14, 1}, {15, 2}, {16, 3}, { \
      18, 4                               \
    }                                     \
  }

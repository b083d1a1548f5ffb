/* C-only use of generated loong code: integrates the default airframe's model with explicit
 * Euler steps (dt = 1 ms) from hover with the thrust of rotors 1 and 3 raised, and prints the
 * state after 0.5 s. It shows the calling convention: inputs and outputs as arrays of pointers,
 * sparse outputs in CSC order (the Jacobian's pattern from *_sparsity_out). */
#include <math.h>
#include <stdio.h>

#include "loong_default_model.h"

int main(void) {
  double x[LOONG_DEFAULT_F_IN0_SIZE] = {0}, u[LOONG_DEFAULT_F_IN1_SIZE] = {0};
  double xdot[LOONG_DEFAULT_F_OUT0_NNZ], A[LOONG_DEFAULT_F_JAC_OUT1_NNZ], B[LOONG_DEFAULT_F_JAC_OUT2_NNZ];
  const double* in[2];
  double* out[3];
  const double hover = 1.55 * 9.81 / 4.0, dt = 1e-3;
  const int* sp = loong_default_f_jac_sparsity_out(1);
  int i, k;
  x[3] = 1.0; /* unit quaternion */
  for (i = 0; i < 4; ++i) x[13 + i] = hover;
  x[13] += 0.05; /* rotors 1 and 3 spin clockwise: a small positive yaw torque */
  x[15] += 0.05;
  in[0] = x;
  in[1] = u;
  out[0] = xdot;
  for (k = 0; k < 500; ++k) {
    loong_default_f(in, out, 0);
    for (i = 0; i < LOONG_DEFAULT_F_IN0_SIZE; ++i) x[i] += dt * xdot[i];
  }
  out[1] = A;
  out[2] = B;
  loong_default_f_jac(in, out, 0);
  printf("after 0.5 s: z = %.4f m, vz = %.4f m/s, yaw rate = %.4f rad/s\n", x[2], x[9], x[12]);
  printf("df/dx: %dx%d with %d nonzeros; |q| = %.12f\n", sp[0], sp[1], sp[2 + sp[1]],
         sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]));
  return 0;
}

/* Prints the racer's vertical acceleration at hover thrust: 0 when the generated model is right. */
#include <math.h>
#include <stdio.h>

#include "racer_5inch_model.h"

int main(void) {
  double x[RACER_5INCH_F_IN0_SIZE] = {0}, u[RACER_5INCH_F_IN1_SIZE] = {0}, xdot[RACER_5INCH_F_OUT0_NNZ];
  const double* in[2];
  double* out[1];
  int i;
  x[3] = 1.0;
  for (i = 0; i < 4; ++i) x[13 + i] = 0.75 * 9.81 / 4.0;
  in[0] = x;
  in[1] = u;
  out[0] = xdot;
  racer_5inch_f(in, out, 0);
  printf("hover vertical acceleration %.3e\n", fabs(xdot[9]));
  return fabs(xdot[9]) < 1e-12 ? 0 : 1;
}

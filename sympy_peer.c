#include <math.h>
void sympy_peer_eval(const double *x, double *out) {
  const double x0 = tan(x[3]);
  const double x1 = cos(x[2]);
  const double x2 = 1.0/pow(x1, 3);
  const double x3 = tan(x[2]);
  const double x4 = sin(x[2]);
  const double x5 = pow(x0, 2);
  out[0] = x[0];
  out[1] = x0*x2;
  out[2] = x3;
  out[3] = x[1];
  out[4] = x1;
  out[5] = 0;
  out[6] = 3.0*x4*x5/pow(x1, 4);
  out[7] = x2*(x5 + 1);
  out[8] = 1.0*x0*(pow(x3, 2) + 1);
  out[9] = 0;
  out[10] = x4;
  out[11] = 0;
}

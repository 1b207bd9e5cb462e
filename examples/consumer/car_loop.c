/* The same closed loop as car_loop.cpp, in C99 through the C ABI (c_api.h):
 * the controller's state is a plain struct on the stack, every call returns a
 * status. Prints the final state and exits 0 when it ends within the success
 * radius of the origin (the car's target). */
#include <math.h>
#include <stdio.h>

#include "four_wheel_car/c_api.h"

#define NX NHGEN_FOUR_WHEEL_CAR_NX
#define NU NHGEN_FOUR_WHEEL_CAR_NU

static void rk4(double t, double h, double* x, const double* u) {
  double k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
  const double h6 = h / 6.0;
  int i;
  nhgen_four_wheel_car_plant_rhs(t, x, u, k1);
  for (i = 0; i < NX; ++i) y[i] = x[i] + 0.5 * h * k1[i];
  nhgen_four_wheel_car_plant_rhs(t + 0.5 * h, y, u, k2);
  for (i = 0; i < NX; ++i) y[i] = x[i] + 0.5 * h * k2[i];
  nhgen_four_wheel_car_plant_rhs(t + 0.5 * h, y, u, k3);
  for (i = 0; i < NX; ++i) y[i] = x[i] + h * k3[i];
  nhgen_four_wheel_car_plant_rhs(t + h, y, u, k4);
  for (i = 0; i < NX; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

int main(void) {
  double x[NX] = {1.0, -2.0, 0.5235987755982989, -0.7853981633974483}; /* the spec's start */
  double u[NU];
  double norm = 0.0;
  const double h = NHGEN_FOUR_WHEEL_CAR_DT, t_final = NHGEN_FOUR_WHEEL_CAR_T_FINAL;
  const long steps = lround(t_final / h);
  long k;
  int i, status;
  nhgen_four_wheel_car_controller ctl; /* no heap: the caller owns the state */

  status = nhgen_four_wheel_car_controller_reset(&ctl, 0.0, x);
  if (status < 0) {
    printf("reset failed: %d\n", status);
    return 1;
  }
  for (k = 0; k < steps; ++k) {
    const double t = (double)k * h;
    status = nhgen_four_wheel_car_controller_step(&ctl, t, x, u);
    if (status < 0) {
      printf("step failed at t = %g: %d\n", t, status);
      return 1;
    }
    rk4(t, h, x, u);
  }
  for (i = 0; i < NX; ++i) norm += x[i] * x[i];
  norm = sqrt(norm);
  printf("x(%g) =", t_final);
  for (i = 0; i < NX; ++i) printf(" %.17g", x[i]);
  printf("\n|x| = %.3g, mode %s, %u bytes of controller state\n", norm,
         nhgen_four_wheel_car_mode_name(nhgen_four_wheel_car_controller_mode(&ctl)),
         (unsigned)sizeof ctl);
  return norm <= NHGEN_FOUR_WHEEL_CAR_SUCCESS_RADIUS ? 0 : 1;
}

/* Package.CApiOfEveryExampleCompiles, the statuses of the C ABI on the car
 * (generated/four_wheel_car): each case is derived from the car's spec, domain
 * |theta| < pi/2, |phi| < pi/2, singular set cos(theta) cos(phi) = 0.
 * Exits non-zero naming the first case that fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "c_api.h"

static int failures = 0;
static void expect(int got, int want, const char* what) {
  if (got != want) {
    printf("FAIL: %s: status %d, expected %d\n", what, got, want);
    ++failures;
  }
}

int main(void) {
  nhgen_four_wheel_car_controller c, copy;
  double x[4] = {1.0, -2.0, 0.5235987755982989, -0.7853981633974483};
  double u[2] = {7.0, 7.0}, u2[2];
  int k;

  expect(nhgen_four_wheel_car_controller_reset(NULL, 0.0, x), NHGEN_NULL_ARGUMENT, "reset(NULL)");
  expect(nhgen_four_wheel_car_controller_reset(&c, 0.0, x), NHGEN_OK, "reset at the spec's start");
  expect(nhgen_four_wheel_car_controller_step(&c, 0.0, NULL, u), NHGEN_NULL_ARGUMENT, "step(x = NULL)");
  expect(nhgen_four_wheel_car_controller_step(&c, 0.0, x, u), NHGEN_OK, "step at the start");
  if (nhgen_four_wheel_car_controller_mode(&c) < 0 || nhgen_four_wheel_car_controller_mode(NULL) != -1) {
    printf("FAIL: mode\n");
    ++failures;
  }
  if (nhgen_four_wheel_car_controller_size() > sizeof c) {
    printf("FAIL: the struct is smaller than the controller\n");
    ++failures;
  }
  /* a copy is a snapshot: both continue identically */
  memcpy(&copy, &c, sizeof c);
  for (k = 1; k < 50; ++k) {
    nhgen_four_wheel_car_controller_step(&c, k * 0.001, x, u);
    nhgen_four_wheel_car_controller_step(&copy, k * 0.001, x, u2);
    if (u[0] != u2[0] || u[1] != u2[1]) {
      printf("FAIL: a copied controller gives another input at step %d\n", k);
      ++failures;
      break;
    }
  }
  /* theta = 1.5 is inside the domain; cos(1.5) = 0.0707 is above the 1e-3 threshold */
  x[2] = 1.5;
  expect(nhgen_four_wheel_car_controller_step(&c, 0.05, x, u), NHGEN_OK, "theta = 1.5");
  /* theta = pi/2 - 5e-4: inside the open domain, cos(theta) = 5e-4 < 1e-3 */
  x[2] = 1.5707963267948966 - 5e-4;
  expect(nhgen_four_wheel_car_controller_step(&c, 0.051, x, u), NHGEN_NEAR_SINGULAR, "cos(theta) = 5e-4");
  /* theta = 2 is outside the domain box */
  x[2] = 2.0;
  expect(nhgen_four_wheel_car_controller_step(&c, 0.052, x, u), NHGEN_OUTSIDE_DOMAIN, "theta = 2");
  /* a NaN in the state: nothing is run, u is zeroed */
  x[2] = NAN;
  u[0] = u[1] = 7.0;
  expect(nhgen_four_wheel_car_controller_step(&c, 0.053, x, u), NHGEN_NONFINITE_STATE, "theta = NaN");
  if (u[0] != 0.0 || u[1] != 0.0) {
    printf("FAIL: u not zeroed after a NaN state\n");
    ++failures;
  }
  expect(nhgen_four_wheel_car_controller_reset(&c, 0.0, x), NHGEN_NONFINITE_STATE, "reset with a NaN");
  if (strcmp(nhgen_four_wheel_car_state_name(2), "theta") != 0 || nhgen_four_wheel_car_state_name(4) != NULL ||
      nhgen_four_wheel_car_state_name(-1) != NULL || strcmp(nhgen_four_wheel_car_input_name(1), "u2") != 0 ||
      strcmp(nhgen_four_wheel_car_mode_name(0), "open-loop") != 0) {
    printf("FAIL: names\n");
    ++failures;
  }
  if (failures == 0) printf("the C ABI's statuses, copies and names are as expected\n");
  return failures == 0 ? 0 : 1;
}

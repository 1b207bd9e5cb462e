// A closed loop of the user's own around the generated car controller: the
// controller samples the plant every meta::dt and holds u in between; the plant
// is integrated here with classical RK4 over each period. Prints the final
// state and exits 0 when it ends within the spec's success radius of the goal.
#include <array>
#include <cmath>
#include <cstdio>

#include "four_wheel_car/model.hpp"

namespace car = nhgen_gen::four_wheel_car;

int main() {
  using meta = car::meta;
  constexpr int nx = meta::nx, nu = meta::nu;
  std::array<double, nx> x{1.0, -2.0, 0.5235987755982989, -0.7853981633974483};  // the spec's start
  std::array<double, nu> u{};
  car::controller ctl;
  ctl.reset(0.0, x.data());
  const long steps = std::lround(meta::t_final / meta::dt);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * meta::dt, h = meta::dt;
    ctl.step(t, x.data(), u.data());
    std::array<double, nx> k1, k2, k3, k4, y;
    car::plant::rhs(t, x.data(), u.data(), k1.data());
    for (int i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    car::plant::rhs(t + 0.5 * h, y.data(), u.data(), k2.data());
    for (int i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    car::plant::rhs(t + 0.5 * h, y.data(), u.data(), k3.data());
    for (int i = 0; i < nx; ++i) y[i] = x[i] + h * k3[i];
    car::plant::rhs(t + h, y.data(), u.data(), k4.data());
    const double h6 = h / 6.0;
    for (int i = 0; i < nx; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    if (!car::plant::in_domain(x.data())) {
      std::printf("left the domain at t = %g\n", t + h);
      return 1;
    }
  }
  double norm = 0;
  for (int i = 0; i < nx; ++i) norm += (x[i] - meta::target[i]) * (x[i] - meta::target[i]);
  norm = std::sqrt(norm);
  std::printf("x(%g) =", meta::t_final);
  for (double v : x) std::printf(" %.17g", v);
  std::printf("\n|x - target| = %.3g (success radius %g), mode %s\n", norm, meta::success_radius,
              meta::mode_names[static_cast<std::size_t>(ctl.mode())]);
  return norm <= meta::success_radius ? 0 : 1;
}

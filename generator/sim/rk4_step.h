// One classical RK4 step with the input held, in the arithmetic of
// runtime/nhgen/rk4.hpp (x += h/6 (k1 + 2 (k2 + k3) + k4)), so that the
// in-process loops round as the generated simulator does. f(t, x, dx).
#pragma once
#include <cstddef>
#include <vector>

namespace nhgen {

struct Rk4Scratch {
  std::vector<double> k1, k2, k3, k4, xs;
  explicit Rk4Scratch(size_t n) : k1(n), k2(n), k3(n), k4(n), xs(n) {}
};

template <class Rhs>
void rk4_step(const Rhs& f, double t0, double h, std::vector<double>& x, Rk4Scratch& s) {
  const size_t n = x.size();
  const double h2 = 0.5 * h;
  f(t0, x.data(), s.k1.data());
  for (size_t i = 0; i < n; ++i) s.xs[i] = x[i] + h2 * s.k1[i];
  f(t0 + h2, s.xs.data(), s.k2.data());
  for (size_t i = 0; i < n; ++i) s.xs[i] = x[i] + h2 * s.k2[i];
  f(t0 + h2, s.xs.data(), s.k3.data());
  for (size_t i = 0; i < n; ++i) s.xs[i] = x[i] + h * s.k3[i];
  f(t0 + h, s.xs.data(), s.k4.data());
  const double h6 = h / 6.0;
  for (size_t i = 0; i < n; ++i) x[i] += h6 * (s.k1[i] + 2.0 * (s.k2[i] + s.k3[i]) + s.k4[i]);
}

}  // namespace nhgen

// A hand-written model in the shape nhgen generates (see runtime/nhgen/model.hpp):
// the 3-state chained form under Astolfi's sigma-process law.
//
//   plant   x1' = u1,  x2' = u2,  x3' = x2 u1      (already chained: z = x)
//   law     u1 = -k x1,  k = 1;   xi = (x2, x3 / x1)  (the sigma-process)
//           xi2' = u2,  xi3' = (x2 u1 x1 - x3 u1) / x1^2 = -k xi2 + k xi3
//           so xi' = A xi + B u2,  A = [[0, 0], [-k, k]],  B = (1, 0)^T.
//           u2 = -K xi:  A - B K = [[-K1, -K2], [-k, k]],
//           det(sI - A + BK) = s^2 + (K1 - k) s - k (K1 + K2).
//           Poles -2, -2.5: s^2 + 4.5 s + 5, so K1 = 5.5, K2 = -10.5:
//           u2 = -5.5 x2 + 10.5 x3 / x1.
// From (1, 1, 1): u(0) = (-1, 5), and x1 = (1 - dt)^k exactly under RK4 with u held.
// Singular set x1 = 0 (where xi3 is undefined): singular_margin = |x1|.
#pragma once
#include <array>
#include <cmath>
#include <limits>

namespace nhgen_gen::sigma3 {

struct model {
  struct meta {
    static constexpr int nx = 3, nu = 2, nz = 3, nmon = 2, nmodes = 1;
    static constexpr const char* system = "sigma3";
    static constexpr const char* method = "sigma_process";
    static constexpr std::array<const char*, nx> state_names{"x1", "x2", "x3"};
    static constexpr std::array<const char*, nu> input_names{"u1", "u2"};
    static constexpr std::array<const char*, nz> chained_names{"z1", "z2", "z3"};
    static constexpr std::array<const char*, nmon> monitor_names{"xi2", "xi3"};
    static constexpr std::array<const char*, nmodes> mode_names{"sigma"};
    static constexpr double dt = 1e-3, t_final = 10.0, success_radius = 1e-3;
    static constexpr double singular_threshold = 1e-6;
  };

  struct plant {
    static void rhs(double, const double* x, const double* u, double* dx) {
      dx[0] = u[0];
      dx[1] = u[1];
      dx[2] = x[1] * u[0];
    }
    static bool in_domain(const double* x) {
      return std::abs(x[0]) < 10.0 && std::abs(x[1]) < 10.0 && std::abs(x[2]) < 10.0;
    }
    static double singular_margin(const double* x) { return std::abs(x[0]); }
  };

  struct transform {
    static void to_chained(const double* x, double* z) {
      z[0] = x[0];
      z[1] = x[1];
      z[2] = x[2];
    }
  };

  class controller {
   public:
    void reset(double, const double*) { mon_ = {0.0, 0.0}; }
    void step(double, const double* x, double* u) {
      const double xi3 = x[2] / x[0];
      u[0] = -k * x[0];
      u[1] = -K1 * x[1] - K2 * xi3;
      mon_ = {x[1], xi3};
    }
    int mode() const { return 0; }
    const double* monitors() const { return mon_.data(); }

   private:
    static constexpr double k = 1.0, K1 = 5.5, K2 = -10.5;
    std::array<double, 2> mon_{};
  };
};

}  // namespace nhgen_gen::sigma3

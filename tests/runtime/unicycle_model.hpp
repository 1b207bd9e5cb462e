// A hand-written model in the shape nhgen generates: the unicycle in its own
// coordinates, stabilised through its chained form by the sigma-process law of
// sigma3_model.hpp.
//
//   plant      x' = v cos(th),  y' = v sin(th),  th' = omega      (u = (v, omega))
//   chained    z1 = th,  z2 = x cos(th) + y sin(th),  z3 = x sin(th) - y cos(th)
//              z1' = omega,  z2' = v - z3 omega,  z3' = omega (x cos + y sin) = z2 omega
//              so with w1 = omega, w2 = v - z3 omega: z1' = w1, z2' = w2, z3' = z2 w1
//   inverse    omega = w1,  v = w2 + z3 w1
//   law        w1 = -z1,  w2 = -5.5 z2 + 10.5 z3 / z1   (poles -2, -2.5, see sigma3)
// (x, y) -> (z2, z3) is a rotation, so |(x, y, th)| = |z|: the state norm, and the
// settling time, are those of sigma3 from z(0). z(0) = (1, 1, 1) is
// th = 1, x = cos 1 + sin 1, y = sin 1 - cos 1.
// Singular set th = 0 (z3 / z1); threshold 1e-4 so a run from z1 = 1 comes near it
// once z1 = (1 - dt)^k < 1e-4, at k = 9206 (t = 9.206 s), for 0.794 s of the 10.
#pragma once
#include <array>
#include <cmath>

namespace nhgen_gen::unicycle {

struct model {
  struct meta {
    static constexpr int nx = 3, nu = 2, nz = 3, nmon = 2, nmodes = 1;
    static constexpr const char* system = "unicycle";
    static constexpr const char* method = "sigma_process";
    static constexpr std::array<const char*, nx> state_names{"x", "y", "theta"};
    static constexpr std::array<const char*, nu> input_names{"v", "omega"};
    static constexpr std::array<const char*, nz> chained_names{"z1", "z2", "z3"};
    static constexpr std::array<const char*, nmon> monitor_names{"xi2", "xi3"};
    static constexpr std::array<const char*, nmodes> mode_names{"sigma"};
    static constexpr double dt = 1e-3, t_final = 10.0, success_radius = 1e-3;
    static constexpr double singular_threshold = 1e-4;
  };

  struct plant {
    static void rhs(double, const double* x, const double* u, double* dx) {
      const double c = std::cos(x[2]), s = std::sin(x[2]);
      dx[0] = u[0] * c;
      dx[1] = u[0] * s;
      dx[2] = u[1];
    }
    static bool in_domain(const double* x) {
      return std::abs(x[0]) < 10.0 && std::abs(x[1]) < 10.0 && std::abs(x[2]) < 3.0;
    }
    static double singular_margin(const double* x) { return std::abs(x[2]); }
  };

  struct transform {
    static void to_chained(const double* x, double* z) {
      const double c = std::cos(x[2]), s = std::sin(x[2]);
      z[0] = x[2];
      z[1] = x[0] * c + x[1] * s;
      z[2] = x[0] * s - x[1] * c;
    }
  };

  class controller {
   public:
    void reset(double, const double*) { mon_ = {0.0, 0.0}; }
    void step(double, const double* x, double* u) {
      double z[3];
      transform::to_chained(x, z);
      const double xi3 = z[2] / z[0];
      const double w1 = -z[0];
      const double w2 = -5.5 * z[1] + 10.5 * xi3;
      u[0] = w2 + z[2] * w1;  // v
      u[1] = w1;              // omega
      mon_ = {z[1], xi3};
    }
    int mode() const { return 0; }
    const double* monitors() const { return mon_.data(); }

   private:
    std::array<double, 2> mon_{};
  };
};

}  // namespace nhgen_gen::unicycle

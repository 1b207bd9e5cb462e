// A hand-written model in the shape nhgen generates, for timing: the kinematic
// car (rear-axle reference point, wheelbase L = 1) stabilised through the
// Murray-Sastry chained form by the sigma-process law, 4 states.
//
//   plant    x' = v cos th,  y' = v sin th,  th' = v tan(phi) / L,  phi' = omega    (u = (v, omega))
//   chained  z1 = x,  z2 = tan(phi) / (L cos^3 th),  z3 = tan th,  z4 = y
//            z1' = w1, z2' = w2, z3' = z2 w1, z4' = z3 w1   with w1 = v cos th,
//            w2 = omega / (L cos^3 th cos^2 phi) + 3 tan(phi) sin th th' / (L cos^4 th)
//   inverse  v = w1 / cos th,  omega = (w2 - 3 tan(phi) sin th th' / (L cos^4 th)) L cos^3 th cos^2 phi
//   law      w1 = -k z1 (k = 1),  xi = (z2, z3 / z1, z4 / z1^2):
//            xi' = A xi + e1 w2,  A = [[0, 0, 0], [-k, k, 0], [0, -k, 2k]];
//            w2 = -K xi, det(sI - A + e1 K) = s^3 + (K1 - 3) s^2 + (2 - 3 K1 - K2) s + 2 K1 + 2 K2 + K3;
//            poles -2, -2.5, -3 (s^3 + 7.5 s^2 + 18.5 s + 15): K = (10.5, -48, 90).
// Singular set: z1 = 0 (the sigma-process) and cos th = 0 (the chained form);
// singular_margin = min(|z1|, |cos th|).
#pragma once
#include <array>
#include <cmath>

namespace nhgen_gen::car4 {

struct model {
  struct meta {
    static constexpr int nx = 4, nu = 2, nz = 4, nmon = 3, nmodes = 1;
    static constexpr const char* system = "car4";
    static constexpr const char* method = "sigma_process";
    static constexpr std::array<const char*, nx> state_names{"x", "y", "theta", "phi"};
    static constexpr std::array<const char*, nu> input_names{"v", "omega"};
    static constexpr std::array<const char*, nz> chained_names{"z1", "z2", "z3", "z4"};
    static constexpr std::array<const char*, nmon> monitor_names{"xi2", "xi3", "xi4"};
    static constexpr std::array<const char*, nmodes> mode_names{"sigma"};
    static constexpr double dt = 1e-3, t_final = 12.0, success_radius = 1e-2;
    static constexpr double singular_threshold = 1e-6;
  };

  struct plant {
    static void rhs(double, const double* x, const double* u, double* dx) {
      const double c = std::cos(x[2]), s = std::sin(x[2]);
      dx[0] = u[0] * c;
      dx[1] = u[0] * s;
      dx[2] = u[0] * std::tan(x[3]);
      dx[3] = u[1];
    }
    static bool in_domain(const double* x) {
      return std::abs(x[0]) < 20.0 && std::abs(x[1]) < 20.0 && std::abs(x[2]) < 1.5 && std::abs(x[3]) < 1.5;
    }
    static double singular_margin(const double* x) { return std::fmin(std::abs(x[0]), std::abs(std::cos(x[2]))); }
  };

  struct transform {
    static void to_chained(const double* x, double* z) {
      const double c = std::cos(x[2]);
      z[0] = x[0];
      z[1] = std::tan(x[3]) / (c * c * c);
      z[2] = std::tan(x[2]);
      z[3] = x[1];
    }
  };

  class controller {
   public:
    void reset(double, const double*) { mon_ = {0.0, 0.0, 0.0}; }
    void step(double, const double* x, double* u) {
      const double c = std::cos(x[2]), s = std::sin(x[2]), tp = std::tan(x[3]), cp = std::cos(x[3]);
      const double c3 = c * c * c;
      const double z1 = x[0], z2 = tp / c3, z3 = s / c, z4 = x[1];
      const double xi3 = z3 / z1, xi4 = z4 / (z1 * z1);
      const double w1 = -z1;
      const double w2 = -(10.5 * z2 - 48.0 * xi3 + 90.0 * xi4);
      const double v = w1 / c;
      const double thdot = v * tp;
      u[0] = v;
      u[1] = (w2 - 3.0 * tp * s * thdot / (c3 * c)) * c3 * cp * cp;
      mon_ = {z2, xi3, xi4};
    }
    int mode() const { return 0; }
    const double* monitors() const { return mon_.data(); }

   private:
    std::array<double, 3> mon_{};
  };
};

}  // namespace nhgen_gen::car4

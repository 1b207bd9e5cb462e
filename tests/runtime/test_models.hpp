// Small hand-written models, in the generated-code shape, whose runs are known
// in closed form: they pin down the runtime's checks and metrics.
#pragma once
#include <array>
#include <cmath>
#include <limits>

namespace nhgen_test {

inline constexpr double inf = std::numeric_limits<double>::infinity();

/// x' = -x (u unused), no chained coordinates, monitors or modes (zero-size arrays).
/// dt = 0.01, success radius 0.5: |x_k| > 0.5 for k <= 69 (e^-0.69 = 0.5016), so the
/// settling time is 0.70 s.
struct decay {
  struct meta {
    static constexpr int nx = 1, nu = 1, nz = 0, nmon = 0, nmodes = 0;
    static constexpr const char* system = "decay";
    static constexpr const char* method = "none";
    static constexpr std::array<const char*, nx> state_names{"x"};
    static constexpr std::array<const char*, nu> input_names{"u"};
    static constexpr std::array<const char*, nz> chained_names{};
    static constexpr std::array<const char*, nmon> monitor_names{};
    static constexpr std::array<const char*, nmodes> mode_names{};
    static constexpr double dt = 0.01, t_final = 2.0, success_radius = 0.5;
    static constexpr double singular_threshold = 0.0;
  };
  struct plant {
    static void rhs(double, const double* x, const double*, double* dx) { dx[0] = -x[0]; }
    static bool in_domain(const double*) { return true; }
    static double singular_margin(const double*) { return inf; }
  };
  struct transform {
    static void to_chained(const double*, double*) {}
  };
  class controller {
   public:
    void reset(double, const double*) {}
    void step(double, const double*, double* u) { u[0] = 0; }
    int mode() const { return 0; }
    const double* monitors() const { return nullptr; }
  };
};

/// x' = u1 with a prescribed input, by controller step count k (dt = 0.01, 300 steps):
///   u1 = 1 for k < 100, -1 for 100 <= k < 200, 0 after;  u2 = 0.5 throughout.
/// So x goes 0 -> 1 (t = 1) -> 0 (t = 2) and stays;  effort = 1.25 + 1.25 + 0.25 = 2.75,
/// total variation 2 + 1 = 3, max |u| = 1. Radius 0.505: outside for k = 51..149
/// (x = 0.51 at k = 51 and 149), settling time 1.50 s.
/// Monitor: the step count; mode: the phase 0, 1, 2.
struct prescribed {
  struct meta {
    static constexpr int nx = 1, nu = 2, nz = 1, nmon = 1, nmodes = 3;
    static constexpr const char* system = "prescribed";
    static constexpr const char* method = "open_loop";
    static constexpr std::array<const char*, nx> state_names{"x"};
    static constexpr std::array<const char*, nu> input_names{"u1", "u2"};
    static constexpr std::array<const char*, nz> chained_names{"z"};
    static constexpr std::array<const char*, nmon> monitor_names{"count"};
    static constexpr std::array<const char*, nmodes> mode_names{"up", "down", "rest"};
    static constexpr double dt = 0.01, t_final = 3.0, success_radius = 0.505;
    static constexpr double singular_threshold = 0.0;
  };
  struct plant {
    static void rhs(double, const double*, const double* u, double* dx) { dx[0] = u[0]; }
    static bool in_domain(const double* x) { return std::abs(x[0]) < 5; }
    static double singular_margin(const double*) { return inf; }
  };
  struct transform {
    static void to_chained(const double* x, double* z) { z[0] = x[0]; }
  };
  class controller {
   public:
    void reset(double, const double*) { k_ = 0; count_[0] = 0; }
    void step(double, const double*, double* u) {
      mode_ = k_ < 100 ? 0 : (k_ < 200 ? 1 : 2);
      u[0] = mode_ == 0 ? 1.0 : (mode_ == 1 ? -1.0 : 0.0);
      u[1] = 0.5;
      count_[0] = static_cast<double>(k_);
      ++k_;
    }
    int mode() const { return mode_; }
    const double* monitors() const { return count_.data(); }

   private:
    long k_ = 0;
    int mode_ = 0;
    std::array<double, 1> count_{};
  };
};

/// x1' = 1, x2' = 0 with dt = 1/8 (exact in binary: x1_k = k/8), domain |x1| < 1,
/// singular_margin = |x1 - 0.75| with threshold 0.2 (near for x1 = 0.625, 0.75, 0.875).
///   Variant 0: leaves the domain at t = 1 (x1 = 1), near the singular set from t = 0.625.
///   Variant 1: the controller returns NaN once x1 > 0.5 (t = 0.625).
///   Variant 2: the right-hand side is NaN for t >= 0.5, so x(0.5) is NaN.
template <int Variant>
struct ramp {
  struct meta {
    static constexpr int nx = 2, nu = 1, nz = 2, nmon = 0, nmodes = 1;
    static constexpr const char* system = "ramp";
    static constexpr const char* method = "none";
    static constexpr std::array<const char*, nx> state_names{"x1", "x2"};
    static constexpr std::array<const char*, nu> input_names{"u"};
    static constexpr std::array<const char*, nz> chained_names{"z1", "z2"};
    static constexpr std::array<const char*, nmon> monitor_names{};
    static constexpr std::array<const char*, nmodes> mode_names{"only"};
    static constexpr double dt = 0.125, t_final = 2.0, success_radius = 0.1;
    static constexpr double singular_threshold = 0.2;
  };
  struct plant {
    static void rhs(double t, const double*, const double*, double* dx) {
      dx[0] = (Variant == 2 && t >= 0.5) ? std::numeric_limits<double>::quiet_NaN() : 1.0;
      dx[1] = 0;
    }
    static bool in_domain(const double* x) { return std::abs(x[0]) < 1.0; }
    static double singular_margin(const double* x) { return std::abs(x[0] - 0.75); }
  };
  struct transform {
    static void to_chained(const double* x, double* z) { z[0] = x[0]; z[1] = x[1]; }
  };
  class controller {
   public:
    void reset(double, const double*) {}
    void step(double, const double* x, double* u) {
      u[0] = (Variant == 1 && x[0] > 0.5) ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    }
    int mode() const { return 0; }
    const double* monitors() const { return nullptr; }
  };
};

/// Plants for the integrators alone (Plant::rhs only).
/// Rotation x1' = -x2, x2' = x1: x(t) = (cos t, sin t) from (1, 0).
struct rotation_plant {
  static void rhs(double, const double* x, const double*, double* dx) {
    dx[0] = -x[1];
    dx[1] = x[0];
  }
};
/// x' = -x: x(t) = e^-t.
struct decay_plant {
  static void rhs(double, const double* x, const double*, double* dx) { dx[0] = -x[0]; }
};
/// A damped pendulum with a held torque: x1' = x2, x2' = -sin x1 - 0.1 x2 + u1 (smooth, nonlinear).
struct pendulum_plant {
  static void rhs(double, const double* x, const double* u, double* dx) {
    dx[0] = x[1];
    dx[1] = -std::sin(x[0]) - 0.1 * x[1] + u[0];
  }
};

/// x' = u with u = -10 x commanded and the actuator's range [-1, 2] (meta::input_lo/hi):
/// from x0 = 1 the law asks for -10 x < -1 while x > 0.1, so the plant gets u = -1 and x
/// falls linearly, x_k = 1 - 0.01 k, reaching 0.1 at k = 90 (0.9 s); then -10 x is inside
/// and x decays as e^-10t. So 90 periods clipped (-10 x_k < -1 for k < 90; k = 90 is at
/// the bound, -10 * 0.1 = -1), 91 at the bound, max |u| = 1, x(t) = 0.1 e^(-10 (t - 0.9)).
struct saturated {
  struct meta {
    static constexpr int nx = 1, nu = 1, nz = 0, nmon = 0, nmodes = 0;
    static constexpr const char* system = "saturated";
    static constexpr const char* method = "none";
    static constexpr std::array<const char*, nx> state_names{"x"};
    static constexpr std::array<const char*, nu> input_names{"u"};
    static constexpr std::array<const char*, nz> chained_names{};
    static constexpr std::array<const char*, nmon> monitor_names{};
    static constexpr std::array<const char*, nmodes> mode_names{};
    static constexpr double dt = 0.01, t_final = 2.0, success_radius = 1e-3;
    static constexpr double singular_threshold = 0.0;
    static constexpr std::array<double, nu> input_lo{-1.0}, input_hi{2.0};
  };
  struct plant {
    static void rhs(double, const double*, const double* u, double* dx) { dx[0] = u[0]; }
    static bool in_domain(const double*) { return true; }
    static double singular_margin(const double*) { return inf; }
  };
  struct transform {
    static void to_chained(const double*, double*) {}
  };
  class controller {
   public:
    void reset(double, const double*) {}
    void step(double, const double* x, double* u) { u[0] = -10.0 * x[0]; }
    int mode() const { return 0; }
    const double* monitors() const { return nullptr; }
  };
};

}  // namespace nhgen_test

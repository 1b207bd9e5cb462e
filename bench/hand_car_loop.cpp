// The ceiling for bench/bench_sim.sh (a): the four-wheel car's sigma-phase closed
// loop written by hand in C++, the way an engineer who knows the model would
// write it for speed. The same math as bench/peer_car_closed_loop.py's
// simulate() (its docstring has the formulas): the law's trigonometry computed
// once and reused by the first RK4 stage, tan(phi) shared by the stages 2 and 3
// (phi' = u2 is constant over the step), no supervisor, no checks, no statistics.
// Compiled -std=c++17 -O2 (nhgen run compiles the generated loop at -O1).
//
// usage: hand_car_loop X Y THETA PHI STEPS DT K K1 K2 K3 REPEAT
// prints: steps_per_s (the median of REPEAT timed runs) and the final state
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct State {
  double x, y, th, ph;
};

constexpr double L = 1.0;

State simulate(State s, long steps, double h, double k, double K1, double K2, double K3) {
  const double h2 = 0.5 * h, h6 = h / 6.0;
  double x = s.x, y = s.y, th = s.th, ph = s.ph;
  for (long n = 0; n < steps; ++n) {
    const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ph), sp = std::sin(ph);
    const double ct2 = ct * ct, ct3 = ct2 * ct;
    const double z1 = x, z2 = sp / (L * ct3 * cp), z3 = st / ct, z4 = y;
    const double v1 = -k * z1;
    const double v2 = -(K1 * z2 + K2 * z3 / z1 + K3 * z4 / (z1 * z1));
    const double u1 = v1 / ct;
    const double u2 = -(3.0 / L) * st * sp * sp / ct2 * v1 + L * ct3 * cp * cp * v2;
    const double a = u1 / L;
    const double k1x = ct * u1, k1y = st * u1, k1t = sp / cp * a;
    double t_ = th + h2 * k1t;
    const double tp = std::tan(ph + h2 * u2);  // stages 2 and 3 have the same phi
    const double k2x = std::cos(t_) * u1, k2y = std::sin(t_) * u1, k2t = tp * a;
    t_ = th + h2 * k2t;
    const double k3x = std::cos(t_) * u1, k3y = std::sin(t_) * u1, k3t = tp * a;
    t_ = th + h * k3t;
    const double k4x = std::cos(t_) * u1, k4y = std::sin(t_) * u1, k4t = std::tan(ph + h * u2) * a;
    x += h6 * (k1x + 2.0 * (k2x + k3x) + k4x);
    y += h6 * (k1y + 2.0 * (k2y + k3y) + k4y);
    th += h6 * (k1t + 2.0 * (k2t + k3t) + k4t);
    ph += h * u2;  // exact: phi' = u2 is constant over the step
  }
  return {x, y, th, ph};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 12) {
    std::fprintf(stderr, "usage: %s X Y THETA PHI STEPS DT K K1 K2 K3 REPEAT\n", argv[0]);
    return 2;
  }
  const State s0{std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])};
  const long steps = std::atol(argv[5]);
  const double h = std::atof(argv[6]), k = std::atof(argv[7]);
  const double K1 = std::atof(argv[8]), K2 = std::atof(argv[9]), K3 = std::atof(argv[10]);
  const int repeat = std::max(1, std::atoi(argv[11]));
  std::vector<double> rates;
  State end{};
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    end = simulate(s0, steps, h, k, K1, K2, K3);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(static_cast<double>(steps) / sec);
  }
  std::sort(rates.begin(), rates.end());
  std::printf("steps_per_s %.6g\nfinal %.17g %.17g %.17g %.17g\n", rates[rates.size() / 2], end.x, end.y, end.th,
              end.ph);
  return 0;
}

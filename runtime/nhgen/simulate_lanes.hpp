// nhgen runtime: W closed-loop runs side by side, their laws and plants computed in SIMD lanes.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// A sweep's samples are independent runs of the same model. lane_kernels<Model>()
// runs up to W of them at once:
//   - each run's checks, supervisor and metrics are its own ClosedLoop
//     (simulate.hpp, the scalar loop's code);
//   - the law's pass of each step is computed in lanes for the runs in the same
//     mode (controller::pass_lanes, the mode's one pass on nhgen::lanes::Lanes<W>)
//     and handed to each controller, which checks its guards and switches as
//     step() does (step_with_pass);
//   - the reset's planned pre-phase (a LatchPlan) is predicted for the W runs
//     side by side (plan_lanes, predict_lanes: predict()'s steps);
//   - the W plants take one RK4 step together (plant::rhs_lanes).
// What runs per lane in plain code: the guards' consequences (latches, a
// planned switch's predictions after the reset), a second pass after a switch,
// the checks and the metrics. The kernels are chosen at run time: AVX-512F
// (W = 8) and AVX2 (W = 4) where the CPU has them; none elsewhere (the sweep
// stays scalar). A lane's run is the scalar run's but for the ulps of SLEEF's
// sin, cos, tan, ... against glibc's (nhgen/lanes.hpp).
//
// Included by a generated main.cpp built with -DNHGEN_LANES (a sweep's
// simulator), which then links libsleef.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "nhgen/lanes.hpp"
#include "nhgen/simulate.hpp"
#include "nhgen/simulator.hpp"

namespace nhgen {

/// Plant::rhs_lanes and Plant::ndraws: what a plant stepped in lanes provides
/// (generated plants do; draws are its per-sample parameters, ndraws of them).
template <class P, class = void>
struct has_rhs_lanes : std::false_type {};
#if NHGEN_HAS_LANES
template <class P>
struct has_rhs_lanes<P, std::void_t<decltype(P::ndraws),
                                    decltype(P::rhs_lanes(std::declval<const lanes::Lanes<4>&>(),
                                                          std::declval<const lanes::Lanes<4>*>(),
                                                          std::declval<const lanes::Lanes<4>*>(),
                                                          std::declval<const lanes::Lanes<4>*>(),
                                                          std::declval<lanes::Lanes<4>*>()))>>
    : std::true_type {};
#endif

/// Controller::pass_lanes and npass: a controller whose first pass of a step
/// can be computed in lanes (generated controllers do), then handed to step_with_pass.
template <class C, class = void>
struct has_pass_lanes : std::false_type {};
#if NHGEN_HAS_LANES
template <class C>
struct has_pass_lanes<C, std::void_t<decltype(C::npass),
                                     decltype(C::pass_lanes(0, std::declval<const lanes::Lanes<4>&>(),
                                                            std::declval<const lanes::Lanes<4>*>(),
                                                            std::declval<const lanes::Lanes<4>*>(),
                                                            std::declval<const lanes::Lanes<4>*>(),
                                                            std::declval<lanes::Lanes<4>*>()))>>
    : std::bool_constant<has_step_with_pass<C>::value> {};
#endif

#if NHGEN_HAS_LANES
namespace detail {

/// The first passes at time t of the controllers ctl[l] at states x[l], for
/// the lanes l in `live` (a bit mask), in lanes: grouped by mode, one
/// pass_lanes per mode present (a lane outside the group computes a group
/// member's pass, discarded). pass[l]: lane l's outputs.
template <class C, int W, std::size_t NX, std::size_t NP>
NHGEN_LANES_INLINE void controller_passes(const std::array<const C*, W>& ctl, const std::array<const double*, W>& x,
                                          unsigned live, double t, std::array<std::array<double, NP>, W>& pass) {
  using V = lanes::Lanes<W>;
  constexpr std::size_t ni = static_cast<std::size_t>(C::ni) + 1, nl = static_cast<std::size_t>(C::nl) + 1;
  unsigned todo = live;
  while (todo) {
    const int lead = __builtin_ctz(todo);
    const int mode = ctl[lead]->mode();
    unsigned group = 0;
    for (int l = lead; l < W; ++l)
      if ((todo >> l & 1u) && ctl[l]->mode() == mode) group |= 1u << l;
    todo &= ~group;
    std::array<V, NX> xv;
    std::array<V, ni> in;
    std::array<V, nl> la;
    std::array<V, NP> o;
    for (int l = 0; l < W; ++l) {
      const int src = (group >> l & 1u) ? l : lead;
      for (std::size_t i = 0; i < NX; ++i) xv[i].set(l, x[src][i]);
      for (std::size_t i = 0; i < ni; ++i) in[i].set(l, ctl[src]->internal()[i]);
      for (std::size_t i = 0; i < nl; ++i) la[i].set(l, ctl[src]->latched()[i]);
    }
    C::pass_lanes(mode, V(t), xv.data(), in.data(), la.data(), o.data());
    for (int l = lead; l < W; ++l)
      if (group >> l & 1u)
        for (std::size_t j = 0; j < NP; ++j) pass[l][j] = o[j][l];
  }
}

// The runs' own code is plain SSE: with the upper halves of the vector
// registers dirty from the lanes, every SSE instruction would wait on them
// (2-5x slower). GCC does not clear them before the calls of a function whose
// instruction set comes from a target attribute: this does, before plain code.
#define NHGEN_LANES_PLAIN_CODE_NEXT()                                                                              \
  __asm__ __volatile__("vzeroupper" ::: "xmm0", "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8", \
                       "xmm9", "xmm10", "xmm11", "xmm12", "xmm13", "xmm14", "xmm15", "memory")

/// Controller::predictor and the rest of plan()'s parts (generated controllers
/// with a LatchPlan): their reset's predictions can run in lanes.
template <class C, class = void>
struct has_lane_plan : std::false_type {};
template <class C>
struct has_lane_plan<C, std::void_t<decltype(C::settled_mode), decltype(std::declval<const C&>().prediction_over()),
                                    decltype(std::declval<const C&>().predictor(
                                        std::declval<const std::array<double, C::nl + 1>&>(), 0))>>
    : std::bool_constant<has_pass_lanes<C>::value && has_deferred_plan<C>::value> {};

/// Plant::singular_factors_lanes and nsingular: singular_margin's factors on lanes.
template <class P, class = void>
struct has_singular_factors_lanes : std::false_type {};
template <class P>
struct has_singular_factors_lanes<P, std::void_t<decltype(P::nsingular),
                                                 decltype(P::singular_factors_lanes(
                                                     std::declval<const lanes::Lanes<4>*>(),
                                                     std::declval<lanes::Lanes<4>*>()))>> : std::true_type {};

/// rk4_step (rk4.hpp) on W lanes, the same operations in the same order, of
/// x' = rhs(t, x, u, dx) (the plant's rhs_lanes with its draws, or a
/// controller's nominal model_rhs_lanes).
template <class V, std::size_t N, std::size_t M, class Rhs>
NHGEN_LANES_INLINE void rk4_lanes(const Rhs& rhs, double t, double h, std::array<V, N>& x, const std::array<V, M>& u) {
  std::array<V, N> k1, k2, k3, k4, xs;
  const double h2 = 0.5 * h;
  rhs(V(t), x.data(), u.data(), k1.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k1[i];
  rhs(V(t + h2), xs.data(), u.data(), k2.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k2[i];
  rhs(V(t + h2), xs.data(), u.data(), k3.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h * k3[i];
  rhs(V(t + h), xs.data(), u.data(), k4.data());
  const double h6 = h / 6.0;
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/// The lane whose values lane l computes with: itself while it is in `live`
/// (a bit mask), else the first live one, so that no lane computes on garbage.
NHGEN_LANES_INLINE int source_lane(unsigned live, int l) { return (live >> l & 1u) ? l : __builtin_ctz(live); }

/// controller::predict for the lanes in `live`, side by side: lane l predicts
/// `tried[l]` from mode `target[l]`, x0[l], at t; lasted[l] gets what predict
/// returns. Step for step predict's: the checks, the controller's step (its
/// first pass in lanes), the input, then RK4 of the nominal model in lanes.
template <class Model, int W>
NHGEN_LANES_INLINE void predict_lanes(const std::array<const typename Model::controller*, W>& from, unsigned live,
                                      double t, const std::array<std::array<double, model_traits<Model>::nx>, W>& x0,
                                      const std::array<std::array<double, Model::controller::nl + 1>, W>& tried,
                                      std::array<double, W>& lasted) {
  using T = model_traits<Model>;
  using C = typename T::controller;
  using P = typename T::plant;
  using V = lanes::Lanes<W>;
  constexpr std::size_t nx = T::nx, nu = T::nu, np = static_cast<std::size_t>(C::npass);
  constexpr std::size_t nf = [] {
    if constexpr (has_singular_factors_lanes<P>::value) return static_cast<std::size_t>(P::nsingular);
    else return std::size_t{1};
  }();
  std::array<std::optional<C>, W> c;
  std::array<std::array<double, nx>, W> xp = x0;
  std::array<std::array<double, nu>, W> up{};
  for (int l = 0; l < W; ++l)
    if (live >> l & 1u) c[l].emplace(from[l]->predictor(tried[l], from[l]->mode()));
  std::array<const C*, W> cp{};
  std::array<const double*, W> xq{};
  std::array<std::array<double, np>, W> pass;
  const long long steps = std::llround(C::prediction_horizon / C::period);
  const auto model = [](const V& t, const V* x, const V* u, V* dx) __attribute__((always_inline)) {
    C::model_rhs_lanes(t, x, u, dx);
  };
  for (long long k = 0; live; ++k) {
    // plant::singular_margin of each lane: its factors in lanes, then its min |f|
    std::array<std::array<double, nf>, W> factors;
    if constexpr (has_singular_factors_lanes<P>::value) {
      std::array<V, nx> xv;
      std::array<V, nf> f;
      for (int l = 0; l < W; ++l)
        for (std::size_t i = 0; i < nx; ++i) xv[i].set(l, xp[source_lane(live, l)][i]);
      P::singular_factors_lanes(xv.data(), f.data());
      for (int l = 0; l < W; ++l)
        for (std::size_t j = 0; j < nf; ++j) factors[l][j] = f[j][l];
    }
    NHGEN_LANES_PLAIN_CODE_NEXT();
    for (int l = 0; l < W; ++l) {
      if (!(live >> l & 1u)) continue;
      bool finite = true;
      for (double v : xp[l]) finite = finite && std::isfinite(v);
      double margin = std::numeric_limits<double>::infinity();
      if constexpr (has_singular_factors_lanes<P>::value) {
        for (double fk : factors[l]) margin = nhgen::min_abs(margin, fk);
      } else {
        margin = P::singular_margin(xp[l].data());
      }
      if (!finite || !P::in_domain(xp[l].data()) || margin < T::meta::singular_threshold) {
        lasted[l] = static_cast<double>(k) * C::period;
        live &= ~(1u << l);
      } else if (k == steps) {
        lasted[l] = C::prediction_horizon;
        live &= ~(1u << l);
      }
    }
    if (!live) break;
    const double tk = t + static_cast<double>(k) * C::period;
    for (int l = 0; l < W; ++l) {
      const int src = source_lane(live, l);
      cp[l] = &*c[src];
      xq[l] = xp[src].data();
    }
    controller_passes<C, W, nx, np>(cp, xq, live, tk, pass);
    NHGEN_LANES_PLAIN_CODE_NEXT();
    for (int l = 0; l < W; ++l) {
      if (!(live >> l & 1u)) continue;
      c[l]->step_with_pass(tk, xp[l].data(), up[l].data(), pass[l].data());
      if (c[l]->prediction_over()) {
        lasted[l] = C::prediction_horizon;
        live &= ~(1u << l);
      } else {
        C::prediction_input(up[l].data());
      }
    }
    if (!live) break;
    // RK4 of the nominal model, as predict writes it (h / 6.0 * (...) is h6 * (...))
    std::array<V, nx> xv;
    std::array<V, nu> uv;
    for (int l = 0; l < W; ++l) {
      const int src = source_lane(live, l);
      for (std::size_t i = 0; i < nx; ++i) xv[i].set(l, xp[src][i]);
      for (std::size_t i = 0; i < nu; ++i) uv[i].set(l, up[src][i]);
    }
    rk4_lanes(model, tk, C::period, xv, uv);
    for (int l = 0; l < W; ++l)
      if (live >> l & 1u)
        for (std::size_t i = 0; i < nx; ++i) xp[l][i] = xv[i][l];
  }
}

/// The reset's plan of the runs in lanes l < count (their controllers reset
/// without it): plan()'s loop, candidate by candidate, each round's
/// predictions side by side; then each controller's latched values are set.
template <class Model, int W>
NHGEN_LANES_INLINE void plan_lanes(std::array<std::optional<ClosedLoop<Model>>, W>& runs, int count) {
  using C = typename model_traits<Model>::controller;
  using Latched = std::array<double, C::nl + 1>;
  std::array<Latched, W> base, chosen, tried;
  std::array<double, W> best, lasted{};
  std::array<const C*, W> from{};
  std::array<std::array<double, model_traits<Model>::nx>, W> x0{};
  unsigned undecided = 0;
  for (int l = 0; l < count; ++l) {
    const C& c = runs[l]->controller();
    for (std::size_t i = 0; i < base[l].size(); ++i) base[l][i] = c.latched()[i];
    chosen[l] = base[l];
    best[l] = -1.0;
    from[l] = &c;
    x0[l] = runs[l]->x;
    undecided |= 1u << l;
  }
  for (int q = 0; q < C::candidates && undecided; ++q) {
    NHGEN_LANES_PLAIN_CODE_NEXT();
    for (int l = 0; l < count; ++l)
      if (undecided >> l & 1u) {
        tried[l] = base[l];
        from[l]->plan_candidate(q, 0.0, x0[l].data(), tried[l]);
      }
    predict_lanes<Model, W>(from, undecided, 0.0, x0, tried, lasted);
    NHGEN_LANES_PLAIN_CODE_NEXT();
    for (int l = 0; l < count; ++l)
      if (undecided >> l & 1u) {
        if (lasted[l] > best[l]) {
          best[l] = lasted[l];
          chosen[l] = tried[l];
        }
        if (lasted[l] >= C::prediction_horizon) undecided &= ~(1u << l);
      }
  }
  for (int l = 0; l < count; ++l) runs[l]->controller().set_latched(chosen[l]);
}

/// Runs count <= W samples: x0 holds count states (nx each), draws count
/// rows of plant::ndraws values; out gets count results. A lane whose run has
/// ended keeps being integrated with a live lane's state and input (its
/// result is already taken), so that no lane computes on garbage.
template <class Model, int W>
NHGEN_LANES_INLINE void run_lanes(const double* x0, const double* draws, int count, const SimOptions& opt,
                                  RunResult* out) {
  using T = model_traits<Model>;
  using P = typename T::plant;
  using V = lanes::Lanes<W>;
  constexpr std::size_t nx = T::nx, nu = T::nu, nd = static_cast<std::size_t>(P::ndraws);
  std::array<std::optional<ClosedLoop<Model>>, W> runs;
  unsigned live = 0;  // the lanes whose run goes on (a bit each)
  std::array<long long, W> steps{};
  for (int l = 0; l < count; ++l) {
    typename T::state x;
    for (std::size_t i = 0; i < nx; ++i) x[i] = x0[static_cast<std::size_t>(l) * nx + i];
    runs[l].emplace(x, opt, nullptr, !has_lane_plan<typename T::controller>::value);
    live |= 1u << l;
  }
  if constexpr (has_lane_plan<typename T::controller>::value) plan_lanes<Model, W>(runs, count);
  std::array<V, nd + 1> d{};  // lanes past count draw as lane 0
  for (std::size_t j = 0; j < nd; ++j)
    for (int l = 0; l < W; ++l) d[j].set(l, draws[static_cast<std::size_t>(l < count ? l : 0) * nd + j]);
  const auto plant = [&d](const V& t, const V* x, const V* u, V* dx) __attribute__((always_inline)) {
    P::rhs_lanes(t, x, u, d.data(), dx);
  };
  const int substeps = opt.rk4_substeps < 1 ? 1 : opt.rk4_substeps;
  const double dt = T::meta::dt, h = dt / substeps;
  std::array<V, nx> x;
  std::array<V, nu> u;
  using C = typename T::controller;
  constexpr bool passes = has_pass_lanes<C>::value;
  constexpr std::size_t np = [] {
    if constexpr (has_pass_lanes<C>::value) return static_cast<std::size_t>(C::npass);
    else return std::size_t{1};
  }();
  std::array<std::array<double, np>, W> pass;
  std::array<const C*, W> cp{};
  std::array<const double*, W> xq{};
  for (long long k = 0; live; ++k) {
    if constexpr (passes) {
      for (int l = 0; l < W; ++l) {
        const int src = source_lane(live, l);
        cp[l] = &runs[src]->controller();
        xq[l] = runs[src]->x.data();
      }
      controller_passes<C, W, nx, np>(cp, xq, live, static_cast<double>(k) * dt, pass);
    }
    NHGEN_LANES_PLAIN_CODE_NEXT();
    for (int l = 0; l < count; ++l)
      if ((live >> l & 1u) && !runs[l]->before_integration(k, passes ? pass[l].data() : nullptr)) live &= ~(1u << l);
    if (!live) break;
    for (int l = 0; l < W; ++l) {
      const ClosedLoop<Model>& r = *runs[source_lane(live, l)];
      for (std::size_t i = 0; i < nx; ++i) x[i].set(l, r.x[i]);
      for (std::size_t i = 0; i < nu; ++i) u[i].set(l, r.u[i]);
    }
    const double t = static_cast<double>(k) * dt;  // ClosedLoop's t_k
    if (substeps == 1) {
      rk4_lanes(plant, t, dt, x, u);
    } else {
      for (int s = 0; s < substeps; ++s) rk4_lanes(plant, t + s * h, h, x, u);
    }
    for (int l = 0; l < count; ++l)
      if (live >> l & 1u) {
        for (std::size_t i = 0; i < nx; ++i) runs[l]->x[i] = x[i][l];
        steps[l] += substeps;
      }
  }
  for (int l = 0; l < count; ++l) out[l] = runs[l]->finish(steps[l], 0);
}

template <class Model>
__attribute__((target("avx2"))) void run_lanes_avx2(const double* x0, const double* draws, int count,
                                                    const SimOptions& opt, RunResult* out) {
  run_lanes<Model, 4>(x0, draws, count, opt, out);
}
template <class Model>
__attribute__((target("avx512f"))) void run_lanes_avx512(const double* x0, const double* draws, int count,
                                                         const SimOptions& opt, RunResult* out) {
  run_lanes<Model, 8>(x0, draws, count, opt, out);
}

}  // namespace detail
#endif

/// The lane kernels of Model this CPU runs, widest first: AVX-512F (8 lanes),
/// AVX2 (4); none when the CPU has neither, the compiler is not GCC on x86-64,
/// or the plant has no rhs_lanes.
template <class Model>
std::vector<LaneKernel> lane_kernels() {
  std::vector<LaneKernel> k;
#if NHGEN_HAS_LANES
  if constexpr (has_rhs_lanes<typename Model::plant>::value) {
    __builtin_cpu_init();
    constexpr int nd = Model::plant::ndraws;
    if (__builtin_cpu_supports("avx512f")) k.push_back({8, "AVX-512", "avx512", &detail::run_lanes_avx512<Model>, nd});
    if (__builtin_cpu_supports("avx2")) k.push_back({4, "AVX2", "avx2", &detail::run_lanes_avx2<Model>, nd});
  }
#endif
  return k;
}

}  // namespace nhgen

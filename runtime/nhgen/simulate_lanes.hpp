// nhgen runtime: W closed-loop runs side by side, their laws and plants computed in SIMD lanes.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// A sweep's samples are independent runs of the same model. lane_kernel<Model>()
// runs up to W of them at once: each run's checks, supervisor and metrics are
// its own ClosedLoop (simulate.hpp, the scalar loop's code); the law's pass of
// each step is computed in lanes for the runs in the same mode
// (controller::pass_lanes, the mode's one pass on nhgen::lanes::Lanes<W>),
// and handed to each controller, which checks its guards and switches as
// step() does (step_with_pass); the W plants are integrated together, one RK4
// step of W lanes (plant::rhs_lanes). What runs per lane in plain code: the
// guards' consequences (latches, a planned switch's predictions), a second
// pass after a switch, the checks and the metrics. The instruction set is chosen at run time:
// AVX-512F (W = 8) where the CPU has it, else AVX2 (W = 4), else none (the
// sweep stays scalar). A lane's run is the scalar run's but for the ulps of
// SLEEF's sin, cos, tan, ... against glibc's (nhgen/lanes.hpp).
//
// Included by a generated main.cpp built with -DNHGEN_LANES (a sweep's
// simulator), which then links libsleef.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <utility>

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

/// The controllers' first passes at step k, in lanes: the live lanes grouped by
/// mode, one pass_lanes per mode present (a lane outside the group computes a
/// group member's pass, discarded). pass[l]: lane l's outputs.
template <class Model, int W, std::size_t NP>
NHGEN_LANES_INLINE void controller_passes(const std::array<std::optional<ClosedLoop<Model>>, W>& runs,
                                          const std::array<bool, W>& live, int count, double t,
                                          std::array<std::array<double, NP>, W>& pass) {
  using T = model_traits<Model>;
  using C = typename T::controller;
  using V = lanes::Lanes<W>;
  constexpr std::size_t nx = T::nx, ni = static_cast<std::size_t>(C::ni) + 1, nl = static_cast<std::size_t>(C::nl) + 1;
  unsigned todo = 0;
  for (int l = 0; l < count; ++l)
    if (live[l]) todo |= 1u << l;
  while (todo) {
    const int lead = __builtin_ctz(todo);
    const int mode = runs[lead]->controller().mode();
    unsigned group = 0;
    for (int l = lead; l < count; ++l)
      if ((todo >> l & 1u) && runs[l]->controller().mode() == mode) group |= 1u << l;
    todo &= ~group;
    std::array<V, nx> x;
    std::array<V, ni> in;
    std::array<V, nl> la;
    std::array<V, NP> o;
    for (int l = 0; l < W; ++l) {
      const ClosedLoop<Model>& r = *runs[(group >> l & 1u) ? l : lead];
      for (std::size_t i = 0; i < nx; ++i) x[i].set(l, r.x[i]);
      for (std::size_t i = 0; i < ni; ++i) in[i].set(l, r.controller().internal()[i]);
      for (std::size_t i = 0; i < nl; ++i) la[i].set(l, r.controller().latched()[i]);
    }
    C::pass_lanes(mode, V(t), x.data(), in.data(), la.data(), o.data());
    for (int l = lead; l < count; ++l)
      if (group >> l & 1u)
        for (std::size_t j = 0; j < NP; ++j) pass[l][j] = o[j][l];
  }
}

/// rk4_step (rk4.hpp) on W lanes, the same operations in the same order.
template <class P, class V, std::size_t N, std::size_t M>
NHGEN_LANES_INLINE void rk4_lanes(double t, double h, std::array<V, N>& x, const std::array<V, M>& u,
                                  const V* draws) {
  std::array<V, N> k1, k2, k3, k4, xs;
  const double h2 = 0.5 * h;
  P::rhs_lanes(V(t), x.data(), u.data(), draws, k1.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k1[i];
  P::rhs_lanes(V(t + h2), xs.data(), u.data(), draws, k2.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h2 * k2[i];
  P::rhs_lanes(V(t + h2), xs.data(), u.data(), draws, k3.data());
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) xs[i] = x[i] + h * k3[i];
  P::rhs_lanes(V(t + h), xs.data(), u.data(), draws, k4.data());
  const double h6 = h / 6.0;
  NHGEN_UNROLL for (std::size_t i = 0; i < N; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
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
  std::array<bool, W> live{};
  std::array<long long, W> steps{};
  for (int l = 0; l < count; ++l) {
    typename T::state x;
    for (std::size_t i = 0; i < nx; ++i) x[i] = x0[static_cast<std::size_t>(l) * nx + i];
    runs[l].emplace(x, opt, nullptr);
    live[l] = true;
  }
  std::array<V, nd + 1> d{};  // lanes past count draw as lane 0
  for (std::size_t j = 0; j < nd; ++j)
    for (int l = 0; l < W; ++l) d[j].set(l, draws[static_cast<std::size_t>(l < count ? l : 0) * nd + j]);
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
  for (long long k = 0;; ++k) {
    if constexpr (passes) controller_passes<Model, W, np>(runs, live, count, static_cast<double>(k) * dt, pass);
    // The runs' own code is plain SSE: with the upper halves of the vector
    // registers dirty from the lanes, every SSE instruction would wait on them
    // (3-5x slower on Intel). GCC does not clear them before the calls of a
    // function whose instruction set comes from a target attribute.
    __asm__ __volatile__("vzeroupper" ::: "xmm0", "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8",
                         "xmm9", "xmm10", "xmm11", "xmm12", "xmm13", "xmm14", "xmm15", "memory");
    int first = -1;
    for (int l = 0; l < count; ++l) {
      if (live[l]) live[l] = runs[l]->before_integration(k, passes ? pass[l].data() : nullptr);
      if (live[l] && first < 0) first = l;
    }
    if (first < 0) break;
    for (int l = 0; l < W; ++l) {
      const ClosedLoop<Model>& r = *runs[l < count && live[l] ? l : first];
      for (std::size_t i = 0; i < nx; ++i) x[i].set(l, r.x[i]);
      for (std::size_t i = 0; i < nu; ++i) u[i].set(l, r.u[i]);
    }
    const double t = runs[first]->t();
    if (substeps == 1) {
      rk4_lanes<P>(t, dt, x, u, d.data());
    } else {
      for (int s = 0; s < substeps; ++s) rk4_lanes<P>(t + s * h, h, x, u, d.data());
    }
    for (int l = 0; l < count; ++l)
      if (live[l]) {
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

/// The lane kernel of Model on this CPU: AVX-512F (8 lanes), AVX2 (4), or
/// none (width 0) when the CPU has neither, the compiler is not GCC on x86-64,
/// or the plant has no rhs_lanes.
template <class Model>
LaneKernel lane_kernel() {
#if NHGEN_HAS_LANES
  if constexpr (has_rhs_lanes<typename Model::plant>::value) {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return {8, "AVX-512", &detail::run_lanes_avx512<Model>, Model::plant::ndraws};
    if (__builtin_cpu_supports("avx2")) return {4, "AVX2", &detail::run_lanes_avx2<Model>, Model::plant::ndraws};
  }
#endif
  return {};
}

}  // namespace nhgen

// nhgen runtime: what a generated model provides, checked at compile time.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// A generated system is one struct `nhgen_gen::<system>::model` bundling
//   meta        sizes (nx, nu, nz, nmon, nmodes), names, dt, t_final, success_radius,
//               singular_threshold, system and method names; optionally
//               target (nx values: the state norms are measured from; else the origin),
//               input_lo, input_hi (nu values: the actuators' ranges; else unbounded)
//   plant       rhs(t, x, u, dx), in_domain(x), singular_margin(x)   (all static)
//   transform   to_chained(x, z)                                     (static)
//   controller  reset(t0, x0), step(t, x, u), mode(), monitors()     (an object); optionally
//               singular_margin(): plant::singular_margin of the x of its last step
//               (the law shares its trigonometry), which the simulator then uses
//   reference   optional: initial, chained, coordinates, jacobian: the tracked x_d(t)  (static)
// The runtime only ever sees it through this header's aliases, so a model
// that is missing a piece fails here with a readable message.
#pragma once
#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

namespace nhgen {

// controller::singular_margin() when the controller computes it with its step.
template <class C, class = void>
struct has_controller_margin : std::false_type {};
template <class C>
struct has_controller_margin<C, std::void_t<decltype(std::declval<const C&>().singular_margin())>>
    : std::true_type {};

// controller::step_with_pass(t, x, u, pass) when its first pass can come from
// lanes (generated controllers; nhgen/simulate_lanes.hpp).
template <class C, class = void>
struct has_step_with_pass : std::false_type {};
template <class C>
struct has_step_with_pass<C, std::void_t<decltype(std::declval<C&>().step_with_pass(
                                 0.0, std::declval<const double*>(), std::declval<double*>(),
                                 std::declval<const double*>()))>> : std::true_type {};

// controller::reset(t0, x0, plan_now) when its reset's plan can be left to
// the caller (generated controllers; nhgen/simulate_lanes.hpp plans in lanes).
template <class C, class = void>
struct has_deferred_plan : std::false_type {};
template <class C>
struct has_deferred_plan<C, std::void_t<decltype(std::declval<C&>().reset(0.0, std::declval<const double*>(), false))>>
    : std::true_type {};

// meta::target when the model has one (generated ones do), else the origin.
template <class M, class = void>
struct has_target : std::false_type {};
template <class M>
struct has_target<M, std::void_t<decltype(M::target)>> : std::true_type {};
template <class M>
constexpr double target_of(std::size_t i) noexcept {
  if constexpr (has_target<M>::value) {
    return M::target[i];
  } else {
    (void)i;
    return 0.0;
  }
}

// meta::input_lo / input_hi (nu values each, +-infinity where an input is
// free) when the spec bounds its inputs: the plant saturates there, as a real
// actuator does. Without them nothing is bounded.
template <class M, class = void>
struct has_input_limits : std::false_type {};
template <class M>
struct has_input_limits<M, std::void_t<decltype(M::input_lo), decltype(M::input_hi)>> : std::true_type {};
// The range of input i (as target_of: -+infinity when the meta has no limits).
template <class M>
constexpr double input_lo_of(std::size_t i) noexcept {
  if constexpr (has_input_limits<M>::value) {
    return M::input_lo[i];
  } else {
    (void)i;
    return -std::numeric_limits<double>::infinity();
  }
}
template <class M>
constexpr double input_hi_of(std::size_t i) noexcept {
  if constexpr (has_input_limits<M>::value) {
    return M::input_hi[i];
  } else {
    (void)i;
    return std::numeric_limits<double>::infinity();
  }
}

// Model::reference when the law tracks a trajectory (generated tracking laws):
// initial (x_d(0)), chained(t, zd), coordinates(x, z), jacobian(x, J): x_d(t) solves
// coordinates(x_d) = z_d(t) (nhgen::reference_state).
template <class Model, class = void>
struct has_reference : std::false_type {};
template <class Model>
struct has_reference<Model, std::void_t<typename Model::reference>> : std::true_type {};

template <class Model>
struct model_traits {
  using meta = typename Model::meta;
  using plant = typename Model::plant;
  using transform = typename Model::transform;
  using controller = typename Model::controller;

  static constexpr std::size_t nx = static_cast<std::size_t>(meta::nx);
  static constexpr std::size_t nu = static_cast<std::size_t>(meta::nu);
  static constexpr std::size_t nz = static_cast<std::size_t>(meta::nz);
  static constexpr std::size_t nmon = static_cast<std::size_t>(meta::nmon);
  static constexpr std::size_t nmodes = static_cast<std::size_t>(meta::nmodes);

  // std::array allows N = 0, so systems without monitors or modes need no special case.
  using state = std::array<double, nx>;
  using input = std::array<double, nu>;
  using chained = std::array<double, nz>;

  static_assert(meta::nx > 0 && meta::nu > 0, "a model needs at least one state and one input");
  static_assert(meta::nz >= 0 && meta::nmon >= 0 && meta::nmodes >= 0, "negative size in meta");
  static_assert(meta::dt > 0, "meta::dt (the controller period) must be positive");
  static_assert(meta::t_final >= 0, "meta::t_final must be non-negative");
  static_assert(std::is_same_v<decltype(plant::rhs(0.0, std::declval<const double*>(),
                                                   std::declval<const double*>(),
                                                   std::declval<double*>())),
                               void>,
                "plant::rhs(double t, const double* x, const double* u, double* dx)");
  static_assert(std::is_convertible_v<decltype(plant::in_domain(std::declval<const double*>())), bool>,
                "plant::in_domain(const double* x) -> bool");
  static_assert(std::is_convertible_v<decltype(plant::singular_margin(std::declval<const double*>())),
                                      double>,
                "plant::singular_margin(const double* x) -> double");
  static_assert(std::is_default_constructible_v<controller>, "controller must be default-constructible");
  static_assert(std::is_convertible_v<decltype(std::declval<const controller&>().mode()), int>,
                "controller::mode() const -> int");
  static_assert(std::is_convertible_v<decltype(std::declval<const controller&>().monitors()),
                                      const double*>,
                "controller::monitors() const -> const double*");
};

}  // namespace nhgen

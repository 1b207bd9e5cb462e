// nhgen runtime: what a generated main.cpp hands to the simulator application.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// The simulator is two parts, compiled apart:
//   - the model's closed loop (plant + controller + integrator, simulate.hpp),
//     compiled and inlined in the spec's own translation unit (main.cpp);
//   - the application (command line, sweep orchestration and threads, CSV,
//     JSON and summary writing, statistics): the precompiled library
//     nhgen_simulator (runtime/simulator/), which implements sim_main() below.
// They meet here, at a coarse grain: the application calls the model once per
// run (or per sweep sample) through a CompiledModel, a struct of plain data and
// function pointers sized by nx, nu, ... at run time. Standard library only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "nhgen/logger.hpp"
#include "nhgen/model.hpp"
#include "nhgen/options.hpp"
#include "nhgen/result.hpp"
#include "nhgen/simulate.hpp"

namespace nhgen {

/// Sizes and names of a model (its meta, as run-time values).
struct ModelInfo {
  std::string system, method;
  std::size_t nx = 0, nu = 0, nz = 0, nmon = 0, nmodes = 0;
  double dt = 0, t_final = 0, success_radius = 0, singular_threshold = 0;
  std::vector<double> target;  // norms are distances to it
  std::vector<double> input_lo, input_hi;  // the actuators' ranges (+-inf: free); empty: no limits
  std::vector<std::string> state_names, input_names, chained_names, monitor_names, mode_names;
};

/// One closed-loop run from x0 (nx values), as simulate<Model>: logging is off when log is null.
using SimulateFn = RunResult (*)(const double* x0, const SimOptions& opt, Logger* log);

/// Up to `width` RK4 runs at once (nhgen/simulate_lanes.hpp): x0 holds count
/// states, draws count rows of the plant's draws; out gets count results, each
/// the RunResult of simulate() from that state but for the ulps of the lanes' math.
using SimulateLanesFn = void (*)(const double* x0, const double* draws, int count, const SimOptions& opt,
                                 RunResult* out);
/// One of the model's lane kernels; width 0: none (sweeps run one sample at a time).
struct LaneKernel {
  int width = 0;
  const char* isa = "";   // "AVX-512", "AVX2"
  const char* name = "";  // as sim sweep --lanes names it: "avx512", "avx2"
  SimulateLanesFn run = nullptr;
  int ndraws = 0;  // values per row of draws (the plant's)
};

/// A compiled model as the application sees it.
struct CompiledModel {
  ModelInfo info;
  SimulateFn rk4 = nullptr;       // the RK4 closed loop
  SimulateFn adaptive = nullptr;  // the Dormand-Prince one; null when built without it (NHGEN_NO_ODEINT)
  std::vector<LaneKernel> lanes;  // RK4 runs side by side in SIMD lanes, the kernels this CPU runs, widest
                                  // first (a sweep's simulator, -DNHGEN_LANES; else none)
  bool reentrant = true;          // runs may go on several threads at once (nhgen's in-process model: one at a time)

  /// One run with opt.integrator; std::invalid_argument when that integrator was not compiled in.
  RunResult simulate(const double* x0, const SimOptions& opt, Logger* log = nullptr) const {
    const SimulateFn f = opt.integrator == Integrator::adaptive ? adaptive : rk4;
    if (!f)
      throw std::invalid_argument(std::string("this simulator was built without the ") + to_string(opt.integrator) +
                                  " integrator (NHGEN_NO_ODEINT)");
    return f(x0, opt, log);
  }
};

/// What the generator compiles into main.cpp (templates/sim_main.cpp.mustache).
struct SimConfig {
  std::vector<std::vector<double>> initial_conditions;  // `sim run`, each of size nx
  std::vector<double> sweep_lo, sweep_hi;               // `sim sweep` box, size nx each (empty: none)
  std::uint64_t seed = 1;                               // default --seed
  long long samples = 1000;                             // default --samples
  /// What a sweep draws per sample besides the initial condition (simulation.sweep.parameters
  /// and perturbation_scale): {name, uniform (0) or normal (1), lo or mean, hi or sd}.
  struct Draw {
    std::string name;
    int kind = 0;
    double a = 0, b = 0;
  };
  std::vector<Draw> draws;
  /// Sets the calling thread's plant to those draws, in order (plant::set_draws); null without draws.
  void (*set_draws)(const double* values) = nullptr;
  /// The spec and method the code came from: a resumed sweep must be the same one's.
  std::string fingerprint;
};

/// main() of a generated simulator (`sim run | sweep | bench`, runtime/simulator/src/cli.cpp):
/// `return nhgen::sim_main(argc, argv, nhgen::compiled_model<Model>(), config);`.
/// Defined in the library nhgen_simulator.
int sim_main(int argc, char** argv, const CompiledModel& model, const SimConfig& cfg);

template <class Model>
ModelInfo model_info() {
  using M = typename Model::meta;
  using T = model_traits<Model>;
  auto names = [](const auto& arr) { return std::vector<std::string>(arr.begin(), arr.end()); };
  ModelInfo i;
  i.system = M::system;
  i.method = M::method;
  i.nx = T::nx;
  i.nu = T::nu;
  i.nz = T::nz;
  i.nmon = T::nmon;
  i.nmodes = T::nmodes;
  i.dt = M::dt;
  i.t_final = M::t_final;
  i.success_radius = M::success_radius;
  for (std::size_t k = 0; k < T::nx; ++k) i.target.push_back(target_of<M>(k));
  if constexpr (has_input_limits<M>::value) {
    i.input_lo.assign(M::input_lo.begin(), M::input_lo.end());
    i.input_hi.assign(M::input_hi.begin(), M::input_hi.end());
  }
  i.singular_threshold = M::singular_threshold;
  i.state_names = names(M::state_names);
  i.input_names = names(M::input_names);
  i.chained_names = names(M::chained_names);
  i.monitor_names = names(M::monitor_names);
  i.mode_names = names(M::mode_names);
  return i;
}

namespace detail {

template <class Model>
RunResult simulate_rk4_from(const double* x0, const SimOptions& opt, Logger* log) {
  typename model_traits<Model>::state x;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = x0[i];
  SimOptions o = opt;
  o.integrator = Integrator::rk4;
  return simulate<Model>(x, o, log);
}

}  // namespace detail

/// Model's CompiledModel with its RK4 loop; `adaptive`, when given, is its
/// adaptive loop (nhgen_odeint/adaptive.hpp: compiled_model<Model>(&simulate_adaptive_from<Model>)).
template <class Model>
CompiledModel compiled_model(SimulateFn adaptive = nullptr) {
  CompiledModel m;
  m.info = model_info<Model>();
  m.rk4 = &detail::simulate_rk4_from<Model>;
  m.adaptive = adaptive;
  return m;
}

}  // namespace nhgen

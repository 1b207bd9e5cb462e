// nhgen simulator: a SweepTally as bytes, to merge the ranks' tallies on rank 0.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "nhgen_sim/sweep.hpp"

namespace nhgen {

namespace wire {

// 64-bit words in the sender's byte order: the ranks of one job share an architecture
class Writer {
 public:
  void i64(std::int64_t v) { put(&v); }
  void f64(double v) { put(&v); }
  std::vector<char> bytes;

 private:
  template <class T>
  void put(const T* v) {
    const char* p = reinterpret_cast<const char*>(v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : b_(b) {}
  std::int64_t i64() { return get<std::int64_t>(); }
  double f64() { return get<double>(); }
  bool done() const { return at_ == b_.size(); }

 private:
  const std::vector<char>& b_;
  std::size_t at_ = 0;
  template <class T>
  T get() {
    if (at_ + sizeof(T) > b_.size()) throw std::runtime_error("a rank's tally is truncated");
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
};

inline void put_stat(Writer& w, const StatAccumulator& s) {
  w.i64(s.count());
  w.f64(s.min());
  w.f64(s.max());
  std::int64_t limbs[ExactSum::words];
  s.sum().save(limbs);
  for (std::int64_t l : limbs) w.i64(l);
  const QuantileSketch& k = s.sketch();
  w.i64(k.zeros());
  for (const auto* side : {&k.positive(), &k.negative()}) {
    w.i64(static_cast<std::int64_t>(side->size()));
    for (const auto& [key, count] : *side) w.i64(key), w.i64(count);
  }
}

inline StatAccumulator get_stat(Reader& r) {
  const long long count = r.i64();
  const double min = r.f64(), max = r.f64();
  std::int64_t limbs[ExactSum::words];
  for (auto& l : limbs) l = r.i64();
  QuantileSketch k;
  k.add_zeros(r.i64());
  for (bool positive : {true, false}) {
    const std::int64_t n = r.i64();
    for (std::int64_t i = 0; i < n; ++i) {
      const auto key = static_cast<int>(r.i64());
      k.add_bucket(positive, key, r.i64());
    }
  }
  return StatAccumulator::from_parts(count, min, max, ExactSum::load(limbs), k);
}

}  // namespace wire

inline std::vector<char> pack_tally(const SweepTally& t) {
  wire::Writer w;
  for (long long v : {t.samples, t.outcomes.converged, t.outcomes.not_settled, t.outcomes.nonfinite_state,
                      t.outcomes.left_domain, t.outcomes.nonfinite_input, t.outcomes.integrator_failure,
                      t.outcomes.reference_lost, t.failures_total, t.runs_near_singular, t.steps_total})
    w.i64(v);
  for (const auto* s : {&t.settling_time, &t.control_effort, &t.max_abs_input, &t.chattering, &t.final_norm,
                        &t.time_near_singular})
    wire::put_stat(w, *s);
  w.i64(static_cast<std::int64_t>(t.max_failures));
  w.i64(static_cast<std::int64_t>(t.failures.size()));
  for (const auto& f : t.failures) {
    w.i64(f.index);
    w.f64(f.final_norm);
    w.f64(f.t_end);
    w.i64(f.reason);
  }
  return std::move(w.bytes);
}

inline SweepTally unpack_tally(const std::vector<char>& bytes) {
  wire::Reader r(bytes);
  SweepTally t;
  for (long long* v : {&t.samples, &t.outcomes.converged, &t.outcomes.not_settled, &t.outcomes.nonfinite_state,
                       &t.outcomes.left_domain, &t.outcomes.nonfinite_input, &t.outcomes.integrator_failure,
                       &t.outcomes.reference_lost, &t.failures_total, &t.runs_near_singular, &t.steps_total})
    *v = r.i64();
  for (auto* s : {&t.settling_time, &t.control_effort, &t.max_abs_input, &t.chattering, &t.final_norm,
                  &t.time_near_singular})
    *s = wire::get_stat(r);
  t.max_failures = static_cast<std::size_t>(r.i64());
  const std::int64_t n = r.i64();
  for (std::int64_t i = 0; i < n; ++i) {
    SweepTally::Failure f;
    f.index = r.i64();
    f.final_norm = r.f64();
    f.t_end = r.f64();
    f.reason = static_cast<int>(r.i64());
    t.failures.push_back(f);
  }
  if (!r.done()) throw std::runtime_error("a rank's tally has trailing bytes");
  return t;
}

}  // namespace nhgen

// nhgen simulator: a Logger writing the trajectory as CSV.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "nhgen/logger.hpp"
#include "nhgen/simulator.hpp"

namespace nhgen {

/// The most data rows `sim run` writes to one CSV unless --log-stride says
/// otherwise: longer runs log one period in k (k = csv_log_stride(N)).
inline constexpr long long max_csv_rows = 100000;

/// The smallest stride k that keeps N periods (rows at k = 0, stride, ... < N
/// and the final sample) within max_csv_rows rows.
inline long long csv_log_stride(long long periods) noexcept {
  if (periods < max_csv_rows) return 1;
  return (periods + max_csv_rows - 2) / (max_csv_rows - 1);
}

/// Writes `t,<state names>,<chained names>,<input names>,<monitor names>,mode`
/// then one row per logged sample, numbers as %.10g (non-finite as nan / inf),
/// the mode as its index into meta::mode_names. The FILE* stays the caller's.
class CsvLogger : public Logger {
 public:
  CsvLogger(std::FILE* out, std::vector<std::string> state_names, std::vector<std::string> chained_names,
            std::vector<std::string> input_names, std::vector<std::string> monitor_names)
      : out_(out),
        nx_(state_names.size()),
        nz_(chained_names.size()),
        nu_(input_names.size()),
        nmon_(monitor_names.size()) {
    std::string h = "t";
    for (const auto* names : {&state_names, &chained_names, &input_names, &monitor_names})
      for (const auto& n : *names) h += "," + n;
    h += ",mode\n";
    std::fputs(h.c_str(), out_);
  }

  /// The columns of a model (names from its meta).
  static CsvLogger for_model(const ModelInfo& m, std::FILE* out) {
    return CsvLogger(out, m.state_names, m.chained_names, m.input_names, m.monitor_names);
  }

  void row(double t, const double* x, const double* z, const double* u, const double* monitors,
           int mode) override {
    line_.clear();
    number(t);
    put(x, nx_);
    put(z, nz_);
    put(u, nu_);
    put(monitors, nmon_);
    line_ += ',';
    line_ += std::to_string(mode);
    line_ += '\n';
    std::fwrite(line_.data(), 1, line_.size(), out_);
    ++rows_;
  }

  long long rows() const noexcept { return rows_; }

 private:
  void put(const double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      line_ += ',';
      number(v[i]);
    }
  }
  // printf's "%.10g", which std::to_chars with the general format and a
  // precision reproduces byte for byte, several times faster
  void number(double v) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    line_.append(buf, r.ptr);
  }

  std::FILE* out_;
  std::string line_;
  std::size_t nx_, nz_, nu_, nmon_;
  long long rows_ = 0;
};

}  // namespace nhgen

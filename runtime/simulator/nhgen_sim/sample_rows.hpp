// nhgen simulator: one sweep sample as a row of sweep_samples.csv, and back.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "nhgen/simulator.hpp"
#include "nhgen_sim/sweep.hpp"

namespace nhgen {

/// The header: index, the states, the draws, then the outcome and its metrics.
inline std::string sample_header(const ModelInfo& info, const std::vector<SweepDraw>& draws) {
  std::string h = "index";
  for (const auto& n : info.state_names) h += "," + n;
  for (const auto& d : draws) h += "," + d.name;
  h += ",outcome,settling_time,control_effort,max_abs_input,final_norm,t_end,chattering,time_near_singular,steps\n";
  return h;
}

namespace detail {
// the shortest text that reads back as the same double (inf and nan as "inf", "nan")
inline void put_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline bool get_double(std::string_view s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
inline bool get_int(std::string_view s, long long& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
}
}  // namespace detail

/// Sample `index`'s row (with its newline), every number exact (shortest round-trip text).
inline void append_sample_row(std::string& out, long long index, const double* x0, std::size_t nx,
                              const double* draws, std::size_t nd, const SweepSample& o) {
  out += std::to_string(index);
  for (std::size_t j = 0; j < nx; ++j) out += ',', detail::put_double(out, x0[j]);
  for (std::size_t j = 0; j < nd; ++j) out += ',', detail::put_double(out, draws[j]);
  out += ',';
  out += outcome_name(o.reason);
  out += ',';
  if (o.settling >= 0) detail::put_double(out, o.settling);
  for (double v : {o.effort, o.max_abs, o.final_norm, o.t_end, o.chattering, o.near_time})
    out += ',', detail::put_double(out, v);
  out += ',';
  out += std::to_string(o.steps);
  out += '\n';
}

/// Reads a row written by append_sample_row (without its newline) back: its
/// index and outcome; false when it is not such a row of nx states and nd draws.
inline bool parse_sample_row(std::string_view line, std::size_t nx, std::size_t nd, long long& index,
                             SweepSample& o) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (cells.size() != 1 + nx + nd + 9 || !detail::get_int(cells[0], index)) return false;
  const std::size_t at = 1 + nx + nd;
  const std::string_view name = cells[at];
  if (name == "converged") o.reason = -1;
  else if (name == "not_settled") o.reason = -2;
  else {
    o.reason = -3;
    for (int k = 0; k <= static_cast<int>(EventKind::reference_lost); ++k)
      if (name == to_string(static_cast<EventKind>(k))) o.reason = k;
    if (o.reason == -3) return false;
  }
  if (cells[at + 1].empty()) o.settling = -1;
  else if (!detail::get_double(cells[at + 1], o.settling)) return false;
  double* metrics[] = {&o.effort, &o.max_abs, &o.final_norm, &o.t_end, &o.chattering, &o.near_time};
  for (std::size_t k = 0; k < 6; ++k)
    if (!detail::get_double(cells[at + 2 + k], *metrics[k])) return false;
  return detail::get_int(cells[at + 8], o.steps);
}

}  // namespace nhgen

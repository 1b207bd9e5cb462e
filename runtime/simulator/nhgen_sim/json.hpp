// nhgen simulator: a minimal streaming JSON writer (no external library).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nhgen {

/// Builds one JSON document in a string. Objects are indented two spaces per
/// level; arrays opened with begin_array(true) (and the number-array helpers)
/// stay on one line. Numbers: %.17g (round-trips a double); NaN, +-inf and an
/// empty optional are written as null (JSON has no non-finite numbers).
/// Misuse (a value without key in an object) is the caller's bug and is not checked.
class JsonWriter {
 public:
  JsonWriter& begin_object() { open('{', false); return *this; }
  JsonWriter& end_object() { close('}'); return *this; }
  JsonWriter& begin_array(bool one_line = false) { open('[', one_line); return *this; }
  JsonWriter& end_array() { close(']'); return *this; }

  JsonWriter& key(std::string_view k) {
    separate();
    put_string(k);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }

  JsonWriter& value(double v) {
    separate();
    if (!std::isfinite(v)) {
      out_ += "null";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      out_ += buf;
    }
    return *this;
  }
  JsonWriter& value(std::optional<double> v) { return v ? value(*v) : null(); }
  JsonWriter& value(long long v) {
    separate();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(long v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(unsigned long long v) {
    separate();
    out_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(unsigned long v) { return value(static_cast<unsigned long long>(v)); }
  JsonWriter& value(bool v) {
    separate();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonWriter& value(std::string_view s) {
    separate();
    put_string(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& null() {
    separate();
    out_ += "null";
    return *this;
  }

  /// [v0, v1, ...] on one line.
  JsonWriter& numbers(const double* v, std::size_t n) {
    begin_array(true);
    for (std::size_t i = 0; i < n; ++i) value(v[i]);
    return end_array();
  }
  JsonWriter& numbers(const std::vector<double>& v) { return numbers(v.data(), v.size()); }
  JsonWriter& strings(const std::vector<std::string>& v) {
    begin_array(true);
    for (const auto& s : v) value(s);
    return end_array();
  }

  /// The document so far (complete once every container is closed), newline-terminated.
  std::string str() const { return out_ + "\n"; }

  /// JSON string escaping: quote, backslash, the short escapes, other control
  /// characters as \u00XX; bytes >= 0x80 (UTF-8) are copied unchanged.
  static std::string escape(std::string_view s) {
    std::string r;
    r.reserve(s.size() + 2);
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"': r += "\\\""; break;
        case '\\': r += "\\\\"; break;
        case '\b': r += "\\b"; break;
        case '\f': r += "\\f"; break;
        case '\n': r += "\\n"; break;
        case '\r': r += "\\r"; break;
        case '\t': r += "\\t"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            r += buf;
          } else {
            r += static_cast<char>(c);
          }
      }
    }
    return r;
  }

 private:
  struct Level {
    bool one_line;
    bool empty = true;
  };

  void put_string(std::string_view s) {
    out_ += '"';
    out_ += escape(s);
    out_ += '"';
  }
  void newline() {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
  }
  // Before any value or key: the comma and line break its container needs.
  void separate() {
    if (after_key_) {  // the value of a key goes right after ": "
      after_key_ = false;
      return;
    }
    if (stack_.empty()) return;
    Level& l = stack_.back();
    if (!l.empty) out_ += l.one_line ? ", " : ",";
    if (!l.one_line) newline();
    l.empty = false;
  }
  void open(char c, bool one_line) {
    // an array inside a one-line array stays on that line
    const bool inline_ = one_line || (!stack_.empty() && stack_.back().one_line);
    separate();
    out_ += c;
    stack_.push_back(Level{inline_});
  }
  void close(char c) {
    const Level l = stack_.back();
    stack_.pop_back();
    if (!l.one_line && !l.empty) newline();
    out_ += c;
  }

  std::string out_;
  std::vector<Level> stack_;
  bool after_key_ = false;
};

}  // namespace nhgen

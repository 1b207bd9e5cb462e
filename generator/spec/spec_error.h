// User errors in a spec: where (file:line:col), which key, what was expected.
// Internal bugs use NHGEN_ASSERT (algebra/internal_error.h); the two never mix.
#pragma once
#include <stdexcept>
#include <string>

#include "algebra/internal_error.h"

namespace nhgen {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

class SpecError : public std::runtime_error {
 public:
  SpecError(SourceLocation where, std::string key, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

// A text as it appears inside a one-line message: control characters escaped
// (\n, \t, \x01), at most `max` characters (then "...").
std::string shown_text(const std::string& text, size_t max = 80);

}  // namespace nhgen

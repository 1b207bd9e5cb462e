// User errors in a spec: where (file:line:col), which key, what was expected.
// Internal bugs use NHGEN_ASSERT instead; the two never mix.
#pragma once
#include <stdexcept>
#include <string>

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

// An error in nhgen itself (a broken invariant), never the user's fault.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void internal_error(const char* file, int line, const std::string& what);

// A text as it appears inside a one-line message: control characters escaped
// (\n, \t, \x01), at most `max` characters (then "...").
std::string shown_text(const std::string& text, size_t max = 80);

}  // namespace nhgen

#define NHGEN_ASSERT(cond, msg)                                  \
  do {                                                           \
    if (!(cond)) ::nhgen::internal_error(__FILE__, __LINE__, msg); \
  } while (0)

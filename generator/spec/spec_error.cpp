#include "spec/spec_error.h"

#include <fmt/format.h>

namespace nhgen {

// One line, whatever the spec held: control characters are escaped.
static std::string one_line(const std::string& s) {
  std::string r;
  for (char c : s) {
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n') r += "\\n";
    else if (c == '\r') r += "\\r";
    else if (c == '\t') r += "\\t";
    else if (u < 0x20 || u == 0x7f) r += fmt::format("\\x{:02x}", u);
    else r += c;
  }
  return r;
}

static std::string format_spec_error(const SourceLocation& w, const std::string& key_text,
                                     const std::string& message_text) {
  const std::string key = one_line(key_text), message = one_line(message_text);
  std::string where = w.file;
  if (w.line > 0) where += fmt::format(":{}:{}", w.line, w.column > 0 ? w.column : 1);
  if (key.empty()) return fmt::format("{}: error: {}", where, message);
  return fmt::format("{}: error: {}: {}", where, key, message);
}

SpecError::SpecError(SourceLocation where, std::string key, std::string message)
    : std::runtime_error(format_spec_error(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)) {}

void internal_error(const char* file, int line, const std::string& what) {
  throw InternalError(fmt::format("internal error ({}:{}): {}", file, line, what));
}

}  // namespace nhgen

#include "spec/spec_error.h"

#include <fmt/format.h>

namespace nhgen {

std::string shown_text(const std::string& text, size_t max) {
  std::string r;
  for (char c : text) {
    if (r.size() >= max) return r + "...";
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n') r += "\\n";
    else if (c == '\t') r += "\\t";
    else if (c == '\r') r += "\\r";
    else if (u < 0x20 || u == 0x7f) r += fmt::format("\\x{:02x}", u);
    else r += c;
  }
  return r;
}

static std::string format_spec_error(const SourceLocation& w, const std::string& key_text,
                                     const std::string& message_text) {
  // one line, whatever the spec held
  const std::string key = shown_text(key_text, std::string::npos), message = shown_text(message_text, std::string::npos);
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

}  // namespace nhgen

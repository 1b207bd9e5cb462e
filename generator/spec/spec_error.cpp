#include "spec/spec_error.h"

#include <fmt/format.h>

namespace nhgen {

static std::string format_spec_error(const SourceLocation& w, const std::string& key,
                                     const std::string& message) {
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

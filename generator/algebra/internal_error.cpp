#include "algebra/internal_error.h"

#include <fmt/format.h>

namespace nhgen {

void internal_error(const char* file, int line, const std::string& what) {
  throw InternalError(fmt::format("internal error ({}:{}): {}", file, line, what));
}

}  // namespace nhgen

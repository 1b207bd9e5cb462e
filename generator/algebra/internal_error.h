// Errors in nhgen itself (a broken invariant), never the user's fault: exit 3.
// User errors in a spec are SpecError (spec/spec_error.h); the two never mix.
#pragma once
#include <stdexcept>
#include <string>

namespace nhgen {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void internal_error(const char* file, int line, const std::string& what);

}  // namespace nhgen

#define NHGEN_ASSERT(cond, msg)                                  \
  do {                                                           \
    if (!(cond)) ::nhgen::internal_error(__FILE__, __LINE__, msg); \
  } while (0)

// libFuzzer target over nhgen's spec front end (parse_system, parse_expression).
// Build: see fuzz/README.md (clang, -DNHGEN_FUZZ=ON). Persistent, in-process.
#include <cstdint>
#include <string>

#include "fuzz_one.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  nhgen::fuzz::set_fuzz_work_limits();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    nhgen::fuzz::run_one(input);
  } catch (const nhgen::SpecError&) {
  } catch (const nhgen::WorkLimitError&) {
  }
  // Any other exception is left uncaught on purpose: with no handler the C++
  // runtime calls std::terminate at the throw itself (libstdc++ prints the type
  // and what()), so the abort's stack trace shows where nhgen threw it.
  return 0;
}

#include "build/install_layout.h"

#include <cstdlib>

namespace nhgen {

std::string nhgen_home() {
  const char* env = std::getenv("NHGEN_HOME");
  return env && *env ? env : NHGEN_SOURCE_DIR;
}

std::filesystem::path templates_dir() { return std::filesystem::path(nhgen_home()) / "templates"; }

std::filesystem::path runtime_include_dir() { return std::filesystem::path(nhgen_home()) / "runtime"; }

}  // namespace nhgen

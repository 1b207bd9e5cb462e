// Reads a spec file (docs/spec-format.md) into a Spec, validating every key.
#pragma once
#include <cstddef>
#include <string>

#include "spec/spec.h"

namespace nhgen {

// The largest spec file read (docs/spec-format.md, "Limits").
constexpr size_t kMaxSpecBytes = 1 << 20;

// Throws SpecError (file:line:col, key, what was expected) on any bad input.
Spec load_system(const std::string& path);
Spec parse_system(const std::string& yaml_text, const std::string& file_label);

// Name of the k-th time derivative of configuration variable q (k >= 1).
std::string derivative_name(const std::string& q, int k);

}  // namespace nhgen

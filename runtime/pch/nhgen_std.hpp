// nhgen: the standard headers emitted code and runtime/nhgen/ include, as one
// header that nhgen's build precompiles (build/lib/nhgen/pch/nhgen_std.hpp.gch,
// GCC only) with the flags `nhgen run` compiles with. `nhgen run` then passes
// `-include nhgen_std.hpp`, so the standard library is not parsed again for each
// spec; a compiler that cannot use the precompiled form reads this header
// instead, with the same meaning. Keep it in step with the #includes of
// runtime/nhgen/ and templates/ (tests/runtime_split_test.cpp checks).
// SPDX-License-Identifier: MIT
#ifndef NHGEN_STD_HPP  // a guard, not #pragma once: this is the main file when precompiled
#define NHGEN_STD_HPP
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#endif  // NHGEN_STD_HPP

// nhgen runtime: compiler-specific bits.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once

// NHGEN_UNROLL: fully unroll the loop that follows over a compile-time size
// (states, inputs). Why: at -O2 (the generated CMake project's level) GCC keeps
// these 2-10 trip loops rolled, which keeps the RK4 stage arrays in memory and
// costs ~2x in closed-loop steps per second; unrolled, they live in registers.
#if defined(__clang__)
#define NHGEN_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define NHGEN_UNROLL _Pragma("GCC unroll 16")
#else
#define NHGEN_UNROLL
#endif

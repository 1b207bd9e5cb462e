// nhgen runtime: everything, for a generated simulator's main.cpp.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include "nhgen/dense_solve.hpp"
#include "nhgen/math.hpp"
#include "nhgen/model.hpp"
#include "nhgen/options.hpp"
#include "nhgen/rk4.hpp"
#ifndef NHGEN_NO_ODEINT
#include "nhgen/adaptive.hpp"
#endif
#include "nhgen/result.hpp"
#include "nhgen/logger.hpp"
#include "nhgen/simulate.hpp"
#include "nhgen/csv.hpp"
#include "nhgen/json.hpp"
#include "nhgen/stats.hpp"
#include "nhgen/summary.hpp"
#include "nhgen/sweep.hpp"
#include "nhgen/atomic_file.hpp"
#include "nhgen/cli.hpp"

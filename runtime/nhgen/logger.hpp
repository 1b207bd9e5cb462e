// nhgen runtime: the sink simulate() hands trajectory samples to.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once

namespace nhgen {

/// A trajectory sink. simulate() calls row() every log_stride-th controller
/// period and once more for the final sample; with no logger (the default) the
/// loop never touches it, so the virtual call costs nothing when not logging.
class Logger {
 public:
  virtual ~Logger() = default;
  /// t, x[nx], z[nz] (chained coordinates of x), u[nu] (the input held from t),
  /// monitors[nmon] and the controller mode. Pointers are valid during the call only.
  virtual void row(double t, const double* x, const double* z, const double* u, const double* monitors,
                   int mode) = 0;
};

}  // namespace nhgen

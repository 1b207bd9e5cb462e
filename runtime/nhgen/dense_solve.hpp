// nhgen runtime: a small dense linear solve for generated controllers.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#pragma once
#include <cmath>
#include <utility>

namespace nhgen {

// b := M^-1 b for the plans of re-planning laws and the tracked reference's
// Newton step (Gaussian elimination with partial pivoting; M is row-major K x K
// and is overwritten). No heap. nhgen's in-process loop calls the run-time size,
// so that both round alike.
inline void solve_dense(int K, double* M, double* b) {
  for (int c = 0; c < K; ++c) {
    int p = c;
    for (int r = c + 1; r < K; ++r)
      if (std::fabs(M[r * K + c]) > std::fabs(M[p * K + c])) p = r;
    if (p != c) {
      for (int j = 0; j < K; ++j) std::swap(M[c * K + j], M[p * K + j]);
      std::swap(b[c], b[p]);
    }
    for (int r = c + 1; r < K; ++r) {
      const double f = M[r * K + c] / M[c * K + c];
      for (int j = c; j < K; ++j) M[r * K + j] -= f * M[c * K + j];
      b[r] -= f * b[c];
    }
  }
  for (int c = K - 1; c >= 0; --c) {
    for (int j = c + 1; j < K; ++j) b[c] -= M[c * K + j] * b[j];
    b[c] /= M[c * K + c];
  }
}

// The same, K fixed at compile time (generated controllers and the runtime).
template <int K>
inline void solve_dense(double* M, double* b) {
  solve_dense(K, M, b);
}

}  // namespace nhgen

// nhgen runtime: W doubles computed as one (SIMD lanes), for a sweep's plants stepped side by side.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
// Lanes<4> is an AVX2 register, Lanes<8> an AVX-512 one (GCC's vector
// extensions). Arithmetic is lane by lane and rounds exactly as the scalar
// code does: the same IEEE operations, and no contraction of a*b + c into an
// FMA, which GCC does by default (even at -std=c++17) wherever the instruction
// set has one, as AVX-512F does: a sweep's simulator builds with
// -ffp-contract=off (generator/build/simulator_build.cpp, the emitted
// CMakeLists.txt). The transcendental functions
// are SLEEF's (libsleef, Debian's libsleef-dev), within 1 ulp as glibc's are,
// so a lane differs from the scalar run by those ulps only; the functions with
// an exact answer (fabs, sqrt: one instruction each; sgn, sat, min2, max2) are the
// scalar runtime's, lane by lane, and agree to the bit (but the cube root: SLEEF's).
//
// Only the code of a function compiled for the instruction set may call the
// SLEEF functions: everything here is always_inline, and
// nhgen/simulate_lanes.hpp's kernels carry the target attributes. GCC on
// x86-64 only (NHGEN_HAS_LANES); elsewhere sweeps stay scalar.
#pragma once
#include <cmath>
#include <limits>

#include "nhgen/math.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define NHGEN_HAS_LANES 1
#define NHGEN_LANES_INLINE __attribute__((always_inline)) inline

// The vector arguments of these functions pass in AVX registers: GCC warns
// that the ABI differs from code built without AVX, which is why only the
// target kernels call them (after inlining).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace nhgen::lanes {

typedef double v4d __attribute__((vector_size(32)));
typedef double v8d __attribute__((vector_size(64)));

template <int W>
struct raw;
template <>
struct raw<4> {
  using type = v4d;
};
template <>
struct raw<8> {
  using type = v8d;
};

}  // namespace nhgen::lanes

// SLEEF 3.5's 1-ulp functions for AVX2 (d4) and AVX-512F (d8), declared here
// because sleef.h declares them only where the whole unit is compiled for them.
#define NHGEN_SLEEF_1(f)                                                                     \
  extern "C" nhgen::lanes::v4d Sleef_##f##d4_u10avx2(nhgen::lanes::v4d) __attribute__((const));    \
  extern "C" nhgen::lanes::v8d Sleef_##f##d8_u10avx512f(nhgen::lanes::v8d) __attribute__((const));
#define NHGEN_SLEEF_2(f)                                                                                   \
  extern "C" nhgen::lanes::v4d Sleef_##f##d4_u10avx2(nhgen::lanes::v4d, nhgen::lanes::v4d) __attribute__((const)); \
  extern "C" nhgen::lanes::v8d Sleef_##f##d8_u10avx512f(nhgen::lanes::v8d, nhgen::lanes::v8d)                    \
      __attribute__((const));
NHGEN_SLEEF_1(sin)
NHGEN_SLEEF_1(cos)
NHGEN_SLEEF_1(tan)
NHGEN_SLEEF_1(asin)
NHGEN_SLEEF_1(acos)
NHGEN_SLEEF_1(atan)
NHGEN_SLEEF_1(sinh)
NHGEN_SLEEF_1(cosh)
NHGEN_SLEEF_1(tanh)
NHGEN_SLEEF_1(exp)
NHGEN_SLEEF_1(log)
NHGEN_SLEEF_1(cbrt)
NHGEN_SLEEF_2(atan2)
NHGEN_SLEEF_2(pow)
#undef NHGEN_SLEEF_1
#undef NHGEN_SLEEF_2
// sin and cos of one argument in one call (SLEEF's Sleef___m256d_2 / Sleef___m512d_2: {sin, cos})
struct NhgenSleefPair4 {
  nhgen::lanes::v4d x, y;
};
struct NhgenSleefPair8 {
  nhgen::lanes::v8d x, y;
};
extern "C" NhgenSleefPair4 Sleef_sincosd4_u10avx2(nhgen::lanes::v4d) __attribute__((const));
extern "C" NhgenSleefPair8 Sleef_sincosd8_u10avx512f(nhgen::lanes::v8d) __attribute__((const));

namespace nhgen::lanes {

/// W doubles; converts from a double (every lane the same), as the scalar
/// code's constants and parameters must.
template <int W>
struct Lanes {
  using R = typename raw<W>::type;
  R v;
  NHGEN_LANES_INLINE Lanes() : v{} {}
  NHGEN_LANES_INLINE Lanes(double a) : v(R{} + a) {}  // NOLINT: implicit, as a double is
  NHGEN_LANES_INLINE explicit Lanes(R r) : v(r) {}
  NHGEN_LANES_INLINE double operator[](int l) const { return v[l]; }
  NHGEN_LANES_INLINE void set(int l, double a) { v[l] = a; }

  friend NHGEN_LANES_INLINE Lanes operator+(Lanes a, Lanes b) { return Lanes(a.v + b.v); }
  friend NHGEN_LANES_INLINE Lanes operator-(Lanes a, Lanes b) { return Lanes(a.v - b.v); }
  friend NHGEN_LANES_INLINE Lanes operator*(Lanes a, Lanes b) { return Lanes(a.v * b.v); }
  friend NHGEN_LANES_INLINE Lanes operator/(Lanes a, Lanes b) { return Lanes(a.v / b.v); }
  friend NHGEN_LANES_INLINE Lanes operator-(Lanes a) { return Lanes(-a.v); }
  NHGEN_LANES_INLINE Lanes& operator+=(Lanes b) {
    v += b.v;
    return *this;
  }
};

/// f of each lane: the functions whose scalar answer is exact, so that a lane
/// agrees with the scalar run to the bit.
template <int W, class F>
NHGEN_LANES_INLINE Lanes<W> each(Lanes<W> a, F f) {
  Lanes<W> r;
  for (int l = 0; l < W; ++l) r.v[l] = f(a.v[l]);
  return r;
}
template <int W, class F>
NHGEN_LANES_INLINE Lanes<W> each(Lanes<W> a, Lanes<W> b, F f) {
  Lanes<W> r;
  for (int l = 0; l < W; ++l) r.v[l] = f(a.v[l], b.v[l]);
  return r;
}

// The emitted code's std:: and nhgen:: calls, for lanes and (a constant
// subexpression of the parameters) for a double.
// (Templates, instantiated only inside the target kernels, so that GCC has no
// ABI of AVX arguments outside them to note.)
#define NHGEN_LANES_SLEEF_1(f)                                                  \
  NHGEN_LANES_INLINE double f(double a) { return std::f(a); }                   \
  template <int W>                                                              \
  NHGEN_LANES_INLINE Lanes<W> f(const Lanes<W>& a) {                            \
    if constexpr (W == 4) return Lanes<4>(Sleef_##f##d4_u10avx2(a.v));          \
    else return Lanes<8>(Sleef_##f##d8_u10avx512f(a.v));                        \
  }
#define NHGEN_LANES_SLEEF_2(f)                                                      \
  NHGEN_LANES_INLINE double f(double a, double b) { return std::f(a, b); }          \
  template <int W>                                                                  \
  NHGEN_LANES_INLINE Lanes<W> f(const Lanes<W>& a, const Lanes<W>& b) {             \
    if constexpr (W == 4) return Lanes<4>(Sleef_##f##d4_u10avx2(a.v, b.v));         \
    else return Lanes<8>(Sleef_##f##d8_u10avx512f(a.v, b.v));                       \
  }
NHGEN_LANES_SLEEF_1(sin)
NHGEN_LANES_SLEEF_1(cos)
NHGEN_LANES_SLEEF_1(tan)
NHGEN_LANES_SLEEF_1(asin)
NHGEN_LANES_SLEEF_1(acos)
NHGEN_LANES_SLEEF_1(atan)
NHGEN_LANES_SLEEF_1(sinh)
NHGEN_LANES_SLEEF_1(cosh)
NHGEN_LANES_SLEEF_1(tanh)
NHGEN_LANES_SLEEF_1(exp)
NHGEN_LANES_SLEEF_1(log)
NHGEN_LANES_SLEEF_2(atan2)
NHGEN_LANES_SLEEF_2(pow)
#undef NHGEN_LANES_SLEEF_1
#undef NHGEN_LANES_SLEEF_2
/// sin and cos of one argument (the emitted code's sin(a) and cos(a) of the
/// same a, fused by generator/emit/units.cpp's on_lanes).
template <class T>
struct SinCos {
  T sin, cos;
};
NHGEN_LANES_INLINE SinCos<double> sincos(double a) { return {std::sin(a), std::cos(a)}; }
template <int W>
NHGEN_LANES_INLINE SinCos<Lanes<W>> sincos(const Lanes<W>& a) {
  if constexpr (W == 4) {
    const NhgenSleefPair4 r = Sleef_sincosd4_u10avx2(a.v);
    return {Lanes<4>(r.x), Lanes<4>(r.y)};
  } else {
    const NhgenSleefPair8 r = Sleef_sincosd8_u10avx512f(a.v);
    return {Lanes<8>(r.x), Lanes<8>(r.y)};
  }
}
// a double beside lanes: broadcast
template <int W>
NHGEN_LANES_INLINE Lanes<W> atan2(Lanes<W> a, double b) { return atan2(a, Lanes<W>(b)); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> atan2(double a, Lanes<W> b) { return atan2(Lanes<W>(a), b); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> pow(Lanes<W> a, double b) { return pow(a, Lanes<W>(b)); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> pow(double a, Lanes<W> b) { return pow(Lanes<W>(a), b); }

#define NHGEN_LANES_EXACT_1(f, scalar)                                                  \
  NHGEN_LANES_INLINE double f(double a) { return scalar(a); }                           \
  template <int W>                                                                      \
  NHGEN_LANES_INLINE Lanes<W> f(Lanes<W> a) {                                           \
    return each(a, [](double s) { return scalar(s); });                                 \
  }
#define NHGEN_LANES_EXACT_2(f, scalar)                                                            \
  NHGEN_LANES_INLINE double f(double a, double b) { return scalar(a, b); }                        \
  template <int W>                                                                                \
  NHGEN_LANES_INLINE Lanes<W> f(Lanes<W> a, Lanes<W> b) {                                         \
    return each(a, b, [](double s, double t) { return scalar(s, t); });                           \
  }                                                                                               \
  template <int W>                                                                                \
  NHGEN_LANES_INLINE Lanes<W> f(Lanes<W> a, double b) { return f(a, Lanes<W>(b)); }               \
  template <int W>                                                                                \
  NHGEN_LANES_INLINE Lanes<W> f(double a, Lanes<W> b) { return f(Lanes<W>(a), b); }
NHGEN_LANES_EXACT_1(sgn, nhgen::sgn)
NHGEN_LANES_EXACT_1(sat, nhgen::sat)
NHGEN_LANES_EXACT_2(max2, nhgen::max2)
NHGEN_LANES_EXACT_2(min2, nhgen::min2)
#undef NHGEN_LANES_EXACT_1
#undef NHGEN_LANES_EXACT_2

// fabs and sqrt in one instruction each: the sign bit cleared, and vsqrtpd,
// which rounds correctly as sqrtsd does, so both agree with the scalar to the bit.
NHGEN_LANES_INLINE double fabs(double a) { return std::fabs(a); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> fabs(const Lanes<W>& a) {
  typedef long long bits __attribute__((vector_size(8 * W)));
  return Lanes<W>(reinterpret_cast<typename Lanes<W>::R>(reinterpret_cast<bits>(a.v) & 0x7fffffffffffffffLL));
}
NHGEN_LANES_INLINE double sqrt(double a) { return std::sqrt(a); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> sqrt(const Lanes<W>& a) {
  typename Lanes<W>::R r;
  __asm__("vsqrtpd %1, %0" : "=v"(r) : "v"(a.v));
  return Lanes<W>(r);
}

// nhgen::cube_root on lanes: SLEEF's cbrt where x > 0 (glibc's is a call into
// SSE code, which costs 3x in the middle of AVX code), the scalar's special values elsewhere.
NHGEN_LANES_INLINE double cube_root(double a) { return nhgen::cube_root(a); }
template <int W>
NHGEN_LANES_INLINE Lanes<W> cube_root(Lanes<W> a) {
  Lanes<W> c;
  if constexpr (W == 4) c = Lanes<4>(Sleef_cbrtd4_u10avx2(a.v));
  else c = Lanes<8>(Sleef_cbrtd8_u10avx512f(a.v));
  for (int l = 0; l < W; ++l) {
    const double x = a.v[l];
    if (!(x > 0))
      c.v[l] = x == 0 ? 0.0 : (x == -std::numeric_limits<double>::infinity() ? std::numeric_limits<double>::infinity()
                                                                             : std::numeric_limits<double>::quiet_NaN());
  }
  return c;
}

}  // namespace nhgen::lanes

#pragma GCC diagnostic pop
#else
#define NHGEN_LANES_INLINE inline
#endif

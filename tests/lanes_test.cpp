// runtime/nhgen/lanes.hpp: the math of a sweep's SIMD lanes against the scalar
// runtime's, on the instruction sets this CPU has (each test skips where it
// has not). Expectations from glibc's libm and the IEEE operations: SLEEF's
// 1-ulp functions within 2 ulp of glibc's (both within 1 ulp of the true
// value), the exact functions and the arithmetic to the bit, and
// nhgen::cube_root's special values (math.hpp) lane by lane.
#include "nhgen/lanes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#if NHGEN_HAS_LANES
namespace nhgen::lanes {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// How many doubles lie between a and b (0: equal; NaN against NaN: 0).
double ulps(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  if (a == b) return 0;
  const double scale = std::ldexp(1.0, std::ilogb(std::fmax(std::fabs(a), std::fabs(b))) - 52);
  return std::fabs(a - b) / scale;
}

// Inputs in blocks of W: the test's points, then their negatives.
std::vector<double> points() {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  std::vector<double> p = {0.0, -0.0, 1e-300, 0.5, 1.0, 1.5707963267948966, 2.0, 8.0, 27.0, 1e10};
  for (int i = 0; i < 398; ++i) p.push_back(d(gen));
  p.push_back(inf);
  p.push_back(-inf);
  while (p.size() % 8) p.push_back(0.25);
  return p;
}

// f on lanes of W, each block of the points, against g on each point: at most `tol` ulps apart.
// Everything that touches lanes is inlined into the target functions below
// (the vector arguments pass in AVX registers only there).
template <int W, class F, class G>
NHGEN_LANES_INLINE double worst(F f, G g, double lo = -inf) {
  const std::vector<double> p = points();
  double w = 0;
  for (size_t i = 0; i < p.size(); i += W) {
    Lanes<W> x;
    for (int l = 0; l < W; ++l) x.set(l, std::fmax(lo, p[i + static_cast<size_t>(l)]));
    const Lanes<W> y = f(x);
    for (int l = 0; l < W; ++l) w = std::fmax(w, ulps(y[l], g(x[l])));
  }
  return w;
}

template <int W>
NHGEN_LANES_INLINE void check_all() {
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sin(x); }, [](double x) { return std::sin(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return cos(x); }, [](double x) { return std::cos(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return tan(x); }, [](double x) { return std::tan(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sincos(x).sin; },
                     [](double x) { return std::sin(x); }),
            2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sincos(x).cos; },
                     [](double x) { return std::cos(x); }),
            2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return atan(x); }, [](double x) { return std::atan(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return exp(x); }, [](double x) { return std::exp(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return tanh(x); }, [](double x) { return std::tanh(x); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return log(x); }, [](double x) { return std::log(x); }, 0.0), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return atan2(x, 0.5); }, [](double x) { return std::atan2(x, 0.5); }), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return pow(x, 1.5); }, [](double x) { return std::pow(x, 1.5); }, 0.0), 2);
  EXPECT_LE(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return cube_root(x); }, [](double x) { return nhgen::cube_root(x); }), 2);
  // exact: to the bit
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sqrt(x); }, [](double x) { return std::sqrt(x); }, 0.0), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return fabs(x); }, [](double x) { return std::fabs(x); }), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sgn(x); }, [](double x) { return nhgen::sgn(x); }), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return sat(x); }, [](double x) { return nhgen::sat(x); }), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return min2(x, 0.5); }, [](double x) { return nhgen::min2(x, 0.5); }), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return max2(x, nan); }, [](double x) { return nhgen::max2(x, nan); }), 0);
  EXPECT_EQ(worst<W>([](Lanes<W> x) __attribute__((always_inline)) { return 2.0 * x - x / 3.0 + (-x); },
                     [](double x) { return 2.0 * x - x / 3.0 + (-x); }),
            0);
  // cube_root's special values, per lane: NaN below 0, +0 at -0, +inf at -inf (as pow(x, 1/3))
  Lanes<W> s;
  const double v[8] = {-8.0, -0.0, -inf, inf, 8.0, nan, 0.0, 1e-300};
  for (int l = 0; l < W; ++l) s.set(l, v[l]);
  const Lanes<W> c = cube_root(s);
  EXPECT_TRUE(std::isnan(c[0]));
  EXPECT_EQ(c[1], 0.0);
  EXPECT_FALSE(std::signbit(c[1]));
  EXPECT_EQ(c[2], inf);
  EXPECT_EQ(c[3], inf);
  if (W == 8) {
    EXPECT_EQ(c[4], 2.0);
    EXPECT_TRUE(std::isnan(c[5]));
    EXPECT_EQ(c[6], 0.0);
    EXPECT_NEAR(c[7], 1e-100, 1e-115);
  }
}

__attribute__((target("avx2"))) void check_avx2() { check_all<4>(); }
__attribute__((target("avx512f"))) void check_avx512() { check_all<8>(); }

TEST(Lanes, Avx2MathAgreesWithTheScalarRuntime) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
  check_avx2();
}

TEST(Lanes, Avx512MathAgreesWithTheScalarRuntime) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "no AVX-512F on this CPU";
  check_avx512();
}

}  // namespace
}  // namespace nhgen::lanes
#else
TEST(Lanes, NotOnThisCompiler) { GTEST_SKIP() << "SIMD lanes are GCC on x86-64 only"; }
#endif

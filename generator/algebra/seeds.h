// The seeds of nhgen's random choices.
//
// Every random choice of the symbolic work (sample points of probabilistic
// zero tests, of factorizations, of the sampled coordinate determinant, of the
// rank computation) derives from one seed: the one the LARC report states
// (`rank_seed` in JSON, "seed N" in text), LarcOptions::seed, set by
// `nhgen analyze --seed` and 1 otherwise (generate, synthesize and run use 1).
// Each use draws from a stream numbered below (the streams 5 and 7 share their
// numbers with two of the zero-set searches 1..8, which ask other questions of
// other expressions, so a shared sequence correlates nothing that matters). The
// loader's admissible fields always use the default seed (the loader has no --seed).
//
//     seed of stream k = k XOR splitmix64(seed - 1)
//
// splitmix64's finalizer maps 0 to 0, so the default seed 1 gives every stream
// its number itself: the fixed seeds these streams had before, unchanged results.
#pragma once
#include <cstdint>

namespace nhgen {

constexpr std::uint64_t kDefaultSeed = 1;

enum class SeedStream : std::uint64_t {
  kClassifyZero = 1,         // analysis/singular_set.cpp: does a singular factor vanish in the domain
  // 1..8 also: analysis/singular_set.cpp, the k-th search for a point on a zero set (point_on_zero_set)
  kChainedDeterminant = 5,  // transform/chained_form.cpp: det dPhi/dx sampled over the domain
  kConstraintRank = 7,       // analysis/constraints.cpp: the rank of the admissible distribution and its brackets
  kChainedRank = 11,         // transform/chained_form.cpp: rank_is, the rank of a distribution of the search
  kChainedInvolutive = 13,   // transform/chained_form.cpp: involutive, the brackets against the span
  kTrigFactorConstant = 17,  // algebra/trig_factor.cpp: the exact point giving a factorization's constant
  kTrigFactorAtoms = 23,     // algebra/trig_factor.cpp: points on the zero sets of trigonometric atoms
  kZeroTest = 12345,         // algebra/trig_form.cpp: 40-digit evaluation beyond the exact class
};

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) { return stream ^ splitmix64(seed - 1); }
constexpr std::uint64_t derive_seed(std::uint64_t seed, SeedStream stream) {
  return derive_seed(seed, static_cast<std::uint64_t>(stream));
}

static_assert(derive_seed(kDefaultSeed, SeedStream::kZeroTest) == 12345, "the default seed keeps the historic streams");

}  // namespace nhgen

// The "sc form": trigonometric expressions as rational functions of symbols.
//
// Every sin/cos/tan of an integer combination of symbols is expanded with the
// angle-sum formulas into polynomials of two symbols per angle, S_a = sin(a) and
// C_a = cos(a), where the angles a are independent linear forms (see angle_for). An expression then is a rational function over the states, the
// parameters and these symbols, on which GiNaC's normal() is exact. The only
// relations left are S_a^2 + C_a^2 = 1; reducing every S_a^2 to 1 - C_a^2 gives a
// normal form modulo them. Because Q[S, C]/(S^2 + C^2 - 1) is an integral domain,
// an expression is identically zero iff the reduced numerator is zero. This
// decides zero-equivalence for rational functions of sines and cosines of integer
// combinations of the variables (all systems of the thesis, the N-trailer car).
// Anything else (exp, sqrt, atan, sin of a product) stays as an opaque GiNaC
// function; zero tests involving those are backed by high-precision evaluation at
// random points and reported as probabilistic.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "algebra/seeds.h"
#include "algebra/structural_order.h"

namespace nhgen {

struct ZeroTest {
  bool zero = false;
  bool exact = true;  // false: decided by evaluation at `points` random points
  int points = 0;
};

class TrigForm {
 public:
  // seed: of the random points of zero tests beyond the exact class and of
  // factor_sc (algebra/seeds.h)
  explicit TrigForm(std::uint64_t seed = kDefaultSeed) : seed_(seed) {}
  std::uint64_t seed() const { return seed_; }

  struct Angle {
    GiNaC::ex arg;       // the angle, in the original variables
    GiNaC::symbol S, C;  // sin(arg), cos(arg)
    bool linear_base;    // arg is a basis linear form: independent of the others
  };

  // Original expression -> sc form.
  GiNaC::ex to_sc(const GiNaC::ex& e);
  // Registers the angles of all these expressions at once, simplest forms
  // first (single symbols before sums), so that the basis of angles covers the
  // others with integer coefficients where possible.
  void declare_angles(const std::vector<GiNaC::ex>& exprs);
  // sc form -> sin/cos of the original angles.
  GiNaC::ex from_sc(const GiNaC::ex& e) const;
  // Total derivative of an sc-form expression with respect to a variable.
  GiNaC::ex diff(const GiNaC::ex& e, const GiNaC::symbol& x);
  // normal() plus reduction modulo S^2 + C^2 = 1 (S^2 -> 1 - C^2); large
  // expressions of the exact class are first put over one denominator.
  GiNaC::ex canonical(const GiNaC::ex& e) const;
  // normal() plus the reduction, always.
  GiNaC::ex canonical_by_normal(const GiNaC::ex& e) const;
  // Reduction of a polynomial modulo the circle relations; `keep_cos` picks the
  // direction (S^2 -> 1 - C^2, or C^2 -> 1 - S^2).
  GiNaC::ex reduce_polynomial(const GiNaC::ex& p, bool keep_cos = true) const;
  // Exact in the exact class: the numerator over a common denominator (no
  // gcds), reduced, is zero; beyond it, evaluation at random points.
  ZeroTest is_zero(const GiNaC::ex& e) const;

  const std::vector<Angle>& angles() const { return angles_; }
  // How many zero tests so far were decided by evaluation rather than exactly
  // (reports say so).
  int probabilistic_tests() const { return probabilistic_tests_; }
  // Whether e uses anything beyond rational functions of the variables and the
  // angle symbols of linear bases (so that zero tests are exact).
  bool is_exact_class(const GiNaC::ex& e) const;
  // Symbols whose values determine an sc expression: the variables plus, for
  // each angle, the base symbol's S/C. Returns the angle index for S/C symbols.
  int angle_of_symbol(const GiNaC::symbol& s) const;

 private:
  std::uint64_t seed_;
  std::vector<Angle> angles_;
  mutable int probabilistic_tests_ = 0;
  StructuralMap<size_t> by_arg_;
  StructuralMap<size_t> by_symbol_;  // S or C -> angle

  // Angles are kept as the linear forms the model itself uses (theta0 - theta1
  // rather than its expansion), as long as those forms are linearly independent:
  // then they are independent coordinates and the circle reduction stays exact.
  // A form in their span with integer coefficients is expanded in them.
  std::vector<size_t> basis_;
  std::vector<StructuralMap<GiNaC::numeric>> basis_coeffs_;
  bool express_in_basis(const StructuralMap<GiNaC::numeric>& form,
                        std::vector<GiNaC::numeric>& k) const;
  size_t angle_for(const GiNaC::ex& arg, bool linear_base);
  std::pair<GiNaC::ex, GiNaC::ex> phasor(const GiNaC::ex& arg);  // (cos, sin)
  GiNaC::ex convert(const GiNaC::ex& e);
};

}  // namespace nhgen

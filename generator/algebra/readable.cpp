#include "algebra/readable.h"

#include "algebra/structural_order.h"

#include "algebra/expr_printer.h"
#include "algebra/trig_factor.h"

#include <optional>
#include <unordered_map>

namespace nhgen {
using namespace GiNaC;

namespace {

constexpr size_t kMaxTermsToFactor = 40;

// The numerator of N * D1^-k1 * ... (normal()'s quotients) read off the
// factors, when each factor is a polynomial: numer() would call normal(), a
// gcd of N and D, most of the time readable() spent on long chains.
std::optional<ex> quotient_numerator(const ex& sc) {
  if (!is_a<mul>(sc) && !is_a<power>(sc)) return std::nullopt;
  exvector factors = is_a<mul>(sc) ? exvector(sc.begin(), sc.end()) : exvector{sc};
  exvector num;
  for (const ex& f : factors) {
    const bool inverse = is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer() &&
                         ex_to<numeric>(f.op(1)).is_negative();
    if (!(inverse ? f.op(0) : f).info(info_flags::polynomial)) return std::nullopt;
    if (!inverse) num.push_back(f);
  }
  return expand(mul(num));
}

// Large expressions (inverse input maps of long chains) are shown as they are:
// polishing them costs more than everything else and makes them no easier to read.
bool too_big(const ex& sc) {
  const std::optional<ex> quick = quotient_numerator(sc);
  const ex num = quick ? *quick : sc.numer();
  return (is_a<add>(num) ? num.nops() : 1) > kMaxTermsToFactor;
}

size_t printed_size(const ex& e) { return to_spec_string(e).size(); }

ex pick_shorter(const ex& a, const ex& b) { return printed_size(b) < printed_size(a) ? b : a; }

// Cheap factoring for display: integer content, common monomials, and trial
// division by sin/cos of single angles and of angle sums and differences.
// (GiNaC's full factor() costs far more than the brackets themselves.)
ex light_factor(const ex& poly, const TrigForm& trig) {
  ex p = expand(poly);
  if (is_a<numeric>(p)) return p;
  ex out = 1;
  numeric content = p.integer_content();
  if (!content.is_zero() && !content.is_equal(1)) {
    out *= content;
    p = expand(p / content);
  }
  // common monomial factors
  StructuralSet syms;
  for (const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
    if (is_a<symbol>(*it)) syms.insert(*it);
  for (const ex& s : syms) {
    if (!p.is_polynomial(s)) continue;
    int low = p.ldegree(s);
    if (low > 0) {
      out *= pow(trig.from_sc(s), low);
      p = expand(p / pow(s, low));
    }
  }
  // trial division by angle-sum polynomials
  std::vector<ex> candidates;
  const auto& angles = trig.angles();
  for (size_t i = 0; i < angles.size(); ++i)
    for (size_t j = i + 1; j < angles.size(); ++j) {
      const auto& a = angles[i];
      const auto& b = angles[j];
      if (!(p.has(a.S) || p.has(a.C)) || !(p.has(b.S) || p.has(b.C))) continue;
      candidates.push_back(a.C * b.C + a.S * b.S);
      candidates.push_back(a.C * b.C - a.S * b.S);
      candidates.push_back(a.S * b.C - a.C * b.S);
      candidates.push_back(a.S * b.C + a.C * b.S);
    }
  for (const ex& c : candidates) {
    if (is_a<numeric>(p)) break;
    ex q;
    int k = 0;
    while (!is_a<numeric>(p) && divide(p, c, q)) {
      p = q;
      ++k;
    }
    if (k) out *= pow(readable_factor(c, trig), k);
  }
  if (!is_a<numeric>(p)) out *= readable_factor(p, trig);
  else out *= p;
  return out;
}

}  // namespace

ex readable_factor(const ex& sc_factor, const TrigForm& trig) {
  ex best_sc = sc_factor;
  ex best = trig.from_sc(sc_factor);
  const auto& angles = trig.angles();
  // try angle-sum recombination for each pair of angles present
  bool improved = true;
  while (improved) {
    improved = false;
    for (size_t i = 0; i < angles.size() && !improved; ++i) {
      for (size_t j = i + 1; j < angles.size() && !improved; ++j) {
        const auto& a = angles[i];
        const auto& b = angles[j];
        if (!(best_sc.has(a.S) || best_sc.has(a.C)) || !(best_sc.has(b.S) || best_sc.has(b.C))) continue;
        struct Cand {
          ex sc;
          ex orig;
        };
        const Cand cands[] = {
            {a.C * b.C + a.S * b.S, cos(a.arg - b.arg)},
            {a.C * b.C - a.S * b.S, cos(a.arg + b.arg)},
            {a.S * b.C - a.C * b.S, sin(a.arg - b.arg)},
            {a.S * b.C + a.C * b.S, sin(a.arg + b.arg)},
        };
        for (const Cand& c : cands) {
          ex q;
          if (!divide(expand(best_sc), c.sc, q)) continue;  // not a multiple
          ex rest = trig.from_sc(q);
          ex candidate = rest * c.orig;
          if (printed_size(candidate) < printed_size(best)) {
            best = candidate;
            best_sc = q * c.sc;
            improved = true;
            break;
          }
        }
      }
    }
  }
  return best;
}

ex readable_affine(const ex& sc, const std::vector<symbol>& inputs, const TrigForm& trig) {
  if (too_big(sc)) return trig.from_sc(sc);
  // sc = N/D with N affine in the inputs: coefficients without a gcd
  ex nd = sc.numer_denom();
  ex N = expand(nd.op(0)), D = nd.op(1);
  exvector terms;
  ex rest = N;
  for (const symbol& u : inputs) {
    ex coeff = N.coeff(u, 1);
    if (coeff.is_zero()) continue;
    terms.push_back(readable(coeff / D, trig) * u);
    rest -= coeff * u;
  }
  rest = expand(rest);
  if (!rest.is_zero()) terms.push_back(readable(rest / D, trig));
  return pick_shorter(readable(sc, trig), add(terms));
}

ex readable(const ex& sc, const TrigForm& trig) {
  if (is_a<numeric>(sc)) return sc;
  if (too_big(sc)) return trig.from_sc(sc);
  ex c = trig.canonical(sc);
  ex best = trig.from_sc(c);
  ex nd = c.numer_denom();
  // -N/-D: a leading minus distributed over the numerator
  best = pick_shorter(best, trig.from_sc(expand(-nd.op(0))) / trig.from_sc(-nd.op(1)));
  // the other reduction direction (keep sines)
  ex alt = normal(trig.reduce_polynomial(nd.op(0), false) / trig.reduce_polynomial(nd.op(1), false));
  best = pick_shorter(best, trig.from_sc(alt));
  // factored, with angle sums recombined
  auto terms = [](const ex& p) { return is_a<add>(p) ? p.nops() : 1; };
  if (terms(nd.op(0)) + terms(nd.op(1)) > kMaxTermsToFactor) return best;
  try {
    // each polynomial factored once: the candidates share denominators
    std::unordered_map<ex, ex, std::hash<ex>, ex_is_equal> factored;
    auto factor = [&](const ex& p) -> const ex& {
      auto it = factored.find(p);
      if (it == factored.end()) it = factored.emplace(p, light_factor(p, trig)).first;
      return it->second;
    };
    ex fac = factor(nd.op(0)) / factor(nd.op(1));
    best = pick_shorter(best, fac);
    ex alt_nd = alt.numer_denom();
    best = pick_shorter(best, factor(alt_nd.op(0)) / factor(alt_nd.op(1)));
    // sines kept in the numerator only: sin(a)^2/cos(a)^2 then prints as tan(a)^2
    ex mixed_num = trig.reduce_polynomial(nd.op(0), false);
    best = pick_shorter(best, factor(mixed_num) / factor(nd.op(1)));
  } catch (const std::exception&) {
    // non-polynomial input (sqrt, exp): keep the other forms
  }
  return best;
}

}  // namespace nhgen

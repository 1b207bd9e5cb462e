#include "algebra/readable.h"

#include "algebra/expr_printer.h"

namespace nhgen {
using namespace GiNaC;

namespace {

size_t printed_size(const ex& e) { return to_spec_string(e).size(); }

ex pick_shorter(const ex& a, const ex& b) { return printed_size(b) < printed_size(a) ? b : a; }

// Product of the irreducible factors of a polynomial, each made readable.
ex readable_product(const ex& poly, const TrigForm& trig) {
  ex f = factor(poly);
  ex out = 1;
  auto one = [&](const ex& g) -> ex {
    if (is_a<power>(g)) return pow(readable_factor(g.op(0), trig), g.op(1));
    if (is_a<numeric>(g)) return g;
    return readable_factor(g, trig);
  };
  if (is_a<mul>(f))
    for (size_t i = 0; i < f.nops(); ++i) out *= one(f.op(i));
  else
    out = one(f);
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
          ex q = trig.canonical(best_sc / c.sc);
          ex qd = q.denom();
          if (!is_a<numeric>(normal(qd))) continue;  // not a multiple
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

ex readable(const ex& sc, const TrigForm& trig) {
  if (is_a<numeric>(sc)) return sc;
  ex c = trig.canonical(sc);
  ex best = trig.from_sc(c);
  ex nd = c.numer_denom();
  // the other reduction direction (keep sines)
  ex alt = normal(trig.reduce_polynomial(nd.op(0), false) / trig.reduce_polynomial(nd.op(1), false));
  best = pick_shorter(best, trig.from_sc(alt));
  // factored, with angle sums recombined
  try {
    ex fac = readable_product(nd.op(0), trig) / readable_product(nd.op(1), trig);
    best = pick_shorter(best, fac);
  } catch (const std::exception&) {
    // factor() refuses non-polynomial input (sqrt, exp): keep the other forms
  }
  return best;
}

}  // namespace nhgen

#include "algebra/trig_factor.h"

#include "algebra/structural_order.h"

#include <map>
#include <random>

namespace nhgen {
using namespace GiNaC;

namespace {

constexpr size_t kMaxTermsToFactor = 60;

struct HalfAngle {
  std::vector<size_t> angle;  // indices into trig.angles() (linear bases)
  std::vector<symbol> t;
};

// total degree of p in (S_a, C_a)
int sc_degree(const ex& p, const TrigForm::Angle& a) {
  ex q = expand(p);
  int best = 0;
  auto term_degree = [&](const ex& term) {
    int d = 0;
    auto one = [&](const ex& f) {
      if (f.is_equal(a.S) || f.is_equal(a.C)) d += 1;
      else if (is_a<power>(f) && (f.op(0).is_equal(a.S) || f.op(0).is_equal(a.C)))
        d += static_cast<int>(ex_to<numeric>(f.op(1)).to_long());
    };
    if (is_a<mul>(term))
      for (size_t i = 0; i < term.nops(); ++i) one(term.op(i));
    else
      one(term);
    return d;
  };
  if (is_a<add>(q))
    for (size_t i = 0; i < q.nops(); ++i) best = std::max(best, term_degree(q.op(i)));
  else
    best = term_degree(q);
  return best;
}

// N(t) = p(t) * prod (1 + t^2)^w: a polynomial in the half-angle variables,
// built monomial by monomial (S^i C^j -> (2t)^i (1-t^2)^j (1+t^2)^(w-i-j)),
// which avoids a costly normal() of the whole substituted expression.
ex to_half_angle(const ex& p, const TrigForm& trig, const HalfAngle& h, std::vector<int>& w) {
  w.assign(h.angle.size(), 0);
  for (size_t k = 0; k < h.angle.size(); ++k) w[k] = sc_degree(p, trig.angles()[h.angle[k]]);
  ex q = expand(p);
  exvector terms;
  auto convert = [&](const ex& term) {
    ex r = term;
    for (size_t k = 0; k < h.angle.size(); ++k) {
      const auto& a = trig.angles()[h.angle[k]];
      const symbol& t = h.t[k];
      int i = r.degree(a.S), j = r.degree(a.C);
      r = r.subs(exmap{{a.S, 1}, {a.C, 1}});
      r *= pow(2 * t, i) * pow(1 - t * t, j) * pow(1 + t * t, w[k] - i - j);
    }
    terms.push_back(r);
  };
  if (is_a<add>(q))
    for (size_t i = 0; i < q.nops(); ++i) convert(q.op(i));
  else
    convert(q);
  return expand(add(terms));
}

// sc polynomial equal to N(t) / prod (1 + t^2)^e, needs deg_t N <= 2 e.
ex from_half_angle(const ex& N, const TrigForm& trig, const HalfAngle& h, const std::vector<int>& e) {
  ex r = expand(N);
  for (size_t k = 0; k < h.angle.size(); ++k) {
    const auto& a = trig.angles()[h.angle[k]];
    const symbol& t = h.t[k];
    ex acc = 0;
    int d = r.degree(t);
    for (int j = 0; j <= d; ++j) {
      ex c = r.coeff(t, j);
      if (c.is_zero()) continue;
      int i = j / 2, odd = j % 2;
      int rest = e[k] - i - odd;
      if (rest < 0) return ex();  // not representable: caller falls back
      acc += c * pow(a.S, odd) * pow(1 - a.C, i) * pow(1 + a.C, rest) / pow(2, e[k]);
    }
    r = expand(acc);
  }
  return r;
}

}  // namespace

std::optional<ex> divide_sc(const ex& p, const ex& d, const TrigForm& trig) {
  ex P = expand(p), D = expand(d);
  ex q;
  if (divide(P, D, q)) return q;  // already divisible as polynomials
  HalfAngle h;
  for (size_t i = 0; i < trig.angles().size(); ++i) {
    const auto& a = trig.angles()[i];
    if (a.linear_base && (P.has(a.S) || P.has(a.C) || D.has(a.S) || D.has(a.C))) {
      h.angle.push_back(i);
      h.t.push_back(symbol("t_" + std::to_string(i)));
    }
  }
  std::vector<int> wp, wd;
  ex Np = to_half_angle(P, trig, h, wp), Nd = to_half_angle(D, trig, h, wd);
  if (!divide(Np, Nd, q)) return std::nullopt;
  std::vector<int> e(h.t.size());
  for (size_t j = 0; j < h.t.size(); ++j) e[j] = wp[j] - wd[j];
  for (int x : e)
    if (x < 0) return std::nullopt;
  ex back = from_half_angle(q, trig, h, e);
  if (back.is_zero() && !P.is_zero()) return std::nullopt;
  if (!trig.is_zero(P - D * back).zero) return std::nullopt;
  return back;
}

namespace {

// One factorization in progress: P in sc form, N its half-angle numerator
// (what is left to factor) and the half-angle weights not yet accounted for.
struct Factoring {
  const TrigForm& trig;
  ex P, N;
  HalfAngle h;
  std::vector<int> weight;
  TrigFactorization out;

  TrigFactorization fallback() const {
    TrigFactorization f;
    f.factors.push_back({P, 1});
    return f;
  }

  // Trigonometric atoms (cos a, sin a, cos(a -+ b), sin(a -+ b)), each with
  // points on its zero set: an atom whose zero set P does not vanish on cannot
  // divide P, which one exact evaluation shows far faster than a division.
  struct Atom {
    ex sc;
    std::vector<exmap> zeros;
  };
  std::vector<Atom> candidate_atoms() const {
    std::mt19937 prng(static_cast<std::uint32_t>(derive_seed(trig.seed(), SeedStream::kTrigFactorAtoms)));
    auto rnd = [&]() {
      for (;;) {
        int a = static_cast<int>(prng() % 181) - 90, b = 29 + static_cast<int>(prng() % 60);
        if (a != 0 && a != b && a != -b) return numeric(a, b);
      }
    };
    exmap base;  // a random point for every other symbol and angle (symbols in the structural order)
    for (const symbol& x : structural_symbols(P))
      if (trig.angle_of_symbol(x) < 0) base[x] = rnd();
    for (size_t k = 0; k < h.angle.size(); ++k) {
      const auto& a = trig.angles()[h.angle[k]];
      numeric t = rnd();
      base[a.S] = 2 * t / (1 + t * t);
      base[a.C] = (1 - t * t) / (1 + t * t);
    }
    auto with = [&](std::initializer_list<std::pair<ex, ex>> kv) {
      exmap m = base;
      for (const auto& [k, v] : kv) m[k] = v;
      return m;
    };
    std::vector<Atom> atoms;
    for (size_t k = 0; k < h.angle.size(); ++k) {
      const auto& a = trig.angles()[h.angle[k]];
      atoms.push_back({a.C, {with({{a.C, 0}, {a.S, 1}}), with({{a.C, 0}, {a.S, -1}})}});
      atoms.push_back({a.S, {with({{a.S, 0}, {a.C, 1}}), with({{a.S, 0}, {a.C, -1}})}});
    }
    for (size_t k = 0; k < h.angle.size(); ++k)
      for (size_t l = k + 1; l < h.angle.size(); ++l) {
        const auto& a = trig.angles()[h.angle[k]];
        const auto& b = trig.angles()[h.angle[l]];
        ex Sa = base.at(a.S), Ca = base.at(a.C);
        // b on each component of the atom's zero set, given a
        atoms.push_back({a.C * b.C + a.S * b.S, {with({{b.S, Ca}, {b.C, -Sa}}), with({{b.S, -Ca}, {b.C, Sa}})}});
        atoms.push_back({a.C * b.C - a.S * b.S, {with({{b.S, Ca}, {b.C, Sa}}), with({{b.S, -Ca}, {b.C, -Sa}})}});
        atoms.push_back({a.S * b.C - a.C * b.S, {with({{b.S, Sa}, {b.C, Ca}}), with({{b.S, -Sa}, {b.C, -Ca}})}});
        atoms.push_back({a.S * b.C + a.C * b.S, {with({{b.S, -Sa}, {b.C, Ca}}), with({{b.S, Sa}, {b.C, -Ca}})}});
      }
    return atoms;
  }

  // Divides every atom that vanishes where P does out of N, as often as it goes.
  void divide_atoms() {
    for (const Atom& atom : candidate_atoms()) {
      bool vanishes = true;
      for (const exmap& z : atom.zeros) {
        ex v = N.is_zero() ? ex(0) : P.subs(z);
        vanishes = vanishes && v.is_zero();
      }
      if (!vanishes) continue;
      std::vector<int> wc;
      ex Nc = to_half_angle(atom.sc, trig, h, wc);
      int k = 0;
      ex q;
      while (!is_a<numeric>(N) && divide(N, Nc, q)) {
        N = q;
        ++k;
        for (size_t j = 0; j < weight.size(); ++j) weight[j] -= wc[j];
      }
      if (k) out.factors.push_back({atom.sc, k});
    }
  }

  // What is left, factored over Z when small, each piece mapped back with its
  // own weight; when the pieces of one trigonometric factor need more weight
  // than is left (cos(a - 2b) splits into two half-angle factors), the whole
  // remainder at once. False: no mapping back (the caller falls back).
  bool factor_rest() {
    std::vector<std::pair<ex, int>> rest;
    size_t terms = is_a<add>(N) ? N.nops() : 1;
    ex F = terms <= kMaxTermsToFactor ? factor(N) : N;
    auto take = [&](const ex& g) {
      if (is_a<numeric>(g)) return;
      if (is_a<power>(g) && is_a<numeric>(g.op(1))) rest.push_back({g.op(0), static_cast<int>(ex_to<numeric>(g.op(1)).to_long())});
      else rest.push_back({g, 1});
    };
    if (is_a<mul>(F))
      for (size_t i = 0; i < F.nops(); ++i) take(F.op(i));
    else
      take(F);
    std::vector<int> left = weight;
    std::vector<std::pair<ex, int>> mapped;
    bool ok = true;
    for (const auto& [g, k] : rest) {
      std::vector<int> e(h.t.size(), 0);
      for (size_t j = 0; j < h.t.size(); ++j) {
        e[j] = (g.degree(h.t[j]) + 1) / 2;
        left[j] -= k * e[j];
        ok = ok && left[j] >= 0;
      }
      ex back = ok ? from_half_angle(g, trig, h, e) : ex();
      ok = ok && !(back.is_zero() && !g.is_zero());
      mapped.push_back({back, k});
    }
    if (!ok) {
      ex whole = 1;
      mapped.clear();
      for (const auto& [g, k] : rest) {
        bool has_t = false;
        for (const symbol& t : h.t) has_t = has_t || g.has(t);
        if (has_t) whole *= pow(g, k);
        else mapped.push_back({g, k});  // free of angles: keeps its own place
      }
      left = weight;
      std::vector<int> e(h.t.size(), 0);
      whole = expand(whole);
      for (size_t j = 0; j < h.t.size(); ++j) {
        e[j] = (whole.degree(h.t[j]) + 1) / 2;
        left[j] -= e[j];
        if (left[j] < 0) return false;
      }
      ex back = from_half_angle(whole, trig, h, e);
      if (back.is_zero()) return false;
      mapped.push_back({back, 1});
    }
    for (const auto& f : mapped) out.factors.push_back(f);
    // leftover weight: factors 1 + cos a (zero at a = pi)
    for (size_t j = 0; j < h.t.size(); ++j)
      if (left[j] > 0) out.factors.push_back({1 + trig.angles()[h.angle[j]].C, left[j]});
    return true;
  }

  // Each factor without its integer content and in its canonical sign, the
  // factors in the structural order; the constant from one exact point, then
  // an exact check of the identity. False: the check failed.
  bool normalise_and_check() {
    for (auto& [g, k] : out.factors) {
      ex gg = expand(g);
      numeric c = gg.integer_content();
      if (!c.is_zero() && !c.is_equal(1)) g = expand(gg / c);
      // the sign factor() gave follows its hash order: canonical instead (the
      // constant below takes the sign)
      if (!sum_sign_is_canonical(g)) g = expand(-g);
    }
    std::stable_sort(out.factors.begin(), out.factors.end(), [](const auto& a, const auto& b) {
      if (int c = structural_compare(a.first, b.first)) return c < 0;
      return a.second < b.second;
    });
    ex prod = 1;
    for (const auto& [f, k] : out.factors) prod *= pow(f, k);
    exmap pt;
    std::mt19937 rng(static_cast<std::uint32_t>(derive_seed(trig.seed(), SeedStream::kTrigFactorConstant)));
    const std::vector<symbol> syms = structural_symbols(P);
    for (int attempt = 0; attempt < 5; ++attempt) {
      for (const symbol& s : syms) pt[s] = numeric(static_cast<int>(rng() % 181) - 90, 37 + static_cast<int>(rng() % 50));
      for (size_t j = 0; j < h.t.size(); ++j) {
        const auto& a = trig.angles()[h.angle[j]];
        numeric t(static_cast<int>(rng() % 181) - 90, 41 + static_cast<int>(rng() % 50));
        pt[a.S] = 2 * t / (1 + t * t);
        pt[a.C] = (1 - t * t) / (1 + t * t);
      }
      ex den = prod.subs(pt);
      if (den.is_zero()) continue;
      out.constant = P.subs(pt) / den;
      break;
    }
    if (!is_a<numeric>(out.constant) || !trig.is_zero(P - out.constant * prod).zero) return false;
    out.verified = true;
    return true;
  }
};

}  // namespace

TrigFactorization factor_sc(const ex& polynomial, const TrigForm& trig) {
  Factoring f{trig, expand(polynomial), 0, {}, {}, {}};
  if (is_a<numeric>(f.P)) {
    f.out.constant = f.P;
    f.out.verified = true;
    return f.out;
  }
  for (size_t i = 0; i < trig.angles().size(); ++i) {
    const auto& a = trig.angles()[i];
    if (a.linear_base && (f.P.has(a.S) || f.P.has(a.C))) {
      f.h.angle.push_back(i);
      f.h.t.push_back(symbol("t_" + std::to_string(i)));
    }
  }
  for (size_t i = 0; i < trig.angles().size(); ++i)
    if (!trig.angles()[i].linear_base && (f.P.has(trig.angles()[i].S) || f.P.has(trig.angles()[i].C)))
      return f.fallback();
  f.N = to_half_angle(f.P, trig, f.h, f.weight);
  f.divide_atoms();
  if (!f.factor_rest() || !f.normalise_and_check()) return f.fallback();
  return f.out;
}

}  // namespace nhgen

#include "algebra/trig_form.h"

#include "algebra/work_limits.h"

#include <functional>
#include <algorithm>
#include <random>

#include "algebra/internal_error.h"

namespace nhgen {
using namespace GiNaC;

namespace {

// (cos(k a), sin(k a)) from (C, S) = (cos a, sin a), by de Moivre.
std::pair<ex, ex> multiple_angle(const ex& C, const ex& S, long k) {
  bool neg = k < 0;
  long m = neg ? -k : k;
  ex re = 0, im = 0;
  numeric binom(1);
  for (long j = 0; j <= m; ++j) {
    if (j > 0) binom = binom * numeric(m - j + 1) / numeric(j);
    ex term = binom * pow(C, m - j) * pow(S, j);
    switch (j % 4) {
      case 0: re += term; break;
      case 1: im += term; break;
      case 2: re -= term; break;
      case 3: im -= term; break;
    }
  }
  return {re, neg ? -im : im};
}

bool has_function_call(const ex& e) {
  if (is_a<function>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_function_call(e.op(i))) return true;
  return false;
}

// e as num / prod base^k with the bases (polynomials, their monomial factors
// apart) combined by their largest powers and no gcd taken: enough to decide
// zero, since Q[x, S, C]/(S^2 + C^2 - 1) is an integral domain and no base is
// zero. normal() would find the gcds at every sum, most of a zero test's time.
struct Fraction {
  ex num;
  StructuralMap<long> den;
};

// base^k into the denominator (num: the numeric content's inverse)
void divide_by(Fraction& f, const ex& base, long k) {
  if (is_a<numeric>(base)) {
    f.num = f.num * pow(base, -k);
  } else if (is_a<mul>(base)) {
    for (size_t i = 0; i < base.nops(); ++i) divide_by(f, base.op(i), k);
  } else if (is_a<power>(base) && is_a<numeric>(base.op(1)) && ex_to<numeric>(base.op(1)).is_pos_integer()) {
    divide_by(f, base.op(0), k * ex_to<numeric>(base.op(1)).to_long());
  } else {
    f.den[base] += k;
  }
}

Fraction fraction_of(const ex& e) {
  Fraction f;
  if (is_a<add>(e)) {
    std::vector<Fraction> parts;
    for (size_t i = 0; i < e.nops(); ++i) parts.push_back(fraction_of(e.op(i)));
    for (const Fraction& p : parts)
      for (const auto& [b, k] : p.den) f.den[b] = std::max(f.den[b], k);
    exvector terms;
    for (const Fraction& p : parts) {
      ex t = p.num;
      for (const auto& [b, k] : f.den) {
        const auto it = p.den.find(b);
        const long missing = k - (it == p.den.end() ? 0 : it->second);
        if (missing > 0) t = t * pow(b, missing);
      }
      terms.push_back(t);
    }
    f.num = expand(add(terms));
  } else if (is_a<mul>(e)) {
    exvector factors;
    for (size_t i = 0; i < e.nops(); ++i) {
      Fraction p = fraction_of(e.op(i));
      factors.push_back(p.num);
      for (const auto& [b, k] : p.den) f.den[b] += k;
    }
    f.num = expand(mul(factors));
  } else if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()) {
    const long k = ex_to<numeric>(e.op(1)).to_long();
    const Fraction b = fraction_of(e.op(0));
    if (k >= 0) {
      f.num = expand(pow(b.num, k));
      for (const auto& [base, j] : b.den) f.den[base] = j * k;
    } else {
      exvector factors;
      for (const auto& [base, j] : b.den) factors.push_back(pow(base, -j * k));
      f.num = expand(mul(factors));
      divide_by(f, b.num, -k);
    }
  } else {
    f.num = e;  // a symbol or a number
  }
  check_work(f.num);
  return f;
}

}  // namespace

size_t TrigForm::angle_for(const ex& arg, bool linear_base) {
  auto it = by_arg_.find(arg);
  if (it != by_arg_.end()) return it->second;
  std::string tag = is_a<symbol>(arg) ? ex_to<symbol>(arg).get_name() : std::to_string(angles_.size());
  Angle a{arg, symbol("S_" + tag), symbol("C_" + tag), linear_base};
  angles_.push_back(a);
  size_t idx = angles_.size() - 1;
  by_arg_[arg] = idx;
  by_symbol_[a.S] = idx;
  by_symbol_[a.C] = idx;
  return idx;
}

int TrigForm::angle_of_symbol(const symbol& s) const {
  auto it = by_symbol_.find(s);
  return it == by_symbol_.end() ? -1 : static_cast<int>(it->second);
}

// Coefficients of a linear form over its symbols; false if not linear with
// rational coefficients. `constant` receives the symbol-free part.
static bool linear_coefficients(const ex& arg, StructuralMap<numeric>& coeffs, ex& constant) {
  StructuralSet syms;
  for (const_preorder_iterator it = arg.preorder_begin(); it != arg.preorder_end(); ++it)
    if (is_a<symbol>(*it)) syms.insert(*it);
  if (has_function_call(arg)) return false;
  constant = arg;
  for (const ex& s : syms) {
    const symbol& x = ex_to<symbol>(s);
    if (!arg.is_polynomial(x) || arg.degree(x) != 1) return false;
    ex c = arg.coeff(x, 1);
    if (!is_a<numeric>(c) || !ex_to<numeric>(c).is_rational()) return false;
    coeffs[x] = ex_to<numeric>(c);
    constant = constant.coeff(x, 0);
  }
  return true;
}

bool TrigForm::express_in_basis(const StructuralMap<numeric>& form, std::vector<numeric>& k) const {
  // solve sum_b k_b basis_b = form over Q by Gaussian elimination
  std::vector<ex> vars;
  for (const auto& [x, c] : form) vars.push_back(x);
  for (size_t b : basis_)
    for (const auto& entry : basis_coeffs_[b]) {
      const ex& x = entry.first;  // not a structured binding: C++17 lambdas cannot capture one (clang)
      if (std::find_if(vars.begin(), vars.end(), [&](const ex& v) { return v.is_equal(x); }) == vars.end()) vars.push_back(x);
    }
  const size_t nb = basis_.size(), nv = vars.size();
  // rows: variables; columns: basis forms, then the target
  std::vector<std::vector<numeric>> M(nv, std::vector<numeric>(nb + 1, 0));
  for (size_t r = 0; r < nv; ++r) {
    for (size_t b = 0; b < nb; ++b) {
      auto it = basis_coeffs_[basis_[b]].find(vars[r]);
      if (it != basis_coeffs_[basis_[b]].end()) M[r][b] = it->second;
    }
    auto it = form.find(vars[r]);
    if (it != form.end()) M[r][nb] = it->second;
  }
  std::vector<int> pivot_col;
  size_t row = 0;
  for (size_t c = 0; c < nb && row < nv; ++c) {
    size_t p = row;
    while (p < nv && M[p][c].is_zero()) ++p;
    if (p == nv) continue;
    std::swap(M[p], M[row]);
    numeric inv = 1 / M[row][c];
    for (auto& v : M[row]) v *= inv;
    for (size_t r = 0; r < nv; ++r)
      if (r != row && !M[r][c].is_zero()) {
        numeric f = M[r][c];
        for (size_t j = 0; j <= nb; ++j) M[r][j] -= f * M[row][j];
      }
    pivot_col.push_back(static_cast<int>(c));
    ++row;
  }
  for (size_t r = row; r < nv; ++r)
    if (!M[r][nb].is_zero()) return false;  // not in the span
  k.assign(nb, 0);
  for (size_t r = 0; r < pivot_col.size(); ++r) k[pivot_col[r]] = M[r][nb];
  return true;
}

std::pair<ex, ex> TrigForm::phasor(const ex& raw_arg) {
  ex arg = expand(raw_arg);
  StructuralMap<numeric> coeffs;
  ex constant;
  if (!linear_coefficients(arg, coeffs, constant)) {
    const Angle& a = angles_[angle_for(arg, false)];
    return {a.C, a.S};
  }
  ex re = 1, im = 0;
  auto times = [&](const ex& c, const ex& s) {
    ex nre = re * c - im * s;
    ex nim = re * s + im * c;
    re = nre;
    im = nim;
  };
  if (!coeffs.empty()) {
    std::vector<numeric> k;
    if (!express_in_basis(coeffs, k)) {
      // a new independent angle: the linear form itself, with a positive
      // leading coefficient so that a - b and b - a share one angle
      ex form = arg - constant;
      // the alphabetically first symbol prints first: make its coefficient positive
      auto first = coeffs.begin();
      for (auto it = coeffs.begin(); it != coeffs.end(); ++it)
        if (ex_to<symbol>(it->first).get_name() < ex_to<symbol>(first->first).get_name()) first = it;
      numeric lead = first->second;
      bool flip = lead.is_negative();
      if (flip) {
        form = expand(-form);
        for (auto& [x, c] : coeffs) c = -c;
      }
      size_t idx = angle_for(form, true);
      basis_.push_back(idx);
      if (basis_coeffs_.size() <= idx) basis_coeffs_.resize(idx + 1);
      basis_coeffs_[idx] = coeffs;
      const Angle& a = angles_[idx];
      times(a.C, flip ? ex(-a.S) : ex(a.S));
    } else {
      bool integral = true;
      for (const numeric& c : k) integral = integral && c.is_integer();
      if (integral) {
        for (size_t b = 0; b < k.size(); ++b) {
          if (k[b].is_zero()) continue;
          const Angle& a = angles_[basis_[b]];
          auto [c, s] = multiple_angle(a.C, a.S, k[b].to_long());
          times(c, s);
        }
      } else {
        const Angle& a = angles_[angle_for(arg - constant, false)];
        times(a.C, a.S);
      }
    }
  }
  if (!constant.is_zero()) {
    ex c = cos(constant).eval(), s = sin(constant).eval();
    if (has_function_call(c) || has_function_call(s)) {
      const Angle& a = angles_[angle_for(constant, false)];
      times(a.C, a.S);
    } else {
      times(c, s);
    }
  }
  return {expand(re), expand(im)};
}

namespace {
struct ConvertMap : map_function {
  explicit ConvertMap(std::function<ex(const ex&)> f) : f_(std::move(f)) {}
  ex operator()(const ex& e) override { return f_(e); }
  std::function<ex(const ex&)> f_;
};
}  // namespace

ex TrigForm::convert(const ex& e) {
  if (is_ex_the_function(e, sin)) return phasor(e.op(0)).second;
  if (is_ex_the_function(e, cos)) return phasor(e.op(0)).first;
  if (is_ex_the_function(e, tan)) {
    auto [c, s] = phasor(e.op(0));
    return s / c;
  }
  if (e.nops() == 0) return e;
  ConvertMap m([this](const ex& x) { return convert(x); });
  return e.map(m);
}

void TrigForm::declare_angles(const std::vector<ex>& exprs) {
  std::vector<ex> forms;
  for (const ex& e : exprs)
    for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_ex_the_function(*it, sin) || is_ex_the_function(*it, cos) || is_ex_the_function(*it, tan)) {
        StructuralMap<numeric> coeffs;
        ex constant;
        if (linear_coefficients(expand(it->op(0)), coeffs, constant) && !coeffs.empty())
          forms.push_back(expand(it->op(0) - constant));
      }
  auto symbols_in = [](const ex& f) {
    size_t k = 0;
    for (const_preorder_iterator it = f.preorder_begin(); it != f.preorder_end(); ++it) k += is_a<symbol>(*it);
    return k;
  };
  // ties in the structural order, not in the order the traversal met them
  // (GiNaC's operand order): which forms become the basis depends on it
  std::stable_sort(forms.begin(), forms.end(), [&](const ex& a, const ex& b) {
    const size_t na = symbols_in(a), nb = symbols_in(b);
    if (na != nb) return na < nb;
    return structural_compare(a, b) < 0;
  });
  for (const ex& f : forms) phasor(f);
}

ex TrigForm::to_sc(const ex& e) {
  declare_angles({e});
  return convert(e);
}

ex TrigForm::from_sc(const ex& e) const {
  exmap m;
  for (const Angle& a : angles_) {
    if (!e.has(a.S) && !e.has(a.C)) continue;
    m[a.S] = sin(a.arg);
    m[a.C] = cos(a.arg);
  }
  return m.empty() ? e : e.subs(m);
}

ex TrigForm::diff(const ex& e, const symbol& x) {
  ex r = e.diff(x);
  // by index, and a copy of the angle: to_sc() below may append to angles_
  // (the derivative of a nested argument brings new angles), which reallocates
  for (size_t i = 0; i < angles_.size(); ++i) {
    const Angle a = angles_[i];
    if (!a.arg.has(x)) continue;
    bool hs = e.has(a.S), hc = e.has(a.C);
    if (!hs && !hc) continue;
    ex darg = a.linear_base ? a.arg.diff(x) : to_sc(a.arg.diff(x));
    ex d = 0;
    if (hs) d += e.diff(a.S) * a.C;
    if (hc) d -= e.diff(a.C) * a.S;
    r += d * darg;
  }
  return r;
}

ex TrigForm::reduce_polynomial(const ex& p, bool keep_cos) const {
  ex r = expand(p);
  for (const Angle& a : angles_) {
    const symbol& drop = keep_cos ? a.S : a.C;   // power to reduce
    const symbol& keep = keep_cos ? a.C : a.S;
    if (!r.has(drop)) continue;
    auto reduce_term = [&](const ex& term) -> ex {
      // exponent of `drop` among the term's top-level factors
      ex factors = is_a<mul>(term) ? term : ex(lst{term});
      long k = 0;
      for (size_t i = 0; i < factors.nops(); ++i) {
        const ex& f = is_a<mul>(term) ? term.op(i) : term;
        if (f.is_equal(drop)) k += 1;
        else if (is_a<power>(f) && f.op(0).is_equal(drop) && is_a<numeric>(f.op(1)) &&
                 ex_to<numeric>(f.op(1)).is_pos_integer())
          k += ex_to<numeric>(f.op(1)).to_long();
      }
      if (k < 2) return term;
      long half = k / 2;
      return term / pow(drop, 2 * half) * pow(1 - keep * keep, half);
    };
    ex acc = 0;
    if (is_a<add>(r)) {
      exvector terms;
      for (size_t i = 0; i < r.nops(); ++i) terms.push_back(reduce_term(r.op(i)));
      acc = add(terms);
    } else {
      acc = reduce_term(r);
    }
    r = expand(acc);
  }
  return r;
}

ex TrigForm::canonical_by_normal(const ex& e) const {
  check_work(e);
  ex nd = e.numer_denom();  // normal() once: numer_denom() normalizes itself
  ex n = nd.op(0), d = nd.op(1);
  check_work(nd);
  ex rn = reduce_polynomial(n), rd = reduce_polynomial(d);
  bool changed = !rn.is_equal(expand(n)) || !rd.is_equal(expand(d));
  if (!changed) return n / d;
  if (rn.is_zero()) return 0;
  return normal(rn / rd);
}

// Past this many nodes canonical() first brings e over a common denominator
// without gcds (fraction_of) and reduces the numerator: normal() then sees one
// quotient instead of a sum of them. Below it normal() alone is faster (the
// Lie brackets of the LARC check, measured on the car with 5 trailers: the
// head's input coefficients, about 10^5 nodes, 3x faster; brackets of a few
// hundred nodes 20 % slower).
constexpr size_t kFractionFirstNodes = 10000;

ex TrigForm::canonical(const ex& e) const {
  if (expression_nodes(e, kFractionFirstNodes) <= kFractionFirstNodes || !is_exact_class(e))
    return canonical_by_normal(e);
  check_work(e);
  const Fraction f = fraction_of(e);
  const ex rn = reduce_polynomial(f.num);
  if (rn.is_zero()) return 0;
  exvector den;
  for (const auto& [b, k] : f.den) den.push_back(pow(b, k));
  return canonical_by_normal(rn / mul(den));
}

bool TrigForm::is_exact_class(const ex& e) const {
  for (const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (is_a<function>(*it)) return false;
    if (is_a<power>(*it) && is_a<numeric>(it->op(1)) && !ex_to<numeric>(it->op(1)).is_integer()) return false;
    if (is_a<symbol>(*it)) {
      int a = angle_of_symbol(ex_to<symbol>(*it));
      if (a >= 0 && !angles_[a].linear_base) {
        // constant angles (sin 1) and non-integer multiples are still exact only
        // if the argument is a plain multiple of one symbol; report probabilistic
        return false;
      }
    }
  }
  return true;
}

ZeroTest TrigForm::is_zero(const ex& e) const {
  ZeroTest z;
  if (is_exact_class(e)) {  // decided exactly, without normal()'s gcds
    z.zero = reduce_polynomial(fraction_of(e).num).is_zero();
    return z;
  }
  ex nd = e.numer_denom();
  ex n = reduce_polynomial(nd.op(0));
  if (n.is_zero()) {
    z.zero = true;
    z.exact = true;
    return z;
  }
  if (is_exact_class(n)) {
    z.zero = false;
    return z;
  }
  // Beyond the exact class: evaluate at random points, 40 digits.
  z.exact = false;
  ex orig = from_sc(n);
  StructuralSet syms;
  for (const_preorder_iterator it = orig.preorder_begin(); it != orig.preorder_end(); ++it)
    if (is_a<symbol>(*it)) syms.insert(*it);
  std::mt19937_64 rng(derive_seed(seed_, SeedStream::kZeroTest));
  std::uniform_int_distribution<int> dist(-900, 900);
  Digits = 40;
  numeric tiny(1);
  for (int k = 0; k < 20; ++k) tiny /= 10;
  bool all_small = true;
  const int points = 6;
  int evaluated = 0;
  for (int p = 0; p < points; ++p) {
    exmap m;
    for (const ex& s : syms) m[s] = numeric(dist(rng), 617) + numeric(1, 7);
    ex v;
    try {
      v = evalf(orig.subs(m));
    } catch (const std::exception&) {
      continue;  // a pole at this point: try the next one
    }
    ++evaluated;
    if (!is_a<numeric>(v) || abs(ex_to<numeric>(v)) > tiny) {
      all_small = false;
      break;
    }
  }
  Digits = 17;
  ++probabilistic_tests_;
  z.zero = all_small && evaluated > 0;  // no point evaluated: not shown to be zero
  z.points = evaluated;
  return z;
}

}  // namespace nhgen

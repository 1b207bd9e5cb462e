#include "transform/chained_form.h"

#include "algebra/structural_order.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <functional>
#include <set>

#include "algebra/determinant.h"
#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/lie.h"
#include "algebra/readable.h"
#include "algebra/seeds.h"
#include "algebra/trig_form.h"
#include "eval/compiled_expr.h"

namespace nhgen {
using namespace GiNaC;

namespace {

// Everything the construction shares: the sc algebra of one system.
struct Context {
  const Spec& sys;
  TrigForm trig;
  FieldCalculus calc;
  VectorField drift;
  std::vector<VectorField> g;
  SourceLocation where;

  Context(const Spec& s, const SourceLocation& w, std::uint64_t seed)
      : sys(s), trig(seed), calc(trig, s.state), where(w) {
    std::vector<ex> all(s.drift.begin(), s.drift.end());
    for (const auto& f : s.input_fields) all.insert(all.end(), f.begin(), f.end());
    trig.declare_angles(all);
    drift = calc.to_sc(s.drift);
    for (const auto& f : s.input_fields) g.push_back(calc.to_sc(f));
  }
  bool zero(const ex& e) const { return e.is_zero() || trig.is_zero(e).zero; }
  std::string show(const ex& sc) const { return to_spec_string(readable(sc, trig)); }
  [[noreturn]] void fail(const std::string& msg) const { throw SpecError(where, "chained_form", msg); }
};

bool rank_is(Context& c, const std::vector<VectorField>& cols, size_t expected, size_t n) {
  std::vector<ex> comps;
  for (const auto& f : cols) comps.insert(comps.end(), f.begin(), f.end());
  PointSampler sampler(c.trig, c.sys.state, c.sys.parameter_values(), derive_seed(c.trig.seed(), SeedStream::kChainedRank));
  size_t best = 0;
  const size_t most = std::min(cols.size(), n);  // the largest rank these columns can have
  int overflowed = 0;
  for (int p = 0; p < 3; ++p) {
    SamplePoint pt = sampler.draw(comps);
    std::vector<NumericColumn> num;
    try {
      for (const auto& f : cols) num.push_back(evaluate_field(f, pt));
    } catch (const std::domain_error&) {
      continue;
    } catch (const EvaluationOverflow&) {
      ++overflowed;
      continue;
    }
    best = std::max(best, rank_of(num, n));
    if (best == expected && expected == most) return true;  // no later point can change the answer
  }
  // a rank short of `expected` is only known where no point overflowed
  if (best < expected && overflowed > 0)
    throw EvaluationOverflow("chained form: the fields' values at the sample points leave the 40-digit floating-point "
                             "range, so the rank of a distribution cannot be decided");
  return best == expected;
}

// Involutive iff every bracket of two fields stays in their span. Brackets are
// evaluated at exact sample points from unsimplified derivatives: the rank test
// needs their values, not their simplified symbolic form.
bool involutive(Context& c, const std::vector<VectorField>& d) {
  const size_t n = c.sys.n();
  if (!rank_is(c, d, d.size(), n)) return false;
  std::vector<ex> comps;
  for (const auto& f : d) comps.insert(comps.end(), f.begin(), f.end());
  // derivatives once per field
  std::vector<std::vector<std::vector<ex>>> jac(d.size());
  for (size_t k = 0; k < d.size(); ++k) {
    jac[k].assign(n, std::vector<ex>(n));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) jac[k][i][j] = d[k][i].is_zero() ? ex(0) : c.trig.diff(d[k][i], c.sys.state[j]);
  }
  PointSampler sampler(c.trig, c.sys.state, c.sys.parameter_values(),
                       derive_seed(c.trig.seed(), SeedStream::kChainedInvolutive));
  int evaluated = 0, overflowed = 0;
  for (int p = 0; p < 2; ++p) {
    SamplePoint pt = sampler.draw(comps);
    if (pt.overflowed) {
      ++overflowed;
      continue;
    }
    auto at = [&](const ex& e) {
      DigitsScope digits(40);
      ex v = e.is_zero() ? ex(0) : value_at(e, pt.values);
      if (!is_a<numeric>(v)) v = evalf(v);
      if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) throw std::domain_error("not defined at the point");
      return ex_to<numeric>(v);
    };
    std::vector<NumericColumn> cols;
    std::vector<std::vector<numeric>> dv(d.size(), std::vector<numeric>(n));
    std::vector<std::vector<std::vector<numeric>>> jv(d.size(), std::vector<std::vector<numeric>>(n, std::vector<numeric>(n)));
    try {
      for (size_t k = 0; k < d.size(); ++k) {
        for (size_t i = 0; i < n; ++i) {
          dv[k][i] = at(d[k][i]);
          for (size_t j = 0; j < n; ++j) jv[k][i][j] = at(jac[k][i][j]);
        }
        cols.push_back(dv[k]);
      }
    } catch (const EvaluationOverflow&) {
      ++overflowed;
      continue;
    } catch (const std::exception&) {
      continue;  // a pole at this point
    }
    ++evaluated;
    size_t base = rank_of(cols, n);
    for (size_t a = 0; a < d.size(); ++a)
      for (size_t b = a + 1; b < d.size(); ++b) {
        NumericColumn br(n, 0);
        for (size_t i = 0; i < n; ++i)
          for (size_t j = 0; j < n; ++j) br[i] += jv[b][i][j] * dv[a][j] - jv[a][i][j] * dv[b][j];
        cols.push_back(br);
      }
    if (rank_of(cols, n) > base) return false;
  }
  // involutive only where a point was evaluated: none is no evidence
  if (evaluated == 0 && overflowed > 0)
    throw EvaluationOverflow("chained form: the fields' values at the sample points leave the 40-digit floating-point "
                             "range, so whether a distribution is involutive cannot be decided");
  return true;
}

MurraySastry murray_sastry(Context& c, const ex& h1, const ex& h2, const VectorField& g1n, const VectorField& g2) {
  MurraySastry ms;
  const size_t n = c.sys.n();
  // the conditions are implied by a verified transformation; as an independent
  // cross-check they are computed where that is cheap (n <= 6)
  if (c.sys.m() != 2 || c.sys.has_drift() || n < 3 || n > 6) return ms;
  ms.applies = true;
  std::vector<VectorField> ads{g2};
  for (size_t k = 1; k + 1 < n; ++k) ads.push_back(c.calc.bracket(g1n, ads.back()));
  std::vector<VectorField> d0{g1n};
  d0.insert(d0.end(), ads.begin(), ads.end());
  std::vector<VectorField> d1 = ads;                                    // g2 .. ad^(n-2) g2
  std::vector<VectorField> d2(ads.begin(), ads.end() - 1);              // g2 .. ad^(n-3) g2
  ms.delta0_full_rank = rank_is(c, d0, n, n);
  ms.delta1_involutive = involutive(c, d1);
  ms.delta2_involutive = involutive(c, d2);
  ms.h1_annihilates_delta1 = true;
  for (const auto& f : d1) ms.h1_annihilates_delta1 = ms.h1_annihilates_delta1 && c.zero(c.calc.lie_derivative_unsimplified(h1, f));
  ms.h2_annihilates_delta2 = true;
  for (const auto& f : d2) ms.h2_annihilates_delta2 = ms.h2_annihilates_delta2 && c.zero(c.calc.lie_derivative_unsimplified(h2, f));
  VectorField dh1, dh2;
  for (const symbol& x : c.sys.state) {
    dh1.push_back(c.trig.diff(h1, x));
    dh2.push_back(c.trig.diff(h2, x));
  }
  ms.h1_h2_independent = rank_is(c, {dh1, dh2}, 2, n);
  return ms;
}

// det dPhi/dx over the domain box by sampling (compiled, double precision):
// a sign change proves a fold of the coordinates inside the domain.
// Returns whether the determinant changes sign (then it vanishes inside the domain).
bool sample_determinant(Context& c, const std::vector<VectorField>& jac, const std::string& what, std::string& note) {
  const Spec& sys = c.sys;
  const size_t n = jac.size();
  std::vector<ex> entries;
  for (const auto& col : jac)
    for (const ex& e : col) entries.push_back(c.trig.from_sc(e).subs(sys.parameter_values()));
  CompiledExprs eval(entries, sys.state);
  auto box = domain_box(sys);
  std::mt19937_64 rng(derive_seed(c.trig.seed(), SeedStream::kChainedDeterminant));
  std::vector<double> x(sys.n()), v(entries.size());
  int pos = 0, neg = 0;
  double min_abs = std::numeric_limits<double>::infinity();
  const int samples = 2000;
  for (int s = 0; s < samples; ++s) {
    for (size_t i = 0; i < sys.n(); ++i) {
      double lo = std::isfinite(box[i].first) ? box[i].first : -2, hi = std::isfinite(box[i].second) ? box[i].second : 2;
      x[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    eval.eval(x.data(), v.data());
    Eigen::MatrixXd M(n, n);
    for (size_t j = 0; j < n; ++j)
      for (size_t i = 0; i < n; ++i) M(i, j) = v[j * n + i];
    if (!M.allFinite()) continue;
    double d = M.determinant();
    (d > 0 ? pos : neg)++;
    min_abs = std::min(min_abs, std::fabs(d));
  }
  note = fmt::format("{} (n = {} > 6, not factored) sampled at {} points of the domain: {}; min |det| {:.3e}", what,
                     sys.n(), samples, pos && neg ? "it changes sign (singular inside the domain)" : "no sign change",
                     min_abs);
  return pos && neg;
}

// The jets of the proposed coordinates along the dynamics: y_i^(k) = L_f^k
// phi_i for k < p (no input may enter before the p-th derivative), and the
// p-th derivative a_i + sum_j b_ij u_j. a and b are not simplified (but for
// the generator's, i = 0): most of them only enter the zero tests of the chain
// relations, and TrigForm::is_zero decides those without normal(); the heads'
// are simplified where the input map needs them.
struct CoordinateJets {
  std::vector<std::vector<ex>> jet;  // [i][k], k < p
  std::vector<ex> a;                 // drift part of the p-th derivative
  std::vector<std::vector<ex>> b;    // input coefficients of the p-th derivative
};

CoordinateJets coordinate_jets(Context& c, const std::vector<ex>& phi) {
  const Spec& sys = c.sys;
  const int p = sys.order;
  const size_t nq = phi.size(), m = sys.m();
  CoordinateJets J;
  std::vector<std::vector<ex>>& jet = J.jet;
  std::vector<ex>& a = J.a;
  std::vector<std::vector<ex>>& b = J.b;
  // jets: y_i^(k) = L_f^k phi_i for k < p, inputs may enter only at k = p
  jet.assign(nq, std::vector<ex>(p));
  a.assign(nq, ex(0));
  b.assign(nq, std::vector<ex>(m));
  for (size_t i = 0; i < nq; ++i) {
    jet[i][0] = phi[i];
    for (int k = 1; k <= p; ++k) {
      const ex& prev = jet[i][k - 1];
      std::vector<ex> gin(m);
      for (size_t j = 0; j < m; ++j) gin[j] = c.calc.lie_derivative_unsimplified(prev, c.g[j]);
      ex fpart = c.calc.lie_derivative_unsimplified(prev, c.drift);
      if (k < p) {
        for (size_t j = 0; j < m; ++j)
          if (!c.zero(gin[j]))
            c.fail(fmt::format("coordinate z{} = {} has relative degree {} < {}: its derivative {} depends on {} "
                               "(coefficient {})",
                               i + 1, c.show(phi[i]), k, p, k, sys.input_names[j], c.show(c.trig.canonical(gin[j]))));
        jet[i][k] = c.trig.canonical(fpart);
      } else {
        a[i] = i == 0 ? c.trig.canonical(fpart) : fpart;
        for (size_t j = 0; j < m; ++j) b[i][j] = i == 0 ? c.trig.canonical(gin[j]) : gin[j];
      }
    }
  }
  return J;
}

// The chain relations z_k^(p) = z_{k-1} v1, or z_k starts a new chain (a
// head); sets cf.chains and returns the heads (the generator first). Refuses
// coordinates that give another number of chains than the inputs need.
std::vector<size_t> chain_heads(Context& c, const std::vector<ex>& phi, const CoordinateJets& J, ChainedForm& cf) {
  const Spec& sys = c.sys;
  const int p = sys.order;
  const size_t nq = phi.size(), m = sys.m();
  const std::vector<ex>& a = J.a;
  const std::vector<std::vector<ex>>& b = J.b;
  std::vector<size_t> heads{0};
  std::vector<std::string> first_residual;
  cf.chains.clear();
  std::vector<int> current;
  for (size_t k = 1; k < nq; ++k) {
    // zero tests on the unsimplified residuals (coordinate_jets)
    ex r0 = a[k] - phi[k - 1] * a[0];
    std::vector<ex> rj(m);
    bool follows = k > 1 && c.zero(r0);
    for (size_t j = 0; j < m; ++j) {
      rj[j] = b[k][j] - phi[k - 1] * b[0][j];
      follows = follows && c.zero(rj[j]);
    }
    if (follows) {
      current.push_back(static_cast<int>(k + 1));
      ++cf.relations_checked;
      continue;
    }
    if (k > 1) {
      // the residual of z_k^(p) - z_{k-1} v1, as a function of x and u
      ex res = r0;
      for (size_t j = 0; j < m; ++j) res += rj[j] * sys.inputs[j];
      first_residual.push_back(fmt::format("z{}{} - z{}*v1 = {}", k + 1, p == 1 ? "'" : fmt::format("^({})", p), k,
                                           c.show(c.trig.canonical(res))));
    }
    if (!current.empty()) cf.chains.push_back(current);
    current = {static_cast<int>(k + 1)};
    heads.push_back(k);
  }
  if (!current.empty()) cf.chains.push_back(current);
  if (heads.size() != m) {
    if (heads.size() > m && !first_residual.empty())
      c.fail(fmt::format("the coordinates do not give the canonical chained form: {} (expected 0; {} chained inputs "
                         "needed, the system has {})",
                         first_residual.front(), heads.size(), m));
    c.fail(fmt::format("the coordinates form {} chain(s) plus the generator, but the system has {} inputs "
                       "(expected {} chains)",
                       heads.size() - 1, m, m - 1));
  }
  return heads;
}

// The input map v = a + B u of the heads and its inverse, proved to invert;
// det B factored (n <= 6) or sampled for sign changes.
std::optional<FactoredDeterminant> input_maps(Context& c, const CoordinateJets& J, const std::vector<size_t>& heads,
                                              ChainedForm& cf, std::string& detB_note) {
  const Spec& sys = c.sys;
  const size_t n = sys.n(), m = sys.m();
  const std::vector<ex>& a = J.a;
  const std::vector<std::vector<ex>>& b = J.b;
  // input map v = a + B u and its inverse
  matrix B(m, m);
  std::vector<ex> av(m);
  for (size_t r = 0; r < m; ++r) {
    av[r] = c.trig.canonical(a[heads[r]]);
    for (size_t j = 0; j < m; ++j) B(r, j) = c.trig.canonical(b[heads[r]][j]);
  }
  std::vector<VectorField> bcols(m, VectorField(m));
  for (size_t j = 0; j < m; ++j)
    for (size_t r = 0; r < m; ++r) bcols[j][r] = B(r, j);
  if (!rank_is(c, bcols, m, m)) c.fail("the input map v = B(x) u is singular everywhere (det B = 0)");
  std::optional<FactoredDeterminant> detB;
  if (n <= 6) detB = factored_determinant(bcols, c.trig);
  else cf.sampled_sign_change = sample_determinant(c, bcols, "det B", detB_note);
  matrix Binv = ex_to<matrix>(B.inverse());
  for (size_t r = 0; r < m; ++r) {
    symbol vr(fmt::format("v{}", r + 1));
    cf.v.push_back(vr);
    cf.input_names.push_back(vr.get_name());
    ex vi = av[r];
    for (size_t j = 0; j < m; ++j) vi += B(r, j) * sys.inputs[j];
    cf.inputs.push_back(readable_affine(c.trig.canonical(vi), sys.inputs, c.trig));
  }
  for (size_t j = 0; j < m; ++j) {
    ex uj = 0;
    for (size_t r = 0; r < m; ++r) uj += Binv(j, r) * (cf.v[r] - av[r]);
    cf.inverse_inputs.push_back(readable_affine(c.trig.canonical(uj), cf.v, c.trig));
  }
  // proof: the inverse map really inverts (B B^-1 = I)
  for (size_t r = 0; r < m; ++r)
    for (size_t j = 0; j < m; ++j) {
      ex e = 0;
      for (size_t k = 0; k < m; ++k) e += B(r, k) * Binv(k, j);
      NHGEN_ASSERT(c.zero(c.trig.canonical(e - (r == j ? 1 : 0))), "the inverse input map does not invert B");
    }
  return detB;
}

// The chained coordinates with their names, and Phi a local diffeomorphism:
// det dPhi/dx != 0 generically, factored (n <= 6) or sampled.
std::optional<FactoredDeterminant> coordinates_and_jacobian(Context& c, const std::vector<ex>& phi,
                                                            const CoordinateJets& J, ChainedForm& cf,
                                                            std::string& detJ_note) {
  const Spec& sys = c.sys;
  const int p = sys.order;
  const size_t nq = phi.size(), n = sys.n();
  const std::vector<std::vector<ex>>& jet = J.jet;
  std::vector<ex> full;
  for (int k = 0; k < p; ++k)
    for (size_t i = 0; i < nq; ++i) full.push_back(jet[i][k]);
  std::vector<VectorField> jac(n, VectorField(n));
  for (size_t i = 0; i < n; ++i) {
    const std::vector<ex>& d = c.calc.gradient(full[i]);  // the jets' Lie derivatives computed it
    // simplified only where the determinant is factored; sampling needs values
    for (size_t j = 0; j < n; ++j) jac[j][i] = n <= 6 ? c.trig.canonical(d[j]) : d[j];
  }
  if (!rank_is(c, jac, n, n)) c.fail("the coordinates are not independent: dPhi/dx is singular everywhere");
  // det dPhi/dx factored exactly up to n = 6; beyond, its pivots grow too large
  // to factor in reasonable time and the domain is sampled for sign changes
  std::optional<FactoredDeterminant> detJ;
  if (n <= 6) detJ = factored_determinant(jac, c.trig);
  else cf.sampled_sign_change = sample_determinant(c, jac, "det dPhi/dx", detJ_note) || cf.sampled_sign_change;
  for (int k = 0; k < p; ++k)
    for (size_t i = 0; i < nq; ++i) {
      std::string base = fmt::format("z{}", i + 1);
      cf.state_names.push_back(k == 0 ? base : (k == 1 ? base + "_dot" : (k == 2 ? base + "_ddot" : fmt::format("{}_d{}", base, k))));
      cf.coordinates.push_back(readable(jet[i][k], c.trig));
    }
  return detJ;
}

// The singular set: where B or dPhi/dx lose rank, where Phi, a or B are
// undefined; each factor classified against the domain.
void chained_singular_set(Context& c, const std::vector<ex>& phi, const std::vector<ex>& extra_pole_sources,
                          const std::optional<FactoredDeterminant>& detB, const std::optional<FactoredDeterminant>& detJ,
                          ChainedForm& cf) {
  const Spec& sys = c.sys;
  auto merge = [&](std::vector<SingularFactor> fs) {
    for (auto& f : fs) {
      bool dup = false;
      for (const auto& s : cf.singular)
        dup = dup || (s.kind == f.kind && (c.zero(s.sc - f.sc) || c.zero(s.sc + f.sc)));
      if (!dup) cf.singular.push_back(f);
    }
  };
  if (detB) merge(singular_factors(*detB, c.trig));
  if (detJ) merge(singular_factors(*detJ, c.trig));
  // poles: Lie derivatives only raise the powers of existing denominators, so
  // every pole of Phi, a and B lies where the proposed coordinates or the fields
  // themselves are undefined; those small denominators are factored, once each
  StructuralSet denominators;
  // each multiplicative piece of a denominator separately (cos(a)^3 * L -> cos(a), L)
  std::function<void(const ex&)> add_denominator = [&](const ex& d) {
    if (is_a<numeric>(d)) return;
    if (is_a<mul>(d)) {
      for (size_t i = 0; i < d.nops(); ++i) add_denominator(d.op(i));
    } else if (is_a<power>(d) && is_a<numeric>(d.op(1))) {
      add_denominator(d.op(0));
    } else {
      denominators.insert(expand(d));
    }
  };
  auto denominator_of = [&](const ex& e) { add_denominator(c.trig.canonical(e).denom()); };
  for (const ex& e : phi) denominator_of(e);
  for (const ex& e : c.drift) denominator_of(e);
  for (const auto& f : c.g)
    for (const ex& e : f) denominator_of(e);
  for (const ex& e : extra_pole_sources) denominator_of(e);
  std::vector<SingularFactor> poles;
  for (const ex& d : denominators) add_poles(1 / d, c.trig, poles);
  merge(poles);
  cf.valid_in_domain = !cf.sampled_sign_change;
  for (auto& f : cf.singular) {
    classify_in_domain(f, sys, c.trig);
    cf.valid_in_domain = cf.valid_in_domain && f.in_domain == false;
  }
}

// The proof and the maps, shared by both ways in: configuration-level
// coordinates phi (sc form), differentiated `order` times along the dynamics.
ChainedForm verify_coordinates(Context& c, const std::vector<ex>& phi, const std::string& method,
                               const std::vector<ex>& extra_pole_sources = {}) {
  ChainedForm cf;
  cf.method = method;
  cf.order = c.sys.order;
  const CoordinateJets J = coordinate_jets(c, phi);
  const std::vector<size_t> heads = chain_heads(c, phi, J, cf);
  std::string detB_note, detJ_note;
  const std::optional<FactoredDeterminant> detB = input_maps(c, J, heads, cf, detB_note);
  const std::optional<FactoredDeterminant> detJ = coordinates_and_jacobian(c, phi, J, cf, detJ_note);
  cf.determinants_sampled = !detB || !detJ;
  for (const std::string& note : {detB_note, detJ_note})
    if (!note.empty()) cf.sampling_note += (cf.sampling_note.empty() ? "" : "; ") + note;
  cf.verified = true;
  chained_singular_set(c, phi, extra_pole_sources, detB, detJ, cf);
  return cf;
}

ChainedForm from_generator(Context& c, const ChainedFormSpec& spec, std::vector<ex>* coordinates) {
  const Spec& sys = c.sys;
  if (sys.has_drift()) c.fail("generator/chains construct first-order driftless chained forms; give 'coordinates'");
  ex h1 = c.trig.canonical(c.trig.to_sc(*spec.generator));
  // The driving field: an input field along which h1 changes. Any input basis
  // will do (Murray & Sastry 1993): when several fields move h1, one of them,
  // g_d, drives and the others are recombined to annihilate dh1,
  // g'_j = g_j - (L_gj h1 / L_gd h1) g_d. The input map v = a(x) + B(x) u is
  // computed from the coordinates along the original fields, so it includes
  // this recombination, and the verification below proves it.
  int driving = -1;
  std::vector<ex> lg(sys.m());
  for (size_t i = 0; i < sys.m(); ++i) {
    lg[i] = c.trig.canonical(c.calc.lie_derivative(h1, c.g[i]));
    if (c.zero(lg[i])) continue;
    // prefer a field with constant L_g h1 (no new pole), else the first
    bool constant = is_a<numeric>(lg[i]);
    if (driving < 0 || (constant && !is_a<numeric>(lg[driving]))) driving = static_cast<int>(i);
  }
  if (driving < 0) c.fail(fmt::format("no input field moves the generator {} (L_g h1 = 0 for every g)", c.show(h1)));
  // the other fields, made to annihilate dh1
  std::vector<VectorField> others(sys.m());
  bool recombined = false;
  for (size_t i = 0; i < sys.m(); ++i) {
    if (static_cast<int>(i) == driving) continue;
    if (c.zero(lg[i])) {
      others[i] = c.g[i];
      continue;
    }
    recombined = true;
    ex k = c.trig.canonical(lg[i] / lg[driving]);
    for (size_t r = 0; r < sys.n(); ++r) others[i].push_back(c.trig.canonical(c.g[i][r] - k * c.g[driving][r]));
  }
  VectorField gn;
  for (const ex& e : c.g[driving]) gn.push_back(c.trig.canonical(e / lg[driving]));
  std::vector<ex> phi{h1};
  ex last_h2;
  for (const ex& hj : spec.chains) {
    ex h = c.trig.canonical(c.trig.to_sc(hj));
    last_h2 = h;
    std::vector<ex> chain{h};
    // extend until another input appears (the chain's relative degree)
    for (size_t guard = 0;; ++guard) {
      bool other = false;
      for (size_t i = 0; i < sys.m(); ++i)
        if (static_cast<int>(i) != driving && !c.zero(c.calc.lie_derivative_unsimplified(chain.back(), others[i]))) other = true;
      if (other) break;
      if (guard > sys.n())
        c.fail(fmt::format("the chain ending in {} never reaches another input", c.show(h)));
      ex next = c.calc.lie_derivative(chain.back(), gn);
      if (is_a<numeric>(next))
        c.fail(fmt::format("the chain ending in {} degenerates: a Lie derivative along g{}/L_g{} h1 is constant",
                           c.show(h), driving + 1, driving + 1));
      chain.push_back(next);
    }
    phi.insert(phi.end(), chain.rbegin(), chain.rend());  // head first
  }
  if (phi.size() != sys.n())
    c.fail(fmt::format("the generator and chains give {} coordinates for {} states (the chains are too {})", phi.size(),
                       sys.n(), phi.size() < sys.n() ? "short" : "long"));
  // 1 / L_g h1 enters every coordinate built along the normalized field
  ChainedForm cf = verify_coordinates(c, phi, "generator", {c.trig.canonical(1 / lg[driving])});
  *coordinates = phi;
  if (recombined) {
    std::string note = fmt::format("input fields recombined: g{} drives (L_g{} h1 = {})", driving + 1, driving + 1,
                                   c.show(lg[driving]));
    for (size_t i = 0; i < sys.m(); ++i)
      if (static_cast<int>(i) != driving && !c.zero(lg[i])) {
        ex k = c.trig.canonical(lg[i] / lg[driving]);
        note += fmt::format(", g{}' = g{} - {}g{}", i + 1, i + 1, k.is_equal(1) ? "" : "(" + c.show(k) + ")*", driving + 1);
      }
    cf.recombination = note;
  }
  if (spec.chains.size() == 1) cf.conditions = murray_sastry(c, h1, last_h2, gn, others[driving == 0 ? 1 : 0]);
  return cf;
}

// Power form (thesis 3.25): xi1' = v1, xi2' = v2, xi_k' = xi1^(k-2)/(k-2)! v2.
// From the chained z (z1' = v1, z2' = v2, z_k' = z_{k-1} v1), derived by hand:
// xi_k = sum_{i=2..k} (-1)^i z1^(k-i)/(k-i)! z_i; differentiating, the v1 terms
// telescope and only (-1)^k (-1)^k z1^(k-2)/(k-2)! v2 is left. The relations are
// then proved again by substitution in the original coordinates.
void to_power_form(Context& c, ChainedForm& cf, const std::vector<ex>& z_sc) {
  const Spec& sys = c.sys;
  if (cf.order != 1 || cf.chains.size() != 1 || sys.m() != 2)
    c.fail("the power form target needs a first-order system with one chain (two inputs)");
  const size_t n = z_sc.size();
  // positional chain z1, z2 (head), z3, ... is what verify_coordinates found
  std::vector<ex> xi{z_sc[0], z_sc[1]};
  for (size_t k = 3; k <= n; ++k) {
    ex s = 0;
    for (size_t i = 2; i <= k; ++i)
      s += pow(-1, static_cast<int>(i)) * pow(z_sc[0], static_cast<int>(k - i)) / factorial(static_cast<int>(k - i)) * z_sc[i - 1];
    xi.push_back(c.trig.canonical(s));
  }
  // proof in x: xi_k' along the dynamics equals xi1^(k-2)/(k-2)! v2(x, u)
  auto rate = [&](const ex& h) {
    ex r = c.calc.lie_derivative(h, c.drift);
    for (size_t j = 0; j < sys.m(); ++j) r += c.calc.lie_derivative(h, c.g[j]) * sys.inputs[j];
    return r;
  };
  ex v2 = rate(z_sc[1]);
  for (size_t k = 3; k <= n; ++k) {
    ex res = c.trig.canonical(rate(xi[k - 1]) - pow(xi[0], static_cast<int>(k - 2)) / factorial(static_cast<int>(k - 2)) * v2);
    NHGEN_ASSERT(c.zero(res), fmt::format("the power-form relation for xi{} does not hold: residual {}", k, c.show(res)));
    ++cf.relations_checked;
  }
  cf.method += "+power";
  cf.coordinates.clear();
  cf.state_names.clear();
  for (size_t k = 0; k < n; ++k) {
    cf.coordinates.push_back(readable(xi[k], c.trig));
    cf.state_names.push_back(fmt::format("xi{}", k + 1));
  }
}

}  // namespace

ChainedForm build_chained_form(const Spec& sys, const ChainedFormSpec& spec, std::uint64_t seed) {
  Context c(sys, spec.where, seed);
  std::vector<ex> phi;
  ChainedForm cf;
  if (spec.generator) {
    cf = from_generator(c, spec, &phi);
  } else {
    for (const ex& e : spec.coordinates) phi.push_back(c.trig.canonical(c.trig.to_sc(e)));
    cf = verify_coordinates(c, phi, "coordinates");
  }
  if (spec.target == "power") to_power_form(c, cf, phi);
  return cf;
}

std::vector<ChainedCandidate> find_chained_forms(const Spec& sys, std::uint64_t seed) {
  std::vector<ChainedCandidate> out;
  if (sys.order != 1 || sys.has_drift() || sys.m() < 2) return out;
  const size_t n = sys.n(), k = sys.m() - 1;
  for (size_t g = 0; g < n; ++g) {
    std::vector<size_t> others;
    for (size_t i = 0; i < n; ++i)
      if (i != g) others.push_back(i);
    // every ordered choice of k distinct chain ends
    std::vector<size_t> pick;
    std::function<void()> rec = [&]() {
      if (pick.size() == k) {
        ChainedFormSpec spec;
        spec.generator = sys.state[g];
        ChainedCandidate cand;
        cand.generator = sys.state_names[g];
        for (size_t i : pick) {
          spec.chains.push_back(sys.state[i]);
          cand.chains.push_back(sys.state_names[i]);
        }
        try {
          ChainedForm cf = build_chained_form(sys, spec, seed);
          cand.works = cf.verified;
          cand.valid_in_domain = cf.valid_in_domain;
          std::string s;
          for (const auto& f : cf.singular)
            if (f.in_domain != false) s += (s.empty() ? "" : ", ") + to_spec_string(f.readable) + " = 0";
          cand.reason = s.empty() ? "regular on the domain" : "singular in the domain where " + s;
        } catch (const SpecError& e) {
          cand.reason = e.message();
        } catch (const EvaluationOverflow& e) {
          cand.undecided = true;  // this candidate cannot be decided; the others still can
          cand.reason = e.what();
        }
        out.push_back(cand);
        return;
      }
      for (size_t i : others) {
        if (std::find(pick.begin(), pick.end(), i) != pick.end()) continue;
        if (!pick.empty() && k > 1 && i < pick.back()) continue;  // chains are unordered
        pick.push_back(i);
        rec();
        pick.pop_back();
      }
    };
    rec();
  }
  return out;
}

}  // namespace nhgen

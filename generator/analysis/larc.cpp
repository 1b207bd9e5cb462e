#include "analysis/larc.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "algebra/determinant.h"
#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/hall_basis.h"
#include "algebra/readable.h"
#include "numeric/compiled_expr.h"
#include "numeric/interval.h"

namespace nhgen {
using namespace GiNaC;

std::vector<std::string> generator_names(const System& sys) {
  std::vector<std::string> names;
  if (sys.has_drift()) names.push_back("f");
  for (size_t i = 0; i < sys.m(); ++i) names.push_back(fmt::format("g{}", i + 1));
  return names;
}

namespace {

// The Hall elements of one system with their fields, computed on demand.
class BracketTable {
 public:
  BracketTable(FieldCalculus& calc, const std::vector<VectorField>& gens, std::vector<std::string> names)
      : calc_(calc), hall_(std::move(names)) {
    for (const auto& g : gens) fields_.push_back(g);
    zero_.assign(fields_.size(), false);
    for (size_t i = 0; i < fields_.size(); ++i) zero_[i] = all_zero(fields_[i]);
  }
  // Makes sure element i exists (adds Hall levels as needed); false past max depth.
  bool ensure(size_t i, int max_depth) {
    while (i >= hall_.size()) {
      if (hall_.max_depth() >= max_depth) return false;
      hall_.add_level(hall_.max_depth() + 1);
    }
    while (fields_.size() <= i) {
      const HallElement& e = hall_[fields_.size()];
      VectorField f;
      bool z = zero_[e.left] || zero_[e.right];
      if (z) f.assign(calc_.state().size(), 0);
      else f = calc_.bracket(fields_[e.left], fields_[e.right]);
      fields_.push_back(f);
      zero_.push_back(z || all_zero(f));
    }
    return true;
  }
  bool ensure_depth(int depth, int max_depth) {
    if (depth > max_depth) return false;
    while (hall_.max_depth() < depth) hall_.add_level(hall_.max_depth() + 1);
    return ensure(hall_.size() - 1, max_depth);
  }
  const VectorField& field(size_t i) const { return fields_[i]; }
  bool zero(size_t i) const { return zero_[i]; }
  const HallElement& element(size_t i) const { return hall_[i]; }
  size_t computed() const { return fields_.size(); }
  std::vector<ex> all_components() const {
    std::vector<ex> v;
    for (const auto& f : fields_) v.insert(v.end(), f.begin(), f.end());
    return v;
  }

 private:
  FieldCalculus& calc_;
  HallBasis hall_;
  std::vector<VectorField> fields_;
  std::vector<bool> zero_;
  bool all_zero(const VectorField& f) const {
    for (const ex& e : f)
      if (!e.is_zero()) return false;
    return true;
  }
};

void numeric_backing(const System& sys, const TrigForm& trig, const std::vector<VectorField>& basis,
                     const LarcOptions& opt, NumericBacking& out) {
  const size_t n = sys.n();
  std::vector<ex> entries;
  exmap pv = sys.parameter_values();
  for (const auto& f : basis)
    for (const ex& e : f) entries.push_back(trig.from_sc(e).subs(pv));
  CompiledExprs eval(entries, sys.state);
  out.seed = opt.seed;
  out.count = opt.samples;
  out.box = domain_box(sys);
  for (auto& b : out.box) {
    if (!std::isfinite(b.first)) b.first = -2;
    if (!std::isfinite(b.second)) b.second = 2;
  }
  std::mt19937_64 rng(opt.seed);
  std::vector<double> x(n), v(entries.size());
  Eigen::MatrixXd M(n, basis.size());
  out.min_singular_value = std::numeric_limits<double>::infinity();
  for (int s = 0; s < opt.samples; ++s) {
    for (size_t i = 0; i < n; ++i) x[i] = std::uniform_real_distribution<double>(out.box[i].first, out.box[i].second)(rng);
    eval.eval(x.data(), v.data());
    bool finite = true;
    for (size_t j = 0; j < basis.size(); ++j)
      for (size_t i = 0; i < n; ++i) {
        M(i, j) = v[j * n + i];
        finite = finite && std::isfinite(M(i, j));
      }
    if (!finite) {
      ++out.undefined;
      continue;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
    const auto& sv = svd.singularValues();
    double smin = sv.size() ? sv(sv.size() - 1) : 0, smax = sv.size() ? sv(0) : 0;
    out.min_singular_value = std::min(out.min_singular_value, smin);
    if (basis.size() < n || smin <= 1e-9 * std::max(1.0, smax)) ++out.rank_deficient;
  }
  if (!std::isfinite(out.min_singular_value)) out.min_singular_value = 0;
}

// Greedy choice of independent fields at one point: `order` lists candidates.
std::vector<size_t> independent_at(const BracketTable& table, const std::vector<size_t>& order,
                                   const SamplePoint& p, size_t n, bool* exact) {
  IncrementalRank r(n);
  std::vector<size_t> chosen;
  for (size_t i : order) {
    if (table.zero(i)) continue;
    NumericColumn c;
    try {
      c = evaluate_field(table.field(i), p);
    } catch (const std::domain_error&) {
      continue;
    }
    if (r.add(c)) chosen.push_back(i);
    if (r.rank() == n) break;
  }
  if (exact) *exact = r.exact();
  return chosen;
}

// Numeric rank at a double-precision point (for sampled zero sets), SVD based.
std::vector<size_t> independent_numeric(const BracketTable& table, const std::vector<size_t>& order,
                                        const System& sys, const TrigForm& trig, const std::vector<double>& x) {
  const size_t n = sys.n();
  exmap pv = sys.parameter_values();
  std::vector<size_t> chosen;
  Eigen::MatrixXd M(n, 0);
  for (size_t i : order) {
    if (table.zero(i)) continue;
    std::vector<ex> comps;
    for (const ex& e : table.field(i)) comps.push_back(trig.from_sc(e).subs(pv));
    CompiledExprs ev(comps, sys.state);
    std::vector<double> v(n);
    ev.eval(x.data(), v.data());
    Eigen::MatrixXd T(n, M.cols() + 1);
    T << M, Eigen::Map<Eigen::VectorXd>(v.data(), n);
    if (!T.allFinite()) continue;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(T);
    const auto& sv = svd.singularValues();
    if (sv(sv.size() - 1) > 1e-8 * std::max(1.0, sv(0))) {
      M = T;
      chosen.push_back(i);
      if (chosen.size() == n) break;
    }
  }
  return chosen;
}

}  // namespace

LarcReport check_larc(const System& sys, const LarcOptions& opt) {
  LarcReport rep;
  const size_t n = sys.n();
  rep.n = n;
  rep.with_drift = sys.has_drift();
  rep.seed = opt.seed;
  rep.rank_points = opt.rank_points;
  TrigForm trig;
  FieldCalculus calc(trig, sys.state);
  std::vector<std::string> names = generator_names(sys);
  std::vector<VectorField> gens;
  {
    std::vector<ex> all(sys.drift.begin(), sys.drift.end());
    for (const auto& g : sys.input_fields) all.insert(all.end(), g.begin(), g.end());
    trig.declare_angles(all);
  }
  if (rep.with_drift) gens.push_back(calc.to_sc(sys.drift));
  for (const auto& g : sys.input_fields) gens.push_back(calc.to_sc(g));
  BracketTable table(calc, gens, names);
  // a single chain of n states needs brackets of length n - 1; allow n
  int max_depth = opt.max_depth > 0 ? opt.max_depth : std::max<int>(2, std::min<int>(static_cast<int>(n), 12));
  rep.max_depth = max_depth;

  // generic rank: greedy at point 0, level by level, until rank n or max depth
  PointSampler sampler(trig, sys.state, sys.parameter_values(), opt.seed);
  std::vector<ex> comps = table.all_components();
  std::vector<SamplePoint> points;
  for (int k = 0; k < opt.rank_points; ++k) points.push_back(sampler.draw(comps));
  std::vector<IncrementalRank> ranks(points.size(), IncrementalRank(n));
  std::vector<std::vector<size_t>> chosen_at(points.size());  // greedy choice per point
  int depth = 1;
  size_t best_rank = 0;
  for (size_t i = 0;; ++i) {
    if (!table.ensure(i, max_depth)) break;
    const HallElement& e = table.element(i);
    if (e.depth > depth) {
      rep.rank_by_depth.emplace_back(depth, best_rank);
      depth = e.depth;
    }
    if (table.zero(i)) continue;
    for (size_t k = 0; k < points.size(); ++k) {
      // points drawn before new angles appeared are topped up lazily
      SamplePoint& p = points[k];
      sampler.extend(p);
      NumericColumn c;
      try {
        c = evaluate_field(table.field(i), p);
      } catch (const std::domain_error&) {
        continue;
      }
      if (ranks[k].add(c)) chosen_at[k].push_back(i);
    }
    for (const auto& r : ranks) best_rank = std::max(best_rank, r.rank());
    if (best_rank == n) break;
  }
  // the basis: the greedy choice at the point where the rank is largest (a
  // field undefined at one point is skipped there, so points can differ)
  std::vector<size_t> basis_idx;
  for (const auto& c : chosen_at)
    if (c.size() > basis_idx.size()) basis_idx = c;
  rep.rank_by_depth.emplace_back(depth, best_rank);
  rep.generic_rank = best_rank;
  for (const auto& r : ranks) rep.rank_exact = rep.rank_exact && r.exact();
  rep.depth = depth;
  for (size_t k = 0; k < rep.rank_by_depth.size(); ++k)
    if (rep.rank_by_depth[k].second == best_rank) {
      rep.depth = rep.rank_by_depth[k].first;
      break;
    }

  auto named = [&](size_t i) {
    NamedField nf;
    nf.name = table.element(i).name;
    nf.depth = table.element(i).depth;
    if (table.element(i).left >= 0) {
      nf.left = table.element(table.element(i).left).name;
      nf.right = table.element(table.element(i).right).name;
    }
    nf.sc = table.field(i);
    for (const ex& c : nf.sc) nf.readable.push_back(readable(c, trig));
    return nf;
  };
  std::vector<VectorField> basis_fields;
  for (size_t i : basis_idx) {
    rep.basis.push_back(table.element(i).name);
    basis_fields.push_back(table.field(i));
  }

  // poles of the model itself: where its fields are undefined
  for (const auto& g : gens)
    for (const ex& c : g) add_poles(c, trig, rep.singular);

  if (basis_idx.size() == n) {
    FactoredDeterminant det = factored_determinant(basis_fields, trig);
    rep.determinant_sc = det.value();
    ex shown = det.constant;
    for (const auto& [g, k] : det.factors) shown *= pow(readable_factor(g, trig), k);
    rep.determinant = shown;
    rep.has_determinant = true;
    NHGEN_ASSERT(!det.constant.is_zero(), "the chosen basis has a zero determinant although sampled independent");
    std::vector<SingularFactor> det_factors = singular_factors(det, trig);
    for (auto& f : det_factors) {
      bool dup = false;
      for (const auto& s : rep.singular) dup = dup || normal(s.sc - f.sc).is_zero() || normal(s.sc + f.sc).is_zero();
      if (!dup) rep.singular.push_back(f);
    }
  }
  for (auto& f : rep.singular) classify_in_domain(f, sys, trig);

  // restore the rank on each zero factor that meets the domain
  std::vector<size_t> order = basis_idx;
  auto refresh_order = [&]() {
    std::set<size_t> in(order.begin(), order.end());
    for (size_t i = 0; i < table.computed(); ++i)
      if (!in.count(i)) order.push_back(i);
  };
  for (auto& f : rep.singular) {
    if (f.kind != SingularFactor::Kind::kZero || f.in_domain == false || rep.generic_rank < n) continue;
    std::vector<exmap> branches = solve_factor(f.sc, sys, trig);
    // a branch that fixes sin/cos of an angle needs the angle's states to occur
    // only through it (else the point would be inconsistent): otherwise sample
    {
      std::vector<ex> comps_now = table.all_components();
      bool consistent = true;
      for (const exmap& b : branches)
        for (const auto& [k, v] : b) {
          int ai = is_a<symbol>(k) ? trig.angle_of_symbol(ex_to<symbol>(k)) : -1;
          if (ai < 0) continue;
          for (const ex& comp : comps_now)
            for (const symbol& x : sys.state)
              consistent = consistent && !(trig.angles()[ai].arg.has(x) && comp.has(x));
        }
      if (!consistent) branches.clear();
    }
    for (int d = table.element(table.computed() - 1).depth;; ++d) {
      table.ensure_depth(d, max_depth);
      refresh_order();
      std::set<size_t> extra;
      bool ok = true;
      if (!branches.empty()) {
        for (const exmap& b : branches) {
          exmap fixed;
          for (const auto& [k, v] : b)
            if (is_a<numeric>(v)) fixed[k] = v;
          SamplePoint p = sampler.draw_with(table.all_components(), fixed);
          for (const auto& [k, v] : b)
            if (!is_a<numeric>(v)) {
              ex val = v.subs(p.values);
              if (!is_a<numeric>(val)) val = evalf(val);
              p.values[k] = val;
            }
          bool exact = true;
          std::vector<size_t> chosen = independent_at(table, order, p, n, &exact);
          if (chosen.size() < n) ok = false;
          for (size_t i : chosen)
            if (std::find(basis_idx.begin(), basis_idx.end(), i) == basis_idx.end()) extra.insert(i);
        }
        f.how = "symbolic";
        std::string sol;
        for (const auto& [k, v] : branches[0]) sol += (sol.empty() ? "" : ", ") + to_spec_string(trig.from_sc(k)) + " = " + to_spec_string(trig.from_sc(v));
        f.detail = fmt::format("solved the factor exactly ({}{}) and evaluated every bracket up to depth {} there",
                               sol, branches.size() > 1 ? fmt::format(", {} branches", branches.size()) : "", d);
      } else {
        // sampled: points on the zero set found by sign changes in the domain
        int found = 0;
        for (unsigned s = 1; s <= 8; ++s) {
          std::optional<std::vector<double>> point = point_on_zero_set(f, sys, s, opt.seed);
          if (!point) continue;
          const std::vector<double>& x = *point;
          ++found;
          std::vector<size_t> chosen = independent_numeric(table, order, sys, trig, x);
          if (chosen.size() < n) ok = false;
          for (size_t i : chosen)
            if (std::find(basis_idx.begin(), basis_idx.end(), i) == basis_idx.end()) extra.insert(i);
        }
        if (found == 0) ok = false;
        f.how = "sampled";
        f.detail = fmt::format("evaluated every bracket up to depth {} at {} points on the factor's zero set "
                               "(found by sign changes; SVD rank, tolerance 1e-8)", d, found);
      }
      if (ok) {
        f.resolved = true;
        for (size_t i : extra) f.restored_by.push_back(table.element(i).name);
        break;
      }
      if (d >= max_depth) break;
    }
  }

  // every field computed, the resolution's deeper brackets included
  for (size_t i = 0; i < gens.size(); ++i) rep.generators.push_back(named(i));
  rep.vanishing.clear();
  for (size_t i = gens.size(); i < table.computed(); ++i) {
    if (!table.zero(i)) rep.brackets.push_back(named(i));
    else rep.vanishing.push_back(table.element(i).name);
  }
  numeric_backing(sys, trig, basis_fields, opt, rep.samples);
  rep.holds = rep.generic_rank == n && basis_idx.size() == n;
  for (const auto& f : rep.singular) {
    bool fine = f.in_domain == false || (f.kind == SingularFactor::Kind::kZero && f.resolved);
    rep.holds = rep.holds && fine;
  }
  if (trig.probabilistic_tests() > 0)
    rep.notes.push_back(fmt::format("{} zero test(s) involved functions beyond rational trigonometry and were decided by "
                                    "40-digit evaluation at up to 6 random points (probabilistic)",
                                    trig.probabilistic_tests()));
  if (!rep.rank_exact)
    rep.notes.push_back("the rank was computed in 40-digit arithmetic (not every entry is rational at the sample points)");
  return rep;
}

}  // namespace nhgen

#include "analysis/larc.h"

#include "algebra/structural_order.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>

#include "algebra/determinant.h"
#include "algebra/exact_rank.h"
#include "algebra/expr_printer.h"
#include "algebra/hall_basis.h"
#include "algebra/readable.h"
#include "algebra/work_limits.h"
#include "eval/compiled_expr.h"
#include "eval/interval.h"

namespace nhgen {
using namespace GiNaC;

std::vector<std::string> generator_names(const Spec& sys) {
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
      if (z) {
        f.assign(calc_.state().size(), 0);
      } else {
        WorkStep step("LARC: bracket " + e.name);
        f = calc_.bracket(fields_[e.left], fields_[e.right]);
        for (const ex& c : f) check_work(c);
      }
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
  int levels() const { return hall_.max_depth(); }
  // the deepest level whose every element has been computed
  int complete_depth() const {
    return fields_.size() >= hall_.size() ? hall_.max_depth() : hall_[fields_.size()].depth - 1;
  }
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

void numeric_backing(const Spec& sys, const TrigForm& trig, const std::vector<VectorField>& basis,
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

// Rank of double-precision columns offered one by one (SVD, tolerance 1e-8
// relative to the largest singular value): for points found numerically.
class NumericRank {
 public:
  explicit NumericRank(size_t n) : n_(n), M_(n, 0) {}
  bool add(const std::vector<double>& v) {
    Eigen::Map<const Eigen::VectorXd> col(v.data(), static_cast<Eigen::Index>(n_));
    if (!col.allFinite()) return false;
    Eigen::MatrixXd T(n_, M_.cols() + 1);
    T << M_, col;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(T);
    const auto& sv = svd.singularValues();
    if (sv(sv.size() - 1) > 1e-8 * std::max(1.0, sv(0))) {
      M_ = T;
      return true;
    }
    return false;
  }
  size_t rank() const { return static_cast<size_t>(M_.cols()); }

 private:
  size_t n_;
  Eigen::MatrixXd M_;
};

// One point at which the rank is raised bracket by bracket (exact or numeric).
struct RankProbe {
  SamplePoint exact_point;           // exact probes
  std::vector<double> x;             // numeric probes
  bool numeric = false;
  IncrementalRank exact_rank{0};
  NumericRank numeric_rank{0};
  std::vector<size_t> chosen;
  size_t rank() const { return numeric ? numeric_rank.rank() : exact_rank.rank(); }
};

// Whether fixing sin/cos of angle `ai` alone gives a real point: every angle
// linked to it through shared states is an independent linear form in the
// states (then the angles are coordinates) and none of those states occurs
// outside trigonometric functions (it would be pinned to a random value).
bool fixing_angle_is_consistent(int ai, const TrigForm& trig, const Spec& sys, const std::vector<ex>& comps) {
  const auto& angles = trig.angles();
  auto states_of = [&](const ex& arg) {
    StructuralSet v;
    for (const_preorder_iterator it = arg.preorder_begin(); it != arg.preorder_end(); ++it)
      if (is_a<symbol>(*it)) v.insert(*it);
    return v;
  };
  auto is_state = [&](const ex& s) { return std::find(sys.state.begin(), sys.state.end(), s) != sys.state.end(); };
  StructuralSet states = states_of(angles[ai].arg);
  std::vector<bool> in(angles.size(), false);
  in[ai] = true;
  for (bool grown = true; grown;) {
    grown = false;
    for (size_t k = 0; k < angles.size(); ++k) {
      if (in[k]) continue;
      StructuralSet sk = states_of(angles[k].arg);
      bool shares = false;
      for (const ex& x : sk) shares = shares || states.count(x);
      if (!shares) continue;
      in[k] = grown = true;
      states.insert(sk.begin(), sk.end());
    }
  }
  for (size_t k = 0; k < angles.size(); ++k)
    if (in[k] && !angles[k].linear_base) return false;
  for (const ex& x : states) {
    if (!is_state(x)) return false;
    for (const ex& c : comps)
      if (c.has(x)) return false;  // sc form: a state left in it occurs outside trig
  }
  return true;
}

// Substitutes a branch of solve_factor into an sc expression: is it zero on
// the whole branch? (The other variables stay free: the test is exact.)
bool vanishes_on_branch(const ex& e, const exmap& branch, const TrigForm& trig) {
  try {
    ex v = e.subs(branch, subs_options::no_pattern);
    return trig.is_zero(trig.canonical(v)).zero;
  } catch (const std::exception&) {
    return false;  // a pole on the branch
  }
}

// One LARC check, phase by phase (docs/analysis.md section 3): the generic
// rank by greedy sampling and deepening, with a closure proof of failure; the
// basis, its determinant and the singular set; the rank restored on each zero
// factor; with drift, the rest points; every field for the report; the
// verdict. The members are what the phases share.
class LarcCheck {
 public:
  LarcCheck(const Spec& sys, const LarcOptions& opt);
  LarcCheck(const LarcCheck&) = delete;  // calc, table and sampler refer to members
  LarcCheck& operator=(const LarcCheck&) = delete;
  LarcReport run();

 private:
  using Clock = std::chrono::steady_clock;
  static std::vector<VectorField> generators(const Spec& sys, TrigForm& trig, FieldCalculus& calc);

  // the phases, in order
  void find_generic_rank();
  void basis_and_singular_set();
  void restore_rank_on_factors();
  bool prove_invariant(SingularFactor& f, const std::vector<exmap>& branches, const std::string& fname);
  std::vector<RankProbe> probes_on(SingularFactor& f, const std::vector<exmap>& branches);
  void check_rest_points();
  std::vector<std::pair<std::string, std::vector<ex>>> rest_point_candidates() const;
  bool is_rest_point(const std::vector<ex>& x) const;
  SamplePoint exact_point_at(const std::vector<ex>& x);
  PointCheck rank_at_rest_point(const std::string& label, const std::vector<ex>& x);
  void list_fields();
  void decide_verdict();

  // what the phases use
  bool budget_left();
  bool generic_search(int limit);
  std::vector<size_t> basis_now() const;
  bool closed_under_generators(const std::vector<size_t>& basis);
  NamedField named(size_t i);
  bool raise_rank(std::vector<RankProbe>& probes, const std::string& where, bool hall_order = false);
  int chosen_depth(const std::vector<RankProbe>& probes) const;

  const Spec& sys;
  const LarcOptions& opt;
  LarcReport rep;
  const size_t n;
  TrigForm trig;
  FieldCalculus calc;
  std::vector<std::string> names;
  std::vector<VectorField> gens;  // sc form: the drift (if any), then g1..gm
  std::vector<ex> gen_comps;
  BracketTable table;
  int max_depth = 0, bound = 0;  // the generic search's depth, and the deepening's
  Clock::time_point start;
  PointSampler sampler;
  std::vector<SamplePoint> points;             // the rank points
  std::vector<IncrementalRank> ranks;          // per point
  std::vector<std::vector<size_t>> chosen_at;  // greedy choice per point
  int depth = 1;
  size_t best_rank = 0;
  size_t next = 0;  // the next Hall element the generic search offers
  std::vector<size_t> basis_idx;
  std::vector<VectorField> basis_fields;
  std::vector<size_t> order;  // the basis first, then every other element in Hall order
  size_t ordered = 0;         // the elements computed when `order` was made
  std::string last_stop;      // the budget that stopped the last raise_rank, if one did
};

std::vector<VectorField> LarcCheck::generators(const Spec& sys, TrigForm& trig, FieldCalculus& calc) {
  {
    std::vector<ex> all(sys.drift.begin(), sys.drift.end());
    for (const auto& g : sys.input_fields) all.insert(all.end(), g.begin(), g.end());
    trig.declare_angles(all);
  }
  std::vector<VectorField> gens;
  if (sys.has_drift()) gens.push_back(calc.to_sc(sys.drift));
  for (const auto& g : sys.input_fields) gens.push_back(calc.to_sc(g));
  return gens;
}

LarcCheck::LarcCheck(const Spec& sys_, const LarcOptions& opt_)
    : sys(sys_),
      opt(opt_),
      n(sys_.n()),
      trig(opt_.seed),
      calc(trig, sys_.state),
      names(generator_names(sys_)),
      gens(generators(sys_, trig, calc)),
      table(calc, gens, names),
      start(Clock::now()),
      sampler(trig, sys_.state, sys_.parameter_values(), opt_.seed) {
  rep.n = n;
  rep.with_drift = sys.has_drift();
  rep.seed = opt.seed;
  rep.rank_points = opt.rank_points;
  for (const auto& g : gens) gen_comps.insert(gen_comps.end(), g.begin(), g.end());
  // a single chain of n states needs brackets of length n - 1; allow n
  max_depth = opt.max_depth > 0 ? opt.max_depth : std::max<int>(2, std::min<int>(static_cast<int>(n), 12));
  rep.max_depth = max_depth;
  // where the rank is short within max_depth, the depth is raised up to the
  // bound (an explicit --depth is the bound itself)
  bound = opt.depth_bound > 0 ? std::max(opt.depth_bound, max_depth)
                              : (opt.max_depth > 0 ? max_depth : std::max(max_depth, std::min<int>(static_cast<int>(n) + 4, 12)));
  rep.depth_bound = bound;
  // generic rank: greedy at each point, level by level, until rank n or max depth
  std::vector<ex> comps = table.all_components();
  for (int k = 0; k < opt.rank_points; ++k) points.push_back(sampler.draw(comps));
  ranks.assign(points.size(), IncrementalRank(n));
  chosen_at.resize(points.size());
}

LarcReport LarcCheck::run() {
  find_generic_rank();
  basis_and_singular_set();
  restore_rank_on_factors();
  check_rest_points();
  list_fields();
  decide_verdict();
  return rep;
}

// the deepening's soft budget: false (and the reason in rep.stopped) once spent
bool LarcCheck::budget_left() {
  if (table.computed() > opt.max_brackets) {
    rep.stopped = fmt::format("the budget of {} Hall elements was spent", opt.max_brackets);
    return false;
  }
  if (opt.deepen_seconds > 0 && std::chrono::duration<double>(Clock::now() - start).count() > opt.deepen_seconds) {
    rep.stopped = fmt::format("the time budget of {} s was spent", opt.deepen_seconds);
    return false;
  }
  return true;
}

// offers Hall elements in order up to `limit`; false when the level limit stopped it
bool LarcCheck::generic_search(int limit) {
  for (;; ++next) {
    if (!table.ensure(next, limit)) return false;
    const HallElement& e = table.element(next);
    if (e.depth > depth) {
      rep.rank_by_depth.emplace_back(depth, best_rank);
      depth = e.depth;
    }
    if (table.zero(next)) continue;
    for (size_t k = 0; k < points.size(); ++k) {
      // points drawn before new angles appeared are topped up lazily
      SamplePoint& p = points[k];
      sampler.extend(p);
      NumericColumn c;
      try {
        c = evaluate_field(table.field(next), p);
      } catch (const std::domain_error&) {
        continue;
      } catch (const EvaluationOverflow&) {
        ++rep.overflowed_evaluations;
        continue;
      }
      if (ranks[k].add(c)) chosen_at[k].push_back(next);
    }
    for (const auto& r : ranks) best_rank = std::max(best_rank, r.rank());
    if (best_rank == n) {
      ++next;
      return true;
    }
  }
}

// the basis: the greedy choice at the point where the rank is largest (a
// field undefined at one point is skipped there, so points can differ)
std::vector<size_t> LarcCheck::basis_now() const {
  std::vector<size_t> b;
  for (const auto& c : chosen_at)
    if (c.size() > b.size()) b = c;
  return b;
}

// Generic rank below n proved: the basis fields X span a distribution closed
// under the brackets with every generator ([g, X] in span X at every rank
// point), so over the rational functions every bracket lies in span X.
bool LarcCheck::closed_under_generators(const std::vector<size_t>& basis) {
  WorkStep step("LARC: closure of the generic distribution");
  int usable = 0;
  std::vector<IncrementalRank> base;
  std::vector<size_t> at;
  for (size_t k = 0; k < points.size(); ++k) {
    IncrementalRank r(n);
    try {
      for (size_t i : basis) r.add(evaluate_field(table.field(i), points[k]));
    } catch (const std::domain_error&) {
      continue;
    } catch (const EvaluationOverflow&) {
      ++rep.overflowed_evaluations;
      continue;
    }
    if (r.rank() != basis.size()) continue;
    base.push_back(r);
    at.push_back(k);
    ++usable;
  }
  // a field that overflowed at a rank point may be the one that raises the
  // rank: the generic rank is then a lower bound only, and proves nothing
  if (usable == 0 || rep.overflowed_evaluations > 0) return false;
  for (size_t gi = 0; gi < gens.size(); ++gi)
    for (size_t i : basis) {
      VectorField b = calc.bracket(gens[gi], table.field(i));
      for (const ex& c : b) check_work(c);
      int evaluated = 0;
      for (size_t k = 0; k < at.size(); ++k) {
        IncrementalRank r = base[k];
        sampler.extend(points[at[k]]);
        try {
          if (r.add(evaluate_field(b, points[at[k]]))) return false;
          ++evaluated;
        } catch (const std::domain_error&) {
        } catch (const EvaluationOverflow&) {
          ++rep.overflowed_evaluations;
        }
      }
      if (evaluated == 0 || rep.overflowed_evaluations > 0) return false;
    }
  return true;
}

void LarcCheck::find_generic_rank() {
  std::optional<WorkStep> phase;  // names the phase in work-limit messages
  phase.emplace("LARC: generic rank");
  bool full = generic_search(max_depth);
  if (!full) {
    rep.rank_by_depth.emplace_back(depth, best_rank);
    // the generic rank before the last level searched
    size_t rank_before = rep.rank_by_depth.size() > 1 ? rep.rank_by_depth[rep.rank_by_depth.size() - 2].second : 0;
    // closed: a proof of failure; else deeper, up to the bound
    for (;;) {
      if (closed_under_generators(basis_now())) {
        rep.generic_closed = true;
        break;
      }
      if (table.levels() >= bound || !budget_left()) break;
      // past an overflow, deeper brackets of the same functions overflow too:
      // go on only while a level still raises the rank somewhere
      if (rep.overflowed_evaluations > 0 && best_rank == rank_before) {
        rep.stopped = "the fields overflow at the sample points and the last level raised the rank nowhere";
        break;
      }
      rank_before = best_rank;
      int level = table.levels() + 1;
      full = generic_search(level);
      if (full) break;
      rep.rank_by_depth.emplace_back(depth, best_rank);
    }
    if (full) rep.rank_by_depth.emplace_back(depth, best_rank);
  } else {
    rep.rank_by_depth.emplace_back(depth, best_rank);
  }
  // one entry per depth (the last level may have been recorded twice)
  {
    std::vector<std::pair<int, size_t>> dedup;
    for (const auto& e : rep.rank_by_depth)
      if (!dedup.empty() && dedup.back().first == e.first) dedup.back().second = std::max(dedup.back().second, e.second);
      else dedup.push_back(e);
    rep.rank_by_depth = dedup;
  }
  basis_idx = basis_now();
  phase.reset();
  rep.generic_rank = best_rank;
  for (const auto& r : ranks) rep.rank_exact = rep.rank_exact && r.exact();
  rep.depth = depth;
  for (size_t k = 0; k < rep.rank_by_depth.size(); ++k)
    if (rep.rank_by_depth[k].second == best_rank) {
      rep.depth = rep.rank_by_depth[k].first;
      break;
    }
}

NamedField LarcCheck::named(size_t i) {
  WorkStep step("LARC: readable form of " + table.element(i).name);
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
}

// The basis and its fields, the model's own poles, the factored determinant
// and its factors, each classified against the domain.
void LarcCheck::basis_and_singular_set() {
  for (size_t i : basis_idx) {
    rep.basis.push_back(table.element(i).name);
    basis_fields.push_back(table.field(i));
  }

  // poles of the model itself: where its fields are undefined
  for (const auto& g : gens)
    for (const ex& c : g) add_poles(c, trig, rep.singular);

  if (basis_idx.size() == n) {
    WorkStep step("LARC: determinant of the basis");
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
  for (auto& f : rep.singular) {
    WorkStep step("LARC: is " + to_spec_string(f.readable) + " = 0 in the domain");
    classify_in_domain(f, sys, trig);
  }

  // the order in which fields are offered on a factor or at a point: the
  // basis first, then every other computed element in Hall order
  order = basis_idx;
  ordered = table.computed();
  {
    std::set<size_t> in(order.begin(), order.end());
    for (size_t i = 0; i < ordered; ++i)
      if (!in.count(i)) order.push_back(i);
  }
}

// Raises the rank at every probe, first over `order`, then over new Hall
// elements up to the bound; true when every probe reaches rank n.
bool LarcCheck::raise_rank(std::vector<RankProbe>& probes, const std::string& where, bool hall_order) {
  std::map<size_t, std::unique_ptr<CompiledExprs>> compiled;
  exmap pv = sys.parameter_values();
  auto offer = [&](size_t i) {
    if (table.zero(i)) return;
    for (RankProbe& p : probes) {
      if (p.rank() == n) continue;
      bool added = false;
      if (p.numeric) {
        auto it = compiled.find(i);
        if (it == compiled.end()) {
          std::vector<ex> cs;
          for (const ex& e : table.field(i)) cs.push_back(trig.from_sc(e).subs(pv));
          it = compiled.emplace(i, std::make_unique<CompiledExprs>(cs, sys.state)).first;
        }
        std::vector<double> v(n);
        it->second->eval(p.x.data(), v.data());
        added = p.numeric_rank.add(v);
      } else {
        sampler.extend(p.exact_point);
        try {
          added = p.exact_rank.add(evaluate_field(table.field(i), p.exact_point));
        } catch (const std::domain_error&) {
        } catch (const EvaluationOverflow&) {
          ++rep.overflowed_evaluations;
        }
      }
      if (added) p.chosen.push_back(i);
    }
  };
  auto done = [&]() {
    for (const RankProbe& p : probes)
      if (p.rank() < n) return false;
    return true;
  };
  for (size_t k = 0; k < order.size(); ++k) {
    if (done()) break;
    offer(hall_order ? k : order[k]);
  }
  WorkStep step("LARC: raising the depth " + where);
  last_stop.clear();
  for (size_t i = ordered; !done(); ++i) {
    if (i >= table.computed()) {
      if (!budget_left()) {
        last_stop = rep.stopped;
        break;
      }
      if (!table.ensure(i, bound)) break;
    }
    offer(i);
  }
  return done();
}

int LarcCheck::chosen_depth(const std::vector<RankProbe>& probes) const {
  int d = 0;
  for (const RankProbe& p : probes)
    for (size_t i : p.chosen) d = std::max(d, table.element(i).depth);
  return d;
}

// A proof of failure on f = 0 (cheap, so first): every generator tangent to
// the zero set; sets f.invariant and f.proof.
bool LarcCheck::prove_invariant(SingularFactor& f, const std::vector<exmap>& branches, const std::string& fname) {
  WorkStep step("LARC: is " + fname + " = 0 invariant under every field");
  bool invariant = true;
  std::string how;
  // Substituting the solution proves tangency only where dh != 0 on the
  // branch (for 1 - cos(a), dh = sin(a) da vanishes on a = 0 and every
  // L_g h would); the division L_g h = q h proves invariance of the set
  // itself (h(t) = h(0) exp(int q) along every field), whatever dh does.
  bool regular = !branches.empty();
  for (const exmap& b : branches) {
    bool some = false;
    for (const symbol& x : sys.state) some = some || !vanishes_on_branch(trig.diff(f.sc, x), b, trig);
    regular = regular && some;
  }
  for (size_t gi = 0; gi < gens.size() && invariant; ++gi) {
    ex lg = trig.canonical(calc.lie_derivative(f.sc, gens[gi]));
    check_work(lg);
    if (lg.is_zero()) continue;
    bool zero_on = false;
    if (regular) {
      zero_on = true;
      for (const exmap& b : branches) zero_on = zero_on && vanishes_on_branch(lg, b, trig);
      if (zero_on && how.find("substituting") == std::string::npos)
        how += std::string(how.empty() ? "" : " and ") + "substituting the exact solution of the factor, where dh != 0";
    }
    if (!zero_on) {
      // L_g h = q h / den exactly: zero wherever h = 0 (and g is defined)
      ex nd = lg.numer_denom(), q;
      try {
        zero_on = divide(expand(nd.op(0)), expand(f.sc), q);
      } catch (const std::exception&) {
        zero_on = false;  // not a polynomial over Q (exp, sqrt, ...): no proof
      }
      if (zero_on && how.find("division") == std::string::npos)
        how += std::string(how.empty() ? "" : " and ") + "exact polynomial division by the factor";
    }
    invariant = zero_on;
  }
  if (!invariant) return false;
  f.invariant = true;
  f.proof = fmt::format("every field is tangent to {0} = 0 (L_g h vanishes on it for each generator g, by {1}): "
                        "every bracket is tangent too, so the rank there is at most n - 1 = {2} and no motion leaves it",
                        fname, how.empty() ? "L_g h = 0 identically" : how, n - 1);
  return true;
}

// Where the rank is evaluated on f = 0: the exact solution of each branch,
// else up to 8 points found by sign changes in the domain; sets f.how.
std::vector<RankProbe> LarcCheck::probes_on(SingularFactor& f, const std::vector<exmap>& branches) {
  std::vector<RankProbe> probes;
  if (!branches.empty()) {
    for (const exmap& b : branches) {
      exmap fixed;
      for (const auto& [k, v] : b)
        if (is_a<numeric>(v)) fixed[k] = v;
      SamplePoint p = sampler.draw_with(table.all_components(), fixed);
      for (const auto& [k, v] : b)
        if (!is_a<numeric>(v)) {
          try {
            DigitsScope digits(40);
            ex val = value_at(v, p.values);
            if (!is_a<numeric>(val)) val = evalf(val);
            p.values[k] = val;
          } catch (const EvaluationOverflow&) {
            p.overflowed = true;  // evaluate_field then says so at this probe
          }
        }
      RankProbe probe;
      probe.exact_point = p;
      probe.exact_rank = IncrementalRank(n);
      probes.push_back(std::move(probe));
    }
    f.how = "symbolic";
  } else {
    // sampled: points on the zero set found by sign changes in the domain
    for (unsigned s = 1; s <= 8; ++s) {
      std::optional<std::vector<double>> point = point_on_zero_set(f, sys, s, opt.seed);
      if (!point) continue;
      RankProbe probe;
      probe.numeric = true;
      probe.x = *point;
      probe.numeric_rank = NumericRank(n);
      probes.push_back(std::move(probe));
    }
    f.how = "sampled";
  }
  return probes;
}

void LarcCheck::restore_rank_on_factors() {
  // restore the rank on each zero factor that meets the domain (or may)
  for (auto& f : rep.singular) {
    if (f.kind != SingularFactor::Kind::kZero || f.in_domain == false || rep.generic_rank < n) continue;
    std::string fname = to_spec_string(f.readable);
    std::vector<exmap> branches = solve_factor(f.sc, sys, trig);
    // a branch that fixes sin/cos of an angle must give a real point
    {
      bool consistent = true;
      for (const exmap& b : branches)
        for (const auto& [k, v] : b) {
          int ai = is_a<symbol>(k) ? trig.angle_of_symbol(ex_to<symbol>(k)) : -1;
          if (ai >= 0 && !fixing_angle_is_consistent(ai, trig, sys, gen_comps)) consistent = false;
        }
      if (!consistent) branches.clear();
    }
    if (prove_invariant(f, branches, fname)) continue;
    std::vector<RankProbe> probes = probes_on(f, branches);
    bool ok = !probes.empty() && raise_rank(probes, "on " + fname + " = 0");
    f.depth_reached = std::max(table.complete_depth(), chosen_depth(probes));
    f.resolved_depth = chosen_depth(probes);
    if (f.how == "symbolic") {
      // in the order of the printed text: an exmap iterates in GiNaC's hash order
      std::vector<std::string> parts;
      for (const auto& [k, v] : branches[0]) parts.push_back(to_spec_string(trig.from_sc(k)) + " = " + to_spec_string(trig.from_sc(v)));
      std::sort(parts.begin(), parts.end());
      std::string sol;
      for (const auto& part : parts) sol += (sol.empty() ? "" : ", ") + part;
      f.detail = fmt::format("solved the factor exactly ({}{}) and evaluated the brackets there, exactly, ", sol,
                             branches.size() > 1 ? fmt::format(", {} branches", branches.size()) : "");
    } else {
      f.detail = fmt::format("evaluated the brackets at {} points on the factor's zero set (found by sign changes; "
                             "SVD rank, tolerance 1e-8), ", probes.size());
    }
    if (ok) {
      f.resolved = true;
      std::set<size_t> extra;
      for (const RankProbe& p : probes)
        for (size_t i : p.chosen)
          if (std::find(basis_idx.begin(), basis_idx.end(), i) == basis_idx.end()) extra.insert(i);
      for (size_t i : extra) f.restored_by.push_back(table.element(i).name);
      f.detail += fmt::format("full rank at depth {}", f.resolved_depth);
    } else {
      size_t low = n;
      for (const RankProbe& p : probes) low = std::min(low, p.rank());
      f.detail += probes.empty() ? std::string("but no point on it was found")
                                 : fmt::format("rank {} up to depth {}{}", low, f.depth_reached,
                                               last_stop.empty() ? "" : " (" + last_stop + ")");
    }
  }
}

// With drift: the rest points the spec names (the origin, each initial
// condition's), the brackets' rank evaluated exactly there.
void LarcCheck::check_rest_points() {
  if (!rep.with_drift || rep.generic_rank != n) return;
  for (const auto& [label, x] : rest_point_candidates()) {
    bool dup = false;
    for (const auto& e : rep.equilibria) {
      bool same = true;
      for (size_t i = 0; i < n; ++i) same = same && (e.point[i] - x[i]).is_zero();
      dup = dup || same;
    }
    if (dup || !is_rest_point(x)) continue;
    rep.equilibria.push_back(rank_at_rest_point(label, x));
  }
}

std::vector<std::pair<std::string, std::vector<ex>>> LarcCheck::rest_point_candidates() const {
  std::vector<std::pair<std::string, std::vector<ex>>> candidates;
  candidates.emplace_back("the origin", std::vector<ex>(n, ex(0)));
  if (!sys.simulation) return candidates;
  const auto& ics = sys.simulation->initial_conditions;
  for (size_t k = 0; k < ics.size(); ++k) {
    if (ics[k].size() != n) continue;
    // the rest point of x0: the states that enter the drift outside
    // trigonometric functions set to 0 (order p: the velocities)
    std::vector<ex> x = ics[k];
    for (size_t i = 0; i < n; ++i) {
      bool plain = sys.order > 1 ? i >= sys.config_names.size() : false;
      if (sys.order == 1)
        for (const ex& c : gens[0]) plain = plain || c.has(sys.state[i]);
      if (plain) x[i] = 0;
    }
    candidates.emplace_back(fmt::format("the rest point of initial condition {}", k + 1), x);
  }
  return candidates;
}

// In the open domain box, and the drift vanishes there (exactly).
bool LarcCheck::is_rest_point(const std::vector<ex>& x) const {
  const auto box = domain_box(sys);
  exmap at = sys.parameter_values();
  for (size_t i = 0; i < n; ++i) {
    if (!is_a<numeric>(evalf(x[i]))) return false;
    const double v = ex_to<numeric>(evalf(x[i])).to_double();
    if (!(v > box[i].first && v < box[i].second)) return false;
    at[sys.state[i]] = x[i];
  }
  for (const ex& c : sys.drift) {
    try {
      if (!normal(c.subs(at)).is_zero()) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return true;
}

// The point x with every angle's sin and cos: exact where they are rational there.
SamplePoint LarcCheck::exact_point_at(const std::vector<ex>& x) {
  SamplePoint p;
  p.values = sys.parameter_values();
  for (size_t i = 0; i < n; ++i) p.values[sys.state[i]] = x[i];
  p.exact = true;
  for (const auto& a : trig.angles()) {
    DigitsScope digits(40);
    ex arg;
    try {
      arg = value_at(a.arg, p.values);
    } catch (const EvaluationOverflow&) {
      p.overflowed = true;  // evaluate_field then says so at this rest point
      continue;
    }
    ex sv = sin(arg).eval(), cv = cos(arg).eval();
    if (!(is_a<numeric>(sv) && is_a<numeric>(cv) && ex_to<numeric>(sv).is_rational() && ex_to<numeric>(cv).is_rational())) {
      sv = evalf(sv);
      cv = evalf(cv);
      p.exact = false;
    }
    p.values[a.S] = sv;
    p.values[a.C] = cv;
  }
  for (size_t i = 0; i < n; ++i) p.exact = p.exact && is_a<numeric>(x[i]) && ex_to<numeric>(x[i]).is_rational();
  return p;
}

// The rank at one rest point, brackets offered in Hall order, depth by depth.
PointCheck LarcCheck::rank_at_rest_point(const std::string& label, const std::vector<ex>& x) {
  PointCheck pc;
  pc.label = label;
  pc.point = x;
  RankProbe probe;
  probe.exact_rank = IncrementalRank(n);
  probe.exact_point = exact_point_at(x);
  const bool point_exact = probe.exact_point.exact;
  std::vector<RankProbe> probes{probe};
  std::string shown;
  for (size_t i = 0; i < n; ++i) shown += (i ? ", " : "") + sys.state_names[i] + " = " + to_spec_string(x[i]);
  raise_rank(probes, "at " + label + " (" + shown + ")", true);
  pc.rank = probes[0].rank();
  pc.exact = probes[0].exact_rank.exact() && point_exact;
  pc.depth = chosen_depth(probes);
  pc.depth_reached = pc.full() ? pc.depth : table.complete_depth();
  for (size_t i : probes[0].chosen) pc.basis.push_back(table.element(i).name);
  // offered in Hall order, level by level: the count chosen up to depth d is the rank there
  for (int d = 1; d <= pc.depth_reached; ++d) {
    size_t k = 0;
    for (size_t i : probes[0].chosen) k += table.element(i).depth <= d;
    pc.rank_by_depth.emplace_back(d, k);
  }
  if (!pc.full()) pc.stopped = last_stop;
  return pc;
}

void LarcCheck::list_fields() {
  // every field computed, the deeper brackets included
  for (size_t i = 0; i < gens.size(); ++i) rep.generators.push_back(named(i));
  rep.vanishing.clear();
  for (size_t i = gens.size(); i < table.computed(); ++i) {
    if (!table.zero(i)) rep.brackets.push_back(named(i));
    else rep.vanishing.push_back(table.element(i).name);
  }
  rep.depth_reached = table.complete_depth();
  {
    WorkStep step("LARC: numerical backing");
    numeric_backing(sys, trig, basis_fields, opt, rep.samples);
  }
}

void LarcCheck::decide_verdict() {
  // the verdict: holds with a proof of full rank, fails with a proof of less
  std::vector<std::string> fails, undecided;
  if (rep.generic_rank < n) {
    std::string names;
    for (const auto& b : rep.basis) names += (names.empty() ? "" : ", ") + b;
    if (rep.generic_closed)
      fails.push_back(fmt::format("generic rank {} < n = {}: the fields {} span a distribution closed under the brackets "
                                  "with every generator (checked at {} sample points), so every bracket lies in it",
                                  rep.generic_rank, n, names, rep.rank_points));
    else if (rep.overflowed_evaluations > 0)
      undecided.push_back(fmt::format("generic rank at least {} (n = {}) up to depth {}: {} field evaluation(s) at the sample "
                                      "points left the floating-point range, so the rank there is unknown",
                                      rep.generic_rank, n, rep.depth_reached, rep.overflowed_evaluations));
    else
      undecided.push_back(fmt::format("generic rank {} < n = {} up to depth {}{}, and the distribution is not closed", rep.generic_rank, n,
                                      rep.depth_reached, rep.stopped.empty() ? "" : " (" + rep.stopped + ")"));
  } else {
    for (const auto& f : rep.singular) {
      std::string fx = to_spec_string(f.readable);
      if (f.in_domain == false) continue;
      bool zero = f.kind == SingularFactor::Kind::kZero;
      if (zero && f.resolved) continue;
      if (!zero && f.in_domain == true) fails.push_back(fmt::format("the fields are undefined on {} = 0 in the domain", fx));
      else if (zero && f.invariant && f.in_domain == true) fails.push_back(f.proof);
      else if (!zero) undecided.push_back(fmt::format("whether the pole {} = 0 meets the domain is undecided", fx));
      else if (f.invariant) undecided.push_back(fmt::format("{} = 0 is invariant (rank < n there), but whether it meets the domain is undecided", fx));
      else undecided.push_back(fmt::format("on {} = 0 the rank is not full up to depth {}", fx, f.depth_reached));
    }
    for (const auto& e : rep.equilibria)
      if (!e.full())
        undecided.push_back(fmt::format("at {} the rank is {} up to depth {}", e.label, e.rank, e.depth_reached));
  }
  if (!fails.empty()) {
    rep.verdict = Verdict::kFails;
    rep.reason = fails.front();
  } else if (!undecided.empty()) {
    rep.verdict = Verdict::kUndecided;
    rep.reason = undecided.front();
  } else {
    rep.verdict = Verdict::kHolds;
  }
  rep.holds = rep.verdict == Verdict::kHolds;
  if (trig.probabilistic_tests() > 0)
    rep.notes.push_back(fmt::format("{} zero test(s) involved functions beyond rational trigonometry and were decided by "
                                    "40-digit evaluation at up to 6 random points (probabilistic)",
                                    trig.probabilistic_tests()));
  if (rep.overflowed_evaluations > 0)
    rep.notes.push_back(fmt::format("{} field evaluation(s) at sample points left the 40-digit floating-point range and "
                                    "were not counted as evidence",
                                    rep.overflowed_evaluations));
  if (!rep.rank_exact)
    rep.notes.push_back("the rank was computed in 40-digit arithmetic (not every entry is rational at the sample points)");
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kFails: return "fails";
    case Verdict::kUndecided: return "undecided";
  }
  return "undecided";
}

LarcReport check_larc(const Spec& sys, const LarcOptions& opt) { return LarcCheck(sys, opt).run(); }

}  // namespace nhgen

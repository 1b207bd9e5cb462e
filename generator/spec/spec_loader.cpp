#include "spec/spec_loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "algebra/work_limits.h"
#include "spec/admissible_fields.h"
#include "spec/expression_parser.h"

namespace nhgen {
using namespace GiNaC;

std::string derivative_name(const std::string& q, int k) {
  if (k == 1) return q + "_dot";
  if (k == 2) return q + "_ddot";
  return fmt::format("{}_d{}", q, k);
}

bool Spec::has_drift() const {
  for (const ex& e : drift)
    if (!e.is_zero()) return true;
  return false;
}

int Spec::state_index(const std::string& name) const {
  for (size_t i = 0; i < state_names.size(); ++i)
    if (state_names[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Spec::target() const {
  std::vector<double> t(state.size(), 0.0);
  if (has_target())
    for (size_t i = 0; i < t.size(); ++i) t[i] = ex_to<numeric>(evalf(simulation->target[i])).to_double();
  return t;
}

exmap Spec::parameter_values() const {
  exmap m;
  for (const auto& p : parameters) m[p.symbol] = p.value;
  return m;
}

namespace {

constexpr size_t kMaxYamlNodes = 100000;

const std::vector<std::string> kTopKeys = {"name",     "title",       "order",        "states",
                                           "inputs",   "parameters",  "dynamics",     "domain",
                                           "constraints", "chained_form", "perturbations", "controller",
                                           "simulation", "limits", "reference", "report"};

// [A-Za-z_][A-Za-z0-9_]* (or [a-z][a-z0-9_]* with lower_only), checked by hand:
// std::regex recurses per character and overflows the stack on long names.
bool is_identifier(const std::string& s, bool lower_only = false) {
  if (s.empty() || s.size() > kMaxNameLength) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    bool lower = c >= 'a' && c <= 'z', digit = c >= '0' && c <= '9';
    bool letter = lower || (!lower_only && c >= 'A' && c <= 'Z');
    bool ok = letter || (c == '_' && (i > 0 || !lower_only)) || (digit && i > 0);
    if (!ok) return false;
  }
  return true;
}

bool is_method_name(const std::string& s) {  // [a-z][a-z0-9-]*
  if (s.empty() || s.size() > kMaxNameLength || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// Reads one spec; holds the file label so that every error names it.
class Loader {
 public:
  explicit Loader(std::string file) : file_(std::move(file)) {}

  Spec load(const YAML::Node& root);

 private:
  std::string file_;
  Spec sys_;
  std::map<std::string, ex> all_names_;  // every declared name -> symbol

  SourceLocation loc(const YAML::Node& n) const {
    YAML::Mark m = n.Mark();
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }
  // Location of the first character of a scalar's text (after a quote).
  SourceLocation text_loc(const YAML::Node& n) const {
    SourceLocation w = loc(n);
    if (n.Tag() == "!" && w.line > 0) w.column += 1;
    return w;
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& msg) const {
    throw SpecError(loc(n), key, msg);
  }
  static std::string kind(const YAML::Node& n) {
    switch (n.Type()) {
      case YAML::NodeType::Map: return "a mapping";
      case YAML::NodeType::Sequence: return "a list";
      case YAML::NodeType::Scalar: return fmt::format("'{}'", shown_text(n.Scalar(), 60));
      case YAML::NodeType::Null: return "nothing";
      default: return "an undefined value";
    }
  }
  void expect_map(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, fmt::format("expected a mapping, got {}", kind(n)));
  }
  void expect_seq(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, fmt::format("expected a list, got {}", kind(n)));
  }
  std::string scalar(const YAML::Node& n, const std::string& key, const std::string& what) const {
    if (!n.IsScalar()) fail(n, key, fmt::format("expected {}, got {}", what, kind(n)));
    return n.Scalar();
  }
  // The text of a mapping key: a key that is a list or a mapping is refused.
  std::string key_text(const YAML::Node& k, const std::string& parent) const {
    if (!k.IsScalar())
      fail(k, parent.empty() ? "spec" : parent, fmt::format("expected a name as a key, got {}", kind(k)));
    return k.Scalar();
  }
  // The index of the state `name` (at node n, under key), refused with the
  // states listed when it is none.
  int state_named(const YAML::Node& n, const std::string& key, const std::string& name) const {
    const int i = sys_.state_index(name);
    if (i < 0)
      fail(n, key, fmt::format("'{}' is not a state (expected one of: {})", shown_text(name, 60), join(sys_.state_names)));
    return i;
  }
  // A map key under `section` that names a state (domain, target, box, ...).
  struct StateKey {
    std::string name, key;  // the state, and the key's path for messages
    int index;
  };
  StateKey state_key(const YAML::Node& k, const std::string& section) const {
    std::string name = key_text(k, section);
    std::string key = section + "." + shown_text(name, 60);
    const int i = state_named(k, key, name);
    return {std::move(name), std::move(key), i};
  }
  void check_keys(const YAML::Node& map, const std::string& key, const std::vector<std::string>& allowed) const {
    for (const auto& kv : map) {
      std::string k = key_text(kv.first, key);
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(kv.first, key.empty() ? shown_text(k, 60) : key + "." + shown_text(k, 60),
             fmt::format("unknown key '{}' (expected one of: {})", shown_text(k, 60), join(allowed)));
    }
  }
  std::string identifier(const YAML::Node& n, const std::string& key) const {
    std::string s = scalar(n, key, "a name");
    if (s.size() > kMaxNameLength)
      fail(n, key, fmt::format("a name of {} characters; the limit is {}", s.size(), kMaxNameLength));
    if (!is_identifier(s))
      fail(n, key, fmt::format("'{}' is not a valid name (expected letters, digits, '_')", shown_text(s, 60)));
    return s;
  }
  // A constant: a number or an expression of numbers and pi.
  ex constant(const YAML::Node& n, const std::string& key) const {
    NameTable none{{}, "a number (constants and pi only)"};
    return parse_expression(scalar(n, key, "a number"), none, text_loc(n), key);
  }
  double number(const YAML::Node& n, const std::string& key) const { return finite_value(constant(n, key), n, key); }
  // The double value of an exact constant; refused when it is complex or
  // outside the double range (1e300*1e300, exp(1000)).
  double finite_value(const ex& v, const YAML::Node& n, const std::string& key) const {
    ex f;
    try {
      f = evalf(v);
    } catch (const std::exception&) {
      fail(n, key, fmt::format("'{}' cannot be evaluated to a number", shown_text(n.Scalar(), 60)));
    }
    if (!is_a<numeric>(f) || !ex_to<numeric>(f).is_real())
      fail(n, key, fmt::format("expected a real number, got '{}'", shown_text(n.Scalar(), 60)));
    const numeric& x = ex_to<numeric>(f);
    if (abs(x) > numeric(DBL_MAX) || (!x.is_zero() && abs(x) < numeric(DBL_MIN)))
      fail(n, key, fmt::format("'{}' is outside the range of a double (about 2.2e-308 to 1.8e308)",
                               shown_text(n.Scalar(), 60)));
    return x.to_double();
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    double v = number(n, key);
    if (!(v > 0)) fail(n, key, fmt::format("expected a positive number, got {}", shown_text(n.Scalar(), 60)));
    return v;
  }
  long integer(const YAML::Node& n, const std::string& key, long min, long max) const {
    std::string s = scalar(n, key, "an integer");
    size_t start = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
    bool digits = s.size() > start && s.find_first_not_of("0123456789", start) == std::string::npos;
    if (!digits) fail(n, key, fmt::format("expected an integer, got '{}'", shown_text(s, 60)));
    // no conversion of a number of any length: more than 18 digits is out of range anyway
    std::string body = s.substr(start);
    size_t nz = body.find_first_not_of('0');
    body = nz == std::string::npos ? "0" : body.substr(nz);
    if (body.size() > 18)
      fail(n, key, fmt::format("expected an integer in [{}, {}], got {}", min, max, shown_text(s, 40)));
    long v = std::stol(body) * (s[0] == '-' ? -1 : 1);
    if (v < min || v > max) fail(n, key, fmt::format("expected an integer in [{}, {}], got {}", min, max, v));
    return v;
  }
  ex expression(const YAML::Node& n, const std::string& key, const NameTable& t) const {
    return parse_expression(scalar(n, key, "an expression"), t, text_loc(n), key);
  }
  void declare(const YAML::Node& n, const std::string& key, const std::string& name, const ex& value) {
    static const std::set<std::string> reserved = {"t", "pi", "I", "Pi"};
    if (reserved.count(name) || function_arity_known(name))
      fail(n, key, fmt::format("'{}' is reserved (time, pi or a function name) and cannot be declared", name));
    if (all_names_.count(name)) fail(n, key, fmt::format("name '{}' is declared twice", name));
    all_names_[name] = value;
  }
  static bool function_arity_known(const std::string& name) {
    for (const auto& [fn, a] : supported_functions())
      if (fn == name) return true;
    return false;
  }
  NameTable table(bool states, bool inputs, bool params, bool time, const std::string& desc) const {
    NameTable t;
    t.description = desc;
    if (states)
      for (size_t i = 0; i < sys_.state.size(); ++i) t.names[sys_.state_names[i]] = sys_.state[i];
    if (inputs)
      for (size_t i = 0; i < sys_.inputs.size(); ++i) t.names[sys_.input_names[i]] = sys_.inputs[i];
    if (params)
      for (const auto& p : sys_.parameters) t.names[p.name] = p.symbol;
    if (time) t.names["t"] = sys_.time;
    return t;
  }

  void read_states(const YAML::Node& root);
  void read_inputs(const YAML::Node& root);
  void read_parameters(const YAML::Node& root);
  void read_dynamics(const YAML::Node& node);
  void read_constraints(const YAML::Node& node);
  void read_domain(const YAML::Node& node);
  void read_chained_form(const YAML::Node& node);
  void read_perturbations(const YAML::Node& node);
  void read_controller(const YAML::Node& node);
  void read_simulation(const YAML::Node& node);
  std::vector<std::vector<ex>> read_initial_conditions(const YAML::Node& ics);
  std::vector<ex> read_target(const YAML::Node& tg);
  SweepSpec read_sweep(const YAML::Node& w);
  SweepDrawSpec read_draw(const YAML::Node& n, const std::string& key, const std::string& name) const;
  void read_limits(const YAML::Node& node);
  void read_reference(const YAML::Node& node);
  void read_report(const YAML::Node& node);
  std::pair<double, double> read_range(const YAML::Node& n, const std::string& key,
                                       ex* lo = nullptr, ex* hi = nullptr) const;
  // An initial condition must lie in the open domain: a run starting outside
  // (or on the boundary) would stop at t = 0.
  void check_in_domain(const YAML::Node& n, const std::string& key, const std::string& state, double v) const {
    auto d = sys_.domain.find(state);
    if (d == sys_.domain.end()) return;
    if (!(v > d->second.lo_value && v < d->second.hi_value))
      fail(n, key, fmt::format("{} = {} is outside the domain of {}, the open interval ({}, {})", state,
                               shown_text(n.Scalar(), 40), state, d->second.lo_value, d->second.hi_value));
  }
};

Spec Loader::load(const YAML::Node& root) {
  if (!root.IsMap()) throw SpecError({file_, 1, 1}, "", fmt::format("expected a mapping of spec keys, got {}", kind(root)));
  check_keys(root, "", kTopKeys);
  sys_.source_file = file_;
  if (!root["name"]) throw SpecError(loc(root), "name", "missing required key 'name'");
  sys_.name = scalar(root["name"], "name", "a name");
  if (!is_identifier(sys_.name, true))
    fail(root["name"], "name",
         fmt::format("'{}' is not a valid system name (expected [a-z][a-z0-9_]*)", shown_text(sys_.name, 60)));
  if (root["title"]) sys_.title = scalar(root["title"], "title", "free text");
  if (root["order"]) sys_.order = static_cast<int>(integer(root["order"], "order", 1, 6));
  read_states(root);
  read_parameters(root);
  bool has_dyn = static_cast<bool>(root["dynamics"]);
  bool has_con = static_cast<bool>(root["constraints"]);
  if (has_dyn && has_con)
    fail(root["constraints"], "constraints", "give either 'dynamics' or 'constraints', not both");
  if (!has_dyn && !has_con)
    throw SpecError(loc(root), "dynamics", "missing required key 'dynamics' (or 'constraints' for a first-order system)");
  if (has_dyn) {
    read_inputs(root);
    read_dynamics(root["dynamics"]);
  } else {
    read_constraints(root["constraints"]);
    // inputs u1..u_{n-k}: later keys may name them. The elimination needs
    // polynomial or trigonometric coefficients; GiNaC refuses others (abs,
    // sgn, ...) with an exception that is the spec's problem, not nhgen's.
    try {
      sys_ = with_admissible_fields(sys_);
    } catch (const SpecError&) {
      throw;
    } catch (const WorkLimitError&) {
      throw;
    } catch (const std::exception& e) {
      fail(root["constraints"], "constraints",
           fmt::format("cannot solve the constraints for the admissible fields ({}); expected coefficients "
                       "polynomial in the states and their sines and cosines",
                       shown_text(e.what(), 80)));
    }
  }
  if (root["domain"]) read_domain(root["domain"]);
  if (root["chained_form"]) read_chained_form(root["chained_form"]);
  if (root["perturbations"]) read_perturbations(root["perturbations"]);
  if (root["controller"]) read_controller(root["controller"]);
  if (root["simulation"]) read_simulation(root["simulation"]);
  if (root["limits"]) read_limits(root["limits"]);
  if (root["reference"]) read_reference(root["reference"]);
  if (root["report"]) read_report(root["report"]);
  return sys_;
}

void Loader::read_states(const YAML::Node& root) {
  if (!root["states"]) throw SpecError(loc(root), "states", "missing required key 'states' (a list of names)");
  const YAML::Node& n = root["states"];
  expect_seq(n, "states");
  if (n.size() == 0) fail(n, "states", "expected at least one state");
  for (size_t i = 0; i < n.size(); ++i) {
    std::string key = fmt::format("states[{}]", i);
    std::string q = identifier(n[i], key);
    sys_.config_names.push_back(q);
  }
  // order p: full state (q, q', ..., q^(p-1)), derivatives named q_dot, q_ddot, q_d<k>
  for (int k = 0; k < sys_.order; ++k) {
    for (size_t i = 0; i < sys_.config_names.size(); ++i) {
      std::string name = k == 0 ? sys_.config_names[i] : derivative_name(sys_.config_names[i], k);
      symbol s(name);
      declare(n[i], fmt::format("states[{}]", i), name, s);
      sys_.state_names.push_back(name);
      sys_.state.push_back(s);
    }
  }
  // q_d1 and q_d2 are accepted spellings of q_dot and q_ddot
  for (int k = 1; k < sys_.order && k <= 2; ++k)
    for (size_t i = 0; i < sys_.config_names.size(); ++i)
      all_names_[fmt::format("{}_d{}", sys_.config_names[i], k)] = sys_.state[k * sys_.config_names.size() + i];
}

void Loader::read_inputs(const YAML::Node& root) {
  if (!root["inputs"]) throw SpecError(loc(root), "inputs", "missing required key 'inputs' (a list of names)");
  const YAML::Node& n = root["inputs"];
  expect_seq(n, "inputs");
  if (n.size() == 0) fail(n, "inputs", "expected at least one input");
  for (size_t i = 0; i < n.size(); ++i) {
    std::string key = fmt::format("inputs[{}]", i);
    std::string u = identifier(n[i], key);
    symbol s(u);
    declare(n[i], key, u, s);
    sys_.input_names.push_back(u);
    sys_.inputs.push_back(s);
  }
}

void Loader::read_parameters(const YAML::Node& root) {
  if (!root["parameters"]) return;
  const YAML::Node& n = root["parameters"];
  if (n.IsNull()) return;
  expect_map(n, "parameters");
  for (const auto& kv : n) {
    std::string name = key_text(kv.first, "parameters");
    std::string key = "parameters." + shown_text(name, 60);
    if (!is_identifier(name)) fail(kv.first, key, fmt::format("'{}' is not a valid name", shown_text(name, 60)));
    ex value = constant(kv.second, key);
    finite_value(value, kv.second, key);  // real and within the double range
    symbol s(name);
    declare(kv.first, key, name, s);
    sys_.parameters.push_back({name, s, value});
  }
}

void Loader::read_dynamics(const YAML::Node& node) {
  expect_map(node, "dynamics");
  const size_t nq = sys_.config_names.size();
  const size_t n = sys_.state.size();
  NameTable t = table(true, true, true, true,
                      "a state, derivative, input or parameter name declared in the spec, or t");
  for (const auto& [name, value] : all_names_) t.names[name] = value;  // q_d1 spellings
  for (const auto& p : sys_.parameters) t.names[p.name] = p.symbol;
  std::vector<ex> rhs(nq);
  std::vector<bool> seen(nq, false);
  for (const auto& kv : node) {
    std::string q = key_text(kv.first, "dynamics");
    std::string key = "dynamics." + shown_text(q, 60);
    auto it = std::find(sys_.config_names.begin(), sys_.config_names.end(), q);
    if (it == sys_.config_names.end())
      fail(kv.first, key, fmt::format("'{}' is not a state (expected one of: {})", shown_text(q, 60), join(sys_.config_names)));
    size_t i = static_cast<size_t>(it - sys_.config_names.begin());
    ex e = expression(kv.second, key, t);
    if (e.has(sys_.time))
      fail(kv.second, key, "the dynamics must not depend on t (time-varying models are not supported; use perturbations)");
    // affine in the inputs: every second derivative in the inputs vanishes
    for (const symbol& a : sys_.inputs)
      for (const symbol& b : sys_.inputs)
        if (!normal(e.diff(a).diff(b)).is_zero())
          fail(kv.second, key,
               fmt::format("'{}' is not affine in the inputs (it has a term nonlinear in {}{}); "
                           "expected f(x) + sum g_i(x) u_i",
                           shown_text(kv.second.Scalar()), a.get_name(), a == b ? "" : " and " + b.get_name()));
    rhs[i] = e;
    seen[i] = true;
  }
  for (size_t i = 0; i < nq; ++i)
    if (!seen[i])
      fail(node, "dynamics." + sys_.config_names[i],
           fmt::format("missing entry for state '{}' (every state needs one)", sys_.config_names[i]));
  // first-order form on the full state: chain of derivatives, then the dynamics
  exmap zero;
  for (const symbol& u : sys_.inputs) zero[u] = 0;
  sys_.drift.assign(n, 0);
  sys_.input_fields.assign(sys_.inputs.size(), VectorField(n, 0));
  for (size_t i = 0; i + nq < n; ++i) sys_.drift[i] = sys_.state[i + nq];
  for (size_t i = 0; i < nq; ++i) {
    size_t row = n - nq + i;
    sys_.drift[row] = rhs[i].subs(zero);
    for (size_t j = 0; j < sys_.inputs.size(); ++j) sys_.input_fields[j][row] = rhs[i].diff(sys_.inputs[j]).subs(zero);
  }
}

void Loader::read_constraints(const YAML::Node& node) {
  if (sys_.order != 1) fail(node, "constraints", "Pfaffian constraints are for first-order systems (order: 1)");
  expect_seq(node, "constraints");
  if (node.size() == 0) fail(node, "constraints", "expected at least one constraint");
  if (node.size() >= sys_.state.size())
    fail(node, "constraints", fmt::format("{} constraints on {} states leave no motion (expected fewer than {})",
                                          node.size(), sys_.state.size(), sys_.state.size()));
  NameTable t = table(true, false, true, false, "a state, a velocity <state>_dot or a parameter");
  for (size_t i = 0; i < sys_.state.size(); ++i) {
    symbol v(sys_.state_names[i] + "_dot");
    t.names[v.get_name()] = v;
    sys_.velocities.push_back(v);
  }
  for (size_t c = 0; c < node.size(); ++c) {
    std::string key = fmt::format("constraints[{}]", c);
    ex e = expression(node[c], key, t);
    // polynomial of degree <= 1 in each velocity before anything is substituted
    // (cos(theta)/y_dot at y_dot = 0 would be a pole)
    const ex expanded = expand(e);
    for (const symbol& v : sys_.velocities)
      if (!expanded.is_polynomial(v) || expanded.degree(v) > 1)
        fail(node[c], key, fmt::format("'{}' is not linear in the velocities (expected sum A_j(q) q_dot_j; {} enters "
                                       "otherwise)",
                                       shown_text(node[c].Scalar()), v.get_name()));
    exmap zero;
    for (const symbol& v : sys_.velocities) zero[v] = 0;
    if (!normal(e.subs(zero)).is_zero())
      fail(node[c], key, "expected a constraint linear in the velocities with no velocity-free term");
    PfaffianConstraint pc{node[c].Scalar(), e, {}, text_loc(node[c])};
    for (const symbol& v : sys_.velocities) {
      ex a = e.diff(v);
      for (const symbol& w : sys_.velocities)
        if (!normal(a.diff(w)).is_zero())
          fail(node[c], key, fmt::format("'{}' is not linear in the velocities (expected sum A_j(q) q_dot_j)", shown_text(pc.text)));
      pc.covector.push_back(a.subs(zero));
    }
    bool all_zero = true;
    for (const ex& a : pc.covector) all_zero = all_zero && normal(a).is_zero();
    if (all_zero) fail(node[c], key, "the constraint is identically zero");
    sys_.constraints.push_back(pc);
  }
  sys_.from_constraints = true;
}

std::pair<double, double> Loader::read_range(const YAML::Node& n, const std::string& key, ex* lo, ex* hi) const {
  expect_seq(n, key);
  if (n.size() != 2) fail(n, key, fmt::format("expected [lo, hi], got a list of {}", n.size()));
  ex a = constant(n[0], key + "[0]"), b = constant(n[1], key + "[1]");
  double av = number(n[0], key + "[0]"), bv = number(n[1], key + "[1]");
  if (!(av < bv)) fail(n, key, fmt::format("expected lo < hi, got [{}, {}]", shown_text(n[0].Scalar(), 40), shown_text(n[1].Scalar(), 40)));
  if (lo) *lo = a;
  if (hi) *hi = b;
  return {av, bv};
}

void Loader::read_domain(const YAML::Node& node) {
  if (node.IsNull()) return;
  expect_map(node, "domain");
  for (const auto& kv : node) {
    const auto [s, key, index] = state_key(kv.first, "domain");
    Interval iv;
    auto [a, b] = read_range(kv.second, key, &iv.lo, &iv.hi);
    iv.lo_value = a;
    iv.hi_value = b;
    sys_.domain[s] = iv;
  }
}

void Loader::read_limits(const YAML::Node& node) {
  expect_map(node, "limits");
  sys_.limits_where = loc(node);
  std::vector<std::optional<InputLimit>> limits(sys_.inputs.size());
  for (const auto& kv : node) {
    std::string in = key_text(kv.first, "limits");
    std::string key = "limits." + shown_text(in, 60);
    auto it = std::find(sys_.input_names.begin(), sys_.input_names.end(), in);
    if (it == sys_.input_names.end())
      fail(kv.first, key, fmt::format("'{}' is not an input (expected one of: {})", shown_text(in, 60), join(sys_.input_names)));
    auto [lo, hi] = read_range(kv.second, key);
    // the law must be able to stop: u = 0 inside the range, and both signs (a driftless
    // system that can move one way only cannot come back)
    if (!(lo < 0 && hi > 0))
      fail(kv.second, key, fmt::format("expected lo < 0 < hi (the input must be able to stop and reverse), got [{}, {}]",
                                       shown_text(kv.second[0].Scalar(), 40), shown_text(kv.second[1].Scalar(), 40)));
    limits[static_cast<size_t>(it - sys_.input_names.begin())] = InputLimit{lo, hi, loc(kv.second)};
  }
  if (node.size() == 0) fail(node, "limits", "expected a range [lo, hi] for at least one input");
  sys_.limits = limits;
}

void Loader::read_reference(const YAML::Node& node) {
  expect_map(node, "reference");
  check_keys(node, "reference", {"outputs", "waypoints", "speed"});
  ReferenceSpec r;
  r.block = loc(node);
  if (sys_.simulation && !sys_.simulation->target.empty())
    fail(node, "reference", "a reference replaces simulation.target: give one or the other");
  if (node["waypoints"]) {
    if (node["outputs"]) fail(node["outputs"], "reference.outputs", "give either 'outputs' or 'waypoints', not both");
    const YAML::Node& wp = node["waypoints"];
    expect_map(wp, "reference.waypoints");
    size_t count = 0;
    for (const auto& kv : wp) {
      const auto [st, key, i] = state_key(kv.first, "reference.waypoints");
      expect_seq(kv.second, key);
      if (kv.second.size() < 2 || kv.second.size() > 1000)
        fail(kv.second, key, fmt::format("expected 2 to 1000 values, got {}", kv.second.size()));
      if (count != 0 && kv.second.size() != count)
        fail(kv.second, key, fmt::format("expected {} values, as many as the other waypoint lists, got {}", count,
                                         kv.second.size()));
      count = kv.second.size();
      std::vector<double> v;
      for (size_t j = 0; j < kv.second.size(); ++j) {
        const std::string k = fmt::format("{}[{}]", key, j);
        v.push_back(finite_value(constant(kv.second[j], k), kv.second[j], k));
      }
      r.waypoints.push_back({i, v});
      r.where[i] = loc(kv.second);
    }
    if (r.waypoints.empty()) fail(wp, "reference.waypoints", "expected a list of values for each flat output");
    if (node["speed"]) r.speed = positive(node["speed"], "reference.speed");
    sys_.reference = r;
    return;
  }
  if (node["speed"]) fail(node["speed"], "reference.speed", "speed belongs to waypoints (outputs are functions of t)");
  if (!node["outputs"])
    fail(node, "reference.outputs", "missing 'outputs' (the flat outputs as expressions in t) or 'waypoints'");
  const YAML::Node& out = node["outputs"];
  expect_map(out, "reference.outputs");
  NameTable t = table(false, false, true, true, "a parameter or t");
  for (const auto& kv : out) {
    const auto [st, key, i] = state_key(kv.first, "reference.outputs");
    r.outputs.push_back({i, expression(kv.second, key, t)});
    r.where[i] = text_loc(kv.second);
  }
  if (r.outputs.empty()) fail(out, "reference.outputs", "expected an expression in t for each flat output");
  sys_.reference = r;
}

void Loader::read_report(const YAML::Node& node) {
  expect_map(node, "report");
  check_keys(node, "report", {"plane", "units"});
  ReportSpec r;
  if (const YAML::Node& plane = node["plane"]) {
    expect_seq(plane, "report.plane");
    if (plane.size() < 2 || plane.size() > 3)
      fail(plane, "report.plane", fmt::format("expected [x, y] or [x, y, heading] (state names), got {} name{}",
                                              plane.size(), plane.size() == 1 ? "" : "s"));
    for (size_t j = 0; j < plane.size(); ++j) {
      const std::string k = fmt::format("report.plane[{}]", j);
      const std::string st = scalar(plane[j], k, "a state name");
      const int i = state_named(plane[j], k, st);
      if (std::find(r.plane.begin(), r.plane.end(), i) != r.plane.end())
        fail(plane[j], k, fmt::format("'{}' is named twice (expected distinct states)", st));
      r.plane.push_back(i);
    }
  }
  if (const YAML::Node& units = node["units"]) {
    expect_map(units, "report.units");
    for (const auto& kv : units) {
      const std::string name = key_text(kv.first, "report.units");
      const std::string key = "report.units." + shown_text(name, 60);
      const bool known = name == "t" || sys_.state_index(name) >= 0 ||
                         std::find(sys_.input_names.begin(), sys_.input_names.end(), name) != sys_.input_names.end();
      if (!known)
        fail(kv.first, key, fmt::format("'{}' is not a state, an input or t (expected one of: {}, {}, t)",
                                        shown_text(name, 60), join(sys_.state_names), join(sys_.input_names)));
      const std::string u = scalar(kv.second, key, "a unit (text such as m, rad or m/s)");
      if (u.empty() || u.size() > 24)
        fail(kv.second, key, fmt::format("expected a unit of 1 to 24 characters, got {}", u.size()));
      r.units[name] = u;
    }
  }
  sys_.report = r;
}

void Loader::read_chained_form(const YAML::Node& node) {
  expect_map(node, "chained_form");
  check_keys(node, "chained_form", {"generator", "chains", "coordinates", "target"});
  ChainedFormSpec cf;
  cf.where = loc(node);
  // coordinates are configuration-level functions (order p) or state functions (order 1)
  NameTable t;
  t.description = sys_.order == 1 ? "a state or parameter name" : "a configuration variable or parameter name";
  for (size_t i = 0; i < sys_.config_names.size(); ++i) t.names[sys_.config_names[i]] = sys_.state[i];
  for (const auto& p : sys_.parameters) t.names[p.name] = p.symbol;
  bool explicit_coords = static_cast<bool>(node["coordinates"]);
  bool from_generator = node["generator"] || node["chains"];
  if (explicit_coords && from_generator)
    fail(node, "chained_form", "give either 'generator' and 'chains', or 'coordinates', not both");
  if (!explicit_coords && !from_generator)
    fail(node, "chained_form", "expected 'generator' and 'chains', or 'coordinates'");
  if (from_generator) {
    if (sys_.order != 1)
      fail(node, "chained_form", "for order >= 2 give explicit 'coordinates' (configuration-level functions)");
    if (!node["generator"]) fail(node, "chained_form.generator", "missing 'generator' (h1, the coordinate z1)");
    if (!node["chains"]) fail(node, "chained_form.chains", "missing 'chains' (the last coordinate of each chain)");
    cf.generator = expression(node["generator"], "chained_form.generator", t);
    expect_seq(node["chains"], "chained_form.chains");
    if (node["chains"].size() == 0 || node["chains"].size() + 1 > sys_.inputs.size() + 0 + sys_.state.size())
      fail(node["chains"], "chained_form.chains", "expected at least one chain");
    if (node["chains"].size() + 1 != sys_.inputs.size())
      fail(node["chains"], "chained_form.chains",
           fmt::format("expected {} chain(s): one per input besides the generator's (the system has {} inputs)",
                       sys_.inputs.size() - 1, sys_.inputs.size()));
    for (size_t i = 0; i < node["chains"].size(); ++i)
      cf.chains.push_back(expression(node["chains"][i], fmt::format("chained_form.chains[{}]", i), t));
  } else {
    const YAML::Node& c = node["coordinates"];
    expect_seq(c, "chained_form.coordinates");
    if (c.size() != sys_.config_names.size())
      fail(c, "chained_form.coordinates",
           fmt::format("expected {} coordinates (one per {}), got {}", sys_.config_names.size(),
                       sys_.order == 1 ? "state" : "configuration variable", c.size()));
    for (size_t i = 0; i < c.size(); ++i)
      cf.coordinates.push_back(expression(c[i], fmt::format("chained_form.coordinates[{}]", i), t));
  }
  if (node["target"]) {
    cf.target = scalar(node["target"], "chained_form.target", "'chained' or 'power'");
    if (cf.target != "chained" && cf.target != "power")
      fail(node["target"], "chained_form.target", fmt::format("expected 'chained' or 'power', got '{}'", shown_text(cf.target, 60)));
  }
  sys_.chained_form = cf;
}

void Loader::read_perturbations(const YAML::Node& node) {
  expect_seq(node, "perturbations");
  NameTable t = table(true, false, true, true, "a state, chained coordinate z<k>, parameter or t");
  for (size_t k = 1; k <= sys_.state.size(); ++k) t.names[fmt::format("z{}", k)] = symbol(fmt::format("z{}", k));
  for (size_t i = 0; i < node.size(); ++i) {
    std::string key = fmt::format("perturbations[{}]", i);
    const YAML::Node& p = node[i];
    expect_map(p, key);
    check_keys(p, key, {"input", "expr", "bound", "regressor", "theta"});
    Perturbation pert;
    pert.where = loc(p);
    if (!p["input"]) fail(p, key + ".input", "missing 'input' (v<k> for a chained input, u<k> or an input name)");
    pert.input = scalar(p["input"], key + ".input", "an input name");
    bool ok = false;
    // v<k>, k in 1..m: checked as text first, so that no length of digits overflows
    const std::string k = pert.input.size() > 1 && pert.input[0] == 'v' ? pert.input.substr(1) : "";
    if (!k.empty() && k[0] != '0' && k.size() <= 9 && k.find_first_not_of("0123456789") == std::string::npos)
      ok = std::stoul(k) <= std::max<size_t>(sys_.inputs.size(), 1);
    if (std::find(sys_.input_names.begin(), sys_.input_names.end(), pert.input) != sys_.input_names.end()) ok = true;
    if (!ok)
      fail(p["input"], key + ".input",
           fmt::format("'{}' is not an input (expected v1..v{} or one of: {})", shown_text(pert.input, 60), sys_.inputs.size(),
                       join(sys_.input_names)));
    if (p["expr"]) pert.expr = expression(p["expr"], key + ".expr", t);
    if (p["bound"]) pert.bound = positive(p["bound"], key + ".bound");
    if (p["regressor"]) pert.regressor = expression(p["regressor"], key + ".regressor", t);
    if (p["theta"]) pert.theta = number(p["theta"], key + ".theta");
    if (pert.expr && pert.regressor) fail(p, key, "give either 'expr' or 'regressor' (with 'theta'), not both");
    if (!pert.expr && !pert.regressor) fail(p, key, "expected 'expr' or 'regressor'");
    if (pert.regressor && !pert.theta) fail(p, key + ".theta", "a 'regressor' needs 'theta' (the true value)");
    sys_.perturbations.push_back(pert);
  }
}

void Loader::read_controller(const YAML::Node& node) {
  expect_map(node, "controller");
  check_keys(node, "controller", {"method", "robust", "switching", "gains", "poles"});
  ControllerSpec c;
  c.where = loc(node);
  if (node["method"]) {
    c.method = scalar(node["method"], "controller.method", "a method name");
    c.method_where = loc(node["method"]);
    if (!is_method_name(c.method))
      fail(node["method"], "controller.method", fmt::format("'{}' is not a method name", shown_text(c.method, 60)));
  }
  if (node["robust"]) {
    c.robust = scalar(node["robust"], "controller.robust", "'none' or 'ism'");
    c.robust_given = true;
    if (c.robust != "none" && c.robust != "ism")
      fail(node["robust"], "controller.robust", fmt::format("expected 'none' or 'ism', got '{}'", shown_text(c.robust, 60)));
  }
  if (node["switching"]) {
    const YAML::Node& s = node["switching"];
    expect_map(s, "controller.switching");
    check_keys(s, "controller.switching", {"type", "eps"});
    if (s["type"]) c.switching = scalar(s["type"], "controller.switching.type", "a switching type");
    if (c.switching != "sign" && c.switching != "saturation" && c.switching != "super-twisting")
      fail(s["type"], "controller.switching.type",
           fmt::format("expected 'sign', 'saturation' or 'super-twisting', got '{}'", shown_text(c.switching, 60)));
    if (s["eps"]) c.switching_eps = positive(s["eps"], "controller.switching.eps");
  }
  if (node["gains"]) {
    expect_map(node["gains"], "controller.gains");
    for (const auto& kv : node["gains"]) {
      std::string g = key_text(kv.first, "controller.gains");
      if (!is_identifier(g)) fail(kv.first, "controller.gains", fmt::format("'{}' is not a gain name", shown_text(g, 60)));
      c.gains[g] = number(kv.second, "controller.gains." + g);
      c.gain_where[g] = loc(kv.second);
    }
  }
  if (node["poles"]) {
    expect_seq(node["poles"], "controller.poles");
    c.poles_where = loc(node["poles"]);
    for (size_t i = 0; i < node["poles"].size(); ++i) {
      double p = number(node["poles"][i], fmt::format("controller.poles[{}]", i));
      if (!(p < 0)) fail(node["poles"][i], fmt::format("controller.poles[{}]", i), "expected a negative real pole");
      c.poles.push_back(p);
    }
  }
  sys_.controller = c;
}

void Loader::read_simulation(const YAML::Node& node) {
  expect_map(node, "simulation");
  check_keys(node, "simulation", {"t_final", "step", "initial_conditions", "success_radius", "target", "sweep"});
  SimulationSpec s;
  s.where = loc(node);
  s.t_final_where = s.step_where = s.where;
  if (node["t_final"]) {
    s.t_final = positive(node["t_final"], "simulation.t_final");
    s.t_final_where = loc(node["t_final"]);
  }
  if (node["step"]) {
    s.step = positive(node["step"], "simulation.step");
    s.step_where = loc(node["step"]);
  }
  if (s.step >= s.t_final) fail(node["step"] ? node["step"] : node, "simulation.step", "expected a step smaller than t_final");
  if (node["success_radius"]) s.success_radius = positive(node["success_radius"], "simulation.success_radius");
  if (node["initial_conditions"]) s.initial_conditions = read_initial_conditions(node["initial_conditions"]);
  if (node["target"]) {
    s.target_where = loc(node["target"]);
    s.target = read_target(node["target"]);
  }
  if (node["sweep"]) s.sweep = read_sweep(node["sweep"]);
  sys_.simulation = s;
}

// Each initial condition: one number per state, inside the domain.
std::vector<std::vector<ex>> Loader::read_initial_conditions(const YAML::Node& ics) {
  std::vector<std::vector<ex>> out;
  expect_seq(ics, "simulation.initial_conditions");
  for (size_t i = 0; i < ics.size(); ++i) {
    std::string key = fmt::format("simulation.initial_conditions[{}]", i);
    expect_seq(ics[i], key);
    if (ics[i].size() != sys_.state.size())
      fail(ics[i], key,
           fmt::format("expected {} numbers ({}), got {}", sys_.state.size(), join(sys_.state_names), ics[i].size()));
    std::vector<ex> ic;
    for (size_t j = 0; j < ics[i].size(); ++j) {
      std::string k = fmt::format("{}[{}]", key, j);
      ex v = constant(ics[i][j], k);
      double value = finite_value(v, ics[i][j], k);
      check_in_domain(ics[i][j], k, sys_.state_names[j], value);
      ic.push_back(v);
    }
    out.push_back(ic);
  }
  return out;
}

// The target state: a value for every state, inside the domain.
std::vector<ex> Loader::read_target(const YAML::Node& tg) {
  expect_map(tg, "simulation.target");
  std::vector<ex> target(sys_.state.size());
  std::vector<bool> given(sys_.state.size(), false);
  for (const auto& kv : tg) {
    const auto [st, key, i] = state_key(kv.first, "simulation.target");
    target[i] = constant(kv.second, key);
    check_in_domain(kv.second, key, st, finite_value(target[i], kv.second, key));
    given[i] = true;
  }
  std::vector<std::string> missing;
  for (size_t i = 0; i < given.size(); ++i)
    if (!given[i]) missing.push_back(sys_.state_names[i]);
  if (!missing.empty())
    fail(tg, "simulation.target", fmt::format("expected a value for every state; missing: {}", join(missing)));
  return target;
}

// The Monte Carlo box (inside the domain), drawn parameters and perturbation scale.
SweepSpec Loader::read_sweep(const YAML::Node& w) {
  expect_map(w, "simulation.sweep");
  check_keys(w, "simulation.sweep", {"samples", "seed", "box", "parameters", "perturbation_scale"});
  SweepSpec sw;
  if (w["samples"]) sw.samples = static_cast<int>(integer(w["samples"], "simulation.sweep.samples", 1, 100000000));
  if (w["seed"]) sw.seed = static_cast<unsigned>(integer(w["seed"], "simulation.sweep.seed", 0, 4294967295L));
  if (!w["box"]) fail(w, "simulation.sweep.box", "missing 'box' (a range per state)");
  expect_map(w["box"], "simulation.sweep.box");
  for (const auto& kv : w["box"]) {
    const auto [st, key, index] = state_key(kv.first, "simulation.sweep.box");
    sw.box[st] = read_range(kv.second, key);
    // the box is sampled closed: it must lie inside the open domain
    auto d = sys_.domain.find(st);
    if (d != sys_.domain.end() && !(sw.box[st].first > d->second.lo_value && sw.box[st].second < d->second.hi_value))
      fail(kv.second, key,
           fmt::format("the box [{}, {}] is not inside the domain of {}, the open interval ({}, {})",
                       sw.box[st].first, sw.box[st].second, st, d->second.lo_value, d->second.hi_value));
  }
  if (w["parameters"]) {
    const YAML::Node& ps = w["parameters"];
    expect_map(ps, "simulation.sweep.parameters");
    if (ps.size() == 0) fail(ps, "simulation.sweep.parameters", "expected at least one parameter to draw");
    for (const auto& kv : ps) {
      std::string name = key_text(kv.first, "simulation.sweep.parameters");
      std::string key = "simulation.sweep.parameters." + shown_text(name, 60);
      const bool known = std::any_of(sys_.parameters.begin(), sys_.parameters.end(),
                                     [&](const Parameter& p) { return p.name == name; });
      std::vector<std::string> names;
      for (const auto& p : sys_.parameters) names.push_back(p.name);
      if (!known)
        fail(kv.first, key, names.empty() ? fmt::format("'{}' is not a parameter (the spec has none)", shown_text(name, 60))
                                          : fmt::format("'{}' is not a parameter (expected one of: {})", shown_text(name, 60), join(names)));
      sw.parameters.push_back(read_draw(kv.second, key, name));
    }
  }
  if (w["perturbation_scale"]) {
    const YAML::Node& ps = w["perturbation_scale"];
    if (sys_.perturbations.empty())
      fail(ps, "simulation.sweep.perturbation_scale", "the spec has no perturbations to scale");
    if (sw.draws_parameter("perturbation_scale"))
      fail(ps, "simulation.sweep.perturbation_scale", "a drawn parameter is named perturbation_scale too: rename it");
    sw.perturbation_scale = read_draw(ps, "simulation.sweep.perturbation_scale", "perturbation_scale");
    sw.perturbation_scale->scale = true;
  }
  return sw;
}

// [lo, hi] (uniform) or {mean: m, sd: s} (normal, s > 0)
SweepDrawSpec Loader::read_draw(const YAML::Node& n, const std::string& key, const std::string& name) const {
  SweepDrawSpec d;
  d.name = name;
  if (n.IsSequence()) {
    std::tie(d.a, d.b) = read_range(n, key);
    return d;
  }
  if (!n.IsMap()) fail(n, key, fmt::format("expected [lo, hi] (uniform) or {{mean: m, sd: s}} (normal), got {}", kind(n)));
  check_keys(n, key, {"mean", "sd"});
  if (!n["mean"] || !n["sd"]) fail(n, key, "expected both mean and sd (a normal draw)");
  d.normal = true;
  d.a = number(n["mean"], key + ".mean");
  d.b = positive(n["sd"], key + ".sd");
  return d;
}

}  // namespace

namespace {

SourceLocation offset_location(const std::string& file, const std::string& text, size_t offset) {
  int line = 1, col = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {file, line, col};
}

// Offset of the first byte that is not well-formed UTF-8 (YAML text is UTF-8),
// or npos.
size_t invalid_utf8(const std::string& s) {
  size_t i = 0;
  while (i < s.size()) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (len == 0 || i + len > s.size()) return i;
    if (c == 0) return i;
    for (size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return i;
    i += len;
  }
  return std::string::npos;
}

// YAML forbids duplicate keys; yaml-cpp keeps the first and drops the rest
// silently (a second `dynamics:` would vanish). Walks the whole tree without
// recursion, counting nodes (aliases revisit theirs) against a limit.
void check_yaml_tree(const YAML::Node& root, const std::string& file) {
  struct Item {
    YAML::Node node;
    std::string path;
  };
  std::vector<Item> todo{{root, ""}};
  size_t visited = 0;
  while (!todo.empty()) {
    Item it = todo.back();
    todo.pop_back();
    if (++visited > kMaxYamlNodes)
      throw SpecError({file, 1, 1}, "", fmt::format("the spec has more than {} YAML nodes (aliases counted at each use)",
                                                    kMaxYamlNodes));
    if (it.node.IsMap()) {
      std::map<std::string, int> first_line;
      for (const auto& kv : it.node) {
        std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
        std::string path = it.path.empty() ? shown_text(k, 60) : it.path + "." + shown_text(k, 60);
        if (kv.first.IsScalar()) {
          auto [pos, fresh] = first_line.emplace(k, kv.first.Mark().line + 1);
          if (!fresh) {
            YAML::Mark m = kv.first.Mark();
            throw SpecError({file, m.line + 1, m.column + 1}, path,
                            fmt::format("duplicate key '{}' (first given on line {}); YAML keys must be unique",
                                        shown_text(k, 60), pos->second));
          }
        }
        todo.push_back({kv.second, path});
      }
    } else if (it.node.IsSequence()) {
      for (size_t i = 0; i < it.node.size(); ++i) todo.push_back({it.node[i], fmt::format("{}[{}]", it.path, i)});
    }
  }
}

}  // namespace

Spec parse_system(const std::string& yaml_text, const std::string& file_label) {
  if (yaml_text.size() > kMaxSpecBytes)
    throw SpecError({file_label, 1, 1}, "",
                    fmt::format("the spec has {} bytes; the limit is {}", yaml_text.size(), kMaxSpecBytes));
  size_t bad = invalid_utf8(yaml_text);
  if (bad != std::string::npos)
    throw SpecError(offset_location(file_label, yaml_text, bad), "",
                    yaml_text[bad] == 0 ? "a NUL byte in the spec" : "the spec is not valid UTF-8 text");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SpecError({file_label, e.mark.line + 1, e.mark.column + 1}, "", "invalid YAML: " + shown_text(e.msg, 200));
  }
  try {
    check_yaml_tree(root, file_label);
    return Loader(file_label).load(root);
  } catch (const YAML::Exception& e) {
    throw SpecError({file_label, e.mark.line + 1, e.mark.column + 1}, "",
                    "unexpected YAML structure: " + shown_text(e.msg, 200));
  }
}

Spec load_system(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SpecError({path, 0, 0}, "", "cannot read the spec file (a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError({path, 0, 0}, "", "cannot read the spec file");
  // read at most one byte past the limit: a huge file (or /dev/zero) is refused, not loaded
  std::string text(kMaxSpecBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (in.bad()) throw SpecError({path, 0, 0}, "", "cannot read the spec file");
  return parse_system(text, path);
}

}  // namespace nhgen

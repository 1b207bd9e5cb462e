#include "eval/operations.h"

#include <algorithm>
#include <cmath>

#include "algebra/nonsmooth.h"

namespace nhgen {
using namespace GiNaC;

namespace {

bool cos_vanishes(const exvector& a) { return ex(cos(a[0])).is_zero(); }
bool sin_vanishes(const exvector& a) { return ex(sin(a[0])).is_zero(); }
bool at_zero(const exvector& a) { return a[0].is_zero(); }
bool both_zero(const exvector& a) { return a[0].is_zero() && a[1].is_zero(); }

// NaN propagates, as in the runtime's nhgen::max2 / min2
double max_value(double a, double b) { return std::isnan(a) || std::isnan(b) ? NAN : std::max(a, b); }
double min_value(double a, double b) { return std::isnan(a) || std::isnan(b) ? NAN : std::min(a, b); }

constexpr double kExpOverflow = 709;  // exp(709.8) is the largest double

Operation unary(const char* name, bool in_spec, ex (*build)(const exvector&), unsigned serial, const char* cpp,
                double (*eval1)(double), Interval1 (*interval)(Interval1)) {
  Operation op{};
  op.name = name;
  op.arity = 1;
  op.in_spec = in_spec;
  op.build = build;
  op.serial = serial;
  op.is_function = true;
  op.cpp = cpp;
  op.eval1 = eval1;
  op.interval = interval;
  op.cost = 1;
  return op;
}

// An entry a spec writes that becomes other nodes (sec(a) = 1/cos(a)).
Operation spelled(const char* name, ex (*build)(const exvector&)) {
  Operation op{};
  op.name = name;
  op.arity = 1;
  op.in_spec = true;
  op.build = build;
  return op;
}

Operation binary(const char* name, bool in_spec, ex (*build)(const exvector&), unsigned serial, const char* cpp,
                 double (*eval2)(double, double)) {
  Operation op = unary(name, in_spec, build, serial, cpp, nullptr, nullptr);
  op.arity = 2;
  op.eval2 = eval2;
  return op;
}

std::vector<Operation> build_table() {
  std::vector<Operation> t;
  auto add = [&](Operation op, bool periodic = false, double overflow = 0, bool (*pole)(const exvector&) = nullptr) {
    op.periodic = periodic;
    op.overflow_past = overflow;
    op.pole = pole;
    t.push_back(op);
  };
  // the spec's functions, in the order the errors list them
  add(unary("sin", true, [](const exvector& a) { return ex(sin(a[0])); }, sin_SERIAL::serial, "std::sin",
            [](double x) { return std::sin(x); }, interval_sin),
      true);
  add(unary("cos", true, [](const exvector& a) { return ex(cos(a[0])); }, cos_SERIAL::serial, "std::cos",
            [](double x) { return std::cos(x); }, interval_cos),
      true);
  add(unary("tan", true, [](const exvector& a) { return ex(tan(a[0])); }, tan_SERIAL::serial, "std::tan",
            [](double x) { return std::tan(x); }, interval_tan),
      true, 0, cos_vanishes);
  add(spelled("sec", [](const exvector& a) { return 1 / cos(a[0]); }), true, 0, cos_vanishes);
  add(spelled("csc", [](const exvector& a) { return 1 / sin(a[0]); }), true, 0, sin_vanishes);
  add(spelled("cot", [](const exvector& a) { return cos(a[0]) / sin(a[0]); }), true, 0, sin_vanishes);
  add(unary("asin", true, [](const exvector& a) { return ex(asin(a[0])); }, asin_SERIAL::serial, "std::asin",
            [](double x) { return std::asin(x); }, nullptr));
  add(unary("acos", true, [](const exvector& a) { return ex(acos(a[0])); }, acos_SERIAL::serial, "std::acos",
            [](double x) { return std::acos(x); }, nullptr));
  add(unary("atan", true, [](const exvector& a) { return ex(atan(a[0])); }, atan_SERIAL::serial, "std::atan",
            [](double x) { return std::atan(x); }, interval_atan));
  add(binary("atan2", true, [](const exvector& a) { return ex(atan2(a[0], a[1])); }, atan2_SERIAL::serial,
             "std::atan2", [](double y, double x) { return std::atan2(y, x); }),
      false, 0, both_zero);
  add(unary("sinh", true, [](const exvector& a) { return ex(sinh(a[0])); }, sinh_SERIAL::serial, "std::sinh",
            [](double x) { return std::sinh(x); }, interval_sinh),
      false, kExpOverflow);
  add(unary("cosh", true, [](const exvector& a) { return ex(cosh(a[0])); }, cosh_SERIAL::serial, "std::cosh",
            [](double x) { return std::cosh(x); }, interval_cosh),
      false, kExpOverflow);
  add(unary("tanh", true, [](const exvector& a) { return ex(tanh(a[0])); }, tanh_SERIAL::serial, "std::tanh",
            [](double x) { return std::tanh(x); }, interval_tanh));
  add(unary("exp", true, [](const exvector& a) { return ex(exp(a[0])); }, exp_SERIAL::serial, "std::exp",
            [](double x) { return std::exp(x); }, interval_exp),
      false, kExpOverflow);
  add(unary("log", true, [](const exvector& a) { return ex(log(a[0])); }, log_SERIAL::serial, "std::log",
            [](double x) { return std::log(x); }, nullptr),
      false, 0, at_zero);
  add(spelled("sqrt", [](const exvector& a) { return sqrt(a[0]); }));
  add(unary("abs", true, [](const exvector& a) { return ex(abs(a[0])); }, abs_SERIAL::serial, "std::fabs",
            [](double x) { return std::fabs(x); }, interval_abs));
  // the laws' own (algebra/nonsmooth.h), printed as calls into the runtime
  add(unary("sgn", false, [](const exvector& a) { return ex(sgn(a[0])); }, sgn_SERIAL::serial, "nhgen::sgn",
            sgn_value, nullptr));
  add(unary("sat", false, [](const exvector& a) { return ex(sat(a[0])); }, sat_SERIAL::serial, "nhgen::sat",
            sat_value, nullptr));
  add(binary("max2", false, [](const exvector& a) { return ex(max2(a[0], a[1])); }, max2_SERIAL::serial,
             "nhgen::max2", max_value));
  add(binary("min2", false, [](const exvector& a) { return ex(min2(a[0], a[1])); }, min2_SERIAL::serial,
             "nhgen::min2", min_value));
  return t;
}

}  // namespace

const std::vector<Operation>& operations() {
  static const std::vector<Operation> table = build_table();  // after GiNaC's serials are registered
  return table;
}

const Operation* spec_operation(const std::string& name) {
  for (const Operation& op : operations())
    if (op.in_spec && name == op.name) return &op;
  return nullptr;
}

const Operation* function_operation(const function& f) {
  const unsigned serial = f.get_serial();
  for (const Operation& op : operations())
    if (op.is_function && op.serial == serial) return &op;
  return nullptr;
}

}  // namespace nhgen

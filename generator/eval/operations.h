// The one table of the functions an expression may hold. For each: how a spec
// spells it and its arity, the GiNaC expression the parser builds, the GiNaC
// function it is (if any), its C++ spelling in emitted code, its double and
// interval implementations, its printing cost, and what the parser refuses
// about constant arguments. The expression parser, the in-process evaluator
// (compiled_expr.h), interval arithmetic (interval.h), the C++ printer and the
// operation count all read it, so a function is added in one place.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "eval/interval.h"

namespace nhgen {

struct Operation {
  const char* name;  // the spec's spelling (and GiNaC's name where `serial` is set)
  int arity;         // 1 or 2
  bool in_spec;      // a spec may write it; sgn, sat, max2 and min2 are the laws' own
  // What the parser builds from the arguments: sec(a) is 1/cos(a), sqrt a power.
  GiNaC::ex (*build)(const GiNaC::exvector& a);
  // The GiNaC function this entry is (sec, csc, cot and sqrt are none: they
  // become other nodes), and what it computes where it is one.
  unsigned serial;  // valid when is_function
  bool is_function;
  const char* cpp;  // the emitted call: "std::sin", "nhgen::sgn"
  double (*eval1)(double);
  double (*eval2)(double, double);
  Interval1 (*interval)(Interval1);  // nullptr: interval arithmetic cannot bound it
  int cost;                          // operations the printed call counts as
  // the parser's checks of a constant argument
  bool periodic;         // arguments past 1e15 lose every digit: refused
  double overflow_past;  // |a| beyond which the value is not a double (0: none)
  // whether the exact arguments sit on a pole, refused by the parser before
  // GiNaC's eval() throws from inside a constructor (nullptr: no poles)
  bool (*pole)(const GiNaC::exvector& a);
};

// Every entry, the spec's functions first in the order the errors list them.
const std::vector<Operation>& operations();
// The entry a spec spells `name` (nullptr: none).
const Operation* spec_operation(const std::string& name);
// The entry of a GiNaC function (nullptr: not one of the table's).
const Operation* function_operation(const GiNaC::function& f);

}  // namespace nhgen

// Expressions of a spec: infix strings read through GiNaC's parser.
// Names are checked before parsing so that an unknown one is reported at its
// own column; decimal literals become exact rationals (0.5 -> 1/2) so that the
// analysis stays exact.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "spec/spec_error.h"

namespace nhgen {

// The names an expression may use, each bound to its GiNaC value.
struct NameTable {
  std::map<std::string, GiNaC::ex> names;
  std::string description;  // what is allowed, for error messages
};

// The functions every expression may call, with their arity.
const std::vector<std::pair<std::string, int>>& supported_functions();

// Parses `text`. `start` is the location of the text's first character.
GiNaC::ex parse_expression(const std::string& text, const NameTable& table,
                           const SourceLocation& start, const std::string& key);

// Exact value of a decimal or integer literal ("1e-3" -> 1/1000).
GiNaC::numeric exact_number(const std::string& literal);

}  // namespace nhgen

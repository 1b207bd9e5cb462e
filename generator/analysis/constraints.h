// Pfaffian constraints A(q) q' = 0: integrability of each and of the set (the
// admissible fields themselves come from the loader, spec/admissible_fields.h).
#pragma once
#include <string>
#include <vector>

#include "algebra/seeds.h"
#include "spec/spec.h"

namespace nhgen {

struct ConstraintCheck {
  std::string text;
  GiNaC::ex expr;
  bool integrable = false;  // Frobenius: w ^ dw = 0
  bool exact = false;       // thesis test (3.9): dA_j/dq_k = dA_k/dq_j (w = dh)
  std::string witness;      // a nonzero component of w ^ dw when not integrable
};

struct ConstraintReport {
  std::vector<ConstraintCheck> each;
  bool set_integrable = false;      // the admissible distribution is involutive
  size_t distribution_rank = 0;     // rank of the fields and their first brackets
  size_t admissible_dimension = 0;  // n - (number of independent constraints)
};

ConstraintReport check_constraints(const Spec& sys_with_fields, std::uint64_t seed = kDefaultSeed);

}  // namespace nhgen

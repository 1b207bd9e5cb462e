// Chained forms: built from a generator h1 and chain ends h_j (first order), or
// verified from explicit coordinates (any order), with the input map, its
// inverse and the singular set, each claim proved by substitution.
#pragma once
#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "algebra/seeds.h"
#include "analysis/singular_set.h"
#include "spec/spec.h"

namespace nhgen {

// Murray-Sastry conditions for two-input, single-chain driftless systems:
// Delta0 = span{g1, g2, ad g2, ..., ad^(n-2) g2} (g1 normalized so L_g1 h1 = 1),
// Delta1 = span{g2, ..., ad^(n-2) g2}, Delta2 = span{g2, ..., ad^(n-3) g2}.
struct MurraySastry {
  bool applies = false;
  bool delta0_full_rank = false;
  bool delta1_involutive = false, delta2_involutive = false;
  bool h1_annihilates_delta1 = false;  // dh1 . Delta1 = 0
  bool h2_annihilates_delta2 = false;  // dh2 . Delta2 = 0
  bool h1_h2_independent = false;
  bool all() const {
    return delta0_full_rank && delta1_involutive && delta2_involutive && h1_annihilates_delta1 &&
           h2_annihilates_delta2 && h1_h2_independent;
  }
};

struct ChainedForm {
  std::string method;                      // "generator" | "coordinates"
  int order = 1;
  std::vector<GiNaC::ex> coordinates;      // the full chained state z = Phi(x), readable
  std::vector<std::string> state_names;    // z1..zn (order p: z1.., z1_dot.., ...)
  std::vector<std::string> input_names;    // v1..vm
  std::vector<GiNaC::ex> inputs;           // v_i(x, u), drift terms included
  std::vector<GiNaC::ex> inverse_inputs;   // u_j(x, v)
  std::vector<std::vector<int>> chains;    // 1-based configuration-level indices, head first
  bool verified = false;                   // the transformed dynamics are exactly canonical
  int relations_checked = 0;               // chain relations (followers) proved zero
  std::vector<SingularFactor> singular;    // det B zeros, det dPhi/dx zeros, poles
  // n > 6: det B and det dPhi/dx are not factored but sampled over the domain
  bool determinants_sampled = false;
  bool sampled_sign_change = false;        // a sampled determinant changes sign in the domain
  std::string sampling_note;
  bool valid_in_domain = false;
  MurraySastry conditions;
  // generator construction when several input fields move h1: which field
  // drives and how the others were recombined (g'_j = g_j - (L_gj h1 / L_gd h1) g_d)
  std::string recombination;
  std::vector<GiNaC::symbol> v;            // the chained-input symbols used in inverse_inputs
};

// Throws SpecError (at the chained_form key) when the spec's proposal fails,
// with the first nonzero residual.
// seed: of the sampled determinant and the zero tests (algebra/seeds.h).
ChainedForm build_chained_form(const Spec& sys, const ChainedFormSpec& spec, std::uint64_t seed = kDefaultSeed);

struct ChainedCandidate {
  std::string generator;
  std::vector<std::string> chains;
  bool works = false;
  bool valid_in_domain = false;
  bool undecided = false;  // a rank test overflowed at every sample: neither proved nor refuted
  std::string reason;      // why not, or the singular set in brief
};
// Tries every state as generator and every choice of chain ends among the others.
std::vector<ChainedCandidate> find_chained_forms(const Spec& sys, std::uint64_t seed = kDefaultSeed);

}  // namespace nhgen

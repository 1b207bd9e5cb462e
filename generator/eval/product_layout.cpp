#include "eval/product_layout.h"

#include "eval/literal.h"

namespace nhgen {
using namespace GiNaC;

std::size_t ProductLayout::calls() const {
  std::size_t n = 0;
  for (const auto* side : {&numer, &denom})
    for (const LayoutItem& it : *side)
      n += it.kind == LayoutItem::Kind::Sqrt || it.kind == LayoutItem::Kind::CubeRoot || it.kind == LayoutItem::Kind::Pow;
  return n;
}

ProductLayout product_layout(const numeric& coeff, const std::vector<LayoutFactor>& factors) {
  ProductLayout p;
  std::vector<LayoutItem> numer, denom;
  const numeric limit(kMaxExpandedPower);
  for (const LayoutFactor& f : factors) {
    LayoutItem it;
    it.operand = f.base;
    if (f.k_operand) {
      it.kind = LayoutItem::Kind::Pow;
      it.exponent = f.k_operand;
      numer.push_back(it);
    } else if (f.k.is_integer() && abs(f.k) <= limit) {
      it.kind = LayoutItem::Kind::Operand;
      for (long i = 0; i < abs(f.k).to_long(); ++i) (f.k.is_positive() ? numer : denom).push_back(it);
    } else if (f.k.is_equal(numeric(1, 2)) || f.k.is_equal(numeric(-1, 2))) {
      it.kind = LayoutItem::Kind::Sqrt;
      (f.k.is_positive() ? numer : denom).push_back(it);
    } else if (f.k.is_equal(numeric(1, 3))) {
      it.kind = LayoutItem::Kind::CubeRoot;
      numer.push_back(it);
    } else {
      it.kind = LayoutItem::Kind::Pow;
      it.number = f.k;
      numer.push_back(it);
    }
  }
  p.negative = coeff.is_negative();
  const numeric c = abs(coeff);
  auto number = [](const numeric& v) {
    LayoutItem it;
    it.kind = LayoutItem::Kind::Number;
    it.number = v;
    return it;
  };
  if (is_small_fraction(c)) {
    if (!c.numer().is_equal(numeric(1)) || numer.empty()) p.numer.push_back(number(c.numer()));
    if (!c.denom().is_equal(numeric(1))) p.denom.push_back(number(c.denom()));
  } else if (!c.is_equal(numeric(1)) || numer.empty()) {
    p.numer.push_back(number(c));
  }
  p.numer.insert(p.numer.end(), numer.begin(), numer.end());
  p.denom.insert(p.denom.end(), denom.begin(), denom.end());
  return p;
}

ProductLayout term_layout(const Term& t) { return product_layout(t.coeff, {{t.operand, numeric(t.exponent), {}}}); }

ProductLayout instruction_layout(const Instruction& in) {
  if (in.kind == Instruction::Kind::Power) {
    const Operand& k = in.args[1];
    if (k.kind == Operand::Kind::Number) return product_layout(numeric(1), {{in.args[0], k.number, {}}});
    return product_layout(numeric(1), {{in.args[0], numeric(1), k}});
  }
  std::vector<LayoutFactor> factors;
  for (const Term& t : in.terms) factors.push_back({t.operand, numeric(t.exponent), {}});
  return product_layout(in.constant, factors);
}

}  // namespace nhgen

#include "algebra/lie.h"

#include "algebra/work_limits.h"

namespace nhgen {
using namespace GiNaC;

FieldCalculus::FieldCalculus(TrigForm& trig, std::vector<symbol> state) : trig_(trig), state_(std::move(state)) {}

VectorField FieldCalculus::to_sc(const VectorField& f) {
  WorkStep step("the trigonometric normal form of the fields");
  VectorField r;
  r.reserve(f.size());
  for (const ex& e : f) {
    r.push_back(trig_.canonical(trig_.to_sc(e)));
    check_work(r.back());
  }
  return r;
}

const std::vector<ex>& FieldCalculus::gradient(const ex& h) {
  auto it = gradients_.find(h);
  if (it != gradients_.end()) return it->second;
  std::vector<ex> g;
  g.reserve(state_.size());
  for (const symbol& x : state_) g.push_back(h.is_zero() || is_a<numeric>(h) ? ex(0) : trig_.diff(h, x));
  return gradients_.emplace(h, std::move(g)).first->second;
}

ex FieldCalculus::lie_derivative_unsimplified(const ex& h, const VectorField& f) {
  const std::vector<ex>& dh = gradient(h);
  exvector terms;
  for (size_t j = 0; j < state_.size(); ++j)
    if (!f[j].is_zero() && !dh[j].is_zero()) terms.push_back(dh[j] * f[j]);
  return add(terms);
}

ex FieldCalculus::lie_derivative(const ex& h, const VectorField& f) {
  return trig_.canonical(lie_derivative_unsimplified(h, f));
}

VectorField FieldCalculus::bracket(const VectorField& f, const VectorField& g) {
  WorkStep step("a Lie bracket");
  const size_t n = state_.size();
  VectorField r(n);
  for (size_t i = 0; i < n; ++i) {
    exvector terms;
    const std::vector<ex>& dg = gradient(g[i]);
    const std::vector<ex>& df = gradient(f[i]);
    for (size_t j = 0; j < n; ++j) {
      if (!f[j].is_zero() && !dg[j].is_zero()) terms.push_back(dg[j] * f[j]);
      if (!g[j].is_zero() && !df[j].is_zero()) terms.push_back(-df[j] * g[j]);
    }
    r[i] = terms.empty() ? ex(0) : trig_.canonical(add(terms));
    check_work(r[i]);
  }
  return r;
}

VectorField FieldCalculus::ad(const VectorField& f, const VectorField& g, int k) {
  VectorField r = g;
  for (int i = 0; i < k; ++i) r = bracket(f, r);
  return r;
}

bool FieldCalculus::is_zero(const VectorField& f) const {
  for (const ex& e : f)
    if (!e.is_zero() && !trig_.is_zero(e).zero) return false;
  return true;
}

}  // namespace nhgen

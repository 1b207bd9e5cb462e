#include "algebra/determinant.h"

#include "algebra/trig_factor.h"

namespace nhgen {
using namespace GiNaC;

ex FactoredDeterminant::value() const {
  ex r = constant;
  for (const auto& [f, k] : factors) r *= pow(f, k);
  return r;
}

namespace {

// adds k * (factors of p) to the list, merging equal factors (up to sign)
void accumulate(const ex& p, int k, const TrigForm& trig, FactoredDeterminant& d) {
  TrigFactorization f = factor_sc(p, trig);
  d.constant *= pow(f.constant, k);
  for (const auto& [g, m] : f.factors) {
    bool merged = false;
    for (auto& [h, n] : d.factors) {
      if (trig.is_zero(h - g).zero) {
        n += k * m;
        merged = true;
      } else if (trig.is_zero(h + g).zero) {
        n += k * m;
        if ((k * m) % 2) d.constant = -d.constant;
        merged = true;
      }
      if (merged) break;
    }
    if (!merged) d.factors.push_back({g, k * m});
  }
}

}  // namespace

FactoredDeterminant factored_determinant(const std::vector<VectorField>& cols, const TrigForm& trig) {
  const size_t n = cols.size();
  FactoredDeterminant out;
  std::vector<std::vector<ex>> A(n, std::vector<ex>(n));
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i) A[i][j] = cols[j][i];
  std::vector<bool> row_done(n, false), col_done(n, false);
  int sign = 1;
  std::vector<ex> pivots;
  for (size_t step = 0; step < n; ++step) {
    std::vector<size_t> row_count(n, 0), col_count(n, 0);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j)
        if (!row_done[i] && !col_done[j] && !A[i][j].is_zero()) {
          ++row_count[i];
          ++col_count[j];
        }
    size_t pr = n, pc = n, best_cost = 0, best_size = 0;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        if (row_done[i] || col_done[j] || A[i][j].is_zero()) continue;
        size_t cost = (row_count[i] - 1) * (col_count[j] - 1);
        // operands without a numeric coefficient: GiNaC writes c*(a - b) as
        // (-c)*(b - a) or, for c = -1, as 1*(b - a) depending on addresses
        const ex& a = A[i][j];
        size_t size = is_a<numeric>(a) ? 0 : a.nops() + 1 - (is_a<mul>(a) && is_a<numeric>(a.op(a.nops() - 1)) ? 1 : 0);
        if (pr == n || cost < best_cost || (cost == best_cost && size < best_size)) {
          pr = i;
          pc = j;
          best_cost = cost;
          best_size = size;
        }
      }
    if (pr == n) {
      out.constant = 0;
      out.factors.clear();
      return out;
    }
    // sign of the permutation: remaining rows and columns passed over
    size_t before = 0;
    for (size_t i = 0; i < pr; ++i) before += !row_done[i];
    for (size_t j = 0; j < pc; ++j) before += !col_done[j];
    if (before % 2) sign = -sign;
    const ex pivot = A[pr][pc];
    pivots.push_back(pivot);
    for (size_t i = 0; i < n; ++i) {
      if (row_done[i] || i == pr || A[i][pc].is_zero()) continue;
      ex factor = A[i][pc] / pivot;
      for (size_t j = 0; j < n; ++j) {
        if (col_done[j] || j == pc || A[pr][j].is_zero()) continue;
        A[i][j] = trig.canonical(A[i][j] - factor * A[pr][j]);
      }
    }
    row_done[pr] = true;
    col_done[pc] = true;
  }
  out.constant = sign;
  for (const ex& p : pivots) {
    ex nd = trig.canonical(p).numer_denom();
    accumulate(nd.op(0), 1, trig, out);
    accumulate(nd.op(1), -1, trig, out);
  }
  std::vector<std::pair<ex, int>> kept;
  for (const auto& f : out.factors)
    if (f.second != 0) kept.push_back(f);
  out.factors = kept;
  return out;
}

}  // namespace nhgen

#include "synthesis/waypoint_path.h"

#include <algorithm>
#include <numeric>

#include "algebra/internal_error.h"
#include "algebra/nonsmooth.h"
#include "synthesis/linear_design.h"

using namespace GiNaC;

namespace nhgen {

namespace {

// The polynomial on [a, b] in powers of (s - a) with P^(k)(a) = da[k], P^(k)(b) = db[k], k = 0..m.
ex hermite_piece(const symbol& s, const numeric& a, const numeric& b, const std::vector<numeric>& da,
                 const std::vector<numeric>& db) {
  const size_t m = da.size(), deg = 2 * m - 1;
  const numeric h = b - a;
  // the first m coefficients are da[k] / k!; the rest from the conditions at b
  std::vector<numeric> c(deg + 1, 0);
  for (size_t k = 0; k < m; ++k) c[k] = da[k] / factorial(numeric(static_cast<long>(k)));
  matrix M(m, m), rhs(m, 1);
  for (size_t k = 0; k < m; ++k) {  // P^(k)(b) = sum_q c_q q!/(q-k)! h^(q-k)
    numeric known = 0;
    for (size_t q = k; q <= deg; ++q) {
      const numeric coef = factorial(numeric(static_cast<long>(q))) / factorial(numeric(static_cast<long>(q - k))) *
                            GiNaC::pow(h, numeric(static_cast<long>(q - k)));
      if (q < m) known += coef * c[q];
      else M(k, q - m) = coef;
    }
    rhs(k, 0) = db[k] - known;
  }
  const matrix sol = M.inverse().mul(rhs);
  for (size_t q = m; q <= deg; ++q) c[q] = ex_to<numeric>(sol(q - m, 0));
  ex p = 0;
  for (size_t q = 0; q <= deg; ++q) p += c[q] * pow(s - a, static_cast<int>(q));
  return p;
}

}  // namespace

ex hermite_path(const symbol& s, const std::vector<double>& knots, const std::vector<double>& values, int order) {
  NHGEN_ASSERT(knots.size() >= 2 && knots.size() == values.size() && order >= 0, "hermite_path: bad waypoints");
  // ascending knots (the polynomial in s does not depend on the direction of travel)
  std::vector<size_t> idx(knots.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (knots.front() > knots.back()) std::reverse(idx.begin(), idx.end());
  std::vector<numeric> S, Y;
  for (size_t i : idx) {
    S.push_back(to_rational(knots[i]));
    Y.push_back(to_rational(values[i]));
  }
  const size_t J = S.size(), m = static_cast<size_t>(order) + 1;
  std::vector<std::vector<numeric>> d(J, std::vector<numeric>(m, 0));
  for (size_t j = 0; j < J; ++j) {
    d[j][0] = Y[j];
    if (m > 1 && j > 0 && j + 1 < J) d[j][1] = (Y[j + 1] - Y[j - 1]) / (S[j + 1] - S[j - 1]);
  }
  const ex half = numeric(1, 2);
  ex y = half * (1 - sgn(s - S[0])) * Y[0] + half * (1 + sgn(s - S[J - 1])) * Y[J - 1];
  for (size_t j = 0; j + 1 < J; ++j)
    y += half * (sgn(s - S[j]) - sgn(s - S[j + 1])) * hermite_piece(s, S[j], S[j + 1], d[j], d[j + 1]);
  return y;
}

}  // namespace nhgen

#include "synthesis/linear_design.h"

#include <fmt/format.h>

#include <cmath>

#include <Eigen/Dense>

#include "spec/spec_error.h"

using namespace GiNaC;

namespace nhgen {

namespace {
matrix identity(unsigned n) { return ex_to<matrix>(unit_matrix(n)); }
}  // namespace

numeric to_rational(double v) {
  // continued fraction, stopped at denominators above 10^6
  const double x = std::fabs(v);
  long long p0 = 0, q0 = 1, p1 = 1, q1 = 0;
  double r = x;
  for (int it = 0; it < 40; ++it) {
    const double a = std::floor(r);
    const long long p2 = static_cast<long long>(a) * p1 + p0, q2 = static_cast<long long>(a) * q1 + q0;
    if (q2 > 1000000) break;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    if (std::fabs(x - static_cast<double>(p1) / q1) <= 1e-15 * std::max(1.0, x)) break;
    const double frac = r - a;
    if (frac < 1e-300) break;
    r = 1 / frac;
  }
  numeric q = numeric(p1) / numeric(q1);
  return v < 0 ? -q : q;
}

matrix ackermann(const matrix& A, const matrix& b, const std::vector<numeric>& poles) {
  const unsigned n = A.rows();
  NHGEN_ASSERT(poles.size() == n, "ackermann: one pole per state");
  matrix C(n, n), col = b;
  for (unsigned j = 0; j < n; ++j) {
    for (unsigned i = 0; i < n; ++i) C(i, j) = col(i, 0);
    col = A.mul(col);
  }
  NHGEN_ASSERT(!C.determinant().is_zero(), "ackermann: (A, b) is not controllable");
  matrix pA = identity(n);
  for (const numeric& p : poles) pA = pA.mul(A.sub(identity(n).mul_scalar(p)));
  matrix en(1, n);
  en(0, n - 1) = 1;
  return en.mul(ex_to<matrix>(C.inverse())).mul(pA);
}

namespace {

Eigen::MatrixXd to_eigen(const matrix& M) {
  Eigen::MatrixXd E(M.rows(), M.cols());
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) E(i, j) = ex_to<numeric>(evalf(M(i, j))).to_double();
  return E;
}

Eigen::MatrixXd kron(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd K(A.rows() * B.rows(), A.cols() * B.cols());
  for (long i = 0; i < A.rows(); ++i)
    for (long j = 0; j < A.cols(); ++j) K.block(i * B.rows(), j * B.cols(), B.rows(), B.cols()) = A(i, j) * B;
  return K;
}

// X with Acl^T X + X Acl + C = 0: vec(Acl^T X + X Acl) = (I (x) Acl^T + Acl^T (x) I) vec(X).
Eigen::MatrixXd lyapunov_double(const Eigen::MatrixXd& Acl, const Eigen::MatrixXd& C) {
  const long n = Acl.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd M = kron(I, Acl.transpose()) + kron(Acl.transpose(), I);
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  Eigen::VectorXd x = M.partialPivLu().solve(-c);
  return Eigen::Map<Eigen::MatrixXd>(x.data(), n, n);
}

}  // namespace

ex characteristic_polynomial(const matrix& A, const symbol& s) {
  return expand(identity(A.rows()).mul_scalar(s).sub(A).determinant());
}

matrix lyapunov_matrix(const matrix& A) {
  const unsigned n = A.rows();
  std::vector<symbol> p;
  matrix P(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j) {
      p.emplace_back(fmt::format("p{}_{}", i, j));
      P(i, j) = P(j, i) = p.back();
    }
  matrix E = A.transpose().mul(P).add(P.mul(A)).add(identity(n));
  lst eqs, vars;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j) eqs.append(E(i, j) == 0);
  for (const auto& s : p) vars.append(s);
  ex sol = lsolve(eqs, vars);
  NHGEN_ASSERT(sol.nops() == p.size(), "lyapunov_matrix: no unique solution (A not Hurwitz?)");
  return ex_to<matrix>(ex(P).subs(ex_to<lst>(sol)));
}

bool positive_definite(const matrix& P) {
  const unsigned n = P.rows();
  for (unsigned k = 1; k <= n; ++k) {
    matrix M(k, k);
    for (unsigned i = 0; i < k; ++i)
      for (unsigned j = 0; j < k; ++j) M(i, j) = P(i, j);
    ex d = M.determinant();
    if (!is_a<numeric>(d) || !(ex_to<numeric>(d) > 0)) return false;
  }
  return true;
}

matrix lqr_gain(const matrix& A, const matrix& b, const matrix& K0, double q, double r) {
  const Eigen::MatrixXd Ad = to_eigen(A), bd = to_eigen(b);
  Eigen::MatrixXd K = to_eigen(K0);
  const long n = Ad.rows();
  const Eigen::MatrixXd Q = q * Eigen::MatrixXd::Identity(n, n);
  for (int it = 0; it < 60; ++it) {
    const Eigen::MatrixXd Acl = Ad - bd * K;
    const Eigen::MatrixXd P = lyapunov_double(Acl, Q + r * K.transpose() * K);
    const Eigen::MatrixXd next = bd.transpose() * P / r;
    const double change = (next - K).norm();
    K = next;
    if (change <= 1e-13 * (1 + K.norm())) break;
  }
  matrix out(1, n);
  for (long i = 0; i < n; ++i) out(0, i) = to_rational(K(0, i));
  return out;
}

HurwitzCheck check_hurwitz(const matrix& A) {
  HurwitzCheck h;
  try {
    h.P = lyapunov_matrix(A);
    h.hurwitz = positive_definite(h.P);
  } catch (const InternalError&) {
    h.hurwitz = false;
  }
  h.summary = fmt::format("A_cl^T P + P A_cl = -I has an exact solution P > 0 (leading minors), so A_cl is Hurwitz: {}",
                          h.hurwitz ? "yes" : "NO");
  return h;
}

PolePlacementCheck check_pole_placement(const matrix& A, const matrix& b, const matrix& K,
                                        const std::vector<numeric>& poles) {
  PolePlacementCheck c;
  matrix Acl = A.sub(b.mul(K));
  symbol s("s");
  ex want = 1;
  for (const numeric& p : poles) want *= (s - p);
  c.charpoly_matches = expand(characteristic_polynomial(Acl, s) - expand(want)).is_zero();
  bool hurwitz = true;
  for (const numeric& p : poles) hurwitz = hurwitz && p.is_real() && p < 0;
  if (c.charpoly_matches && hurwitz) {
    c.P = lyapunov_matrix(Acl);
    c.lyapunov_positive = positive_definite(c.P);
  }
  std::string ps;
  for (const numeric& p : poles) ps += (ps.empty() ? "" : ", ") + fmt::format("{:.6g}", p.to_double());
  c.summary = fmt::format("det(sI - (A - bK)) = prod(s - p) over Q: {}; poles {}; A_cl^T P + P A_cl = -I with P > 0 "
                          "(exact leading minors): {}",
                          c.charpoly_matches ? "yes" : "NO", ps, c.lyapunov_positive ? "yes" : "NO");
  return c;
}

}  // namespace nhgen

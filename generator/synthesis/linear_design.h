// Exact linear design for the LTI models the stabilizers reduce to: pole
// placement (Ackermann over Q, so no conditioning issue whatever the size),
// the Lyapunov matrix of a Hurwitz matrix, and the checks that certify them.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace nhgen {

// The closest rational with denominator <= 10^6 (gains are read as doubles;
// 0.02 becomes 1/50 exactly, so designs with them stay exact).
GiNaC::numeric to_rational(double v);

// K with eig(A - b K) = poles (A: n x n, b: n x 1), by Ackermann's formula
// K = e_n^T C^-1 p(A). Throws InternalError if (A, b) is not controllable.
GiNaC::matrix ackermann(const GiNaC::matrix& A, const GiNaC::matrix& b, const std::vector<GiNaC::numeric>& poles);

// LQR gain K = R^-1 b^T P for x' = A x + b u, cost integral of q |x|^2 + r u^2,
// by Newton-Kleinman from the stabilizing gain K0 (Lyapunov equations solved
// in double precision), rounded to rationals so that the closed loop can be
// certified exactly (check_hurwitz).
GiNaC::matrix lqr_gain(const GiNaC::matrix& A, const GiNaC::matrix& b, const GiNaC::matrix& K0, double q, double r);

// A Hurwitz, shown exactly: A^T P + P A = -I has a solution P > 0 (Lyapunov).
struct HurwitzCheck {
  bool hurwitz = false;
  GiNaC::matrix P;
  std::string summary;
};
HurwitzCheck check_hurwitz(const GiNaC::matrix& A);

// det(s I - A) as a polynomial in s.
GiNaC::ex characteristic_polynomial(const GiNaC::matrix& A, const GiNaC::symbol& s);

// P solving A^T P + P A = -I exactly (A Hurwitz).
GiNaC::matrix lyapunov_matrix(const GiNaC::matrix& A);

// Sylvester's criterion on exact leading principal minors.
bool positive_definite(const GiNaC::matrix& P);

struct PolePlacementCheck {
  bool charpoly_matches = false;  // det(sI - (A - bK)) == prod (s - p_i), exactly
  bool lyapunov_positive = false; // P > 0 with A_cl^T P + P A_cl = -I
  GiNaC::matrix P;
  std::string summary;
};
PolePlacementCheck check_pole_placement(const GiNaC::matrix& A, const GiNaC::matrix& b, const GiNaC::matrix& K,
                                        const std::vector<GiNaC::numeric>& poles);

}  // namespace nhgen

# Independent cross-check (SymPy, not nhgen's code) of the accessibility rank
# of tests/specs/surface_vessel_6.yaml at its rest points u = v = r = 0:
# every Lyndon-basis bracket (standard bracketing) of {f, g1, g2} up to depth
# d, evaluated exactly at (x, y, psi, 0, 0, 0). [a, b] = Db a - Da b.
import sys
import sympy as sp
x, y, psi, u, v, r = X = sp.symbols('x y psi u v r')
m11, m22, m33, d11, d22, d33 = (sp.Rational(6, 5), sp.Rational(9, 5), sp.Rational(1, 2), sp.Rational(2, 5), 1, sp.Rational(3, 10))
f = sp.Matrix([u*sp.cos(psi) - v*sp.sin(psi), u*sp.sin(psi) + v*sp.cos(psi), r,
               m22/m11*v*r - d11/m11*u, -m11/m22*u*r - d22/m22*v, (m11 - m22)/m33*u*v - d33/m33*r])
g1 = sp.Matrix([0, 0, 0, 1/m11, 0, 0]); g2 = sp.Matrix([0, 0, 0, 0, 0, 1/m33])
gens = {1: f, 2: g1, 3: g2}
def br(a, b): return sp.simplify(b.jacobian(X) * a - a.jacobian(X) * b)
def lyndon(k, maxlen):
    out = []; w = [1]
    while w:
        out.append(tuple(w)); m = len(w)
        while len(w) < maxlen: w.append(w[len(w) - m])
        while w and w[-1] == k: w.pop()
        if w: w[-1] += 1
    return sorted(out, key=len)
D = int(sys.argv[1]) if len(sys.argv) > 1 else 4
words = lyndon(3, D); ws = set(words); memo = {}
def F(w):
    if w in memo: return memo[w]
    if len(w) == 1: res = gens[w[0]]
    else:
        k = next(k for k in range(1, len(w)) if w[k:] in ws)
        res = br(F(w[:k]), F(w[k:]))
    memo[w] = res; return res
for point in ({x: 0, y: 0, psi: 0}, {x: sp.Rational(-3, 7), y: sp.Rational(5, 11), psi: sp.Rational(2, 9)}):
    for d in range(1, D + 1):
        cols = [F(w).subs(point).subs({u: 0, v: 0, r: 0}) for w in words if len(w) <= d]
        print(f"rest point {point}: depth {d}: rank {sp.Matrix.hstack(*cols).rank()}", flush=True)

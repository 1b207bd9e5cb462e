# Independent cross-check (SymPy, not nhgen's code): car with 3 on-axle trailers
# (Sordalen model, L = d_i = 1), in coordinates (x, y, phi, a1..a4) with
# a1 = theta3, a2 = theta2 - theta3, a3 = theta1 - theta2, a4 = theta0 - theta1.
# Fields are polynomials in S_i = sin a_i, C_i = cos a_i, T = tan phi; the
# derivation d/da_i: S_i -> C_i, C_i -> -S_i; d/dphi: T -> 1 + T^2.
# Lyndon basis (standard bracketing) of the free Lie algebra on {g1, g2}.
# Rank of all basis brackets up to depth d at exact rational points on a4 = +-pi/2.
import sys, random
from fractions import Fraction
import sympy as sp
S = sp.symbols('S1:5'); C = sp.symbols('C1:5'); T = sp.Symbol('T')
gens = list(S) + list(C) + [T]
coords = ['x', 'y', 'phi', 'a1', 'a2', 'a3', 'a4']
def P(e): return sp.Poly(e, *gens, domain='QQ')
def d(p, k):  # derivative of polynomial p wrt coordinate k
    if k in (0, 1): return P(0)
    if k == 2: return p.diff(T) * P(1 + T**2)
    i = k - 3
    return p.diff(S[i]) * P(C[i]) - p.diff(C[i]) * P(S[i])
S1, S2, S3, S4 = S; C1, C2, C3, C4 = C
g1 = [C1*C2*C3*C4, S1*C2*C3*C4, 0, C4*C3*S2, C4*S3 - C4*C3*S2, S4 - C4*S3, T - S4]
g2 = [0, 0, 1, 0, 0, 0, 0]
g1 = [P(e) for e in g1]; g2 = [P(e) for e in g2]
def bracket(f, g):  # [f, g] = Dg f - Df g
    return [sum((d(g[i], j) * f[j] - d(f[i], j) * g[j] for j in range(7) if True), P(0)) for i in range(7)]
def lyndon(maxlen):
    words = []; w = [1]
    while w:
        words.append(tuple(w))
        m = len(w)
        while len(w) < maxlen: w.append(w[len(w) - m])
        while w and w[-1] == 2: w.pop()
        if w: w[-1] += 1
    return sorted(words, key=len)
D = int(sys.argv[1]) if len(sys.argv) > 1 else 8
words = lyndon(D)
field = {}
def F(w):
    if w in field: return field[w]
    if len(w) == 1: r = g1 if w[0] == 1 else g2
    else:
        for k in range(1, len(w)):
            v = w[k:]
            if v in lynset: u = w[:k]; break  # longest proper Lyndon suffix: smallest k
        r = bracket(F(u), F(v))
    field[w] = r; return r
lynset = set(words)
def circle(t): return Fraction(2*t, 1 + t*t) if False else (sp.Rational(2)*t/(1+t*t), (1-t*t)/(1+t*t))
random.seed(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
def rnd(): return sp.Rational(random.choice([x for x in range(-97, 98) if x not in (0,)]), random.randint(29, 97))
points = []
for s4 in (1, -1):
    pt = {S4: s4, C4: 0, T: rnd()}
    for i in range(3):
        sv, cv = circle(rnd()); pt[S[i]] = sv; pt[C[i]] = cv
    points.append(pt)
for depth in range(1, D + 1):
    cols = [F(w) for w in words if len(w) <= depth]
    for pt in points:
        vals = [tuple(pt[g] for g in gens)]
        M = sp.Matrix([[c[i].eval(dict(zip(gens, vals[0]))) if not c[i].is_zero else 0 for c in cols] for i in range(7)])
        print(f"depth {depth}: {len(cols)} brackets, rank {M.rank()} at S4 = {pt[S4]}", flush=True)

#!/usr/bin/env python3
"""SymPy cross-check of the example specs (examples/*.yaml, tests/data/*.yaml).

For each spec:
  - checks that every expression uses only the allowed functions and declared
    names, and that `dynamics` is affine in the inputs;
  - builds the first-order form (order p: x = (q, q', ..., q^(p-1)),
    f = (q', ..., q^(p-1), dynamics at u = 0), g_i = input columns); for a
    `constraints` spec, a basis of the admissible fields (kernel of the
    constraint matrix, denominators cleared);
  - left-normed Lie brackets [X, B] (X a generator, drift included, B of the
    previous depth), convention [a, b] = Db a - Da b; greedy choice of fields
    that raise the rank at a random point (seed 1, 40 digits), f itself never
    chosen (strong accessibility); stops at full rank, when the algebra closes,
    or at depth 6;
  - symbolic determinant of the chosen n fields, in sin/cos form, factored;
  - chained form: derivative of the coordinates along the dynamics, residual
    against the canonical form (exact zero test: tan/sec/... -> sin/cos,
    expand_trig, half-angle tangent substitution, cancel), the input map
    v = B(x) u (+ drift part for order p) and det B factored;
  - a few comparisons with formulas printed in the thesis.
usage: python3 bench/sympy_crosscheck_examples.py [SPEC.yaml ...]
"""
import glob, keyword, os, random, re, sys
import sympy as sp
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FUNCS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "sec": sp.sec, "csc": sp.csc,
         "cot": sp.cot, "asin": sp.asin, "acos": sp.acos, "atan": sp.atan,
         "atan2": sp.atan2, "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh,
         "exp": sp.exp, "log": sp.log, "sqrt": sp.sqrt, "abs": sp.Abs}
MAXDEPTH = 6


def safe(name):  # python keywords (lambda) cannot be parsed by sympify
    return name + "_" if keyword.iskeyword(name) else name


class Spec:
    pass


def parse_expr(text, ns, where):
    text = str(text)
    for tok in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text):
        if tok not in FUNCS and tok != "pi" and tok not in ns:
            raise SystemExit(f"{where}: undeclared name {tok!r} in {text!r}")
    py = re.sub(r"[A-Za-z_][A-Za-z0-9_]*", lambda m: safe(m.group(0)), text).replace("^", "**")
    loc = {safe(k): v for k, v in ns.items()}
    loc.update(FUNCS); loc["pi"] = sp.pi
    return sp.sympify(py, locals=loc)


def deriv_name(q, k):
    return q if k == 0 else {1: q + "_dot", 2: q + "_ddot"}.get(k, f"{q}_d{k}")


def load(path):
    with open(path) as fh:
        d = yaml.safe_load(fh)
    S = Spec(); S.raw = d; S.name = d["name"]; S.path = path
    S.order = int(d.get("order", 1))
    q = list(d["states"])
    S.q = [sp.Symbol(n) for n in q]
    S.params = {sp.Symbol(k): sp.nsimplify(v) for k, v in (d.get("parameters") or {}).items()}
    ns = {str(p): p for p in S.params}
    ns["t"] = sp.Symbol("t")
    if "constraints" in d:
        qd = [sp.Symbol(deriv_name(n, 1)) for n in q]
        ns.update({str(s): s for s in S.q + qd})
        rows = []
        for c in d["constraints"]:
            e = parse_expr(c, ns, f"{path}: constraints")
            row = [sp.diff(e, v) for v in qd]
            assert sp.expand(e - sum(r * v for r, v in zip(row, qd))) == 0, "not linear in velocities"
            rows.append(row)
        S.A = sp.Matrix(rows)
        S.X = S.q; S.n = len(S.X); S.inputs = []
        S.f = sp.zeros(S.n, 1)
        basis = []
        for v in S.A.nullspace():
            v = v.applyfunc(lambda e: sp.together(to_sincos(sp.simplify(e))))
            den = sp.lcm([sp.fraction(e)[1] for e in v])
            basis.append(v.applyfunc(lambda e: sp.simplify(sp.cancel(e * den))))
        S.g = basis
        return S
    S.inputs = [sp.Symbol(n) for n in d["inputs"]]
    full = [sp.Symbol(deriv_name(n, k)) for k in range(S.order) for n in q]
    ns.update({str(s): s for s in full + S.inputs})
    dyn = [parse_expr(d["dynamics"][n], ns, f"{path}: dynamics.{n}") for n in q]
    for n, e in zip(q, dyn):
        for a in S.inputs:
            for b in S.inputs:
                assert sp.simplify(sp.diff(e, a, b)) == 0, f"{n} not affine in inputs"
    zero = {u: 0 for u in S.inputs}
    S.X = full; S.n = len(full)
    nq = len(q)
    S.f = sp.Matrix(full[nq:] + [e.subs(zero) for e in dyn])
    S.g = [sp.Matrix([0] * (S.n - nq) + [sp.diff(e, u) for e in dyn]) for u in S.inputs]
    S.ns = ns
    if "chained_form" in d:
        cf = d["chained_form"]
        if "coordinates" in cf:
            S.coords = [parse_expr(c, ns, f"{path}: chained_form") for c in cf["coordinates"]]
        else:
            S.coords = None
            S.gen = parse_expr(cf["generator"], ns, path)
            S.chains = [parse_expr(c, ns, path) for c in cf["chains"]]
    for key in ("perturbations",):
        for p in d.get(key) or []:
            zs = {f"z{i+1}": sp.Symbol(f"z{i+1}") for i in range(nq)}
            ns2 = dict(ns); ns2.update(zs)
            parse_expr(p.get("expr", p.get("regressor")), ns2, f"{path}: perturbations")
    for k in ("domain",):
        for n in (d.get(k) or {}):
            assert n in ns, f"domain key {n} undeclared"
    return S


# ---------- exact zero test and display forms ----------
def to_sincos(e):
    return e.replace(sp.tan, lambda a: sp.sin(a) / sp.cos(a)).replace(
        sp.sec, lambda a: 1 / sp.cos(a)).replace(sp.csc, lambda a: 1 / sp.sin(a)).replace(
        sp.cot, lambda a: sp.cos(a) / sp.sin(a))


def half_angle(e):
    e = sp.expand_trig(to_sincos(e))
    rep = {}
    for fn in e.atoms(sp.sin, sp.cos):
        a = fn.args[0]
        if not a.is_Symbol:
            return None
        T = sp.Symbol("T_" + str(a))
        rep[sp.sin(a)] = 2 * T / (1 + T**2)
        rep[sp.cos(a)] = (1 - T**2) / (1 + T**2)
    return sp.cancel(sp.together(e.xreplace(rep)))


def is_zero(e):
    h = half_angle(e)
    if h is not None:
        return sp.fraction(h)[0] == 0
    return sp.simplify(e) == 0


def nice(e):
    e = sp.simplify(e)
    c = [e, sp.factor(e), sp.trigsimp(e)]
    return min(c, key=lambda x: len(str(x)))


def factor_trig(e):
    """sin/cos form as one fraction; numerator and denominator factored."""
    e = sp.together(sp.expand_trig(to_sincos(sp.simplify(e))))
    num, den = sp.fraction(sp.cancel(e))
    return sp.factor(num), sp.factor(den)


# ---------- Lie brackets and rank ----------
def bracket(a, b, X):
    c = b.jacobian(X) * a - a.jacobian(X) * b
    return c.applyfunc(lambda e: sp.simplify(e) if e != 0 else e)


def numeric_point(S, rng, rest=False, values=False):  # noqa: E302
    """Random rational point; rest: derivative states = 0 (equilibria, order p);
    values: parameters at the spec's values, else random (generic)."""
    nq = len(S.q)
    pt = {s: sp.Rational(rng.randint(-700, 700), 1000) for s in S.X}
    if rest:
        for s in S.X[nq:]:
            pt[s] = 0
    for p, v in S.params.items():
        pt[p] = v if values else sp.Rational(rng.randint(100, 900), 1000)
    return pt


def rank_at(cols, pt):
    if not cols:
        return 0
    M = sp.Matrix.hstack(*cols).xreplace(pt).evalf(40)
    return M.rank(iszerofunc=lambda e: abs(e) < 1e-25)


class Brackets:
    """Left-normed brackets [X, B], X a generator (f included), B of the previous
    depth; zero and repeated (up to sign) fields dropped. Levels cached."""
    def __init__(self, S):
        self.S = S
        drift = any(e != 0 for e in S.f)
        self.gens = ([("f", S.f, 1)] if drift else []) + [(f"g{i+1}", g, 1) for i, g in enumerate(S.g)]
        self.levels = [self.gens]
        self.seen = [v for _, v, _ in self.gens]
        self.closed = False

    def level(self, d):
        while len(self.levels) < d and not self.closed:
            k = len(self.levels) + 1
            nxt = []
            for an, a, _ in self.gens:
                for bn, b, _ in self.levels[-1]:
                    if an == bn:
                        continue
                    c = bracket(a, b, self.S.X)
                    if all(is_zero(e) for e in c):
                        continue
                    if any(all(is_zero(x - y) for x, y in zip(c, s)) or
                           all(is_zero(x + y) for x, y in zip(c, s)) for s in self.seen):
                        continue
                    self.seen.append(c)
                    nxt.append((f"[{an},{bn}]", c, k))
            self.levels.append(nxt)
            if not nxt:
                self.closed = True
        return self.levels[d - 1] if d <= len(self.levels) else []


def greedy(S, L, pts):
    """Fields (f excluded) that raise the rank at the points, depth by depth."""
    chosen = []
    for nm, v, d in L.gens:
        if nm != "f" and max(rank_at([c for _, c, _ in chosen] + [v], p) for p in pts) > len(chosen):
            chosen.append((nm, v, d))
    d = 1
    while len(chosen) < S.n and d < MAXDEPTH:
        d += 1
        lev = L.level(d)
        if not lev and L.closed:
            break
        for nm, c, k in lev:
            cand = [v for _, v, _ in chosen] + [c]
            if max(rank_at(cand, p) for p in pts) > len(chosen):
                chosen.append((nm, c, k))
                if len(chosen) == S.n:
                    break
    return chosen, d


def analyze(S, rng):
    L = Brackets(S)
    drift = len(L.gens) > len(S.g)
    runs = {"generic": [numeric_point(S, rng) for _ in range(2)]}
    if drift:
        runs["at rest (q' = ... = 0)"] = [numeric_point(S, rng, rest=True) for _ in range(2)]
    origin = numeric_point(S, rng, values=True)
    origin.update({s: 0 for s in S.X})
    runs["origin, spec parameter values"] = [origin]
    res = {"n": S.n, "drift": drift, "runs": {}}
    for label, pts in runs.items():
        chosen, levels = greedy(S, L, pts)
        r = {"rank": len(chosen), "depth": max([k for _, _, k in chosen] or [0]), "levels": levels,
             "basis": chosen, "closed": L.closed and len(L.levels) <= levels + 1}
        if len(chosen) == S.n:
            det = sp.Matrix.hstack(*[v for _, v, _ in chosen]).det(method="berkowitz")
            r["det"] = nice(det)
            r["det_factors"] = factor_trig(det)
        res["runs"][label] = r
    return res


# ---------- chained form ----------
def total_derivative(h, S, u_included):
    F = S.f + sum((g * u for g, u in zip(S.g, S.inputs)), sp.zeros(S.n, 1))
    return (sp.Matrix([h]).jacobian(S.X) * (F if u_included else S.f))[0]


def structure(S):
    """(generator index, list of chains as index lists head..tail) for order 1."""
    if S.name.startswith("underwater"):
        return [[1, 2], [3, 4], [5]]
    return [list(range(1, len(S.coords)))]


def chained_check(S):
    out = {}
    if S.order == 1:
        if S.coords is None:  # generator + chains[0], z_{k-1} = L_{g1/L_g1 h1} z_k
            g1 = S.g[0]
            Lg = lambda h: (sp.Matrix([h]).jacobian(S.X) * g1)[0]
            g1n = (g1 / Lg(S.gen)).applyfunc(sp.simplify)
            L = lambda h: sp.simplify((sp.Matrix([h]).jacobian(S.X) * g1n)[0])
            z = [S.chains[0]]
            for _ in range(S.n - 2):
                z.append(L(z[-1]))
            S.coords = [S.gen] + z[::-1]
            out["derived coordinates"] = S.coords
        z = S.coords
        zd = [sp.expand(total_derivative(h, S, True)) for h in z]
        chains = structure(S)
        v = [zd[0]] + [zd[c[0]] for c in chains]
        resid = []
        for c in chains:
            for k in range(1, len(c)):
                r = zd[c[k]] - z[c[k - 1]] * zd[0]
                resid.append((f"z{c[k]+1}' - z{c[k-1]+1} v1", r, is_zero(r)))
        B = sp.Matrix([[sp.diff(e, u) for u in S.inputs] for e in v])
        out.update(v=[nice(e) for e in v], B=B, residuals=resid)
        out["detB"] = nice(B.det())
        out["detB_factors"] = factor_trig(B.det())
        return out
    # order p: y_i(q), y^(p) along the full first-order form
    p, y = S.order, S.coords
    ders = []
    for h in y:
        e = h
        for k in range(p - 1):
            e = total_derivative(e, S, False)
        ders.append(sp.expand(total_derivative(e, S, True)))
    r = ders[2] - y[1] * ders[0]
    v = ders[:2]
    B = sp.Matrix([[sp.diff(e, u) for u in S.inputs] for e in v])
    out.update(v=[nice(e) for e in v], B=B,
               residuals=[(f"y3^({p}) - y2 y1^({p})", r, is_zero(r))])
    out["detB"] = nice(B.det())
    out["detB_factors"] = factor_trig(B.det())
    return out


# ---------- comparisons with printed formulas ----------
def extras(S):
    X = dict((str(s), s) for s in S.X + S.inputs + list(S.params))
    lines = []
    if S.name == "hopping_robot":
        Y1, Y2 = S.g
        Y12 = bracket(Y1, Y2, S.X); Y3 = bracket(Y2, Y12, S.X)
        G = sp.Matrix.hstack(Y1, Y2, Y3)
        lines.append(f"[Y1,Y2] = {list(Y12)}; [Y2,[Y1,Y2]] = {[nice(e) for e in Y3]}")
        lines.append(f"printed G = [Y1,Y2,[Y2,[Y1,Y2]]]: det = {nice(G.det())}  (zero at x2^2 = 1/3)")
    if S.name == "fire_truck":
        x = [X[f"x{i}"] for i in range(1, 7)]
        Y1, Y2, Y3 = S.g
        Y13 = bracket(Y1, Y3, S.X); Y112 = bracket(Y1, bracket(Y1, Y2, S.X), S.X)
        a = x[2] - x[3] + x[4]
        pr5 = sp.sec(x[2]) * sp.sec(x[3]) * sp.cos(a) + sp.sin(a) * sp.tan(x[2])
        pr6 = sp.sec(x[1])**2 * sp.sec(x[4])**3
        lines.append(f"[Y1,Y3]_5 = {nice(Y13[4])}; equals printed: {is_zero(Y13[4] - pr5)}; "
                     f"equals sec^2(x3)(cos x5 + sin x5 tan x4): "
                     f"{is_zero(Y13[4] - sp.sec(x[2])**2*(sp.cos(x[4]) + sp.sin(x[4])*sp.tan(x[3])))}")
        lines.append(f"[Y1,[Y1,Y2]]_6 = {nice(Y112[5])}; equals printed (sec x5)^3: {is_zero(Y112[5] - pr6)}")
        pr55 = (sp.sec(x[1]) * sp.sec(x[3]))**2 * sp.sec(x[2]) * sp.cos(a) - sp.sin(a) * sp.tan(x[3])
        lines.append(f"[Y1,[Y1,Y2]]_5 equals printed b3: {is_zero(Y112[4] - pr55)}; [Y1,Y2]_4 equals printed "
                     f"-sec^2(x2) sec(x4): {is_zero(bracket(Y1, Y2, S.X)[3] + sp.sec(x[1])**2*sp.sec(x[3]))}")
        # printed chained map of 4.3.5.2, read in this model's indexing
        zp = [x[0], sp.sec(x[3])**3 * sp.tan(x[2]), sp.tan(x[3]), x[1],
              -sp.sin(x[4] - x[3] + x[5]) * sp.sec(x[3]) * sp.sec(x[4]), x[5]]
        zc = [x[0], sp.sec(x[3])**3 * sp.tan(x[1]), sp.tan(x[3]), x[5],
              -sp.sin(a) * sp.sec(x[2]) * sp.sec(x[3]), x[4]]
        for label, z in (("printed (4.3.5.2)", zp), ("re-indexed", zc)):
            S.coords = z
            S_struct = [[1, 2, 3], [4, 5]]
            zd = [sp.expand(total_derivative(h, S, True)) for h in z]
            res = []
            for c in S_struct:
                for k in range(1, len(c)):
                    res.append(is_zero(zd[c[k]] - z[c[k - 1]] * zd[0]))
            B = sp.Matrix([[sp.diff(e, u) for u in S.inputs] for e in (zd[0], zd[1], zd[4])])
            lines.append(f"chained map {label}: z = {z}; tails zero: {res}; v1 = {nice(zd[0])}; "
                         f"det B = {nice(B.det())}")
        S.coords = None
    if S.name == "ppr_jerk":
        f, g1, g2 = S.f, S.g[0], S.g[1]
        B = lambda a, b: bracket(a, b, S.X)
        fg1 = B(f, g1); fg2 = B(f, g2); ffg1 = B(f, fg1); ffg2 = B(f, fg2)
        c7 = B(g2, ffg1); c8 = B(f, c7); c9 = B(f, c8)
        M = sp.Matrix.hstack(g1, g2, fg1, fg2, ffg1, ffg2, c7, c8, c9)
        lines.append(f"thesis' list (6.11) g1,g2,[f,g1],[f,g2],[f,[f,g1]],[f,[f,g2]],[g2,[f,[f,g1]]],"
                     f"[f,[g2,[f,[f,g1]]]],[f,[f,[g2,[f,[f,g1]]]]]: det = {nice(M.det(method='berkowitz'))}")
        lines.append(f"  [g2,[f,[f,g1]]] = {fmt_field(c7)}")
        xs, th, ys = S.q
        d3 = lambda h: total_derivative(total_derivative(total_derivative(h, S, False), S, False), S, True)
        r = d3(ys) - th * d3(xs)
        lines.append(f"coordinates = states (x, theta, y): residual y(3) - theta x(3) = {nice(r)}")
    if S.name in ("manipulator_3dof", "ppr_planar"):
        u1, u2 = S.inputs
        if S.name == "manipulator_3dof":
            th, thd, lam = X["theta"], X["theta_dot"], X["lambda"]
            w1, w2 = u1, (sp.sin(th) * u1 - sp.cos(th) * u2) / lam  # w1 = xi1, w2 = theta''
            pr = [w1 - lam * sp.sin(th) * w2 - lam * sp.cos(th) * thd**2,
                  sp.sec(th)**2 * w2 + 2 * sp.sec(th)**2 * sp.tan(th) * thd**2]
            lab = "printed v1, v2 of (5.23)"
        else:
            q3, q3d, a5, a6 = X["q3"], X["q3_dot"], X["a5"], X["a6"]
            pr = [u1 + a6 / a5 * sp.sin(q3) * u2 + a6 / a5 * sp.cos(q3) * q3d**2,
                  a5 * sp.sec(q3)**2 * u2 + 2 * a5 * sp.sec(q3)**2 * sp.tan(q3) * q3d**2]
            lab = "printed u1, u2 of (5.34)"
        ok = [is_zero(d - p) for d, p in zip(S._chk["v"], pr)]
        lines.append(f"{lab} equal the derived chained inputs: {ok}")
    if S.name == "four_wheel_car":
        th, ph, l, u1, u2 = X["theta"], X["phi"], X["l"], X["u1"], X["u2"]
        v2 = u2 / (l * sp.cos(th)**3 * sp.cos(ph)**2) + 3 * sp.sin(th) * sp.tan(ph)**2 * u1 / (l**2 * sp.cos(th)**4)
        pr = -3 / l * sp.tan(th) * sp.sin(ph)**2 * u1 + l * sp.cos(th)**3 * sp.cos(ph)**2 * u2
        lines.append(("v2 errata form", v2)); lines.append(("v2 printed 4.3.5.1", pr))
    if S.name.startswith("underwater"):
        ph, th, ps = X["phi"], X["theta"], X["psi"]
        a = [sp.sin(th) / (sp.cos(ph) * sp.cos(ps)**2), sp.cos(th) / (sp.cos(ph) * sp.cos(ps)**2),
             (-sp.cos(ph) * sp.cos(ps) - sp.sin(ph) * sp.sin(th) * sp.sin(ps)) / (sp.cos(th)**2 * sp.cos(ps)**2),
             (sp.sin(ph) * sp.cos(ps) - sp.cos(ph) * sp.sin(th) * sp.sin(ps)) / (sp.cos(th)**2 * sp.cos(ps)**2),
             sp.sin(ph) * sp.sin(th) / sp.cos(th), sp.cos(ph) * sp.sin(th) / sp.cos(th)]
        lines.append(("printed a1..a6 (4.32)", a))
    return lines


def fmt_field(v):
    return "(" + ", ".join(str(nice(e)) for e in v) + ")"


def report(path):
    S = load(path)
    rng = random.Random(1)
    print(f"=== {S.name}  ({os.path.relpath(path, ROOT)})  order {S.order}, n = {S.n}")
    if hasattr(S, "A"):
        print(f"  constraint matrix A = {S.A.tolist()}")
        print(f"  admissible basis: {[fmt_field(g) for g in S.g]}")
        if S.A.rows == 1 and S.n == 3:  # omega ^ d omega
            w = list(S.A.row(0)); x = S.X
            c = (w[0] * (sp.diff(w[2], x[1]) - sp.diff(w[1], x[2]))
                 + w[1] * (sp.diff(w[0], x[2]) - sp.diff(w[2], x[0]))
                 + w[2] * (sp.diff(w[1], x[0]) - sp.diff(w[0], x[1])))
            dw = [sp.diff(w[j], x[i]) - sp.diff(w[i], x[j]) for i in range(3) for j in range(i + 1, 3)]
            print(f"  omega^d omega = ({nice(c)}) dx1^dx2^dx3;  d omega = 0: {all(is_zero(e) for e in dw)}")
    else:
        print(f"  f = {fmt_field(S.f)}")
        for i, g in enumerate(S.g):
            print(f"  g{i+1} = {fmt_field(g)}")
    res = analyze(S, rng)
    for label, r in res["runs"].items():
        note = ("algebra closed: every bracket of the next depth vanishes or repeats"
                if r["closed"] else f"bracket depths computed: {r['levels']}")
        print(f"  [{label} points] rank {r['rank']} of {res['n']}; basis depth {r['depth']}; {note}")
        for nm, v, d in r["basis"]:
            if not nm.startswith("g"):
                print(f"    {nm} (depth {d}) = {fmt_field(v)}")
        if "det" in r:
            num, den = r["det_factors"]
            print(f"    det = {r['det']}")
            print(f"    factored (sin/cos form): numerator {num} ; denominator {den}")
    if getattr(S, "raw", {}).get("chained_form") is not None:
        c = chained_check(S)
        if "derived coordinates" in c:
            print(f"  chained coordinates (derived): {c['derived coordinates']}")
        else:
            print(f"  chained coordinates: {S.coords}")
        for i, e in enumerate(c["v"]):
            print(f"    v{i+1} = {e}")
        for label, res, ok in c["residuals"]:
            print(f"    residual {label}: {'0 (exact)' if ok else nice(res)}")
        print(f"    det dv/du = {c['detB']}  [num {c['detB_factors'][0]} ; den {c['detB_factors'][1]}]")
        ok = all(x[2] for x in c["residuals"])
        print(f"  chained-form check: {'PASS' if ok else 'FAIL'}")
        S._chk = c
    for ln in extras(S):
        if isinstance(ln, tuple):
            label, val = ln
            if S.name == "four_wheel_car":
                v2 = S._chk["v"][1]
                print(f"  {label}: equals derived v2: {is_zero(v2 - val)}")
            else:
                B = S._chk["B"]
                # derived A in terms of u1bar = cos(psi) cos(theta) u1: columns 2..4 of B
                der = [B[1, 2], B[1, 3], B[2, 2], B[2, 3], B[3, 2], B[3, 3]]
                print(f"  {label}: match derived a1..a6: {[is_zero(d - p) for d, p in zip(der, val)]}")
                print(f"    derived a1..a6 = {[nice(d) for d in der]}")
        else:
            print("  " + ln)
    print()


if __name__ == "__main__":
    paths = sys.argv[1:] or sorted(glob.glob(os.path.join(ROOT, "examples", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "tests", "data", "*.yaml")))
    for p in paths:
        report(p)

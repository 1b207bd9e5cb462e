#!/usr/bin/env bash
# Benchmark of nhgen's emission of the chained transformation against SymPy (cse + C
# printer), in the same run: examples/four_wheel_car and N-trailer specs.
#
# For each spec:
#   time   nhgen generate SPEC (the whole system: analysis, chained form, law, all files),
#          median of $REPEAT wall times; `nhgen chained` (chained form only) for information;
#          bench/peer/sympy_peer.py codegen: its own 'seconds' (z = Phi(x) and the full
#          B(x) = dPhi/dx G, cse, C printing), once, capped at $PEER_TIMEOUT.
#   ops    operations of nhgen's transform.hpp, to_chained + chained_inputs bodies (z and
#          v = v(x, u)) and to_chained_with_inputs (both in one pass) against the peer: its own count (sympy count_ops after cse) and the
#          same counter as nhgen's applied to its printed C. The peer computes all n rows
#          of B while nhgen's chained_inputs computes the m = 2 chained inputs v = B_heads u,
#          so the peer is also run on exactly nhgen's outputs (z, v1 = row z1 . u,
#          v2 = row z2 . u; same code as the peer's, same cse): "peer, same outputs".
#   check  nhgen's z and v (compiled) against the peer's expressions at 5 random points.
#   eval   ns per call of nhgen's one pass, of its two functions, and of the peer's C, each
#          -O2 in its own translation unit, on the same 5000 points; ratio to the peer.
# How operations are counted (nhgen's own convention, tests/emit_test.cpp): every binary
# + - * / and every function call is one; a leading minus, loads and copies are free.
# "folded": the same after constant folding, as the compiler does at -O2 (nhgen keeps
# parameters as constexpr members, the peer substitutes them): operations on constants
# only, x*1, x/1, x+0 are free. "calls" counts the function calls (sin, pow, ...) among
# the operations: they cost far more than the arithmetic.
# Issue 15's goals (one pass: <= the peer's operations, <= 0.5x its evaluation time) are printed
# as PASS or FAIL; neither changes the exit status.
#
# usage: bench/bench_emit.sh        (after building: see the message below)
#   NHGEN=path/to/nhgen overrides build/nhgen (copied to a temp dir first); REPEAT
#   (default 5); NTRAILERS (default "1 2": N of make_ntrailer.py); PEER_TIMEOUT=S caps
#   each peer run (default 120 s; a peer cut off there is reported, not an error);
#   NHGEN_TIMEOUT=S caps each nhgen run (default 120 s).
# Exit status: 0 when the run completes, 1 on an error (missing binary or tool, a
# command that fails, unreadable output, nhgen and the peer disagreeing numerically).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
shared_bench="$(cd "$(dirname "$0")/peer" 2>/dev/null && pwd)" || {
  echo "error: the SymPy peer folder not found at $(dirname "$0")/peer" >&2
  exit 1
}
nhgen_src="${NHGEN:-$root/build/nhgen}"
repeat="${REPEAT:-5}"
ntrailers="${NTRAILERS:-1 2}"
peer_cap="${PEER_TIMEOUT:-120}"
cap="${NHGEN_TIMEOUT:-120}"
cxx="${CXX:-c++}"

die() { echo "error: $*" >&2; exit 1; }

# --- prerequisites ---
if [[ ! -x "$nhgen_src" ]]; then
  die "$nhgen_src is missing (or not executable). Build it first, from $root:
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2"
fi
command -v python3 >/dev/null || die "python3 not found"
command -v timeout >/dev/null || die "timeout (coreutils) not found"
command -v "$cxx" >/dev/null || die "C++ compiler '$cxx' not found (the numeric check compiles nhgen's code)"
python3 -c 'import sympy, yaml' 2>/dev/null || die "python3 needs sympy and PyYAML (pip install sympy pyyaml)"
for f in make_ntrailer.py sympy_peer.py; do
  [[ -f "$shared_bench/$f" ]] || die "$shared_bench/$f not found"
done
[[ $repeat =~ ^[1-9][0-9]*$ ]] || die "REPEAT must be a positive integer"
for N in $ntrailers; do [[ $N =~ ^[0-9]+$ ]] || die "NTRAILERS must be integers, got '$N'"; done

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
cp "$nhgen_src" "$tmp/nhgen"
nhgen="$tmp/nhgen"

now() { date +%s.%N; }
elapsed() { python3 -c 'import sys; print(float(sys.argv[2]) - float(sys.argv[1]))' "$1" "$2"; }
median() { python3 -c 'import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))' "$@"; }
loadavg() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo n/a; }
# timed CAP LOG CMD...: wall seconds, or "timeout"; a failing command is an error
timed() {
  local c="$1" log="$2"; shift 2
  local t0 t1 rc=0
  t0="$(now)"
  timeout "$c" "$@" >"$log" 2>"$log.err" || rc=$?
  t1="$(now)"
  if [[ $rc -eq 124 ]]; then echo timeout; return 0; fi
  [[ $rc -eq 0 ]] || die "$* failed (exit $rc): $(tail -5 "$log.err")"
  elapsed "$t0" "$t1"
}

# --- the operation counter: C expressions of `NAME = EXPR;` statements in a function body ---
cat >"$tmp/count_ops.py" <<'EOF'
"""count_ops.py FILE FUNCTION [FUNCTION...] [--params k=v,...]: JSON of operation counts."""
import json, re, sys

TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)|([A-Za-z_][A-Za-z_0-9]*(?:::[A-Za-z_][A-Za-z_0-9]*)*)|(.))")

def tokens(s):
    out, pos = [], 0
    s = s.strip()
    while pos < len(s):
        m = TOKEN.match(s, pos)
        if not m:
            break
        pos = m.end()
        num, name, op = m.groups()
        if num is not None:
            out.append(("num", float(num)))
        elif name is not None:
            out.append(("name", name))
        elif op.strip():
            out.append(("op", op))
    return out

class Parser:
    """expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*; unary := '-' unary | atom."""
    def __init__(self, toks):
        self.t, self.i = toks, 0
    def peek(self):
        return self.t[self.i] if self.i < len(self.t) else (None, None)
    def take(self, v=None):
        tok = self.peek()
        if v is not None and tok != ("op", v):
            raise SyntaxError(f"expected {v!r}, got {tok}")
        self.i += 1
        return tok
    def expr(self):
        n = self.term()
        while self.peek() in (("op", "+"), ("op", "-")):
            n = (self.take()[1], n, self.term())
        return n
    def term(self):
        n = self.unary()
        while self.peek() in (("op", "*"), ("op", "/")):
            n = (self.take()[1], n, self.unary())
        return n
    def unary(self):
        if self.peek() == ("op", "-"):
            self.take()
            return ("neg", self.unary())
        if self.peek() == ("op", "+"):
            self.take()
            return self.unary()
        return self.atom()
    def atom(self):
        kind, v = self.take()
        if kind == "num":
            return ("num", v)
        if kind == "op" and v == "(":
            n = self.expr()
            self.take(")")
            return n
        if kind == "name":
            if self.peek() == ("op", "("):
                self.take()
                args = []
                if self.peek() != ("op", ")"):
                    args.append(self.expr())
                    while self.peek() == ("op", ","):
                        self.take()
                        args.append(self.expr())
                self.take(")")
                return ("call", v, args)
            if self.peek() == ("op", "["):
                self.take()
                idx = self.expr()
                self.take("]")
                return ("index", v, idx)
            return ("name", v)
        raise SyntaxError(f"unexpected {kind} {v!r}")

def body_of(text, func):
    m = re.search(r"\b" + re.escape(func) + r"\s*\([^)]*\)\s*\{", text)
    if not m:
        sys.exit(f"function {func} not found")
    depth, i = 1, m.end()
    while depth:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return text[m.end():i - 1]

def count(files_funcs, params):
    raw = folded = calls = stmts = 0
    for path, func in files_funcs:
        const = dict(params)  # name -> value, or None for a constant of unknown value
        for st in body_of(open(path).read(), func).split(";"):
            st = st.strip()
            if "=" not in st or st.startswith("(void)"):
                continue
            lhs, rhs = st.split("=", 1)
            lhs = lhs.split()[-1]
            node = Parser(tokens(rhs)).expr()
            r, f, c, val, is_const = walk(node, const)
            raw, folded, calls = raw + r, folded + f, calls + c
            stmts += 1
            if is_const:
                const[lhs] = val
            # a parameter read (const double l = plant::s_l) is constant
            if node[0] == "name" and node[1] in const:
                const[lhs] = const[node[1]]
    return {"operations": raw, "folded": folded, "calls": calls, "statements": stmts}

def walk(n, const):
    """(ops as printed, ops after folding, calls (printed), value or None, constant?)"""
    k = n[0]
    if k == "num":
        return 0, 0, 0, n[1], True
    if k == "name":
        if n[1] in const:
            return 0, 0, 0, const[n[1]], True
        name = n[1].split("::")[-1]
        if name.startswith("s_"):  # spec names are emitted as s_<name> (templates/README.md)
            name = name[2:]
        if n[1].startswith("plant::") and name in const:
            return 0, 0, 0, const[name], True
        return 0, 0, 0, None, False
    if k == "index":
        return 0, 0, 0, None, False
    if k == "neg":
        r, f, c, v, cst = walk(n[1], const)
        return r, f, c, (-v if v is not None else None), cst
    if k == "call":
        parts = [walk(a, const) for a in n[2]]
        r = 1 + sum(p[0] for p in parts)
        f = sum(p[1] for p in parts)
        c = 1 + sum(p[2] for p in parts)
        cst = all(p[4] for p in parts)
        return r, f + (0 if cst else 1), c, None, cst
    op, a, b = n
    ra, fa, ca, va, sa = walk(a, const)
    rb, fb, cb, vb, sb = walk(b, const)
    r, f, c = ra + rb + 1, fa + fb, ca + cb
    val, cst = None, sa and sb
    if cst and va is not None and vb is not None:
        try:
            val = {"+": va + vb, "-": va - vb, "*": va * vb, "/": va / vb}[op]
        except ZeroDivisionError:
            val = None
    free = cst or (op == "*" and (va == 1.0 or vb == 1.0)) or (op == "/" and vb == 1.0) or \
        (op in "+-" and (vb == 0.0 or (op == "+" and va == 0.0)))
    return r, f + (0 if free else 1), c, val, cst

if __name__ == "__main__":
    args = sys.argv[1:]
    params = {}
    if "--params" in args:
        i = args.index("--params")
        for kv in filter(None, args[i + 1].split(",")):
            key, v = kv.split("=")
            params[key] = float(v)
        del args[i:i + 2]
    path, funcs = args[0], args[1:]
    print(json.dumps(count([(path, f) for f in funcs], params)))
EOF

# --- the peer on nhgen's outputs: z, and v = (row z1 . u, row z2 . u); the peer's own code ---
cat >"$tmp/peer_same.py" <<'EOF'
"""peer_same.py SHARED_BENCH SPEC OUT.c POINTS.txt: the peer's cse + C on (z, v); values at points."""
import json, random, sys, time
sys.path.insert(0, sys.argv[1])
import sympy as sp
import sympy_peer as P

spec, states, X, drift, fields, params = P.load(sys.argv[2])
if len(fields) != 2:
    sys.exit("only specs with 2 inputs (one chain) are handled")
cf = spec["chained_form"]
ns = {str(x): x for x in states}; ns.update({str(k): k for k in params}); ns.update(P.FUNCS)
h1 = sp.sympify(str(cf["generator"]), locals=ns)
h2 = sp.sympify(str(cf["chains"][0]), locals=ns)
u = sp.Matrix([sp.Symbol(n) for n in spec["inputs"]])
t0 = time.perf_counter()
z = P.chained_coordinates(states, X, fields, h1, h2)
G = sp.Matrix.hstack(*fields)
v = sp.Matrix([z[0], z[1]]).jacobian(X) * G * u   # v1 = L_G z1 u, v2 = L_G z2 u (z2: the chain head)
outs = [e.subs(params) for e in list(z) + list(v)]
ops_before = sum(sp.count_ops(e) for e in outs)
reps, red = sp.cse(outs)
ops_after = sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in red)
sub = {x: sp.Symbol(f"x[{i}]") for i, x in enumerate(states)}
sub.update({s: sp.Symbol(f"u[{i}]") for i, s in enumerate(u)})
lines = ["#include <math.h>", "void sympy_peer_same(const double *x, const double *u, double *out) {"]
for s, e in reps:
    lines.append(f"  const double {s} = {sp.ccode(e.subs(sub))};")
for i, e in enumerate(red):
    lines.append(f"  out[{i}] = {sp.ccode(e.subs(sub))};")
lines.append("}")
secs = time.perf_counter() - t0
open(sys.argv[3], "w").write("\n".join(lines) + "\n")
# random points inside the spec's domain box ([-2, 2] where it gives none; inputs in [-1, 1])
dom = spec.get("domain") or {}
rng = random.Random(1)
pts, vals = [], []
f = sp.lambdify(list(states) + list(u), outs, "math")
for _ in range(5):
    p = []
    for x in states:
        lo, hi = (float(sp.sympify(str(b), locals=P.FUNCS)) for b in dom.get(str(x), [-2, 2]))
        p.append(lo + (hi - lo) * (0.1 + 0.8 * rng.random()))
    p += [rng.uniform(-1, 1) for _ in u]
    pts.append(p)
    vals.append([float(w) for w in f(*p)])
with open(sys.argv[4], "w") as fh:
    for p in pts:
        fh.write(" ".join(repr(w) for w in p) + "\n")
print(json.dumps({"seconds": secs, "outputs": len(outs), "ops_before_cse": int(ops_before),
                  "ops_after_cse": int(ops_after), "nx": len(states), "nu": len(u), "values": vals,
                  "params": {str(k): float(w) for k, w in params.items()}}))
EOF

# --- specs ---
specs=("$root/examples/four_wheel_car.yaml")
[[ -f ${specs[0]} ]] || die "${specs[0]} not found"
for N in $ntrailers; do
  python3 "$shared_bench/make_ntrailer.py" "$N" >"$tmp/ntrailer_$N.yaml" || die "make_ntrailer.py $N failed"
  specs+=("$tmp/ntrailer_$N.yaml")
done

echo "nhgen emission benchmark  ($(date -u +%Y-%m-%dT%H:%M:%SZ), $(uname -m), $(nproc) CPUs, load $(loadavg))"
echo "  nhgen:  $nhgen_src  (git $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo n/a))"
echo "  sympy:  $(python3 -c 'import sympy; print(sympy.__version__)')  ($shared_bench/sympy_peer.py)"
echo

for spec in "${specs[@]}"; do
  name="$(basename "$spec" .yaml)"
  d="$tmp/$name"
  mkdir -p "$d"
  # nhgen generate, median of $repeat (a fresh folder each time)
  gts=()
  for i in $(seq "$repeat"); do
    t="$(timed "$cap" "$d/gen.log" "$nhgen" generate "$spec" -o "$d/gen$i")"
    [[ $t == timeout ]] && { gts=(); break; }
    gts+=("$t")
  done
  [[ ${#gts[@]} -gt 0 ]] || die "nhgen generate $spec cut off at $cap s"
  gen="$(median "${gts[@]}")"
  mv "$d/gen1" "$d/gen"; rm -rf "$d"/gen[0-9]*
  t="$(timed "$cap" "$d/chained.log" "$nhgen" chained "$spec")"
  chained_t="$t"
  [[ -f $d/gen/transform.hpp ]] || die "nhgen generate wrote no transform.hpp for $spec"

  # the peer: its codegen, then the same-outputs variant (skipped when the first is cut off)
  pt="$(timed "$peer_cap" "$d/peer.json" python3 "$shared_bench/sympy_peer.py" codegen "$spec" --out "$d/peer.c")"
  st=timeout
  if [[ $pt != timeout ]]; then
    st="$(timed "$peer_cap" "$d/same.json" python3 "$tmp/peer_same.py" "$shared_bench" "$spec" "$d/same.c" "$d/points.txt")"
  fi

  # counts
  params="$(python3 - "$spec" <<'EOF'
import sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
print(",".join(f"{k}={float(v)}" for k, v in (s.get("parameters") or {}).items()))
EOF
)"
  python3 "$tmp/count_ops.py" "$d/gen/transform.hpp" to_chained chained_inputs --params "$params" >"$d/nh_ops.json"
  python3 "$tmp/count_ops.py" "$d/gen/transform.hpp" to_chained --params "$params" >"$d/nh_z.json"
  python3 "$tmp/count_ops.py" "$d/gen/transform.hpp" chained_inputs --params "$params" >"$d/nh_v.json"
  python3 "$tmp/count_ops.py" "$d/gen/transform.hpp" to_chained_with_inputs --params "$params" >"$d/nh_zv.json"
  echo '{}' >"$d/peer_ops.json"; echo '{}' >"$d/same_ops.json"
  [[ $pt != timeout ]] && python3 "$tmp/count_ops.py" "$d/peer.c" sympy_peer_eval >"$d/peer_ops.json"
  [[ $st != timeout ]] && python3 "$tmp/count_ops.py" "$d/same.c" sympy_peer_same >"$d/same_ops.json"

  # numeric check: nhgen's compiled z and v at the peer's points
  check=none
  if [[ $st != timeout ]]; then
    ns="$(python3 -c 'import sys, yaml; print(yaml.safe_load(open(sys.argv[1]))["name"])' "$spec")"
    read -r nx nu < <(python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(d["nx"], d["nu"])' "$d/same.json")
    cat >"$d/check.cpp" <<EOF
#include <cstdio>
#include "transform.hpp"
int main() {
  double x[$nx], u[$nu], z[$nx], v[$nu];
  for (;;) {
    for (double& w : x) if (std::scanf("%lf", &w) != 1) return 0;
    for (double& w : u) if (std::scanf("%lf", &w) != 1) return 1;
    nhgen_gen::$ns::transform::to_chained(x, z);
    nhgen_gen::$ns::transform::chained_inputs(x, u, v);
    for (double w : z) std::printf("%.17g ", w);
    for (double w : v) std::printf("%.17g ", w);
    std::printf("\n");
  }
}
EOF
    "$cxx" -std=c++17 -O2 -I"$d/gen" -I"$root/runtime" "$d/check.cpp" -o "$d/check" 2>"$d/check.err" ||
      die "compiling the numeric check failed: $(head -5 "$d/check.err")"
    "$d/check" <"$d/points.txt" >"$d/check.txt" || die "the numeric check failed"
    check="$d/check.txt"

    # evaluation time: nhgen's one pass, nhgen's two functions and the peer's C, each
    # compiled -O2 in its own translation unit (no inlining into the timing loop),
    # called on the same 5000 points (the 5 check points, each scaled by 1 + k*1e-7)
    cat >"$d/nh_eval.cpp" <<EOF
#include "transform.hpp"
extern "C" void nh_one_pass(const double* x, const double* u, double* out) {
  nhgen_gen::$ns::transform::to_chained_with_inputs(x, u, out, out + $nx);
}
extern "C" void nh_two(const double* x, const double* u, double* out) {
  nhgen_gen::$ns::transform::to_chained(x, out);
  nhgen_gen::$ns::transform::chained_inputs(x, u, out + $nx);
}
EOF
    cat >"$d/time_eval.cpp" <<EOF
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>
extern "C" void nh_one_pass(const double*, const double*, double*);
extern "C" void nh_two(const double*, const double*, double*);
extern "C" void sympy_peer_same(const double*, const double*, double*);
int main() {
  const int nx = $nx, nu = $nu, per = 1000, reps = 7, sweeps = 200;
  std::vector<double> base;
  for (double w; std::scanf("%lf", &w) == 1;) base.push_back(w);
  const int np = static_cast<int>(base.size()) / (nx + nu);
  std::vector<double> X, U;
  for (int k = 0; k < per; ++k)
    for (int p = 0; p < np; ++p)
      for (int i = 0; i < nx + nu; ++i) (i < nx ? X : U).push_back(base[p * (nx + nu) + i] * (1 + k * 1e-7));
  const int n = per * np;
  std::vector<double> out(nx + nu + 2 * nx * nu);
  double sink = 0;
  auto time = [&](void (*f)(const double*, const double*, double*)) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < sweeps; ++s)
      for (int j = 0; j < n; ++j) {
        f(&X[j * nx], &U[j * nu], out.data());
        sink += out[nx - 1] + out[nx + nu - 1];
      }
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / (sweeps * n);
  };
  std::vector<double> a, b, c;
  for (int r = 0; r < reps; ++r) {  // alternating
    a.push_back(time(nh_one_pass));
    b.push_back(time(nh_two));
    c.push_back(time(sympy_peer_same));
  }
  auto med = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; };
  std::printf("{\"one_pass_ns\": %.3f, \"two_ns\": %.3f, \"peer_ns\": %.3f, \"points\": %d, \"sink\": %g}\n",
              med(a), med(b), med(c), n * sweeps, sink);
}
EOF
    cc="${CC:-cc}"
    command -v "$cc" >/dev/null || die "C compiler '$cc' not found (the timing compiles the peer's C)"
    "$cxx" -std=c++17 -O2 -c -I"$d/gen" -I"$root/runtime" "$d/nh_eval.cpp" -o "$d/nh_eval.o" 2>"$d/time.err" &&
      "$cc" -O2 -c "$d/same.c" -o "$d/peer_eval.o" 2>>"$d/time.err" &&
      "$cxx" -std=c++17 -O2 "$d/time_eval.cpp" "$d/nh_eval.o" "$d/peer_eval.o" -lm -o "$d/time_eval" 2>>"$d/time.err" ||
      die "compiling the evaluation timing failed: $(head -5 "$d/time.err")"
    "$d/time_eval" <"$d/points.txt" >"$d/timing.json" || die "the evaluation timing failed"
  fi

  python3 - "$name" "$gen" "${gts[*]}" "$chained_t" "$pt" "$st" "$peer_cap" "$d" "$check" <<'EOF'
import json, sys
name, gen, runs, chained_t, pt, st, cap, d, check = sys.argv[1:10]
gen, cap = float(gen), float(cap)
load = lambda f: json.load(open(f"{d}/{f}"))
nh, nz, nv, nzv = load("nh_ops.json"), load("nh_z.json"), load("nh_v.json"), load("nh_zv.json")
print(f"{name}")
print(f"  nhgen generate          {gen:8.3f} s  (median of {', '.join(f'{float(r):.3f}' for r in runs.split())}); "
      f"nhgen chained {'> %.0f s' % cap if chained_t == 'timeout' else '%.3f s' % float(chained_t)} (info)")
if pt == "timeout":
    print(f"  sympy_peer codegen      > {cap:.0f} s  (cut off); ratio peer/nhgen > {cap / gen:.0f}x")
else:
    p = load("peer.json")
    print(f"  sympy_peer codegen      {p['seconds']:8.3f} s  its own 'seconds' ({float(pt):.3f} s wall); "
          f"ratio peer/nhgen {p['seconds'] / gen:.1f}x own / wall, {float(pt) / gen:.1f}x wall / wall")
if st != "timeout":
    s = load("same.json")
    print(f"  peer, same outputs      {s['seconds']:8.3f} s  its own 'seconds'; ratio {s['seconds'] / gen:.1f}x")
print(f"  operations (printed / folded / calls):")
print(f"    nhgen z + v             {nh['operations']:5d} / {nh['folded']:5d} / {nh['calls']:4d}   "
      f"(to_chained {nz['operations']} / {nz['folded']}, chained_inputs {nv['operations']} / {nv['folded']}; "
      f"{nh['statements']} statements)")
print(f"    nhgen z + v, one pass   {nzv['operations']:5d} / {nzv['folded']:5d} / {nzv['calls']:4d}   "
      f"(to_chained_with_inputs; {nzv['statements']} statements)")
if pt != "timeout":
    po = load("peer_ops.json")
    print(f"    peer z + B (all rows)   {po['operations']:5d} / {po['folded']:5d} / {po['calls']:4d}   "
          f"(count_ops {p['ops_before_cse']} before cse, {p['ops_after_cse']} after; {p['outputs']} outputs)")
if st != "timeout":
    so = load("same_ops.json")
    print(f"    peer z + v (same outs)  {so['operations']:5d} / {so['folded']:5d} / {so['calls']:4d}   "
          f"(count_ops {s['ops_before_cse']} before cse, {s['ops_after_cse']} after; {s['outputs']} outputs)")
    print(f"    ratio nhgen/peer, same outputs: {nh['operations'] / so['operations']:.2f}x printed, "
          f"{nh['folded'] / so['folded']:.2f}x folded, {nh['calls'] / max(1, so['calls']):.2f}x calls; one pass "
          f"{nzv['operations'] / so['operations']:.2f}x / {nzv['folded'] / so['folded']:.2f}x / "
          f"{nzv['calls'] / max(1, so['calls']):.2f}x")
    print(f"    goal (one pass) <= the peer's operations: "
          f"{'PASS' if nzv['operations'] <= so['operations'] else 'FAIL'} printed, "
          f"{'PASS' if nzv['folded'] <= so['folded'] else 'FAIL'} folded")
    got = [[float(w) for w in l.split()] for l in open(check)]
    ref = s["values"]
    if len(got) != len(ref) or any(len(a) != len(b) for a, b in zip(got, ref)):
        sys.exit("error: numeric check: output shapes differ")
    err = max(abs(a - b) / (1 + abs(b)) for ga, rb in zip(got, ref) for a, b in zip(ga, rb))
    verdict = "agree" if err <= 1e-9 else "DISAGREE"
    print(f"  numeric check, z and v at 5 points in the domain: max |nhgen - peer|/(1 + |peer|) = {err:.2g}: {verdict}")
    if verdict != "agree":
        sys.exit(1)
    tm = load("timing.json")
    r = tm["one_pass_ns"] / tm["peer_ns"]
    print(f"  evaluation, z and v ({tm['points']} calls, -O2, each in its own translation unit; median of 7, "
          f"alternating): nhgen one pass {tm['one_pass_ns']:.1f} ns, nhgen to_chained + chained_inputs "
          f"{tm['two_ns']:.1f} ns, peer {tm['peer_ns']:.1f} ns per call")
    print(f"    ratio nhgen one pass / peer {r:.2f}x, two functions / peer {tm['two_ns'] / tm['peer_ns']:.2f}x; "
          f"goal (one pass) <= 0.5x: {'PASS' if r <= 0.5 else 'FAIL'}")
else:
    print("  (peer cut off: no operation counts of the peer, no numeric check)")
print()
EOF
done
echo "(load after: $(loadavg))"

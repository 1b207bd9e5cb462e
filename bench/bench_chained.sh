#!/usr/bin/env bash
# Chained-form construction for the car with 1 and 2 trailers: nhgen against the
# SymPy peer (bench/peer/sympy_peer.py chained), in the same run, and the
# coordinates of both compared numerically at 50 random points of the domain.
# usage: bench/bench_chained.sh [N ...]   (default 1 2; after the README build command)
# SymPy needs seconds for one trailer but more than 15 minutes for two (2 cores).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
peer="$(cd "$root/bench/peer" 2>/dev/null && pwd)" || { echo "missing bench/peer/" >&2; exit 1; }
nhgen="$root/build/nhgen"
[ -x "$nhgen" ] || { echo "build/nhgen is missing: run cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

now() { python3 -c 'import time; print(time.perf_counter())'; }
for N in ${@:-1 2}; do
  spec="$tmp/ntrailer_$N.yaml"
  python3 "$peer/make_ntrailer.py" "$N" > "$spec"
  # nhgen: median of 3 runs of the whole command (parse, construct, prove, singular set)
  times=()
  for _ in 1 2 3; do
    t0=$(now); "$nhgen" chained "$spec" --json > "$tmp/nhgen_$N.json"; t1=$(now)
    times+=("$(python3 -c "print($t1 - $t0)")")
  done
  ours=$(printf '%s\n' "${times[@]}" | sort -g | sed -n 2p)
  t0=$(now); python3 "$peer/sympy_peer.py" chained "$spec" > "$tmp/sympy_$N.json"; t1=$(now)
  theirs=$(python3 -c "print($t1 - $t0)")
  python3 - "$N" "$ours" "$theirs" "$tmp/nhgen_$N.json" "$tmp/sympy_$N.json" <<'PY'
import json, sys
n, ours, theirs = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
a = json.load(open(sys.argv[4]))["chained_form"]
b = json.load(open(sys.argv[5]))
print(f"ntrailer_{n}: nhgen {ours:.3f} s (verified={a['verified']}), sympy {theirs:.2f} s "
      f"(its own timer {b['seconds']:.2f} s), ratio {theirs / ours:.0f}x  [goal: aim for 100x]")
PY
  # agreement: both coordinate lists evaluated at 50 random points of the domain
  python3 - "$tmp/nhgen_$N.json" "$tmp/sympy_$N.json" <<'PY'
import json, math, random, sys
a = json.load(open(sys.argv[1]))["chained_form"]["coordinates"]
b = json.load(open(sys.argv[2]))["coordinates"]
ns = {f: getattr(math, f) for f in ("sin", "cos", "tan", "sqrt", "exp", "log", "atan", "atan2")}
ns.update(sec=lambda x: 1 / math.cos(x), csc=lambda x: 1 / math.sin(x), cot=lambda x: 1 / math.tan(x), pi=math.pi)
rng = random.Random(1)
worst = 0.0
for _ in range(50):
    env = dict(ns, L=1.0, x=rng.uniform(-2, 2), y=rng.uniform(-2, 2), phi=rng.uniform(-1.1, 1.1))
    for i in range(10):
        env[f"theta{i}"] = rng.uniform(-0.6, 0.6)
        env[f"d{i}"] = 1.0
    for p, q in zip(a, b):
        u, v = eval(p.replace("^", "**"), env), eval(q, env)
        worst = max(worst, abs(u - v) / max(1.0, abs(v)))
ok = len(a) == len(b) and worst < 1e-9
print(f"  coordinates agree with sympy: {'yes' if ok else 'NO'} ({len(a)} coordinates, max relative difference {worst:.1e} at 50 points)")
PY
done

#!/usr/bin/env bash
# Benchmark of `nhgen analyze` on the N-trailer family, against SymPy in the same run.
#
#   ntrailer_2: nhgen (median of 5 wall times) vs bench/peer/sympy_peer.py (once);
#               goal: sympy/nhgen >= 20x (aim 100x); both must agree on rank and depth
#   ntrailer_5: nhgen once; goal < 10 s
# The generated specs carry `chained_form`, which `nhgen analyze` builds and proves
# too, while `sympy_peer.py analyze` does the LARC part only. So each spec is also
# timed without `chained_form` (LARC only), for information; PASS/FAIL is on the
# specs as generated.
#
# usage: bench/bench_analyze.sh        (after building: see the message below)
#   NHGEN=path/to/nhgen overrides build/nhgen; NHGEN_TIMEOUT=S caps each nhgen run
#   (default 120 s; a run cut off there is reported as a FAIL, not an error).
# Exit status: 0 when the run completes (the PASS/FAIL lines are the result),
# 1 on an error (missing binary or tool, a command that fails, unreadable output).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
shared_bench="$(cd "$(dirname "$0")/peer" 2>/dev/null && pwd)" || {
  echo "error: the SymPy peer folder not found at $(dirname "$0")/peer" >&2
  exit 1
}
nhgen="${NHGEN:-$root/build/nhgen}"
cap="${NHGEN_TIMEOUT:-120}"

die() { echo "error: $*" >&2; exit 1; }

# --- prerequisites: nothing is built here ---
if [[ ! -x "$nhgen" ]]; then
  die "$nhgen is missing (or not executable). Build it first, from $root:
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2"
fi
command -v python3 >/dev/null || die "python3 not found"
command -v timeout >/dev/null || die "timeout (coreutils) not found"
python3 -c 'import sympy, yaml' 2>/dev/null || die "python3 needs sympy and PyYAML (pip install sympy pyyaml)"
for f in make_ntrailer.py sympy_peer.py; do
  [[ -f "$shared_bench/$f" ]] || die "$shared_bench/$f not found"
done

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM

# --- helpers ---
now() { date +%s.%N; }
# elapsed START END -> seconds
elapsed() { python3 -c 'import sys; print(float(sys.argv[2]) - float(sys.argv[1]))' "$1" "$2"; }
# median of the arguments
median() { python3 -c 'import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))' "$@"; }
# json_get FILE KEY.PATH -> the value (exits non-zero when missing)
json_get() {
  python3 - "$1" "$2" <<'EOF'
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."):
    v = v[k]
print(v)
EOF
}
# run_nhgen SPEC OUTFILE [ARGS...]: one run; wall seconds on stdout, or "timeout"
run_nhgen() {
  local spec="$1" out="$2"; shift 2
  local t0 t1 rc=0
  t0="$(now)"
  timeout "$cap" "$nhgen" analyze "$spec" "$@" >"$out" 2>"$out.err" || rc=$?
  t1="$(now)"
  if [[ $rc -eq 124 ]]; then echo timeout; return 0; fi
  [[ $rc -eq 0 ]] || die "nhgen analyze $spec failed (exit $rc): $(cat "$out.err")"
  elapsed "$t0" "$t1"
}

# --- specs ---
for N in 2 5; do
  python3 "$shared_bench/make_ntrailer.py" "$N" >"$tmp/ntrailer_$N.yaml" || die "make_ntrailer.py $N failed"
  # LARC only: the same spec without its chained_form block (the last key)
  sed '/^chained_form:/,$d' "$tmp/ntrailer_$N.yaml" >"$tmp/ntrailer_${N}_larc.yaml"
done

echo "nhgen analyze benchmark  ($(date -u +%Y-%m-%dT%H:%M:%SZ), $(uname -m), $(nproc) CPUs)"
echo "  nhgen:  $nhgen"
echo "  sympy:  $(python3 -c 'import sympy; print(sympy.__version__)')  ($shared_bench/sympy_peer.py)"
echo

# --- ntrailer_2: nhgen, median of 5 (a run cut off at the cap ends the series) ---
times=()
nh2=timeout
for _ in 1 2 3 4 5; do
  t="$(run_nhgen "$tmp/ntrailer_2.yaml" "$tmp/nh2.txt")"
  [[ $t == timeout ]] && break
  times+=("$t")
done
echo '{}' >"$tmp/nh2.json"
if [[ ${#times[@]} -eq 5 ]]; then
  nh2="$(median "${times[@]}")"
  # one more run for rank and depth (not timed)
  t="$(run_nhgen "$tmp/ntrailer_2.yaml" "$tmp/nh2.json" --json)"
  [[ $t != timeout ]] || echo '{}' >"$tmp/nh2.json"
fi

# LARC only, for information (median of 5)
larc_times=()
for _ in 1 2 3 4 5; do
  t="$(run_nhgen "$tmp/ntrailer_2_larc.yaml" "$tmp/nh2l.txt")"
  [[ $t == timeout ]] && break
  larc_times+=("$t")
done
nh2_larc=timeout
[[ ${#larc_times[@]} -eq 5 ]] && nh2_larc="$(median "${larc_times[@]}")"

# --- ntrailer_2: sympy, once ---
t0="$(now)"
python3 "$shared_bench/sympy_peer.py" analyze "$tmp/ntrailer_2.yaml" >"$tmp/sp2.json" 2>"$tmp/sp2.err" ||
  die "sympy_peer.py failed: $(cat "$tmp/sp2.err")"
t1="$(now)"
sp_wall="$(elapsed "$t0" "$t1")"
sp_own="$(json_get "$tmp/sp2.json" seconds)" || die "sympy_peer.py printed no 'seconds'"

# --- ntrailer_5: nhgen, once ---
nh5="$(run_nhgen "$tmp/ntrailer_5.yaml" "$tmp/nh5.json" --json)"
[[ $nh5 != timeout ]] || echo '{}' >"$tmp/nh5.json"
nh5_larc="$(run_nhgen "$tmp/ntrailer_5_larc.yaml" "$tmp/nh5l.txt")"

# --- report ---
python3 - "$cap" "$nh2" "$sp_own" "$sp_wall" "$nh5" "$nh2_larc" "$nh5_larc" \
  "$tmp/nh2.json" "$tmp/sp2.json" "$tmp/nh5.json" "${times[@]}" <<'EOF'
import json, sys
cap = float(sys.argv[1])
num = lambda s: None if s == "timeout" else float(s)  # None: cut off at the cap
nh2, sp_own, sp_wall, nh5, nh2_larc, nh5_larc = (num(s) for s in sys.argv[2:8])
nh_json, sp_json, nh5_json = (json.load(open(p)) for p in sys.argv[8:11])
runs = ", ".join(f"{float(t):.3f}" for t in sys.argv[11:])
secs = lambda t: f"> {cap:.0f} s (cut off)" if t is None else f"{t:.3f} s"

print("ntrailer_2 (n = 6)")
if nh2 is None:
    print(f"  nhgen analyze       > {cap:.0f} s  (cut off; completed runs: {runs or 'none'})")
else:
    print(f"  nhgen analyze       {nh2:8.3f} s  (median of 5 wall times: {runs})")
print(f"  sympy_peer analyze  {sp_own:8.3f} s  its own 'seconds'; {sp_wall:.3f} s wall")
# the ratio that counts: SymPy's own symbolic time over nhgen's whole process;
# wall / wall is shown too (SymPy's wall time includes Python start-up and imports)
ratio = sp_own / (nh2 if nh2 is not None else cap)
if nh2 is None:
    print(f"  ratio sympy/nhgen   < {ratio:.2f}x")
else:
    print(f"  ratio sympy/nhgen   {ratio:8.1f}x (own seconds / nhgen wall); {sp_wall / nh2:.1f}x wall / wall")
print(f"  goal >= 20x (aim 100x): {'PASS' if nh2 is not None and ratio >= 20 else 'FAIL'} ({ratio:.1f}x)")
larc_ratio = "" if nh2_larc is None else f"; sympy/nhgen {sp_own / nh2_larc:.1f}x"
print(f"  (info) LARC only, spec without chained_form: nhgen {secs(nh2_larc)} (median of 5){larc_ratio}")

L = nh_json.get("larc")
sp_rank, sp_depth = sp_json["rank"], sp_json["depth"]
if L is None:
    print(f"  generic rank / depth: nhgen n/a (cut off), sympy {sp_rank} / {sp_depth}: not compared")
else:
    agree = (L["generic_rank"], L["depth"]) == (sp_rank, sp_depth)
    print(f"  generic rank / depth: nhgen {L['generic_rank']} / {L['depth']}, sympy {sp_rank} / {sp_depth}: "
          f"{'agree' if agree else 'DISAGREE'}")
    print(f"  nhgen det   = {L['determinant']}")
print(f"  sympy det   = {sp_json['det']}")
print()

print("ntrailer_5 (n = 9)")
if nh5 is None:
    print(f"  nhgen analyze       > {cap:.0f} s  (cut off)")
else:
    L5 = nh5_json["larc"]
    print(f"  nhgen analyze       {nh5:8.3f} s  (one run; generic rank {L5['generic_rank']} at depth {L5['depth']}, "
          f"LARC {L5.get('verdict', 'holds' if L5['holds'] else 'fails')})")
print(f"  goal < 10 s: {'PASS' if nh5 is not None and nh5 < 10 else 'FAIL'}")
print(f"  (info) LARC only, spec without chained_form: nhgen {secs(nh5_larc)} (one run)")
EOF

#!/usr/bin/env bash
# Benchmark of nhgen's generated simulators: closed-loop speed, Monte Carlo sweeps,
# and the time from a spec to a compiled simulator.
#
#   a. RK4 steps/s of examples/four_wheel_car's closed loop on one core (`sim bench`,
#      pinned with taskset -c 0 when available), median of $REPEAT; goal >= 1e7.
#      Peer in the same run: bench/peer_car_closed_loop.py (pure Python RK4 of the same
#      sigma-phase loop, K read from `nhgen synthesize --json`), pinned the same way, from
#      a start that enters the sigma phase at once; nhgen is timed from that start too
#      (a spec variant) and the two states after 10 s (10^4 steps) are compared.
#      Ceiling in the same run: bench/hand_car_loop.cpp, the same loop written by hand in
#      C++ (compiled -O2, the usual release level; nhgen run compiles at -O1, as fast here:
#      docs/performance.md), alternating with nhgen's sigma-start bench;
#      goal: nhgen within 1.2x of it.
#   b. the car's sweep of 10^4 samples (t_final 20 s, step 1 ms: the spec's), `nhgen sweep`
#      with 1 and 2 threads (alternating), median of $SWEEP_REPEAT wall times each (simulator
#      already compiled); goals: < 60 s each, speed-up 1 -> 2 threads >= 1.8x, 2 threads
#      < 5 s; then the compiled simulator's own sweep on one thread in SIMD lanes and one
#      sample at a time (--no-lanes), alternating: samples/s of each, per-sample outcomes
#      compared; goal: lanes >= 3x.
#   d. MPI ranks: the same sweep of the car with `--ranks 1 --threads 1` and `--ranks 2
#      --threads 1` (nhgen starts mpirun; alternating, median of $SWEEP_REPEAT, the MPI
#      simulator compiled first), samples/s each, and whether sweep.json and
#      sweep_samples.csv are byte-identical; goal: 2 ranks >= 1.8x the samples/s of 1.
#      Skipped (said so) when nhgen was built without MPI.
#   c. spec -> compiled simulator: `nhgen run SPEC --out FRESH --quiet` for every example
#      but surface_vessel (no law), median of $RUN_REPEAT; goal < 5 s each. Its parts are
#      timed apart: `nhgen generate`, the c++ command nhgen runs (flags of
#      generator/build/simulator_build.cpp: main.cpp compiled and linked with
#      build/lib/nhgen/libnhgen_simulator.a), and `sim run` of the compiled simulator.
#
# usage: bench/bench_sim.sh        (after building: see the message below)
#   NHGEN=path/to/nhgen overrides build/nhgen (copied to a temp dir first, so a rebuild
#   while the bench runs does not change it); REPEAT (default 5), SWEEP_REPEAT (3),
#   RUN_REPEAT (3); SWEEP_SAMPLES (10000: the goal is judged only at 10000);
#   SECTIONS (default "a b c d"); NHGEN_TIMEOUT=S caps each command (default 300 s; a
#   command cut off there is reported as a FAIL, not an error).
# Exit status: 0 when the run completes (the PASS/FAIL lines are the result),
# 1 on an error (missing binary or tool, a command that fails, unreadable output).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
nhgen_src="${NHGEN:-$root/build/nhgen}"
repeat="${REPEAT:-5}"
sweep_repeat="${SWEEP_REPEAT:-3}"
run_repeat="${RUN_REPEAT:-3}"
samples="${SWEEP_SAMPLES:-10000}"
sections="${SECTIONS:-a b c d}"
cap="${NHGEN_TIMEOUT:-300}"
cxx="${CXX:-c++}"
car="$root/examples/four_wheel_car.yaml"
peer="$root/bench/peer_car_closed_loop.py"

die() { echo "error: $*" >&2; exit 1; }

# --- prerequisites: nothing of nhgen is built here ---
if [[ ! -x "$nhgen_src" ]]; then
  die "$nhgen_src is missing (or not executable). Build it first, from $root:
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2"
fi
command -v python3 >/dev/null || die "python3 not found"
command -v timeout >/dev/null || die "timeout (coreutils) not found"
command -v "$cxx" >/dev/null || die "C++ compiler '$cxx' not found (nhgen run needs it; set CXX)"
[[ -f "$car" ]] || die "$car not found"
[[ -f "$peer" ]] || die "$peer not found"
for v in "$repeat" "$sweep_repeat" "$run_repeat" "$samples"; do
  [[ $v =~ ^[1-9][0-9]*$ ]] || die "REPEAT, SWEEP_REPEAT, RUN_REPEAT and SWEEP_SAMPLES must be positive integers"
done
pin=()
if command -v taskset >/dev/null && taskset -c 0 true 2>/dev/null; then
  pin=(taskset -c 0)
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
# a snapshot of the binary and of the simulator library beside it (where nhgen
# looks first, generator/build/install_layout.h): others may rebuild build/ while this runs
cp "$nhgen_src" "$tmp/nhgen"
nhgen="$tmp/nhgen"
simlib_src="$(dirname "$nhgen_src")/lib/nhgen/libnhgen_simulator.a"
[[ -f "$simlib_src" ]] || die "$simlib_src is missing (the target nhgen_simulator builds it)"
mkdir -p "$tmp/lib/nhgen"
cp "$simlib_src" "$tmp/lib/nhgen/"
simlib="$tmp/lib/nhgen/libnhgen_simulator.a"
# and its MPI variant, when nhgen was built with MPI (section d)
mpilib_src="$(dirname "$nhgen_src")/lib/nhgen/libnhgen_simulator_mpi.a"
[[ -f "$mpilib_src" ]] && cp "$mpilib_src" "$tmp/lib/nhgen/"

# --- helpers ---
now() { date +%s.%N; }
elapsed() { python3 -c 'import sys; print(float(sys.argv[2]) - float(sys.argv[1]))' "$1" "$2"; }
median() { python3 -c 'import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))' "$@"; }
loadavg() { cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo n/a; }
json_get() {
  python3 - "$1" "$2" <<'EOF'
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."):
    v = v[int(k)] if isinstance(v, list) else v[k]
print(json.dumps(v) if isinstance(v, (list, dict)) else v)
EOF
}
# timed LOG CMD...: runs CMD (capped) with stdout+stderr to LOG; prints wall seconds,
# or "timeout"; a failing command is an error
timed() {
  local log="$1"; shift
  local t0 t1 rc=0
  t0="$(now)"
  timeout "$cap" "$@" >"$log" 2>&1 || rc=$?
  t1="$(now)"
  if [[ $rc -eq 124 ]]; then echo timeout; return 0; fi
  [[ $rc -eq 0 ]] || die "$* failed (exit $rc): $(tail -5 "$log")"
  elapsed "$t0" "$t1"
}
# the compiled simulator of an `nhgen run` output folder
sim_of() {
  local b
  for b in "$1"/code/sim-*; do
    [[ $b == *.tmp* || ! -x $b ]] && continue
    echo "$b"; return 0
  done
  die "no compiled simulator in $1/code"
}
# steps/s from `sim bench` output
bench_rate() { sed -n 's/.*: \([0-9.e+-]*\) steps\/s.*/\1/p' "$1"; }

echo "nhgen simulator benchmark  ($(date -u +%Y-%m-%dT%H:%M:%SZ), $(uname -m), $(nproc) CPUs, load $(loadavg))"
echo "  nhgen:    $nhgen_src  (git $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo n/a)$(
  [[ -n "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ]] && echo ', tracked files modified'))"
echo "  c++:      $("$cxx" --version | head -1)"
echo "  python:   $(python3 -c 'import sys; print(sys.version.split()[0])')"
echo "  pinning:  ${pin[*]:-none (taskset not available: one-core figures are unpinned)}"
echo

have() { [[ " $sections " == *" $1 "* ]]; }
cardir="$tmp/car"
if have a || have b; then
  t="$(timed "$tmp/car_run.log" "$nhgen" run "$car" --out "$cardir" --quiet)"
  [[ $t != timeout ]] || die "nhgen run $car cut off at $cap s"
  carsim="$(sim_of "$cardir")"
fi

# ---------------------------------------------------------------- a. steps/s
if have a; then
  echo "a. closed-loop RK4 steps/s, four_wheel_car, one core  (load $(loadavg))"
  # the spec's own initial condition (open-loop pre-phase, sigma, hold): the goal
  rates=()
  for _ in $(seq "$repeat"); do
    ${pin[@]+"${pin[@]}"} "$carsim" bench --repeat 50 >"$tmp/bench.txt" || die "sim bench failed"
    r="$(bench_rate "$tmp/bench.txt")"; [[ -n $r ]] || die "unreadable sim bench output: $(cat "$tmp/bench.txt")"
    rates+=("$r")
  done
  nh_rate="$(median "${rates[@]}")"

  # the start the peer uses: |x| large enough that the supervisor enters sigma at once
  x0=(2.5 -1 0.3 -0.2)
  sed "s/^    - \[1, -2, pi\/6, -pi\/4\]$/    - [${x0[0]}, ${x0[1]}, ${x0[2]}, ${x0[3]}]/" "$car" >"$tmp/car_sigma.yaml"
  grep -q "^    - \[${x0[0]}, " "$tmp/car_sigma.yaml" || die "could not set the initial condition in a copy of $car"
  t="$(timed "$tmp/cs_run.log" "$nhgen" run "$tmp/car_sigma.yaml" --out "$tmp/cs" --quiet)"
  [[ $t != timeout ]] || die "nhgen run (sigma-start variant) cut off"
  cssim="$(sim_of "$tmp/cs")"
  "$cssim" run --out "$tmp/cs10" --t-final 10 >/dev/null || die "sim run --t-final 10 failed"
  # k and K of the generated law (mode "sigma"), for the peer
  "$nhgen" synthesize "$tmp/car_sigma.yaml" --json >"$tmp/law.json" 2>"$tmp/law.err" ||
    die "nhgen synthesize failed: $(cat "$tmp/law.err")"
  gains="$(python3 - "$tmp/law.json" <<'EOF'
import json, sys
law = json.load(open(sys.argv[1]))
m = [m for m in law["modes"] if m["name"] == "sigma"]
if len(m) != 1:
    sys.exit("no single mode 'sigma' in the law")
m = m[0]
defs = {d["name"]: d["value"].replace(" ", "") for d in m["definitions"]}
if defs != {"xi1_1": "z2", "xi1_2": "z3/z1", "xi1_3": "z4/z1^2"}:
    sys.exit(f"sigma coordinates are not (z2, z3/z1, z4/z1^2): {defs}")
ev = lambda e, env: eval(e.replace("^", "**"), {"__builtins__": {}}, env)
k = -ev(m["inputs"]["v1"], {"z1": 1.0})
K = [-ev(m["inputs"]["v2"], {f"xi1_{j}": float(i == j) for j in (1, 2, 3)}) for i in (1, 2, 3)]
print(k, *K)
EOF
)" || die "could not read k, K from nhgen synthesize --json"
  read -r k K1 K2 K3 <<<"$gains"

  # the ceiling: the same sigma-phase loop written by hand in C++ (bench/hand_car_loop.cpp),
  # compiled as nhgen run compiles, alternating with nhgen's so that both see the same load
  "$cxx" -std=c++17 -O2 -o "$tmp/hand_car_loop" "$root/bench/hand_car_loop.cpp" || die "could not compile the hand loop"
  srates=(); hrates=()
  for _ in $(seq "$repeat"); do
    ${pin[@]+"${pin[@]}"} "$cssim" bench --repeat 100 --t-final 10 >"$tmp/bench.txt" || die "sim bench failed"
    r="$(bench_rate "$tmp/bench.txt")"; [[ -n $r ]] || die "unreadable sim bench output: $(cat "$tmp/bench.txt")"
    srates+=("$r")
    ${pin[@]+"${pin[@]}"} "$tmp/hand_car_loop" "${x0[@]}" 10000 0.001 "$k" "$K1" "$K2" "$K3" 100 >"$tmp/hand.txt" ||
      die "the hand loop failed"
    r="$(sed -n 's/^steps_per_s //p' "$tmp/hand.txt")"; [[ -n $r ]] || die "unreadable hand loop output: $(cat "$tmp/hand.txt")"
    hrates+=("$r")
  done
  nh_srate="$(median "${srates[@]}")"
  hand_rate="$(median "${hrates[@]}")"
  ${pin[@]+"${pin[@]}"} python3 "$peer" --x0 "${x0[@]}" --steps 20000 --at 10000 --k "$k" --K "$K1" "$K2" "$K3" \
    --repeat "$repeat" --numpy-batch 1000 >"$tmp/peer.json" 2>"$tmp/peer.err" ||
    die "peer failed: $(cat "$tmp/peer.err")"

  python3 - "$nh_rate" "$nh_srate" "$tmp/peer.json" "$tmp/cs10/summary.json" "$tmp/cs10/run_0.csv" \
    "$k" "$K1" "$K2" "$K3" "${rates[*]}" "${srates[*]}" "$hand_rate" "${hrates[*]}" "$tmp/hand.txt" <<'EOF'
import csv, json, math, sys
nh, nhs = float(sys.argv[1]), float(sys.argv[2])
peer = json.load(open(sys.argv[3]))
run = json.load(open(sys.argv[4]))["runs"][0]
with open(sys.argv[5]) as fh:
    modes = {row[-1] for row in csv.reader(fh) if row and row[0] != "t"}
k, K = float(sys.argv[6]), [float(v) for v in sys.argv[7:10]]
fmt = lambda s: ", ".join(f"{float(v):.3g}" for v in s.split())
pr = peer["steps_per_s"]
print(f"  nhgen sim bench, spec start (1, -2, pi/6, -pi/4), 20 s:  {nh:.3g} steps/s  (median of: {fmt(sys.argv[10])})")
print(f"  nhgen sim bench, start {tuple(peer['x0'])}, 10 s (sigma only): {nhs:.3g} steps/s  (median of: {fmt(sys.argv[11])})")
print(f"  peer  pure Python, same start, {peer['steps']} steps:         {pr:.3g} steps/s  "
      f"(median of {len(peer['seconds_all'])}; Python {peer['python']})")
g = peer["generic"]
print(f"  (info) peer in textbook style (law(), rhs(), lists):  {g['steps_per_s']:.3g} steps/s")
npy = peer.get("numpy")
if npy:
    print(f"  (info) numpy {npy['version']}, batch of {npy['batch']} copies: {npy['trajectory_steps_per_s']:.3g} "
          "trajectory-steps/s")
else:
    print("  (info) numpy not importable: no batched peer")
print(f"  gains from nhgen synthesize: k = {k:g}, K = ({', '.join(f'{v:g}' for v in K)})")
print(f"  ratio nhgen/peer: {nhs / pr:.1f}x same start and loop (sigma phase); {nh / pr:.1f}x with the spec's start")
# the same loop from the same start: states after 10 s (10^4 steps)
a, b = run["final_state"], peer["state_at"]
diff = max(abs(p - q) for p, q in zip(a, b))
scale = max(abs(v) for v in a)
ok = diff <= 1e-9 * max(1.0, max(abs(v) for v in peer["x0"]))
print(f"  state at t = 10 s: nhgen {['%.10g' % v for v in a]} (modes {sorted(modes)})")
print(f"                     peer  {['%.10g' % v for v in b]}")
print(f"  max |difference| {diff:.2g} (largest |component| {scale:.2g}): {'agree' if ok else 'DISAGREE'}"
      f"{'' if modes == {'1'} else '  (nhgen left the sigma phase: not the same loop)'}")
hand = float(sys.argv[12])
hand_state = [float(v) for v in open(sys.argv[14]).read().split("final")[1].split()]
hdiff = max(abs(p - q) for p, q in zip(a, hand_state))
print(f"  hand-written C++ loop, same start and loop:  {hand:.3g} steps/s  (median of: {fmt(sys.argv[13])}); "
      f"its state at 10 s differs from nhgen's by {hdiff:.2g}: {'agree' if hdiff <= 1e-9 else 'DISAGREE'}")
print(f"  goal >= 1e7 steps/s: {'PASS' if nh >= 1e7 else 'FAIL'} ({nh:.3g}, {nh / 1e7:.2f} of the goal)")
print(f"  goal within 1.2x of the hand loop: {'PASS' if hand <= 1.2 * nhs else 'FAIL'} "
      f"(hand / nhgen = {hand / nhs:.2f}, same start and loop)")
EOF
  echo
fi

# ---------------------------------------------------------------- b. sweep
if have b; then
  echo "b. sweep of $samples samples, four_wheel_car (t_final 20 s, step 1 ms)  (load $(loadavg))"
  # 1 and 2 threads alternate, so that a change of load hits both series alike
  declare -A sw_med sw_times
  sw_times[1]=""; sw_times[2]=""
  cut=0
  for _ in $(seq "$sweep_repeat"); do
    for th in 1 2; do
      t="$(timed "$tmp/sweep_$th.log" "$nhgen" sweep "$car" --out "$cardir" --samples "$samples" --threads "$th" --quiet)"
      [[ $t == timeout ]] && { cut=1; break 2; }
      sw_times[$th]+="$t "
      cp "$cardir/sweep.json" "$tmp/sweep_$th.json"
      tail -1 "$tmp/sweep_$th.log" >"$tmp/sweep_${th}_line"
    done
  done
  for th in 1 2; do
    if [[ $cut -eq 1 || -z ${sw_times[$th]} ]]; then
      sw_med[$th]=timeout; echo timeout >"$tmp/sweep_${th}_times"
    else
      # shellcheck disable=SC2086
      sw_med[$th]="$(median ${sw_times[$th]})"
      echo "${sw_times[$th]}" >"$tmp/sweep_${th}_times"
    fi
  done
  echo "  (load after: $(loadavg))"
  python3 - "$cap" "$samples" "${sw_med[1]}" "${sw_med[2]}" "$tmp" <<'EOF'
import json, os, sys
cap, samples = float(sys.argv[1]), int(sys.argv[2])
num = lambda s: None if s == "timeout" else float(s)
t1, t2 = num(sys.argv[3]), num(sys.argv[4])
tmp = sys.argv[5]
best = {}
for th, t in ((1, t1), (2, t2)):
    runs = open(f"{tmp}/sweep_{th}_times").read().split()
    best[th] = min(float(r) for r in runs) if t is not None else None
    if t is None:
        print(f"  {th} thread(s): > {cap:.0f} s (cut off)")
        continue
    s = json.load(open(f"{tmp}/sweep_{th}.json"))
    line = open(f"{tmp}/sweep_{th}_line").read().strip()
    print(f"  {th} thread(s): {t:7.2f} s  (median of {', '.join(f'{float(r):.2f}' for r in runs)}); "
          f"success {s['success_rate']:.4f} ({s['successes']}/{s['samples']}), 95% CI "
          f"[{s['ci95'][0]:.4f}, {s['ci95'][1]:.4f}], {s['steps_total'] / t:.3g} steps/s overall")
    print(f"      simulator: {line}")
judged = samples == 10000
for th, t in ((1, t1), (2, t2)):
    verdict = "not judged (SWEEP_SAMPLES != 10000)" if not judged else ("PASS" if t is not None and t < 60 else "FAIL")
    print(f"  goal < 60 s, {th} thread(s): {verdict}" + (f" ({t:.2f} s)" if t is not None else ""))
if t1 is not None and t2 is not None:
    sp = t1 / t2
    print(f"  speed-up 1 -> 2 threads: {sp:.2f}x (medians; {best[1] / best[2]:.2f}x of the fastest runs, for "
          "information: above 2x means the load changed during the series)")
    print(f"  goal >= 1.8x: {'PASS' if sp >= 1.8 else 'FAIL'} ({sp:.2f}x)")
else:
    print("  goal >= 1.8x: FAIL (a sweep was cut off)")
verdict = "not judged (SWEEP_SAMPLES != 10000)" if not judged else ("PASS" if t2 is not None and t2 < 5 else "FAIL")
print(f"  goal < 5 s on 2 threads (issue 15): {verdict}" + (f" ({t2:.2f} s)" if t2 is not None else ""))
EOF
  # SIMD lanes against one sample at a time: the same simulator's `sim sweep`
  # with and without --no-lanes on one thread, alternating
  sim="$(sim_of "$cardir")"
  declare -A ln_times
  ln_times[lanes]=""; ln_times[scalar]=""
  for _ in $(seq "$sweep_repeat"); do
    for mode in lanes scalar; do
      flag=(); [[ $mode == scalar ]] && flag=(--no-lanes)
      t="$(timed "$tmp/lanes_$mode.log" "$sim" sweep --out "$tmp/lanes_$mode" --samples "$samples" --threads 1 \
        --no-progress "${flag[@]}")"
      [[ $t == timeout ]] && die "the $mode sweep was cut off at $cap s"
      ln_times[$mode]+="$t "
    done
  done
  # shellcheck disable=SC2086
  python3 - "$samples" "$(median ${ln_times[lanes]})" "$(median ${ln_times[scalar]})" "$tmp" <<'EOF'
import csv, sys
samples, tl, ts, tmp = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
line = open(f"{tmp}/lanes_lanes.log").read().strip().splitlines()[-1]
print(f"  one thread, lanes: {tl:.2f} s ({samples / tl:.0f} samples/s); one at a time (--no-lanes): "
      f"{ts:.2f} s ({samples / ts:.0f} samples/s); medians of the simulator's own sweeps")
print(f"      simulator: {line}")
a = list(csv.DictReader(open(f"{tmp}/lanes_lanes/sweep_samples.csv")))
b = list(csv.DictReader(open(f"{tmp}/lanes_scalar/sweep_samples.csv")))
same = len(a) == len(b) and all(x["outcome"] == y["outcome"] and x["steps"] == y["steps"] for x, y in zip(a, b))
worst = max((abs(float(x["final_norm"]) - float(y["final_norm"])) for x, y in zip(a, b)), default=0.0)
print(f"  per sample: outcomes and steps identical: {same}; largest |final_norm difference|: {worst:.2g}")
ratio = ts / tl
print(f"  goal lanes >= 3x one at a time, per core: {'PASS' if ratio >= 3 and same and worst <= 1e-9 else 'FAIL'} "
      f"({ratio:.2f}x)")
EOF
  echo
fi

# ---------------------------------------------------------------- d. MPI ranks
if have d; then
  echo "d. MPI: sweep of $samples samples, four_wheel_car, 1 rank x 1 thread and 2 ranks x 1 thread  (load $(loadavg))"
  if [[ ! -f "$tmp/lib/nhgen/libnhgen_simulator_mpi.a" ]]; then
    echo "  skipped: nhgen was built without MPI (apt-get install libopenmpi-dev openmpi-bin, then rebuild)"
  else
    mpidir="$tmp/car_mpi"
    t="$(timed "$tmp/mpi_warm.log" "$nhgen" sweep "$car" --out "$mpidir" --samples 2 --ranks 1 --threads 1 --quiet)"
    [[ $t != timeout ]] || die "the MPI simulator's first sweep was cut off at $cap s"
    declare -A mp_times
    mp_times[1]=""; mp_times[2]=""
    mcut=0
    for _ in $(seq "$sweep_repeat"); do
      for r in 1 2; do
        t="$(timed "$tmp/mpi_$r.log" "$nhgen" sweep "$car" --out "$mpidir" --samples "$samples" --ranks "$r" --threads 1 --quiet)"
        [[ $t == timeout ]] && { mcut=1; break 2; }
        mp_times[$r]+="$t "
        cp "$mpidir/sweep.json" "$tmp/mpi_$r.json"
        cp "$mpidir/sweep_samples.csv" "$tmp/mpi_$r.csv"
        tail -1 "$tmp/mpi_$r.log" >"$tmp/mpi_${r}_line"
      done
    done
    echo "  (load after: $(loadavg))"
    if [[ $mcut -eq 1 ]]; then
      echo "  goal >= 1.8x: FAIL (a sweep was cut off at $cap s)"
    else
      same_json=no; same_csv=no
      cmp -s "$tmp/mpi_1.json" "$tmp/mpi_2.json" && same_json=yes
      cmp -s "$tmp/mpi_1.csv" "$tmp/mpi_2.csv" && same_csv=yes
      python3 - "$samples" "${mp_times[1]}" "${mp_times[2]}" "$tmp" "$same_json" "$same_csv" <<'EOF'
import statistics, sys
samples = int(sys.argv[1])
times = {1: [float(x) for x in sys.argv[2].split()], 2: [float(x) for x in sys.argv[3].split()]}
tmp = sys.argv[4]
med = {r: statistics.median(v) for r, v in times.items()}
for r in (1, 2):
    line = open(f"{tmp}/mpi_{r}_line").read().strip()
    print(f"  {r} rank(s) x 1 thread: {med[r]:7.2f} s, {samples / med[r]:8.1f} samples/s  "
          f"(median of {', '.join(f'{t:.2f}' for t in times[r])}; nhgen sweep wall time, mpirun included)")
    print(f"      simulator: {line}")
sp = med[1] / med[2]
print(f"  sweep.json identical for 1 and 2 ranks: {sys.argv[5]}; sweep_samples.csv identical: {sys.argv[6]}")
print(f"  speed-up 1 -> 2 ranks: {sp:.2f}x (samples/s, medians)")
ok = sp >= 1.8 and sys.argv[5] == "yes" and sys.argv[6] == "yes"
print(f"  goal >= 1.8x with identical files: {'PASS' if ok else 'FAIL'} ({sp:.2f}x)")
EOF
    fi
  fi
  echo
fi

# ---------------------------------------------------------------- c. spec -> simulator
if have c; then
  echo "c. spec -> compiled simulator, every example but surface_vessel  (load $(loadavg))"
  echo "   (nhgen run: fresh folder each time, median of $run_repeat; parts: generate, c++, sim run, medians)"
  printf '  %-26s %8s %9s %8s %8s %9s  %s\n' spec "run [s]" "generate" "c++" "sim run" "sum" "goal < 5 s"
  for spec in "$root"/examples/*.yaml; do
    name="$(basename "$spec" .yaml)"
    [[ $name == surface_vessel ]] && continue
    runs=(); gens=(); ccs=(); sims=()
    for i in $(seq "$run_repeat"); do
      d="$tmp/c_${name}_$i"
      t="$(timed "$tmp/c_run.log" "$nhgen" run "$spec" --out "$d/run" --quiet)"
      [[ $t == timeout ]] && { runs=(timeout); break; }
      runs+=("$t")
      cp "$tmp/c_run.log" "$tmp/c_${name}_outcome"
      t="$(timed "$tmp/c_gen.log" "$nhgen" generate "$spec" -o "$d/gen")"
      gens+=("$t")
      # the command nhgen runs (generator/build/simulator_build.cpp, rk4 only: NHGEN_NO_ODEINT),
      # linked with the precompiled simulator application
      t="$(timed "$tmp/c_cc.log" "$cxx" -std=c++17 -O1 -DNDEBUG -pthread -DNHGEN_NO_ODEINT -I"$d/gen" \
        -I"$root/runtime" "$d/gen/main.cpp" "$simlib" -o "$d/gen/sim")"
      ccs+=("$t")
      t="$(timed "$tmp/c_sim.log" "$d/gen/sim" run --out "$d/simrun")"
      sims+=("$t")
      rm -rf "$d"
    done
    if [[ ${runs[0]} == timeout || ${gens[0]:-timeout} == timeout || ${ccs[0]:-timeout} == timeout ]]; then
      printf '  %-26s %8s  FAIL (cut off at %s s)\n' "$name" ">$cap" "$cap"; continue
    fi
    r="$(median "${runs[@]}")"; g="$(median "${gens[@]}")"; c="$(median "${ccs[@]}")"; s="$(median "${sims[@]}")"
    python3 - "$name" "$r" "$g" "$c" "$s" "${runs[*]}" "$tmp/c_${name}_outcome" <<'EOF'
import sys
name, r, g, c, s = sys.argv[1], *map(float, sys.argv[2:6])
runs = ", ".join(f"{float(v):.2f}" for v in sys.argv[6].split())
outcome = "; ".join(l.split(",")[0].strip() for l in open(sys.argv[7]) if l.startswith("run "))
print(f"  {name:<26} {r:8.2f} {g:9.2f} {c:8.2f} {s:8.2f} {g + c + s:9.2f}  {'PASS' if r < 5 else 'FAIL'}"
      f"   (runs {runs}; {outcome})")
EOF
  done
  echo "  (load after: $(loadavg))"
fi

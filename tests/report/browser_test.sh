#!/usr/bin/env bash
# The report as a reader sees it (docs/report.md), in headless Chromium:
#   1. `nhgen run --method all` then `nhgen sweep --method all` into one folder
#      on a spec not among the examples (tests/report/unicycle_wheel.yaml):
#      report.html has one comparison row per method and initial condition and
#      one scatter mark per sample of each method's sweep; every plot drew,
#      every equation rendered, no console error, no network request;
#   2. `nhgen analyze --html` and a bundled example's `nhgen run` report load
#      the same way;
#   3. reports are byte-identical when made again from the same spec and seed.
# Screenshots stay in the build tree (tests/report/*.png) as the test's artifacts.
# usage: browser_test.sh NHGEN SOURCE_DIR WORK_DIR PLAYWRIGHT_DIR
# exit 77 (skipped) when Chromium, Node.js or playwright-core is missing; .ci/run installs them.
set -euo pipefail
nhgen="$1" src="$2" work="$3" playwright="$4"
chromium="${NHGEN_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "skipped: no Chromium at $chromium (apt-get install chromium)"
  exit 77
fi
if ! command -v node > /dev/null || [ ! -f "$playwright/package.json" ]; then
  echo "skipped: no Node.js or no playwright-core at $playwright (a build with NHGEN_UPLOT_DIR installs no npm packages)"
  exit 77
fi
# playwright-core 1.66 needs Node.js 20 (Debian 12's own nodejs is 18)
if [ "$(node -p 'process.versions.node.split(".")[0]')" -lt 20 ]; then
  echo "skipped: Node.js $(node --version) is older than 20, which playwright-core needs"
  exit 77
fi
export NHGEN_PLAYWRIGHT="$playwright" NHGEN_CHROMIUM="$chromium"
check() { node "$src/tests/report/browser_check.cjs" "$@"; }
rm -rf "$work"
mkdir -p "$work"
spec="$src/tests/report/unicycle_wheel.yaml"

# 1. every method, two initial conditions, then a sweep of 100 samples each
"$nhgen" run "$spec" --method all --out "$work/all" --quiet > "$work/run.log"
"$nhgen" sweep "$spec" --method all --out "$work/all" --quiet > "$work/sweep.log"
methods=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["methods"]))' "$work/all/summary.json")
runs=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["runs"]))' "$work/all/summary.json")
if [ "$methods" -lt 4 ] || [ "$runs" -ne $((2 * methods)) ]; then
  echo "FAIL: summary.json lists $methods methods and $runs runs (expected >= 4 methods, 2 runs each)"
  exit 1
fi
# plots: per run the path, states, chained states, inputs and |x| (5, plus the law's signals), per sweep a scatter
check "$work/all/report.html" "$work/all.png" "{\"rows\": $runs, \"marks\": 100, \"plots\": $((5 * runs + methods))}"

# 2. the analysis alone, and a bundled example's default run
"$nhgen" analyze "$src/examples/four_wheel_car.yaml" --html "$work/analysis.html" > /dev/null
check "$work/analysis.html" "$work/analysis.png" '{}'
"$nhgen" run "$src/examples/four_wheel_car.yaml" --out "$work/car" --quiet > /dev/null
check "$work/car/report.html" "$work/car.png" '{"rows": 0, "plots": 6}'

# 3. deterministic: the same spec and seed give the same bytes (a run, a sweep, and the analysis)
"$nhgen" run "$spec" --out "$work/again1" --quiet > /dev/null
"$nhgen" run "$spec" --out "$work/again2" --quiet > /dev/null
cmp "$work/again1/report.html" "$work/again2/report.html"
"$nhgen" sweep "$spec" --samples 50 --threads 1 --out "$work/again1" --quiet > /dev/null
"$nhgen" sweep "$spec" --samples 50 --threads 2 --out "$work/again2" --quiet > /dev/null
cmp "$work/again1/report.html" "$work/again2/report.html"
"$nhgen" analyze "$src/examples/four_wheel_car.yaml" --html "$work/analysis2.html" > /dev/null
cmp "$work/analysis.html" "$work/analysis2.html"
echo "report browser test: passed ($methods methods, $runs runs)"

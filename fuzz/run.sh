#!/usr/bin/env bash
# Runs the spec fuzz target for SECONDS on one worker (docs/reliability.md).
#   fuzz/run.sh BUILD_DIR SECONDS [more libFuzzer flags, e.g. -fork=1 -ignore_crashes=1]
# BUILD_DIR is a -DNHGEN_FUZZ=ON build. The growing corpus lives in BUILD_DIR/corpus
# (never in git), findings in BUILD_DIR/artifacts/. Exit status non-zero on a finding.
# NHGEN_FUZZ_NO_REGRESSIONS=1 leaves fuzz/regressions/ out of the seeds (while some
# are open, a seed that crashes would stop the run at start-up).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "$1" && pwd)"
seconds="$2"
shift 2
mkdir -p "$build/corpus" "$build/artifacts"
rm -rf "$build/seeds"
if [ "${NHGEN_FUZZ_NO_REGRESSIONS:-0}" = 1 ]; then
  "$root/fuzz/make_seeds.sh" --no-regressions "$build/seeds"
else
  "$root/fuzz/make_seeds.sh" "$build/seeds"
fi
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
exec "$build/nhgen_fuzz_spec" -dict="$root/fuzz/spec.dict" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -max_total_time="$seconds" -artifact_prefix="$build/artifacts/" \
  -print_final_stats=1 "$@" "$build/corpus" "$build/seeds"

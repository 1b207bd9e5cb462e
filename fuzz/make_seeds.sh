#!/usr/bin/env bash
# Writes the seed corpus of the spec fuzz target into DIR (default: fuzz/seeds-out):
# every example spec, every spec-error test input, the found inputs of
# fuzz/regressions/, and one '='-prefixed expression input (fuzz/fuzz_one.h)
# for each right-hand side of the examples plus a few hand-written ones.
#   fuzz/make_seeds.sh [--no-regressions] [DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
with_regressions=1
if [ "${1:-}" = --no-regressions ]; then with_regressions=0; shift; fi
out="${1:-$root/fuzz/seeds-out}"
mkdir -p "$out"
for f in "$root"/examples/*.yaml; do cp "$f" "$out/example_$(basename "$f")"; done
for f in "$root"/tests/spec_errors/*; do cp "$f" "$out/spec_error_$(basename "$f")"; done
if [ "$with_regressions" = 1 ] && compgen -G "$root/fuzz/regressions/*" > /dev/null; then
  for f in "$root"/fuzz/regressions/*; do cp "$f" "$out/regression_$(basename "$f")"; done
fi
# Expression seeds: the right-hand sides of the examples' "key: expression" lines.
n=0
grep -h -E '^ +[A-Za-z_][A-Za-z0-9_]*: *[^[{ #]' "$root"/examples/*.yaml \
  | sed -E 's/^ +[A-Za-z_][A-Za-z0-9_]*: *//; s/ +#.*$//' \
  | grep -E '[-+*/^(]' | sort -u | while IFS= read -r e; do
    n=$((n + 1)); printf '=%s' "$e" > "$out/expr_example_$n"
  done
i=0
for e in 'cos(theta)*u1' 'tan(phi)/l*u1' 'x^2 + 2*x*y - 1e-3' '-(-(x))' 'atan2(y, x)' \
         'sqrt(abs(x)) + exp(-t)' '1.5e2*sec(theta)^3' '(x + y)*(u1 - u2)/(1 + x^2)' \
         'pi/2 - 0.25' 'log(cosh(x_dot))' 'csc(x) + cot(y)' 'asin(x) + acos(y) + atan(l)'; do
  i=$((i + 1)); printf '=%s' "$e" > "$out/expr_hand_$i"
done
echo "seeds in $out: $(ls "$out" | wc -l)"

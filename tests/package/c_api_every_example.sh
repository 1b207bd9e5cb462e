#!/usr/bin/env bash
# Package.CApiOfEveryExampleCompiles: for every folder of generated/, c_api.h
# is valid strict C99 (and C++), c_api.cpp compiles as C++17 without warnings
# (its static_asserts check the opaque struct's size bound against the
# compiler's sizeof of the controller). Then the car's C ABI runs
# c_api_status.c: every status, copies as snapshots, the names.
# usage: c_api_every_example.sh <source dir> <c++ compiler> <c compiler>
set -euo pipefail
src="$(realpath "$1")" cxx="$2" cc="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
n=0
for d in "$src"/generated/*/; do
  name="$(basename "$d")"
  [ -f "$d/c_api.h" ] || { echo "FAIL: $name has no c_api.h"; exit 1; }
  printf '#include "c_api.h"\nint main(void) { return 0; }\n' > "$tmp/use.c"
  "$cc" -std=c99 -pedantic -Wall -Wextra -Werror -I "$d" -c "$tmp/use.c" -o "$tmp/use.o" ||
    { echo "FAIL: $name/c_api.h as C99"; exit 1; }
  "$cxx" -std=c++17 -O1 -Wall -Wextra -Werror -I "$d" -I "$src/runtime" -c "$d/c_api.cpp" -o "$tmp/$name.o" ||
    { echo "FAIL: $name/c_api.cpp"; exit 1; }
  n=$((n + 1))
done
[ "$n" -ge 10 ] || { echo "FAIL: only $n generated folders"; exit 1; }
echo "the C ABI of $n examples compiles"

# the statuses on the car (c_api_status.c)
car="$src/generated/four_wheel_car"
"$cxx" -std=c++17 -O1 -I "$car" -I "$src/runtime" -c "$car/c_api.cpp" -o "$tmp/car.o"
"$cc" -std=c99 -Wall -Wextra -Werror -I "$car" -c "$src/tests/package/c_api_status.c" -o "$tmp/status.o"
"$cxx" "$tmp/status.o" "$tmp/car.o" -o "$tmp/status" -lm
"$tmp/status"

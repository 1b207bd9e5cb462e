#!/usr/bin/env bash
# Package.InstallAndConsume (tests/CMakeLists.txt): the install, moved to
# another prefix, is what a user builds against (docs/packaging.md).
#  1. cmake --install into a temporary prefix, then moved: nothing may depend on
#     where it was installed; the Debian-style layout and the licences are there.
#  2. The installed nhgen generates a standalone simulator whose CMakeLists.txt
#     points into the moved prefix, and it builds and runs.
#  3. examples/consumer (find_package(nhgen), nhgen_generate) builds its own C++
#     and C closed loops and the Python module; both loops converge and agree.
#  4. The module's simulate() equals `nhgen run` (check_python.py).
#  5. A spec nhgen refuses stops the user's configure step with nhgen's
#     file:line:col message; a spec that reads but has no law stops the build.
# usage: install_and_consume.sh <build dir> <source dir> <python with numpy>
set -euo pipefail
build="$(realpath "$1")" src="$(realpath "$2")" py="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/staged" > "$tmp/install.log"
mv "$tmp/staged" "$tmp/prefix"
p="$tmp/prefix"
for f in bin/nhgen include/nhgen/simulate.hpp include/nhgen/ls_steering.hpp include/nhgen_odeint/adaptive.hpp \
         lib/nhgen/libnhgen_simulator.a lib/cmake/nhgen/nhgenConfig.cmake lib/cmake/nhgen/nhgenConfigVersion.cmake \
         lib/cmake/nhgen/nhgenTargets.cmake lib/cmake/nhgen/nhgenGenerate.cmake \
         share/nhgen/templates/controller.hpp.mustache share/nhgen/templates/c_api.h.mustache \
         share/nhgen/simulator/CMakeLists.txt share/doc/nhgen/LICENSE share/doc/nhgen/LICENSE.runtime-MIT; do
  [ -f "$p/$f" ] || fail "the install lacks $f"
done
grep -q "GPL" "$p/share/doc/nhgen/LICENSE" || fail "the generator's licence does not name the GPL"
grep -q "MIT License" "$p/share/doc/nhgen/LICENSE.runtime-MIT" || fail "the runtime's licence is not MIT"
grep -rq "$tmp/staged" "$p/lib/cmake/nhgen" && fail "the CMake package names the prefix it was installed into"

# 2. the installed nhgen, moved, finds its own templates and runtime
"$p/bin/nhgen" generate "$src/examples/four_wheel_car.yaml" -o "$tmp/gen" > /dev/null
[ -f "$tmp/gen/c_api.h" ] || fail "generate wrote no c_api.h"
runtime_dir="$(sed -n 's/^set(NHGEN_RUNTIME_DIR "\(.*\)" CACHE.*/\1/p' "$tmp/gen/CMakeLists.txt")"
[ "$(cd "$tmp/gen" && realpath "$runtime_dir")" = "$(realpath "$p/include")" ] ||
  fail "the generated CMakeLists.txt names the runtime '$runtime_dir', not the moved prefix's include/"
cmake -S "$tmp/gen" -B "$tmp/gen-build" > "$tmp/gen-cfg.log" || { cat "$tmp/gen-cfg.log"; fail "standalone configure"; }
cmake --build "$tmp/gen-build" -j2 > "$tmp/gen-build.log" || { cat "$tmp/gen-build.log"; fail "standalone build"; }
"$tmp/gen-build/sim" run --out "$tmp/gen-run" > /dev/null || fail "the standalone simulator did not run"
grep -q '"converged": true' "$tmp/gen-run/summary.json" || fail "the standalone simulator's run did not converge"

# 3. the consumer project
cmake -S "$src/examples/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$p" -DCONSUMER_PYTHON=ON \
      -DPython_EXECUTABLE="$py" > "$tmp/consumer-cfg.log" || { cat "$tmp/consumer-cfg.log"; fail "consumer configure"; }
cmake --build "$tmp/consumer" -j2 > "$tmp/consumer-build.log" || { cat "$tmp/consumer-build.log"; fail "consumer build"; }
"$tmp/consumer/car_loop" > "$tmp/cpp.txt" || { cat "$tmp/cpp.txt"; fail "the C++ loop did not converge"; }
"$tmp/consumer/car_loop_c" > "$tmp/c.txt" || { cat "$tmp/c.txt"; fail "the C loop did not converge"; }
cat "$tmp/cpp.txt" "$tmp/c.txt"

# 4. the Python module against nhgen run, and the C and C++ loops against each other
PYTHONPATH="$tmp/consumer/car/python" "$py" "$src/tests/package/check_python.py" \
  --nhgen "$p/bin/nhgen" --spec "$src/examples/four_wheel_car.yaml" --out "$tmp/run" \
  --loops "$tmp/cpp.txt" "$tmp/c.txt"

# 5. refusals reach the user's build
mkdir -p "$tmp/bad"
bad() {  # bad <spec> <phase: configure|build> <expected text>
  cat > "$tmp/bad/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.22)
project(bad LANGUAGES CXX)
find_package(nhgen REQUIRED)
nhgen_generate(bad SPEC "$1")
add_executable(use use.cpp)
target_link_libraries(use PRIVATE bad)
CM
  echo 'int main() { return 0; }' > "$tmp/bad/use.cpp"
  rm -rf "$tmp/bad-build"
  local out="$tmp/bad.log" rc=0
  cmake -S "$tmp/bad" -B "$tmp/bad-build" -DCMAKE_PREFIX_PATH="$p" > "$out" 2>&1 || rc=$?
  if [ "$2" = configure ]; then
    [ "$rc" != 0 ] || fail "configure with $1 succeeded"
  else
    [ "$rc" = 0 ] || { cat "$out"; fail "configure with $1 failed"; }
    rc=0
    cmake --build "$tmp/bad-build" > "$out" 2>&1 || rc=$?
    [ "$rc" != 0 ] || fail "build with $1 succeeded"
  fi
  grep -qF "$3" "$out" || { cat "$out"; fail "the $2 step did not show '$3'"; }
}
bad "$src/tests/spec_errors/bad_name.yaml" configure \
  "bad_name.yaml:2:7: error: name: 'FourWheelCar' is not a valid system name"
bad "$src/tests/synthesis_errors/negative_gain.yaml" build \
  "negative_gain.yaml:9:14: error: controller.gains.k: must be > 0, got -1"
echo "package: install, move, consume, Python and refusals all as expected"

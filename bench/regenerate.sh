#!/usr/bin/env bash
# Regenerates generated/<name> for every example that has a control law
# (the spec's method, else the default); the others are listed and skipped.
set -uo pipefail
cd "$(dirname "$0")/.."
for spec in examples/*.yaml; do
  name=$(basename "$spec" .yaml)
  rm -rf "generated/$name"
  ./build/nhgen generate "$spec" -o "generated/$name" --runtime-dir ../../runtime >/dev/null || echo "skipped $name"
done

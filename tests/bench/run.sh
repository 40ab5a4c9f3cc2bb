#!/usr/bin/env bash
# Runs every benchmark program of the build and prints its figures (make bench). A single one:
# tests/bench/run.sh build bench_channel
set -euo pipefail
build=${1:-build}
only=${2:-}
status=0
for exe in "$build"/bin/bench_*; do
  [ -x "$exe" ] || continue
  name=$(basename "$exe")
  [ -n "$only" ] && [ "$name" != "$only" ] && continue
  echo "=== $name"
  "$exe" || { echo "$name failed" >&2; status=1; }
done
# Scripted benchmarks: bounded runs against a live server (e.g. wrk).
for script in "$(dirname "$0")"/bench_*.sh; do
  [ -x "$script" ] || continue
  name=$(basename "$script" .sh)
  [ -n "$only" ] && [ "$name" != "$only" ] && continue
  echo "=== $name"
  "$script" "$build" || { echo "$name failed" >&2; status=1; }
done
exit $status

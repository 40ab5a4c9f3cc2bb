#!/usr/bin/env bash
# make run: analyzes a bundled mesh and prints the summary.
set -euo pipefail
build=${1:-build}
mesh="$build/data/bunny.obj"
[ -f "$mesh" ] || mesh="$build/data/teapot.obj"
exec "$build/bin/viewpoint" analyze "$mesh"

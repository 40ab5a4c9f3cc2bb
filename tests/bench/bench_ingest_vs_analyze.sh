#!/usr/bin/env bash
# Ingestion through the server against `viewpoint analyze` of the same mesh, at the defaults (642
# viewpoints, 640x480), for a ~1k-triangle and a large real mesh of ../shared/data: the upload's
# wall time until its job is done (`viewpoint upload`, which waits), beside the server's own stage
# times from /metrics (queue, analysis, store), and the ratio. Target (issue 12): <= 1.5x.
# Usage: tests/bench/bench_ingest_vs_analyze.sh [BUILD] [MESH...]
set -euo pipefail
build=${1:-build}
shift || true
data=${VP_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
meshes=("$@")
if [ ${#meshes[@]} -eq 0 ]; then
  [ -d "$data/classic" ] || { echo "no $data/classic: skipped"; exit 0; }
  meshes=("$data/classic/suzanne.obj" "$data/classic/igea.ply")
fi
work=$(mktemp -d)
"$build/bin/viewpoint-server" --listen 127.0.0.1:0 --db "$work/db" --log-level warn \
  > "$work/out" 2> "$work/log" &
server=$!
trap 'kill -TERM $server 2>/dev/null; wait $server 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 100); do grep -q "listening on" "$work/out" 2>/dev/null && break; sleep 0.1; done
url="http://$(sed -n 's/^listening on //p' "$work/out")"

seconds() { python3 -c 'import sys,time; print(time.monotonic())'; }
stage_sum() {  # the sum of one stage's histogram so far
  curl -fsS "$url/metrics" |
    sed -n "s/^viewpoint_ingestion_stage_duration_seconds_sum{stage=\"$1\"} //p"
}
for mesh in "${meshes[@]}"; do
  triangles=$("$build/bin/viewpoint" analyze "$mesh" --viewpoints 12 --resolution 8x8 --json |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["mesh"]["triangles"])')
  t0=$(seconds)
  "$build/bin/viewpoint" analyze "$mesh" --json > /dev/null
  t1=$(seconds)
  before=($(stage_sum queue) $(stage_sum analysis) $(stage_sum store))
  "$build/bin/viewpoint" upload "$mesh" --server "$url" > /dev/null
  t2=$(seconds)
  after=($(stage_sum queue) $(stage_sum analysis) $(stage_sum store))
  python3 - "$(basename "$mesh")" "$triangles" "$t0" "$t1" "$t2" "${before[@]}" "${after[@]}" <<'EOF'
import sys
name, triangles = sys.argv[1], int(sys.argv[2])
t0, t1, t2 = map(float, sys.argv[3:6])
before, after = list(map(float, sys.argv[6:9])), list(map(float, sys.argv[9:12]))
stages = [a - b for a, b in zip(after, before)]
analyze, server = t1 - t0, t2 - t1
print(f"ingest   {name} ({triangles} triangles), defaults: viewpoint analyze {analyze:.2f} s, "
      f"server upload to done {server:.2f} s (queue {stages[0]:.2f}, analysis {stages[1]:.2f}, "
      f"store {stages[2]:.2f} s): {server / analyze:.2f}x")
EOF
done

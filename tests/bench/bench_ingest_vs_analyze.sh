#!/usr/bin/env bash
# Ingestion through the server against `viewpoint analyze` of the same mesh, at the defaults (642
# viewpoints, 640x480), for a ~1k-triangle and a large real mesh of ../shared/data: the upload's
# wall time until its job is done (`viewpoint upload`, which waits), beside the server's own stage
# times from /metrics (queue, analysis, store), and the ratio. Target (issue 12): <= 1.5x.
# RUNS=N (default 1) measures each mesh N times, the stored model deleted between runs, and prints
# the median ratio too: this machine's speed moves by about 10 % between runs.
# Usage: [RUNS=N] tests/bench/bench_ingest_vs_analyze.sh [BUILD] [MESH...]
set -euo pipefail
build=${1:-build}
runs=${RUNS:-1}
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
  : > "$work/ratios"
  for run in $(seq 1 "$runs"); do
    t0=$(seconds)
    "$build/bin/viewpoint" analyze "$mesh" --json > /dev/null
    t1=$(seconds)
    before=($(stage_sum queue) $(stage_sum analysis) $(stage_sum store))
    id=$("$build/bin/viewpoint" upload "$mesh" --server "$url" --json |
      python3 -c 'import json,sys; d=json.load(sys.stdin); print((d[0] if isinstance(d, list) else d)["id"])')
    t2=$(seconds)
    after=($(stage_sum queue) $(stage_sum analysis) $(stage_sum store))
    python3 - "$(basename "$mesh")" "$triangles" "$t0" "$t1" "$t2" "${before[@]}" "${after[@]}" \
      "$run" "$runs" "$work/ratios" <<'EOF'
import sys
name, triangles = sys.argv[1], int(sys.argv[2])
t0, t1, t2 = map(float, sys.argv[3:6])
before, after = list(map(float, sys.argv[6:9])), list(map(float, sys.argv[9:12]))
run, runs, ratios = int(sys.argv[12]), int(sys.argv[13]), sys.argv[14]
stages = [a - b for a, b in zip(after, before)]
analyze, server = t1 - t0, t2 - t1
label = f" run {run}/{runs}" if runs > 1 else ""
print(f"ingest   {name} ({triangles} triangles){label}, defaults: viewpoint analyze {analyze:.2f} s, "
      f"server upload to done {server:.2f} s (queue {stages[0]:.2f}, analysis {stages[1]:.2f}, "
      f"store {stages[2]:.2f} s): {server / analyze:.2f}x")
with open(ratios, "a") as out:
    out.write(f"{server / analyze}\n")
EOF
    # The same content again would be the stored model: deleted for the next run.
    curl -fsS -X DELETE "$url/api/models/$id" > /dev/null
  done
  if [ "$runs" -gt 1 ]; then
    python3 -c 'import statistics, sys; r = [float(x) for x in open(sys.argv[2])]; print(f"ingest   {sys.argv[1]}: median of {len(r)} runs {statistics.median(r):.2f}x")' \
      "$(basename "$mesh")" "$work/ratios"
  fi
done

#!/usr/bin/env bash
# A bounded wrk run on GET /api/models/{id}/similar: starts viewpoint-server on a temporary database
# and port, ingests the sample shapes, then loads the endpoint for a fixed duration and prints
# requests/s, latency and the count of non-2xx answers and socket errors (expected: 0).
# Usage: tests/bench/bench_wrk_similar.sh [build] [seconds] [connections]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
connections=${3:-16}
source "$(dirname "$0")/wrk_server.sh"
start_server "$build"
cat > "$work/report.lua" <<'LUA'
done = function(summary, latency, requests)
  local e = summary.errors
  io.write(string.format("wrk similar: %.0f requests/s, p50 %.2f ms, p99 %.2f ms, %d requests, " ..
    "non-2xx %d, socket errors %d\n", summary.requests / (summary.duration / 1e6),
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, summary.requests, e.status,
    e.connect + e.read + e.write + e.timeout))
end
LUA
wrk -t2 -c"$connections" -d"${seconds}s" -s "$work/report.lua" "$url/api/models/$id/similar?k=10" | tail -1

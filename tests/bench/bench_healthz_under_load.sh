#!/usr/bin/env bash
# /healthz latency while the expensive routes are saturated: starts viewpoint-server on a temporary
# database with a 642-viewpoint, 320x240 analysis, ingests the sample shapes, then for a fixed time
# runs six connections looping POST /api/query (each analyses the uploaded mesh: seconds of CPU on
# every core) and two looping GET /api/models/{id}/geometry, while one connection asks /healthz
# over and over. Prints /healthz p50 and p99 and its request count, what the heavy loops got
# (requests and non-2xx answers: a 503 is the bound's own answer), and the load average.
# Usage: tests/bench/bench_healthz_under_load.sh [build] [seconds]
set -euo pipefail
build=${1:-build}
seconds=${2:-20}
source "$(dirname "$0")/wrk_server.sh"
start_server "$build" --viewpoints 642 --resolution 320x240
mesh="$work/samples/$(ls "$work/samples" | grep '\.obj$' | head -1)"
cat > "$work/query.lua" <<LUA
local f = assert(io.open("$mesh", "rb"))
local body = f:read("*a")
f:close()
request = function()
  return wrk.format("POST", "/api/query?k=5", {["Content-Type"] = "application/octet-stream"}, body)
end
done = function(summary, latency, requests)
  io.write(string.format("heavy /api/query: %d requests, p50 %.0f ms, non-2xx %d, socket errors %d\n",
    summary.requests, latency:percentile(50) / 1000, summary.errors.status,
    summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout))
end
LUA
cat > "$work/geometry.lua" <<LUA
done = function(summary, latency, requests)
  io.write(string.format("heavy geometry: %d requests, p50 %.1f ms, non-2xx %d\n",
    summary.requests, latency:percentile(50) / 1000, summary.errors.status))
end
LUA
cat > "$work/health.lua" <<'LUA'
done = function(summary, latency, requests)
  io.write(string.format("/healthz under load: p50 %.2f ms, p99 %.2f ms, max %.2f ms, %d requests, " ..
    "non-2xx %d, socket errors %d\n", latency:percentile(50) / 1000, latency:percentile(99) / 1000,
    latency.max / 1000, summary.requests, summary.errors.status,
    summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout))
end
LUA
# Idle figure first, for comparison.
wrk -t1 -c1 -d3s -s "$work/health.lua" "$url/healthz" | grep '^/healthz' | sed 's/under load/idle/'
wrk -t1 -c6 -d"$((seconds + 4))s" --timeout 60s -s "$work/query.lua" "$url" > "$work/query.out" &
queries=$!
wrk -t1 -c2 -d"$((seconds + 4))s" --timeout 60s -s "$work/geometry.lua" \
  "$url/api/models/$id/geometry" > "$work/geometry.out" &
geometry=$!
sleep 3  # let the heavy loops saturate the machine first
wrk -t1 -c1 -d"${seconds}s" --timeout 30s -s "$work/health.lua" "$url/healthz" | grep '^/healthz'
wait $queries $geometry
grep '^heavy' "$work/query.out" "$work/geometry.out" | sed 's/^[^:]*://'
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"

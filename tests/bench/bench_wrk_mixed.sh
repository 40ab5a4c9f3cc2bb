#!/usr/bin/env bash
# A bounded wrk run mixing reads, queries and uploads at 64 connections on loopback: starts
# viewpoint-server on a temporary database and port, ingests the sample shapes, then for a fixed
# duration sends 90% GET /api/models/{id}/similar, 5% POST /api/query and 5% POST /api/models. The
# uploads cycle through 16 shapes: the first of each queues an ingestion (503 with Retry-After
# while the queue is full: a limit's own answer), the repeats answer 200 with the stored id, so the
# server reaches a steady state. After the run it waits for the ingestion queue to drain. Prints
# requests/s, answers by status during the run, socket errors, and the server's resident memory at
# the start, every 5 s during the run, at its end and after the drain (expected: no errors other
# than the limits' own, memory flat once the 16 shapes are stored).
# Usage: tests/bench/bench_wrk_mixed.sh [build] [seconds] [connections]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
connections=${3:-64}
source "$(dirname "$0")/wrk_server.sh"
start_server "$build" --queue-capacity 8
rss() { awk '/VmRSS/ {print $2}' "/proc/$server/status"; }
# Answers by status so far, from the server's own metrics: "status count" lines.
statuses() {
  curl -fsS "$url/metrics" | sed -n 's/^viewpoint_http_requests_total{.*status="\([0-9]*\)"} \([0-9]*\)$/\1 \2/p' |
    awk '{c[$1]+=$2} END {for (s in c) print s, c[s]}' | sort
}
# Jobs not finished yet (pending or running), from the metrics' job gauge.
unfinished_jobs() {
  curl -fsS "$url/metrics" | awk -F'[ "]' '/^viewpoint_jobs\{state="(pending|running)"\}/ {n+=$NF} END {print n+0}'
}
# Warm-up run so the "start" figure includes caches and thread stacks.
wrk -t2 -c"$connections" -d2s "$url/api/models/$id/similar?k=10" > /dev/null
statuses > "$work/before"
start=$(rss)
cat > "$work/mixed.lua" <<LUA
local id = "$id"
local n = 0
local cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n" ..
  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n"
request = function()
  n = n + 1
  local r = n % 20
  if r == 0 then
    return wrk.format("POST", "/api/query?k=5", {["Content-Type"] = "text/plain"}, cube)
  elseif r == 10 then
    -- One of 16 boxes, stretched in z by 2 + shape/8: repeats are the same content.
    local shape = math.floor(n / 20) % 16
    local body = cube:gsub("v (%d) (%d) 1", "v %1 %2 " .. string.format("%.3f", 2 + shape / 8))
    return wrk.format("POST", "/api/models?name=load" .. shape, {["Content-Type"] = "text/plain"}, body)
  end
  return wrk.format("GET", "/api/models/" .. id .. "/similar?k=10")
end
done = function(summary, latency, requests)
  local e = summary.errors
  io.write(string.format("wrk mixed: %.0f requests/s, p50 %.2f ms, p99 %.2f ms, %d requests, " ..
    "non-2xx-3xx %d, socket errors %d (connect %d, read %d, write %d, timeout %d)\n",
    summary.requests / (summary.duration / 1e6), latency:percentile(50) / 1000,
    latency:percentile(99) / 1000, summary.requests, e.status,
    e.connect + e.read + e.write + e.timeout, e.connect, e.read, e.write, e.timeout))
end
LUA
wrk -t2 -c"$connections" -d"${seconds}s" -s "$work/mixed.lua" "$url" > "$work/wrk" &
load=$!
during=()
for ((t = 5; t < seconds; t += 5)); do
  sleep 5
  during+=("$(rss)")
done
wait $load
tail -1 "$work/wrk"
end=$(rss)
statuses > "$work/after"
echo "answers during the run by status (503: the ingestion queue's limit):"
join -a2 -e0 -o 0,1.2,2.2 "$work/before" "$work/after" | awk '$3 > $2 {printf "  status %s: %d\n", $1, $3 - $2}'
waited=0
while [ "$(unfinished_jobs)" -gt 0 ] && [ $waited -lt 600 ]; do
  sleep 1
  waited=$((waited + 1))
done
drained=$(rss)
echo "ingestion queue drained ${waited} s after the run ($(curl -fsS "$url/healthz"))"
echo "server resident memory (KiB): start ${start}, during ${during[*]:-none}, end ${end}, after the drain ${drained}"

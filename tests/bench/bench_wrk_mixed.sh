#!/usr/bin/env bash
# A bounded wrk run mixing reads, queries and uploads at 64 connections on loopback: starts
# viewpoint-server on a temporary database and port, ingests the sample shapes, then for a fixed
# duration sends 90% GET /api/models/{id}/similar, 5% POST /api/query and 5% POST /api/models (each
# upload a new shape, so the ingestion queue fills and answers 503 with Retry-After: a limit's own
# answer). Prints requests/s, answers by class, socket errors and the server's resident memory
# before and after (expected: no other errors, memory flat).
# Usage: tests/bench/bench_wrk_mixed.sh [build] [seconds] [connections]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
connections=${3:-64}
command -v wrk >/dev/null || { echo "wrk not installed: skipped"; exit 0; }
work=$(mktemp -d)
"$build/bin/viewpoint-server" --listen 127.0.0.1:0 --db "$work/db" --viewpoints 162 \
  --resolution 160x120 --queue-capacity 8 --log-level warn > "$work/out" 2> "$work/log" &
server=$!
trap 'kill -TERM $server 2>/dev/null; wait $server 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 100); do grep -q "listening on" "$work/out" 2>/dev/null && break; sleep 0.1; done
url="http://$(sed -n 's/^listening on //p' "$work/out")"
"$build/bin/viewpoint-samples" "$work/samples" > /dev/null
"$build/bin/viewpoint" upload "$work"/samples/*.obj --server "$url" > /dev/null
id=$(curl -fsS "$url/api/models" | sed -n 's/.*"id":"\([0-9a-f]\{16\}\)".*/\1/p' | head -1)
rss() { awk '/VmRSS/ {print $2}' "/proc/$server/status"; }
# Warm-up run so the "before" figure includes caches and thread stacks.
wrk -t2 -c"$connections" -d2s "$url/api/models/$id/similar?k=10" > /dev/null
before=$(rss)
cat > "$work/mixed.lua" <<LUA
local id = "$id"
local n = 0
local classes = {}
local cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n" ..
  "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n"
request = function()
  n = n + 1
  local r = n % 20
  if r == 0 then
    return wrk.format("POST", "/api/query?k=5", {["Content-Type"] = "text/plain"}, cube)
  elseif r == 10 then
    -- A fresh shape each time: a box stretched by a counter, so every upload is new content.
    local body = cube:gsub("v (%d) (%d) 1", "v %1 %2 " .. (1 + n % 997) .. "." .. math.random(1, 999999))
    return wrk.format("POST", "/api/models?name=load" .. n, {["Content-Type"] = "text/plain"}, body)
  end
  return wrk.format("GET", "/api/models/" .. id .. "/similar?k=10")
end
response = function(status, headers, body)
  local class = tostring(status)
  classes[class] = (classes[class] or 0) + 1
end
done = function(summary, latency, requests)
  local e = summary.errors
  io.write(string.format("wrk mixed: %.0f requests/s, p50 %.2f ms, p99 %.2f ms, %d requests, " ..
    "non-2xx-3xx %d, socket errors %d\n", summary.requests / (summary.duration / 1e6),
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, summary.requests, e.status,
    e.connect + e.read + e.write + e.timeout))
end
LUA
wrk -t2 -c"$connections" -d"${seconds}s" -s "$work/mixed.lua" "$url" | tail -1
after=$(rss)
echo "server resident memory: ${before} KiB before, ${after} KiB after"
# Answers by status from the server's own metrics (the limits' 503s are expected).
curl -fsS "$url/metrics" | grep -E '^[a-z_]*requests_total' | sed -n 's/.*status="\([0-9]*\)".* \([0-9]*\)$/\1 \2/p' |
  awk '{c[$1]+=$2} END {for (s in c) printf "status %s: %d\n", s, c[s]}' | sort

# Sourced by the wrk benchmarks (bash): start_server BUILD [server flags...] starts viewpoint-server
# on a temporary database and a free loopback port, uploads the sample shapes and sets `work` (the
# temporary folder, removed on exit), `server` (its PID), `url` and `id` (one ingested model).
command -v wrk >/dev/null || { echo "wrk not installed: skipped"; exit 0; }

start_server() {
  local build=$1
  shift
  work=$(mktemp -d)
  "$build/bin/viewpoint-server" --listen 127.0.0.1:0 --db "$work/db" --viewpoints 162 \
    --resolution 160x120 --log-level warn "$@" > "$work/out" 2> "$work/log" &
  server=$!
  trap 'kill -TERM $server 2>/dev/null; wait $server 2>/dev/null; rm -rf "$work"' EXIT
  for _ in $(seq 1 100); do grep -q "listening on" "$work/out" 2>/dev/null && break; sleep 0.1; done
  url="http://$(sed -n 's/^listening on //p' "$work/out")"
  "$build/bin/viewpoint-samples" "$work/samples" > /dev/null
  "$build/bin/viewpoint" upload "$work"/samples/*.obj --server "$url" > /dev/null
  id=$(curl -fsS "$url/api/models" | sed -n 's/.*"id":"\([0-9a-f]\{16\}\)".*/\1/p' | head -1)
}

#!/usr/bin/env bash
# make run: starts viewpoint-server on ./var/viewpoint.db (http://127.0.0.1:8080 unless
# VIEWPOINT_LISTEN says otherwise). On the first run (an empty database) it ingests the sample models:
# the npm bunny and teapot (build/data) and the procedural shapes. Ctrl-C stops the server cleanly.
set -euo pipefail
build=${1:-build}
listen=${VIEWPOINT_LISTEN:-127.0.0.1:8080}
db=${VIEWPOINT_DB:-./var/viewpoint.db}
mkdir -p "$(dirname "$db")"

first_run=0
[ -s "$db" ] || first_run=1

"$build/bin/viewpoint-server" --listen "$listen" --db "$db" &
server=$!
trap 'kill -TERM $server 2>/dev/null; wait $server' INT TERM

url="http://$listen"
for _ in $(seq 1 100); do
  curl -fsS "$url/healthz" >/dev/null 2>&1 && break
  kill -0 $server 2>/dev/null || { wait $server; exit 1; }
  sleep 0.1
done

if [ "$first_run" = 1 ]; then
  samples="$build/data/samples"
  "$build/bin/viewpoint-samples" "$samples" >/dev/null
  files=("$samples"/*.obj)
  for npm_mesh in "$build/data/bunny.obj" "$build/data/teapot.obj"; do
    [ -f "$npm_mesh" ] && files=("$npm_mesh" "${files[@]}")
  done
  echo "first run: ingesting ${#files[@]} sample models in the background (see $url/api/models)" >&2
  # --no-wait: the server analyzes them on its worker pool while it already serves.
  "$build/bin/viewpoint" upload "${files[@]}" --server "$url" --no-wait >&2 || true
fi
echo "viewpoint-server at $url (Ctrl-C stops it)" >&2
wait $server

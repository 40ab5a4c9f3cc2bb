#!/usr/bin/env bash
# The server's memory under three attacks on its limits, and its WAL after a large upload. Each
# attack runs against a fresh viewpoint-server on a temporary database and prints the server's
# resident memory before, its peak (VmHWM) and its resident memory after, and how the attack was
# answered:
#   chunk extension: one chunk whose extension runs for 300 MB (--max-body-bytes 1048576);
#   trailer:         a valid last chunk followed by a 300 MB trailer field (same limit);
#   unauthorized:    twenty concurrent 50 MB uploads with a wrong key (default body limit).
# Then a large OBJ (a subdivided box, about 45 MB) is uploaded and ingested, and the size of the
# database's -wal file is printed.
# Usage: tests/bench/bench_hostile_memory.sh [build]   (any build dir with bin/viewpoint-server)
set -euo pipefail
build=${1:-build}
command -v curl >/dev/null || { echo "curl not installed: skipped"; exit 0; }
work=$(mktemp -d)
server=""
stop_server() {
  if [ -n "$server" ]; then kill -TERM "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; fi
  server=""
}
trap 'stop_server; rm -rf "$work"' EXIT

# start_server NAME [flags...]: a server on a free port; sets `server` (PID) and `port`.
start_server() {
  local name=${1// /-}
  shift
  rm -rf "$work/$name"
  mkdir -p "$work/$name"
  "$build/bin/viewpoint-server" --listen 127.0.0.1:0 --db "$work/$name/db" --viewpoints 12 \
    --resolution 64x48 --thumbnail-size 32 --log-level warn "$@" > "$work/$name/out" 2> "$work/$name/log" &
  server=$!
  for _ in $(seq 1 100); do grep -q "listening on" "$work/$name/out" 2>/dev/null && break; sleep 0.1; done
  port=$(sed -n 's/^listening on .*:\([0-9]*\)$/\1/p' "$work/$name/out")
}
kib() { awk -v k="$1" '$1 == k":" {print $2}' "/proc/$server/status"; }

# stream HEAD BYTES: sends HEAD then BYTES of 'a' on one connection for at most 20 s; prints the
# answer's status line (or "no answer").
stream() {
  local head=$1 bytes=$2
  timeout 20 bash -c '
    exec 3<>/dev/tcp/127.0.0.1/'"$port"'
    { printf "%b" "$0"; head -c '"$bytes"' /dev/zero | tr "\0" a; } >&3 2>/dev/null &
    IFS= read -r -t 20 line <&3 && echo "${line%$'"'"'\r'"'"'}" || echo "no answer"
    kill $! 2>/dev/null' "$head" || echo "no answer in 20 s"
}

report() {
  printf '%-16s answer: %-34s RSS before %6d KiB, peak %7d KiB, after %7d KiB\n' \
    "$1" "$2" "$3" "$(kib VmHWM)" "$(kib VmRSS)"
}

# stream_attack NAME HEAD: a fresh server with a 1 MiB body limit, HEAD followed by 300 MB.
stream_attack() {
  start_server "$1" --max-body-bytes 1048576
  local before answer
  before=$(kib VmRSS)
  answer=$(stream "$2" 314572800)
  sleep 1
  report "$1" "$answer" "$before"
  stop_server
}
chunked='POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n'
stream_attack "chunk extension" "${chunked}1;"
stream_attack "trailer" "${chunked}1\r\na\r\n0\r\nX-Trailer: "

start_server unauthorized --api-key right-key
head -c 52428800 /dev/zero | tr '\0' v > "$work/upload.bin"
before=$(kib VmRSS)
for i in $(seq 1 20); do
  curl -s -o /dev/null -w '%{http_code}\n' -H 'Authorization: Bearer wrong-key' \
    --data-binary @"$work/upload.bin" "http://127.0.0.1:$port/api/models?name=u$i" > "$work/status.$i" &
done
wait $(jobs -p | grep -v "^$server$") 2>/dev/null || true
sleep 1
report "unauthorized" "$(sort "$work"/status.* | uniq -c | tr -s ' ' | tr '\n' ' ')" "$before"
rm -f "$work/upload.bin"
stop_server

# A large upload: a box with 300 subdivisions per side (540 000 triangles).
start_server wal
awk 'BEGIN { n = 300; v = 0
  for (f = 0; f < 6; f++) {
    for (i = 0; i <= n; i++) for (j = 0; j <= n; j++) {
      a = -1 + 2 * i / n; b = -1 + 2 * j / n; s = (f % 2) ? 1 : -1
      if (f < 2) printf "v %.7f %.7f %.7f\n", s, a, b
      else if (f < 4) printf "v %.7f %.7f %.7f\n", a, s, b
      else printf "v %.7f %.7f %.7f\n", a, b, s
    }
    for (i = 0; i < n; i++) for (j = 0; j < n; j++) {
      p = v + i * (n + 1) + j + 1; q = p + n + 1
      printf "f %d %d %d\nf %d %d %d\n", p, q, q + 1, p, q + 1, p + 1
    }
    v += (n + 1) * (n + 1)
  } }' > "$work/big.obj"
size=$(stat -c %s "$work/big.obj")
job=$(curl -s --data-binary @"$work/big.obj" "http://127.0.0.1:$port/api/models?name=big" |
  sed -n 's/.*"job":\([0-9]*\).*/\1/p')
state=""
for _ in $(seq 1 1200); do
  state=$(curl -s "http://127.0.0.1:$port/api/jobs/$job" | sed -n 's/.*"state":"\([a-z]*\)".*/\1/p')
  [ "$state" = done ] || [ "$state" = failed ] && break
  sleep 0.5
done
wal=$(stat -c %s "$work/wal/db-wal" 2>/dev/null || echo 0)
printf 'large upload     %d bytes of OBJ, job %s: WAL %d bytes, database %d bytes\n' "$size" "$state" \
  "$wal" "$(stat -c %s "$work/wal/db")"
stop_server

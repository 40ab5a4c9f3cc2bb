#!/usr/bin/env bash
# Runs every fuzz target of BUILD/tests/fuzz for SECONDS each, seeded from tests/data/bad and from
# small valid meshes; the growing corpus is kept in BUILD/fuzz-corpus/<target>, crash reproducers
# go to BUILD/fuzz-artifacts/. Exits non-zero if any target finds a crash, leak, timeout or OOM.
set -euo pipefail
build=${1:?usage: run.sh BUILD SECONDS}
seconds=${2:-10}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$build/tests/fuzz"
seeds="$build/fuzz-seeds"
artifacts="$build/fuzz-artifacts"
mkdir -p "$seeds" "$artifacts"
"$bin/write_fuzz_seeds" "$seeds"

failed=()
for target in "$bin"/fuzz_*; do
  [ -x "$target" ] || continue
  name=$(basename "$target")
  corpus="$build/fuzz-corpus/$name"
  mkdir -p "$corpus"
  extra=()
  [ -d "$root/tests/data/bad" ] && extra+=("$root/tests/data/bad")
  [ -d "$root/tests/fuzz/corpus/$name" ] && extra+=("$root/tests/fuzz/corpus/$name")
  # assimp's own glTF 2.0 leaks are suppressed for the targets that can reach its glTF 2.0 reader
  # only (.gltf and .glb share it).
  suppressions=/dev/null
  case "$name" in fuzz_load_gltf | fuzz_load_glb | fuzz_load_sniff) suppressions=$root/tests/fuzz/lsan.supp ;; esac
  echo "fuzz: $name for ${seconds}s" >&2
  # -malloc_limit_mb: one allocation over 512 MiB is a bug (a header believed before checking).
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
      LSAN_OPTIONS=suppressions=$suppressions:print_suppressions=0 \
      "$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=512 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$name-" \
      "$corpus" "$seeds" "${extra[@]}" >"$build/$name.log" 2>&1; then
    failed+=("$name")
    tail -n 40 "$build/$name.log" >&2
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/$name.log" |
    sed "s/^/  $name /" >&2 || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failures in ${failed[*]} (reproducers in $artifacts)" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds}s without a finding" >&2

#!/usr/bin/env bash
# A bounded fuzz run for CI: fuzzes from the tree corpus for SECONDS, new inputs go to a
# scratch directory ($TWIP_FUZZ_WORK, emptied first), a crash fails the test and prints the
# reproducer's path (written into the scratch directory, never into the tree).
#   smoke.sh FUZZER CORPUS_DIR SECONDS
set -euo pipefail
fuzzer="$1"; corpus="$2"; seconds="$3"
work="${TWIP_FUZZ_WORK:?}"
rm -rf "$work"; mkdir -p "$work/new" "$work/artifacts"
dict="$(dirname "$0")/$(basename "$corpus").dict"
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix="$work/artifacts/")
[ -f "$dict" ] && args+=(-dict="$dict")
"$fuzzer" "${args[@]}" "$work/new" "$corpus" 2> "$work/log" || {
  tail -n 40 "$work/log" >&2
  echo "smoke.sh: $(basename "$fuzzer") failed; reproducer(s): $(ls "$work"/artifacts/* 2>/dev/null | tr '\n' ' ')" >&2
  exit 1; }
grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$work/log" || true

#!/usr/bin/env bash
# A fuzzing campaign over every target of the fuzz tree (./toolchain/dev.sh fuzz [SECONDS]):
# each target fuzzes from its tree corpus for SECONDS (default 60); the inputs that add
# coverage are merged into tests/fuzz/corpus/<target>/ (-merge=1: only what is new, so
# commit them); a crash, hang or leak writes its reproducer into tests/fuzz/crashes/<target>/
# and prints the command that replays it. Prints one line per target (executions, coverage
# cov/ft, corpus size, crashes) and writes the table to build/fuzz/campaign/summary.md.
# Exit status: the number of targets that crashed (0 = none).
#   tests/fuzz/fuzz_all.sh [SECONDS] [TARGET...]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
seconds="${1:-60}"
shift || true
bin=build/fuzz/tests/fuzz
campaign=build/fuzz/campaign
mkdir -p "$campaign"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$bin"/fuzz_*; do
    t="$(basename "$f")"; t="${t#fuzz_}"
    [ "$t" = make_seeds ] || targets+=("$t")
  done
fi
table="$campaign/summary.md"
{
  echo "| target | seconds | executions | exec/s | cov | ft | corpus before -> after | crashes |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
} > "$table"
failed=0
for t in "${targets[@]}"; do
  exe="$bin/fuzz_$t"
  corpus="tests/fuzz/corpus/$t"
  crashes="tests/fuzz/crashes/$t"
  work="$campaign/$t"
  rm -rf "$work"; mkdir -p "$work/new" "$corpus" "$crashes"
  before=$(find "$corpus" -type f | wc -l)
  dict="tests/fuzz/$t.dict"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/")
  [ -f "$dict" ] && args+=(-dict="$dict")
  known=$(find "$crashes" -type f | sort)
  start=$(date +%s)
  "$exe" "${args[@]}" "$work/new" "$corpus" > "$work/log" 2>&1
  rc=$?
  took=$(( $(date +%s) - start ))
  "$exe" -merge=1 -timeout=10 "$corpus" "$work/new" > "$work/merge.log" 2>&1 || true
  after=$(find "$corpus" -type f | wc -l)
  done_line=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$work/log" | tail -n 1)
  execs=$(grep -E '^stat::number_of_executed_units' "$work/log" | awk '{print $2}')
  rate=$(grep -E '^stat::average_exec_per_sec' "$work/log" | awk '{print $2}')
  cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<< "$done_line")
  ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<< "$done_line")
  new_crashes=$(comm -13 <(echo "$known") <(find "$crashes" -type f | sort) | sed '/^$/d')
  n_crashes=$(echo -n "$new_crashes" | grep -c . || true)
  echo "| $t | $took | ${execs:-?} | ${rate:-?} | ${cov:-?} | ${ft:-?} | $before -> $after | $n_crashes |" >> "$table"
  printf 'fuzz %-18s %4ss  %10s execs  cov %-5s ft %-6s corpus %s -> %s  crashes %s\n' \
    "$t" "$took" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$before" "$after" "$n_crashes"
  if [ "$rc" -ne 0 ] || [ "$n_crashes" -gt 0 ]; then
    failed=$((failed + 1))
    grep -E 'violated|ERROR|SUMMARY' "$work/log" | head -n 5 | sed 's/^/    /'
    for c in $new_crashes; do echo "    reproducer: $c   replay: $exe $c"; done
  fi
done
echo "fuzz_all.sh: table in $table; $failed target(s) crashed"
exit "$failed"

#!/usr/bin/env bash
# Runs every input of the given corpus and crash directories once through a fuzz target
# (libFuzzer runs the files given as arguments and stops; it writes nothing). Fails on the
# first input that crashes or breaks its target's property. Missing directories are empty.
#   replay.sh FUZZER DIR...
set -euo pipefail
fuzzer="$1"; shift
inputs=()
for d in "$@"; do
  [ -d "$d" ] || continue
  while IFS= read -r -d '' f; do inputs+=("$f"); done < <(find "$d" -type f ! -name '.*' -print0 | sort -z)
done
if [ ${#inputs[@]} -eq 0 ]; then
  echo "replay.sh: no inputs in $*" >&2
  exit 1
fi
# Batches keep the command line short; -timeout catches an input that hangs.
for ((i = 0; i < ${#inputs[@]}; i += 500)); do
  "$fuzzer" -timeout=10 "${inputs[@]:i:500}" > /dev/null 2> "${TMPDIR:-/tmp}/replay.$$.log" || {
    cat "${TMPDIR:-/tmp}/replay.$$.log" >&2; rm -f "${TMPDIR:-/tmp}/replay.$$.log"; exit 1; }
done
rm -f "${TMPDIR:-/tmp}/replay.$$.log"
echo "replay.sh: ${#inputs[@]} inputs of $* pass"

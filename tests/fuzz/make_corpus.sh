#!/usr/bin/env bash
# Regenerates the seed corpora in tests/fuzz/corpus/ (committed): valid frames and argument
# vectors (fuzz_make_seeds), the frames of a 3 s lockstep HIL run of paper-piecewise
# (twip-plant + twip-fw over the UDP tunnel, candump -L of the plant side), every shipped
# scenario and the loader tests' scenario texts. Needs build/host (twip-fw, twip-plant)
# and build/fuzz (fuzz_make_seeds).
#   tests/fuzz/make_corpus.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
corpus=tests/fuzz/corpus
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
b=build/host/platform/linux
port=$((20000 + RANDOM % 20000))
"$b/twip-plant" --lockstep sim_host/scenarios/paper-piecewise.toml --duration 3 \
  --bus "udp:127.0.0.1:$port" --candump "$tmp/plant.log" --log "$tmp/run.csv" > "$tmp/plant.out" 2>&1 &
plant=$!
"$b/twip-fw" --lockstep --scenario sim_host/scenarios/paper-piecewise.toml \
  --bus "udp:127.0.0.1:0,peer=127.0.0.1:$port" > "$tmp/fw.out" 2>&1
wait "$plant"
build/fuzz/tests/fuzz/fuzz_make_seeds "$corpus" "$tmp/plant.log"
mkdir -p "$corpus/scenario_loader"
for f in sim_host/scenarios/*.toml; do cp "$f" "$corpus/scenario_loader/shipped-$(basename "$f" .toml)"; done
mkdir -p "$corpus/robot_file"
for f in robots/*.toml; do cp "$f" "$corpus/robot_file/shipped-$(basename "$f" .toml)"; done
echo "make_corpus.sh: $(find "$corpus" -type f | wc -l) inputs in $corpus"

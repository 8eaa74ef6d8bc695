#!/usr/bin/env bash
# Period jitter of twip-fw in real time, side by side with cyclictest (Debian rt-tests) in
# the same run, at the same interval and SCHED_FIFO priority: cyclictest is this machine's
# floor. twip-fw runs against twip-plant (real time, emulated drivers + IMU over UDP on
# 127.0.0.1), so every tick does the full work: drain the bus, ControlLoop::step, send.
#
#   platform/linux/bench_jitter.sh [--floor-only] [SECONDS=60] [RATE_HZ=1000] [PRIORITY=80]
#   TWIP_BUILD=build/host (where twip-fw and twip-plant are built)
#   TWIP_BENCH_CPU=N|none (the CPU of twip-fw and cyclictest; default the last one)
#
# Prints p50 / p99 / p99.9 / max wake-up latency for both, twip-fw's step compute time and
# overruns, each side's wake-ups at least one period late, and the ratio of the p99s.
# Targets: p99 within 1.2x of cyclictest's, zero overruns at 1 kHz in 60 s on an idle
# machine. --floor-only runs cyclictest alone (nothing else of ours running): the deadlines
# this machine misses by itself.
set -euo pipefail

floor_only=0
if [[ ${1:-} == --floor-only ]]; then floor_only=1; shift; fi
seconds=${1:-60}
rate=${2:-1000}
prio=${3:-80}
bad() { echo "bench_jitter: $1 (usage: bench_jitter.sh [--floor-only] [SECONDS] [RATE_HZ] [PRIORITY])" >&2; exit 2; }
[[ $seconds =~ ^[1-9][0-9]{0,4}$ ]] || bad "SECONDS must be a whole number 1..99999, got '$seconds'"
[[ $rate =~ ^[1-9][0-9]{0,4}$ ]] && (( rate <= 10000 && 1000000 % rate == 0 )) ||
  bad "RATE_HZ must divide 1000000 and be at most 10000, got '$rate'"
[[ $prio =~ ^[1-9][0-9]?$ ]] || bad "PRIORITY must be a SCHED_FIFO priority 1..99, got '$prio'"
(( $# <= 3 )) || bad "too many arguments"
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${TWIP_BUILD:-$root/build/host}
fw=$build/platform/linux/twip-fw
plant=$build/platform/linux/twip-plant
(( floor_only )) || for b in "$fw" "$plant"; do
  [[ -x $b ]] || { echo "bench_jitter: $b not built (cmake --build $build --target twip-fw twip-plant)" >&2; exit 2; }
done
if ! command -v cyclictest >/dev/null; then
  echo "bench_jitter: installing rt-tests (cyclictest)" >&2
  if [[ $(id -u) -eq 0 ]]; then apt-get install -y rt-tests >/dev/null; else sudo apt-get install -y rt-tests >/dev/null; fi
fi

# cyclictest -v: one "thread: loop: latency_us" line per wake-up. Unlike twip-fw, cyclictest
# never skips a deadline: after a wake-up at least one period late, its next deadline has
# already passed and it "wakes" at once with the backlog as its latency. Those catch-up
# samples (the previous sample >= one period) are dropped so that both sides count one
# sample per real sleep, with twip-fw's quantile rule (smallest t with >= q of the samples).
# The wake-ups at least one period late are the deadlines the machine itself missed, which
# bound how few overruns any loop can have here; twip-fw counts its own the same way.
cyclic_stats() {
  awk -v period="$interval_us" '
  $1 ~ /^[0-9]+:$/ && $2 ~ /^[0-9]+:$/ && $3 ~ /^[0-9]+$/ {
    lat = $3 + 0
    if (started && prev >= period) { dropped++ } else {
      n[lat]++; total++; if (lat > max) max = lat; if (lat >= period) late++
    }
    prev = lat; started = 1
  }
  END {
    q[1] = 0.5; q[2] = 0.99; q[3] = 0.999
    for (i = 1; i <= 3; i++) {
      need = q[i] * total; if (need > int(need)) need = int(need) + 1
      seen = 0; v[i] = max
      for (us = 0; us <= max; us++) { seen += n[us]; if (seen >= need && seen > 0) { v[i] = us; break } }
    }
    printf "%d %d %d %d %d %d\n", v[1], v[2], v[3], max, late, dropped
  }' "$1"
}

interval_us=$((1000000 / rate))
loops=$((seconds * rate))
work=$(mktemp -d /tmp/twip_bench_XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# twip-fw and cyclictest share one CPU, the plant (the outside world) gets the others: a VM's
# vCPUs stall independently, so the floor must be measured on twip-fw's own CPU.
ncpu=$(nproc)
cpu=${TWIP_BENCH_CPU:-$((ncpu - 1))}
[[ $cpu == none || ($cpu =~ ^[0-9]+$ && cpu -lt ncpu) ]] || bad "TWIP_BENCH_CPU must be none or 0..$((ncpu - 1)), got '$cpu'"
(( ncpu > 1 )) || cpu=none
plant_pin="" fw_pin="" cyclic_pin=""
if [[ $cpu != none ]]; then
  others=$(seq 0 $((ncpu - 1)) | grep -vx "$cpu" | paste -sd, -)
  plant_pin="taskset -c $others" fw_pin="taskset -c $cpu" cyclic_pin="-a $cpu"
fi

if (( floor_only )); then
  cyclictest -m -t1 $cyclic_pin -p "$prio" -i "$interval_us" -l "$loops" -v -q >"$work/cyclic.out" 2>"$work/cyclic.err" ||
    { echo "bench_jitter: cyclictest failed: $(head -1 "$work/cyclic.err")" >&2; exit 1; }
  read -r c50 c99 c999 cmax clate cdropped < <(cyclic_stats "$work/cyclic.out")
  printf '%s\n' "bench_jitter: --floor-only, cyclictest alone ${seconds} s at ${rate} Hz, SCHED_FIFO ${prio}, ${ncpu} CPUs (on: ${cpu}), load $(cut -d' ' -f1-3 /proc/loadavg)"
  printf '%-22s %8s %8s %8s %8s\n' "wake-up latency (us)" p50 p99 p99.9 max
  printf '%-22s %8s %8s %8s %8s\n' "cyclictest" "$c50" "$c99" "$c999" "$cmax"
  printf 'wake-ups at least one period (%s us) late: %s (catch-up samples dropped: %s)\n' "$interval_us" "$clate" "$cdropped"
  exit 0
fi

# The plant outlives the firmware's run by a few seconds; it only paces and answers.
$plant_pin "$plant" "$root/sim_host/scenarios/paper-piecewise.toml" --bus udp:127.0.0.1:0 \
  --duration $((seconds + 5)) --priority $((prio > 1 ? prio - 1 : 1)) >"$work/plant.out" 2>"$work/plant.err" &
pids+=($!)
for _ in $(seq 50); do grep -q ' port ' "$work/plant.out" 2>/dev/null && break; sleep 0.1; done
port=$(grep -o 'port [0-9]*' "$work/plant.out" | head -1 | cut -d' ' -f2)
[[ -n $port ]] || { echo "bench_jitter: twip-plant did not start: $(cat "$work/plant.err")" >&2; exit 1; }

cyclictest -m -t1 $cyclic_pin -p "$prio" -i "$interval_us" -l "$loops" -v -q >"$work/cyclic.out" 2>"$work/cyclic.err" &
cyclic=$!
pids+=($cyclic)
$fw_pin "$fw" --bus "udp:127.0.0.1:0,peer=127.0.0.1:$port" --rate "$rate" --priority "$prio" \
  --duration "$seconds" >"$work/fw.out" 2>"$work/fw.err" || true
# Same window for both: if twip-fw ended early (e.g. an overrun fault let the robot fall and
# the plant ended the run), cyclictest stops too (SIGINT).
kill -INT "$cyclic" 2>/dev/null || true
wait "$cyclic" || true

read -r c50 c99 c999 cmax clate cdropped < <(cyclic_stats "$work/cyclic.out")
timing=$(grep '^twip-fw: timing:' "$work/fw.out" || true)
[[ -n $timing ]] || { echo "bench_jitter: twip-fw printed no timing: $(cat "$work/fw.err")" >&2; exit 1; }
field() { sed -n "s/.*$1 \([0-9.]*\).*/\1/p" <<<"$2"; }
wake=${timing#*wake_latency_us }; wake=${wake%%;*}
compute=${timing#*compute_us }; compute=${compute%%;*}
overruns=$(sed -n 's/.*overruns \([0-9]*\).*/\1/p' <<<"$timing")
ticks=$(sed -n 's/.*ticks \([0-9]*\) period.*/\1/p' <<<"$timing")
causes=$(sed -n 's/.*overruns [0-9]* (\([^)]*\)).*/\1/p' <<<"$timing")
flate=$(sed -n 's/.*late wake-ups \([0-9]*\).*/\1/p' <<<"$timing")

f50=$(field p50 "$wake"); f99=$(field p99 "$wake"); f999=$(field p99.9 "$wake"); fmax=$(field max "$wake")
printf '%s\n' "bench_jitter: ${seconds} s at ${rate} Hz, SCHED_FIFO ${prio}, ${ncpu} CPUs (twip-fw + cyclictest on: ${cpu}), load $(cut -d' ' -f1-3 /proc/loadavg)"
grep -h 'warning' "$work/fw.err" "$work/plant.err" 2>/dev/null || true
printf '%-22s %8s %8s %8s %8s\n' "wake-up latency (us)" p50 p99 p99.9 max
printf '%-22s %8s %8s %8s %8s\n' "cyclictest" "$c50" "$c99" "$c999" "$cmax"
printf '%-22s %8s %8s %8s %8s\n' "twip-fw" "$f50" "$f99" "$f999" "$fmax"
printf '%-22s %8s %8s %8s %8s\n' "twip-fw step compute" "$(field p50 "$compute")" "$(field p99 "$compute")" \
  "$(field p99.9 "$compute")" "$(field max "$compute")"
printf 'twip-fw ticks %s, overruns %s (%s)\n' "$ticks" "$overruns" "$causes"
printf 'wake-ups at least one period (%s us) late: cyclictest %s, twip-fw %s (cyclictest catch-up samples dropped: %s)\n' \
  "$interval_us" "$clate" "$flate" "$cdropped"
if (( ticks < loops )); then echo "note: twip-fw ended after $ticks of $loops ticks (see its line below); both measured over that window"; fi
grep -h -v 'timing:' "$work/fw.out" || true
kill "${pids[0]}" 2>/dev/null || true
wait "${pids[0]}" 2>/dev/null || true
grep -h 'twip-plant: .*ticks' "$work/plant.out" || true
awk -v a="$f99" -v b="$c99" 'BEGIN {
  if (b > 0) printf "p99 ratio twip-fw / cyclictest = %.2f (target <= 1.2)\n", a / b
  else printf "p99 ratio: cyclictest p99 is 0 us (below its resolution); twip-fw p99 %s us\n", a }'

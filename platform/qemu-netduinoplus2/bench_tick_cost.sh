#!/usr/bin/env bash
# Cost of one control tick on the target, in instructions, under qemu-system-arm
# -icount shift=0 (one instruction = 1 ns of virtual time; SysTick at 168 MHz of it, so
# instructions = SysTick counts / 0.168: cycle_counter.hpp). Two measurements:
#   ControlLoop::step per controller  twip-fw-qemu (main.cpp): the 2000 balancing ticks after
#                                     the 2 s IMU calibration on a synthetic stream (robot at
#                                     rest leaning 0.05 rad), step() alone
#   FirmwareApp::step, closed loop    twip-pil-qemu (pil_main.cpp) under twip-pil: 3 s of
#                                     paper-piecewise with smc-epe, the whole tick (frames
#                                     in, ControlLoop::step, SLCAN frames out)
# and the share of a 1 kHz period at 168 MHz, counting one cycle per instruction (a lower
# bound: a Cortex-M4 needs more for loads, divides and flash wait states beyond the ART cache).
#   usage: bench_tick_cost.sh [qemu build dir (build/qemu)] [host build dir (build/host)]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
qemu_dir="${1:-$root/build/qemu}"
host_dir="${2:-$root/build/host}"
img="$qemu_dir/platform/qemu-netduinoplus2"
for f in "$img/twip-fw-qemu.elf" "$img/twip-pil-qemu.elf" "$host_dir/sim_host/pil/twip-pil"; do
  [ -e "$f" ] || { echo "bench_tick_cost.sh: missing $f (build the qemu and host presets first)" >&2; exit 2; }
done

period=168000  # cycles per 1 ms tick at 168 MHz
row() {  # name median max
  awk -v n="$1" -v med="$2" -v max="$3" -v p="$period" \
    'BEGIN { printf "  %-34s median %5d  max %5d instructions  (%.2f %% / %.2f %% of a 1 kHz period)\n", n, med, max, 100 * med / p, 100 * max / p }'
}

echo "tick cost under qemu-system-arm -icount shift=0 (netduinoplus2, Cortex-M4F)"
smoke=$(qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial null \
          -semihosting-config enable=on,target=native -icount shift=0 -kernel "$img/twip-fw-qemu.elf" 2>&1)
echo "ControlLoop::step, synthetic stream, the 2000 balancing ticks after the 2 s calibration, per controller kind:"
# one line per kind of the controller table (firmware/control/controller_kinds.hpp)
while IFS= read -r line; do
  row "${line%%:*}" "$(sed -E 's/.*median ([0-9]+).*/\1/' <<<"$line")" "$(sed -E 's/.* max ([0-9]+).*/\1/' <<<"$line")"
done < <(grep -E "^[a-z-]+: mode " <<<"$smoke")

pil=$("$host_dir/sim_host/pil/twip-pil" --image "$img/twip-pil-qemu.elf" \
        --scenario "$root/sim_host/scenarios/paper-piecewise.toml" --duration 3)
line=$(grep "^pil: tick instructions" <<<"$pil")
echo "FirmwareApp::step (whole tick, SLCAN I/O included), closed loop paper-piecewise 3 s:"
row "smc-epe" "$(sed -E 's/.*median ([0-9]+).*/\1/' <<<"$line")" "$(sed -E 's/.* max ([0-9]+).*/\1/' <<<"$line")"
grep "^twip-pil: paper" <<<"$pil" | sed 's/^/  /'

#!/usr/bin/env bash
# twip-param reaches the PIL image through twip-pil's relay (--params): while the image runs
# paper-piecewise, twip-param (over UDP on loopback) reads a parameter from the image's
# RAM-backed store; the value must be the compiled-in one and the PIL run must still pass.
#   param_relay.sh TWIP_PIL IMAGE QEMU SCENARIO TWIP_PARAM
set -euo pipefail
pil=$1 image=$2 qemu=$3 scenario=$4 param=$5
out=$(mktemp)
trap 'kill "$pid" 2>/dev/null || true; rm -f "$out"' EXIT
"$pil" --image "$image" --qemu "$qemu" --scenario "$scenario" --duration 3 --params udp:127.0.0.1:0 > "$out" 2>&1 &
pid=$!
port=""
for _ in $(seq 1 200); do
  port=$(grep -o "port [0-9]*" "$out" | head -1 | cut -d' ' -f2 || true)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "param_relay: twip-pil printed no relay port"; cat "$out"; exit 1; }
value=""
for _ in $(seq 1 100); do  # the relay answers while the run ticks
  if value=$("$param" --bus "udp:127.0.0.1:0,peer=127.0.0.1:$port" --timeout-ms 500 get supervisor.tilt_limit 2>/dev/null); then
    break
  fi
  value=""
  sleep 0.2
done
rc=0
wait "$pid" || rc=$?
cat "$out"
echo "param_relay: twip-param get supervisor.tilt_limit through the relay: '${value}'"
[ "$value" = "0.8" ] || { echo "param_relay: FAIL (expected 0.8)"; exit 1; }
[ "$rc" -eq 0 ] || { echo "param_relay: FAIL (twip-pil exited $rc)"; exit 1; }
grep -q "twip-pil: PASS" "$out" || { echo "param_relay: FAIL (the PIL run did not pass)"; exit 1; }
echo "param_relay: PASS"

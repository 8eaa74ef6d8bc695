#!/usr/bin/env python3
"""Yaw-rate step response from a twip-sim run log (issue 10's steering target).

Usage: python3 sim_host/report/yaw_step.py LOG.csv [LOG.csv ...]
For each log: the step is where dpsi_ref_radps first leaves 0; its size is the final
reference. Prints the time from the step until the true yaw rate (dpsi_radps, the plant's)
first reaches 90 % of the step, the overshoot beyond the step in %, and the steady-state
error (mean over the last second). Plain Python, no numpy.
"""
import sys


def analyse(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        t_i, w_i, r_i = (header.index(c) for c in ("t_s", "dpsi_radps", "dpsi_ref_radps"))
        rows = [line.split(",") for line in f]
    t = [float(r[t_i]) for r in rows]
    w = [float(r[w_i]) for r in rows]
    ref = [float(r[r_i]) for r in rows]
    start = next((i for i, v in enumerate(ref) if v != 0.0), None)
    if start is None:
        return f"{path}: no yaw-rate step in the log"
    size = ref[-1]
    rise = next((t[i] - t[start] for i in range(start, len(t)) if w[i] / size >= 0.9), None)
    peak = max(v / size for v in w[start:])
    last = [w[i] for i in range(len(t)) if t[i] >= t[-1] - 1.0]
    steady = sum(last) / len(last) - size
    rise_s = f"{rise:.3f} s" if rise is not None else "never"
    return (f"{path}: step {size:+.3f} rad/s at t = {t[start]:.3f} s; 90 % after {rise_s}; "
            f"overshoot {max(0.0, peak - 1.0) * 100:.1f} %; steady error {steady:+.4f} rad/s")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        print(analyse(p))

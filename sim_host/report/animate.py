#!/usr/bin/python3
"""Animates a twip run log (DESIGN.md section 5 CSV) as a GIF: the wheel and body to scale
on the ground the wheel travelled, with the true slope (solid) and the firmware's estimate
alpha_hat (dashed) drawn through the axle, the time, mode and position error.

usage: animate.py RUN.csv [--out FILE.gif] [--fps N] [--r M] [--l-c M] [--max-frames N]

The ground is the trace of the contact point, wheel centre - r * (ground normal), which is
exact for the planar plant and within the contact penetration for the MuJoCo plant. Frames
are taken every 1/fps s of simulated time (decimated rows, cheap to write)."""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

NEEDED = ("t_s", "x_m", "z_m", "alpha_rad", "theta_b_rad", "theta_w_rad", "pos_m", "pos_ref_m",
          "alpha_hat_rad", "mode")


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    missing = [k for k in NEEDED if k not in rows[0]]
    if missing:
        raise ValueError(f"{path}: not a run log (missing {', '.join(missing)})")
    cols = {k: [float(r[k]) for r in rows] for k in NEEDED if k != "mode"}
    cols["mode"] = [r["mode"] for r in rows]
    return cols


def frame_rows(t, fps):
    """Row indices at every 1/fps s of the log's time."""
    out, next_t = [], t[0]
    for i, ti in enumerate(t):
        if ti >= next_t - 1e-9:
            out.append(i)
            next_t += 1.0 / fps
    return out


def main(argv):
    ap = argparse.ArgumentParser(description="Animate a twip run log as a GIF.")
    ap.add_argument("log")
    ap.add_argument("--out", help="output GIF (default: the log's name with .gif)")
    ap.add_argument("--fps", type=float, default=10.0)
    ap.add_argument("--r", type=float, default=0.107, help="wheel radius, m")
    ap.add_argument("--l-c", type=float, default=0.2953, help="axle to body centre of mass, m")
    ap.add_argument("--max-frames", type=int, default=0, help="stop after N frames (0: all)")
    a = ap.parse_args(argv)
    if not (a.fps > 0 and a.r > 0 and a.l_c > 0):
        raise ValueError("--fps, --r and --l-c must be > 0")
    d = read_log(a.log)
    out = a.out or (a.log[:-4] if a.log.endswith(".csv") else a.log) + ".gif"
    r = a.r
    cx = [x + r * math.sin(al) for x, al in zip(d["x_m"], d["alpha_rad"])]
    cz = [z - r * math.cos(al) for z, al in zip(d["z_m"], d["alpha_rad"])]
    idx = frame_rows(d["t_s"], a.fps)
    if a.max_frames > 0:
        idx = idx[: a.max_frames]

    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=72)
    ax.set_aspect("equal")
    ax.plot(cx, cz, color="saddlebrown", lw=2)
    wheel = Circle((0, 0), r, fc="0.85", ec="k", lw=1.5)
    ax.add_patch(wheel)
    (spoke,) = ax.plot([], [], "k-", lw=1.5)
    (body,) = ax.plot([], [], "-", color="tab:blue", lw=6, solid_capstyle="round")
    (com,) = ax.plot([], [], "o", color="tab:red", ms=5)
    (true_slope,) = ax.plot([], [], "-", color="tab:green", lw=2, label="slope (true)")
    (est_slope,) = ax.plot([], [], "--", color="tab:orange", lw=2, label="slope (estimated)")
    ax.legend(loc="upper right", fontsize=7)
    text = ax.text(0.01, 0.97, "", transform=ax.transAxes, va="top", fontsize=8, family="monospace")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    half = 1.2

    def draw(k):
        i = idx[k]
        x, z, tb, tw = d["x_m"][i], d["z_m"][i], d["theta_b_rad"][i], d["theta_w_rad"][i]
        wheel.center = (x, z)
        spoke.set_data([x, x + r * math.sin(tw)], [z, z + r * math.cos(tw)])
        top = 2.0 * a.l_c
        body.set_data([x, x + top * math.sin(tb)], [z, z + top * math.cos(tb)])
        com.set_data([x + a.l_c * math.sin(tb)], [z + a.l_c * math.cos(tb)])
        # Slopes drawn through the axle (parallel to the ground line under the wheel), so
        # they stay visible above the ground.
        L = 0.3
        for line, al in ((true_slope, d["alpha_rad"][i]), (est_slope, d["alpha_hat_rad"][i])):
            line.set_data([x - L * math.cos(al), x + L * math.cos(al)], [z - L * math.sin(al), z + L * math.sin(al)])
        ax.set_xlim(x - half, x + half)
        ax.set_ylim(z - 0.6, z + 0.75)
        text.set_text(f"t {d['t_s'][i]:6.2f} s  {d['mode'][i]}\n"
                      f"pitch {math.degrees(tb):6.1f} deg  pos err {d['pos_m'][i] - d['pos_ref_m'][i]:+.3f} m")
        return wheel, spoke, body, com, true_slope, est_slope, text

    fig.tight_layout()
    anim = FuncAnimation(fig, draw, frames=len(idx), blit=False)
    anim.save(out, writer=PillowWriter(fps=a.fps))
    print(f"wrote {out} ({len(idx)} frames at {a.fps:g} fps)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except (ValueError, OSError) as e:
        print(f"animate.py: {e}", file=sys.stderr)
        sys.exit(2)

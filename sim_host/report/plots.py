#!/usr/bin/env python3
"""Plots of a twip-sim study: the paper's figures (Sec IV, Fig 6-11) for each scenario.

Usage: /usr/bin/python3 sim_host/report/plots.py OUT_DIR
Reads OUT_DIR/summary.json and OUT_DIR/<scenario>/<controller>.csv (run-log layout of
DESIGN.md section 5) and writes OUT_DIR/<scenario>/{position,velocity,torque,terrain,slope}.png:
position and velocity tracking (reference dashed, tracking error below), the applied planar
torque, the terrain with each controller's wheel-centre path, true vs estimated slope; and for
a scenario that steers (a nonzero dpsi_ref_radps) {plane,yaw}.png: the axle's track in the
horizontal plane and yaw-rate tracking (the plant's true rate against the firmware's reference).
Every controller of a scenario is on the same axes. Logs are read at 100 Hz (every 10th
1 ms row), which is finer than any line on a 800-pixel plot. Needs Debian's
python3-matplotlib (call /usr/bin/python3: a python3 on PATH may lack it).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"none": "tab:gray", "lqr": "tab:blue", "smc": "tab:orange", "smc-epe": "tab:green",
         "lqr-epe": "tab:red"}
COLUMNS = ("t_s", "x_m", "z_m", "alpha_rad", "tau_applied_nm", "pos_m", "pos_ref_m", "vel_mps",
           "vel_ref_mps", "alpha_hat_rad", "dpsi_radps", "dpsi_ref_radps", "plane_x_m", "plane_y_m")
DECIMATE = 10
DEG = 57.29577951308232


def load(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        idx = [header.index(c) for c in COLUMNS]
        cols = {c: [] for c in COLUMNS}
        for i, line in enumerate(f):
            if i % DECIMATE:
                continue
            cells = line.split(",")
            for c, j in zip(COLUMNS, idx):
                cols[c].append(float(cells[j]))
    return cols


def tracking(path, title, ylabel, logs, value, ref, unit):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.2), dpi=100, sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    top.set_title(title)
    first = next(iter(logs.values()))
    top.plot(first["t_s"], first[ref], "k--", lw=1, label="reference")
    for c, L in logs.items():
        top.plot(L["t_s"], L[value], label=c, color=STYLE.get(c), lw=1)
        bottom.plot(L["t_s"], [a - b for a, b in zip(L[value], L[ref])], color=STYLE.get(c), lw=0.8)
    top.set_ylabel(ylabel)
    bottom.set_ylabel(f"error [{unit}]")
    bottom.set_xlabel("t [s]")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def single(path, title, xlabel, ylabel, lines, equal=False):
    fig, ax = plt.subplots(figsize=(8, 3.6), dpi=100)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if equal:
        ax.set_aspect("equal", adjustable="datalim")
    for x, y, kw in lines:
        ax.plot(x, y, **kw)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_scenario(out_dir, scenario, controllers):
    logs = {}
    for c in controllers:
        path = os.path.join(out_dir, scenario, c + ".csv")
        if os.path.exists(path):
            logs[c] = load(path)
    if not logs:
        return
    d = os.path.join(out_dir, scenario)
    tracking(os.path.join(d, "position.png"), f"{scenario}: position tracking", "path position p [m]",
             logs, "pos_m", "pos_ref_m", "m")
    tracking(os.path.join(d, "velocity.png"), f"{scenario}: velocity tracking", "path speed [m/s]",
             logs, "vel_mps", "vel_ref_mps", "m/s")
    single(os.path.join(d, "torque.png"), f"{scenario}: control input", "t [s]",
           "applied planar torque [N m]",
           [(L["t_s"], L["tau_applied_nm"], dict(label=c, color=STYLE.get(c), lw=0.7)) for c, L in logs.items()])
    single(os.path.join(d, "terrain.png"), f"{scenario}: terrain (wheel-centre path)", "x [m]", "z [m]",
           [(L["x_m"], L["z_m"], dict(label=c, color=STYLE.get(c), lw=1)) for c, L in logs.items()], equal=True)
    first = next(iter(logs.values()))
    lines = [(first["t_s"], [a * DEG for a in first["alpha_rad"]], dict(label="true (first run)", color="k", lw=1.5))]
    lines += [(L["t_s"], [a * DEG for a in L["alpha_hat_rad"]], dict(label=f"estimate ({c})", color=STYLE.get(c), lw=0.8))
              for c, L in logs.items()]
    single(os.path.join(d, "slope.png"), f"{scenario}: true vs estimated slope", "t [s]", "slope [deg]", lines)
    if any(v != 0.0 for L in logs.values() for v in L["dpsi_ref_radps"]):
        single(os.path.join(d, "plane.png"), f"{scenario}: track in the horizontal plane", "x [m]", "y [m]",
               [(L["plane_x_m"], L["plane_y_m"], dict(label=c, color=STYLE.get(c), lw=1)) for c, L in logs.items()],
               equal=True)
        tracking(os.path.join(d, "yaw.png"), f"{scenario}: yaw-rate tracking", "yaw rate [rad/s]",
                 logs, "dpsi_radps", "dpsi_ref_radps", "rad/s")


def main():
    if len(sys.argv) != 2:
        print("usage: plots.py OUT_DIR", file=sys.stderr)
        return 2
    out_dir = sys.argv[1]
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            runs = json.load(f)["runs"]
    except (OSError, ValueError, KeyError) as e:
        print(f"plots.py: cannot read {out_dir}/summary.json: {e}", file=sys.stderr)
        return 2
    by_scenario = {}
    for r in runs:
        by_scenario.setdefault(r["scenario"], []).append(r["controller"])
    for scenario, controllers in by_scenario.items():
        plot_scenario(out_dir, scenario, controllers)
    return 0


if __name__ == "__main__":
    sys.exit(main())

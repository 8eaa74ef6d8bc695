#!/usr/bin/env python3
"""Plots of a twip-sim robustness sweep.

Usage: /usr/bin/python3 sim_host/report/sweep_plots.py OUT_DIR
Reads OUT_DIR/runs.csv (one row per run: case, ground, controller, the perturbation values,
failed/fell/ran_away/left_ground/stopped, the metrics) and writes
  failure_rate.png  the failure rate (fell, ran away, left the ground or stopped) of each controller
                    against each perturbation that was drawn, in 8 equal bins of its range
  rms_pos_cdf.png   the cumulative distribution of the RMS position error per controller;
                    failed runs count as infinitely bad, so a curve tops out at 1 - failure rate
  worst_cases.png   per controller, the RMS position error of its worst runs (failures first,
                    labelled with how they failed)
Needs Debian's python3-matplotlib (call /usr/bin/python3: a python3 on PATH may lack it).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"lqr": "tab:blue", "smc": "tab:orange", "smc-epe": "tab:green", "lqr-epe": "tab:red"}
BINS = 8
WORST = 5


def load(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        fields = reader.fieldnames
        rows = list(reader)
    perturbations = fields[fields.index("controller") + 1:fields.index("failed")]
    return rows, perturbations


def controllers_of(rows):
    seen = []
    for r in rows:
        if r["controller"] not in seen:
            seen.append(r["controller"])
    return seen


def failure_rate(rows, perturbations, ctls, out):
    varied = [p for p in perturbations if len({r[p] for r in rows}) > 1]
    if not varied:
        return
    cols = 4
    lines = math.ceil(len(varied) / cols)
    fig, axes = plt.subplots(lines, cols, figsize=(4 * cols, 3 * lines), squeeze=False)
    for ax, p in zip(axes.flat, varied):
        values = [float(r[p]) for r in rows]
        lo, hi = min(values), max(values)
        width = (hi - lo) / BINS
        centres = [lo + (i + 0.5) * width for i in range(BINS)]
        for c in ctls:
            runs = [0] * BINS
            failed = [0] * BINS
            for r in rows:
                if r["controller"] != c:
                    continue
                i = min(BINS - 1, int((float(r[p]) - lo) / width)) if width > 0 else 0
                runs[i] += 1
                failed[i] += r["failed"] == "1"
            rate = [f / n if n else float("nan") for f, n in zip(failed, runs)]
            ax.plot(centres, rate, marker="o", ms=3, color=STYLE.get(c), label=c)
        ax.set_xlabel(p)
        ax.set_ylabel("failure rate")
        ax.set_ylim(-0.03, 1.03)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(varied):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle("Failure rate (fell, ran away, left the ground or stopped) against each perturbation")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "failure_rate.png"), dpi=90)
    plt.close(fig)


def cdf(rows, ctls, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for c in ctls:
        mine = [r for r in rows if r["controller"] == c]
        ok = sorted(float(r["rms_pos_err_m"]) for r in mine if r["failed"] == "0")
        n = len(mine)
        if not ok:
            continue
        ys = [(i + 1) / n for i in range(len(ok))]
        ax.step(ok, ys, where="post", color=STYLE.get(c),
                label=f"{c} ({n - len(ok)} of {n} failed)")
    ax.set_xscale("log")
    ax.set_xlabel("RMS position error (m), after the 2 s start window")
    ax.set_ylabel("fraction of runs at or below")
    ax.axhline(0.95, color="gray", lw=0.8, ls="--")
    ax.set_ylim(0, 1.01)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("CDF of the RMS position error per controller (failed runs never reach it)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rms_pos_cdf.png"), dpi=90)
    plt.close(fig)


def outcome(r):
    if r["fell"] == "1":
        return "fell"
    if r["left_ground"] == "1":
        return "left ground"
    if r["ran_away"] == "1":
        return "ran away"
    if r["stopped"] == "1":
        return "stopped"
    return "upright"


def worst(rows, ctls, out):
    fig, axes = plt.subplots(1, len(ctls), figsize=(4.2 * len(ctls), 3.2), squeeze=False)
    for ax, c in zip(axes.flat, ctls):
        mine = [r for r in rows if r["controller"] == c]
        mine.sort(key=lambda r: (r["failed"] != "1", float(r["duration_s"]) if r["failed"] == "1"
                                 else -float(r["rms_pos_err_m"])))
        top = mine[:WORST]
        labels = [f"case {r['case']}" for r in top]
        values = [max(float(r["rms_pos_err_m"]), 1e-3) for r in top]  # a run that fell in the start window has 0
        colours = ["tab:red" if r["failed"] == "1" else STYLE.get(c) for r in top]
        ax.barh(labels[::-1], values[::-1], color=colours[::-1])
        for i, r in enumerate(top[::-1]):
            ax.text(values[::-1][i], i, f" {outcome(r)}, {float(r['duration_s']):.1f} s", va="center", fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel("RMS position error (m)")
        ax.set_title(c)
    fig.suptitle("Worst runs per controller (red: failed; re-run commands in report.md)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "worst_cases.png"), dpi=90)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: sweep_plots.py OUT_DIR")
    out = sys.argv[1]
    rows, perturbations = load(os.path.join(out, "runs.csv"))
    if not rows:
        sys.exit(f"{out}/runs.csv has no runs")
    ctls = controllers_of(rows)
    failure_rate(rows, perturbations, ctls, out)
    cdf(rows, ctls, out)
    worst(rows, ctls, out)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Runs the shipped studies with TOML overrides at several seeds and prints the RMS position
error range per controller (issue 12's bias and mismatch tables in README.md).

usage: override_study.py TWIP_SIM LABEL OVERRIDES [SCENARIO...]
  TWIP_SIM   build/host/sim_host/cli/twip-sim
  LABEL      a name for the case (its scenario files and outputs go to $OUT/LABEL-*)
  OVERRIDES  TOML tables to merge into each scenario, "\\n" for newlines, e.g.
             "[sensors]\\naccel_bias = [0.3, 0, 0]"; "" for the nominal case
  SCENARIO   names in sim_host/scenarios (default paper-sine paper-piecewise slope-updown)
environment: SEEDS (default "1 2 3 4 5 6 7 8"), OUT (default out/override-study)

Keys of a table the scenario already has are appended to it (TOML then rejects a key given
twice, so an override never silently loses); other tables are added at the end.
Prints one line per scenario: controller: min-max RMS position error over the seeds, "F<n>"
when n seeds fell, "A<n>" when n ran away or left the ground, "S<n>" when the firmware stopped
n of them upright (its runaway monitor's controlled stop).
"""
import json
import os
import re
import subprocess
import sys

CONTROLLERS = ["lqr", "smc", "smc-epe", "lqr-epe"]


def merged(text, overrides):
    for block in re.split(r"\n(?=\[)", overrides.strip()):
        if not block.strip():
            continue
        header = block.split("\n")[0].strip()
        body = "\n".join(block.split("\n")[1:])
        pattern = "^" + re.escape(header) + r"\s*(#.*)?$"
        if re.search(pattern, text, re.M):
            text = re.sub(pattern, lambda m: m.group(0) + "\n" + body, text, count=1, flags=re.M)
        else:
            text += "\n" + block + "\n"
    return text


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    twip_sim, label, overrides = sys.argv[1], sys.argv[2], sys.argv[3].replace("\\n", "\n")
    scenarios = sys.argv[4:] or ["paper-sine", "paper-piecewise", "slope-updown"]
    seeds = os.environ.get("SEEDS", "1 2 3 4 5 6 7 8").split()
    out = os.environ.get("OUT", "out/override-study")
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenarios")
    os.makedirs(out, exist_ok=True)
    print(f"## {label}: {overrides!r}")
    for sc in scenarios:
        path = os.path.join(out, f"{label}-{sc}.toml")
        with open(os.path.join(root, sc + ".toml")) as f:
            text = merged(f.read(), overrides)
        with open(path, "w") as f:
            f.write(text)
        runs = {}
        for seed in seeds:
            d = os.path.join(out, f"{label}-{sc}-{seed}")
            r = subprocess.run([twip_sim, "run", path, "--controller", "all", "--seed", seed, "--no-plots", "--out", d],
                               capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"{sc} seed {seed}: {r.stderr.strip()}")
            with open(os.path.join(d, "summary.json")) as f:
                for run in json.load(f)["runs"]:
                    runs.setdefault(run["controller"], []).append(run)
        cells = []
        for c in CONTROLLERS:
            rs = runs.get(c, [])
            pos = [x["rms_pos_err_m"] for x in rs if x["rms_pos_err_m"] is not None]
            cell = f"{min(pos):.3f}-{max(pos):.3f}" if pos else "-"
            fell = sum(1 for x in rs if x["fell"])
            away = sum(1 for x in rs if not x["fell"] and (x["ran_away"] or x["left_ground"]))
            stopped = sum(1 for x in rs if not x["fell"] and not x["ran_away"] and not x["left_ground"] and x["stopped"])
            cell += (f" F{fell}" if fell else "") + (f" A{away}" if away else "") + (f" S{stopped}" if stopped else "")
            cells.append(f"{c}: {cell}")
        print(f"{sc:16s} " + " | ".join(cells))


if __name__ == "__main__":
    main()

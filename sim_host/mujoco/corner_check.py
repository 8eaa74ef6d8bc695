#!/usr/bin/python3
"""Corners of a piecewise ground in two run logs (e.g. the planar and the MuJoCo plant):
for each interior corner, the path speed r*dtheta_w before and after the wheel passes it and
the mechanical energy lost there, from the logs alone, so both plants are measured alike.

usage: corner_check.py SCENARIO.toml PLANAR.csv MUJOCO.csv [--half-window M]

Window: from the tick the axle is `half-window` (default 0.08 m, more than r tan(dalpha/2)
for the 32 deg corner) before the corner's x to the tick it is as far past it. Energy
E = T + V of the planar robot (eq (1)-(2) terms with the logged alpha):
T = 1/2 m22 dth_w^2 + m12 cos(th_b + alpha) dth_w dth_b + 1/2 m11 dth_b^2,
V = (m_w + m_b) g z_axle + m_b g l_c cos th_b; the motor work sum tau_applied dphi dt and
the damping c_w dphi^2 dt over the window are taken out, so loss = work - dE."""
import csv
import math
import sys
import tomllib

m_w, m_b, I_b, I_w, r, l_c, g, c_w = 6.62, 26.293, 3.004, 0.0189, 0.107, 0.2953, 9.8, 0.1
m11, m12, m22 = I_b + m_b * l_c**2, m_b * r * l_c, I_w + (m_b + m_w) * r**2


def load(path):
    with open(path, newline="") as f:
        return [{k: (float(v) if k != "mode" else v) for k, v in row.items()} for row in csv.DictReader(f)]


def energy(row):
    tw, tb, a = row["dtheta_w_radps"], row["dtheta_b_radps"], row["alpha_rad"]
    T = 0.5 * m22 * tw * tw + m12 * math.cos(row["theta_b_rad"] + a) * tw * tb + 0.5 * m11 * tb * tb
    return T + (m_w + m_b) * g * row["z_m"] + m_b * g * l_c * math.cos(row["theta_b_rad"])


def corner(rows, xc, half):
    i0 = next((i for i, rw in enumerate(rows) if rw["x_m"] >= xc - half), None)
    i1 = next((i for i, rw in enumerate(rows) if rw["x_m"] >= xc + half), None)
    if i0 is None or i1 is None:
        return None
    dt = rows[1]["t_s"] - rows[0]["t_s"]
    work = 0.0
    for rw in rows[i0:i1]:
        dphi = rw["dtheta_w_radps"] - rw["dtheta_b_radps"]
        work += (rw["tau_applied_nm"] * dphi - c_w * dphi * dphi) * dt
    a, b = rows[i0], rows[i1]
    return (r * a["dtheta_w_radps"], r * b["dtheta_w_radps"], work - (energy(b) - energy(a)), b["t_s"] - a["t_s"])


def main(argv):
    half = 0.08
    if "--half-window" in argv:
        k = argv.index("--half-window")
        half = float(argv[k + 1])
        del argv[k:k + 2]
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0], "rb") as f:
        pts = tomllib.load(f)["terrain"]["points"]
    logs = [load(argv[1]), load(argv[2])]
    print("| corner x (m) | kind | v before -> after, planar (m/s) | energy lost, planar (J) |"
          " v before -> after, MuJoCo (m/s) | energy lost, MuJoCo (J) |")
    print("|---|---|---|---|---|---|")
    for k in range(1, len(pts) - 1):
        s0 = (pts[k][1] - pts[k - 1][1]) / (pts[k][0] - pts[k - 1][0])
        s1 = (pts[k + 1][1] - pts[k][1]) / (pts[k + 1][0] - pts[k][0])
        kind = "concave" if s1 > s0 else "convex"
        cells = []
        for rows in logs:
            c = corner(rows, pts[k][0], half)
            cells.append("not reached | -" if c is None else f"{c[0]:.3f} -> {c[1]:.3f} | {c[2]:.3f}")
        print(f"| {pts[k][0]:g} | {kind} | {cells[0]} | {cells[1]} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

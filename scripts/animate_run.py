#!/usr/bin/python3
"""Animates a run folder (trajectory.csv, commands.csv, path.csv) as run.gif: the map around
the robot, the planned path, the driven trajectory, the body footprint, the four wheels at
their actual steering angles and the commanded ICR (kinematics.md: C = (R cos beta, R sin beta)
in the body frame).

/usr/bin/python3 scripts/animate_run.py RUN_DIR --map M.yaml --length 0.65 --width 0.70 \
    --L 0.522 --W 0.593 [--every 0.25] [--window 5] [--out RUN_DIR/run.gif]
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
import numpy as np  # noqa: E402

from plot_path import load_map, rectangle  # noqa: E402


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def body_to_world(x, y, yaw, px, py):
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * px - s * py, y + s * px + c * py


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run_dir")
    ap.add_argument("--map", required=True)
    ap.add_argument("--length", type=float, required=True, help="footprint length, m")
    ap.add_argument("--width", type=float, required=True, help="footprint width, m")
    ap.add_argument("--L", type=float, required=True, help="axle distance, m")
    ap.add_argument("--W", type=float, required=True, help="track width, m")
    ap.add_argument("--every", type=float, default=0.25, help="simulated seconds per frame")
    ap.add_argument("--window", type=float, default=5.0, help="view size around the robot, m")
    ap.add_argument("--max-frames", type=int, default=160)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    out = a.out or os.path.join(a.run_dir, "run.gif")

    traj = read_csv(os.path.join(a.run_dir, "trajectory.csv"))
    cmds = read_csv(os.path.join(a.run_dir, "commands.csv"))
    path = read_csv(os.path.join(a.run_dir, "path.csv"))
    if not traj:
        raise SystemExit("animate_run.py: empty trajectory.csv")
    t = np.array([float(r["t"]) for r in traj])
    xs = np.array([float(r["x"]) for r in traj])
    ys = np.array([float(r["y"]) for r in traj])
    yaws = np.array([float(r["yaw"]) for r in traj])
    deltas = np.array([[float(r["delta%d" % (i + 1)]) for i in range(4)] for r in traj])
    px = [float(r["x"]) for r in path]
    py = [float(r["y"]) for r in path]

    dt = t[1] - t[0] if len(t) > 1 else 1.0
    step = max(1, int(round(a.every / dt)))
    frames = list(range(0, len(t), step))
    if len(frames) > a.max_frames:
        frames = list(np.linspace(0, len(t) - 1, a.max_frames).astype(int))
    if frames[-1] != len(t) - 1:
        frames.append(len(t) - 1)

    img, extent = load_map(a.map)
    fig, ax = plt.subplots(figsize=(5.5, 5.5), dpi=72)
    ax.imshow(img, cmap="gray", extent=extent, origin="upper", vmin=0, vmax=img.max() or 1)
    ax.plot(px, py, "--", color="tab:blue", lw=1.0, label="planned path")
    (driven,) = ax.plot([], [], "-", color="tab:orange", lw=1.5, label="driven")
    (body,) = ax.plot([], [], "-", color="k", lw=1.5)
    wheels = [ax.plot([], [], "-", color="tab:red", lw=3)[0] for _ in range(4)]
    (icr,) = ax.plot([], [], "x", color="tab:green", ms=9, mew=2, label="ICR (commanded)")
    icr_lines = [ax.plot([], [], ":", color="tab:green", lw=0.8)[0] for _ in range(4)]
    title = ax.set_title("")
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=7)
    contacts = [(a.L / 2, a.W / 2), (a.L / 2, -a.W / 2), (-a.L / 2, a.W / 2), (-a.L / 2, -a.W / 2)]
    wheel_half = 0.08

    def draw(k):
        x, y, yaw = xs[k], ys[k], yaws[k]
        driven.set_data(xs[: k + 1], ys[: k + 1])
        bx, by = rectangle(x, y, yaw, a.length / 2, a.width / 2)
        body.set_data(bx, by)
        cw = []
        for i, (cx, cy) in enumerate(contacts):
            wx, wy = body_to_world(x, y, yaw, cx, cy)
            cw.append((wx, wy))
            h = yaw + deltas[k][i]
            wheels[i].set_data([wx - wheel_half * math.cos(h), wx + wheel_half * math.cos(h)],
                               [wy - wheel_half * math.sin(h), wy + wheel_half * math.sin(h)])
        R = cmds[k]["R"] if k < len(cmds) else "inf"
        shown = False
        if R != "inf":
            r, beta = float(R), float(cmds[k]["beta"])
            if r < a.window:
                ix, iy = body_to_world(x, y, yaw, r * math.cos(beta), r * math.sin(beta))
                icr.set_data([ix], [iy])
                for i in range(4):
                    icr_lines[i].set_data([cw[i][0], ix], [cw[i][1], iy])
                shown = True
        if not shown:
            icr.set_data([], [])
            for line in icr_lines:
                line.set_data([], [])
        half = a.window / 2
        ax.set_xlim(x - half, x + half)
        ax.set_ylim(y - half, y + half)
        title.set_text("t = %.2f s" % t[k])
        return [driven, body, icr, title, *wheels, *icr_lines]

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    anim.save(out, writer=PillowWriter(fps=max(1, int(round(2.0 / a.every)))))  # twice real time
    plt.close(fig)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Plan, track and plot with the fourws Python bindings (docs/python.md).

  PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_and_track.py [--out run.png]

Plans the warehouse scenario (maps/scenarios.yaml: warehouse_aisles) for the paper robot,
drives the path in closed loop with the Ipopt tracker on the kinematic plant, and draws the
map, the planned path, the driven trajectory, the cross-track error and the wheel commands.
"""

import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from PIL import Image  # noqa: E402

import fourws  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def draw_map(ax, map_yaml):
    meta = yaml.safe_load(map_yaml.read_text())
    img = np.asarray(Image.open(map_yaml.parent / meta["image"]))
    res, (x0, y0, _) = meta["resolution"], meta["origin"]
    h, w = img.shape
    ax.imshow(img, cmap="gray", origin="upper", extent=(x0, x0 + w * res, y0, y0 + h * res))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robot", default=ROOT / "robots" / "paper.yaml", type=pathlib.Path)
    ap.add_argument("--map", default=ROOT / "maps" / "warehouse.yaml", type=pathlib.Path)
    ap.add_argument("--tracker", default="ipopt")
    ap.add_argument("--out", default="plan_and_track.png", type=pathlib.Path)
    a = ap.parse_args()

    robot = fourws.RobotConfig.from_yaml(a.robot)
    result = fourws.plan(a.map, start=(4.0, 3.35, 0.0), goal=(20.0, 10.95, np.pi), time=2.0,
                         robot=robot)
    print(f"plan: {result.status}, {result.length:.2f} m, {len(result.path)} poses")
    if not result.ok:
        print(result.message)
        return 1

    reference = fourws.Reference.from_path(result.path, robot=robot)
    run = fourws.track(reference, tracker=a.tracker)
    m = run.summary["metrics"]
    print(f"tracked: finished {run.finished} in {m['completion_time']:.2f} s "
          f"(bound {m['time_bound']:.2f} s), cross-track RMS {m['rms_cross_track'] * 1e3:.1f} mm, "
          f"max {m['max_cross_track'] * 1e3:.1f} mm, {m['limit_violations']} limit violations")

    col = {name: k for k, name in enumerate(fourws.TRAJECTORY_COLUMNS)}
    cmd = {name: k for k, name in enumerate(fourws.COMMANDS_COLUMNS)}
    traj, cmds = run.trajectory, run.commands
    fig, axes = plt.subplots(3, 1, figsize=(9, 11), gridspec_kw={"height_ratios": [3, 1, 1]})
    draw_map(axes[0], a.map)
    axes[0].plot(result.path[:, 0], result.path[:, 1], "b-", lw=1.5, label="planned path")
    axes[0].plot(traj[:, col["x"]], traj[:, col["y"]], "r--", lw=1.0, label="driven (kinematic plant)")
    axes[0].set(xlabel="x (m)", ylabel="y (m)", title=f"{robot.name} on {a.map.stem}")
    axes[0].legend(loc="upper right")
    axes[1].plot(traj[:, col["t"]], traj[:, col["cross_track"]] * 1e3)
    axes[1].set(xlabel="t (s)", ylabel="cross-track (mm)")
    for w in "1234":
        axes[2].plot(cmds[:, cmd["t"]], cmds[:, cmd["V" + w]], label=f"V{w}")
    axes[2].set(xlabel="t (s)", ylabel="wheel speed command (m/s)")
    axes[2].legend(ncol=4)
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"figure: {a.out}")
    return 0 if run.finished else 1


if __name__ == "__main__":
    raise SystemExit(main())

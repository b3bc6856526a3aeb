#!/usr/bin/env python3
"""Plans every scenario of maps/scenarios.yaml with `fourws plan`'s defaults (seeds 1 and 2,
maze_corners also 3-6) and tracks each plan with `fourws track` once per robot file given
(MuJoCo, default sensors), so that robot settings are compared on the same plans.

    python3 scripts/scenario_runs.py OUT_DIR ROBOT.yaml [ROBOT2.yaml ...]

One line per plan: scenario_seed, then per robot arrival time, RMS / max cross-track (mm),
fallbacks, audit violations, re-steering stops and whether the run finished. The plans and run
folders stay in OUT_DIR. The plan takes its whole budget, so plans differ between machines.
FOURWS_BIN=PATH runs that fourws binary instead of this checkout's build/src/cli/fourws (two
builds compared in one session).
"""
import json
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOURWS = os.environ.get("FOURWS_BIN") or os.path.join(ROOT, "build", "src", "cli", "fourws")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "maps")


def map_path(scenarios, name):
    p = scenarios["maps"][name]
    if p.startswith("shared:"):
        return os.path.join(SHARED, p[len("shared:"):])
    return os.path.join(ROOT, "maps", p)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, robots = sys.argv[1], sys.argv[2:]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(ROOT, "maps", "scenarios.yaml")) as f:
        sc = yaml.safe_load(f)
    runs = [(s, seed) for seed in (1, 2) for s in sc["scenarios"]]
    runs += [(s, seed) for seed in (3, 4, 5, 6) for s in sc["scenarios"] if s["name"] == "maze_corners"]
    for s, seed in runs:
        mp = map_path(sc, s["map"])
        if not os.path.exists(mp):
            print(f"{s['name']}_{seed}: map {mp} missing, skipped", flush=True)
            continue
        name = f"{s['name']}_{seed}"
        path = os.path.join(out, name + ".csv")
        pose = lambda v: ",".join(str(x) for x in v)
        plan = subprocess.run([FOURWS, "plan", "--map", mp, "--start", pose(s["start"]), "--goal", pose(s["goal"]),
                               "--seed", str(seed), "--out", path, "--json", "--quiet"],
                              capture_output=True, text=True)
        if plan.returncode != 0:
            print(f"{name}: plan failed: {plan.stderr.strip()}", flush=True)
            continue
        cells = [name, "length %.2f m" % json.loads(plan.stdout)["length"]]
        for k, robot in enumerate(robots):
            run = subprocess.run([FOURWS, "track", "--path", path, "--robot", robot, "--out",
                                  os.path.join(out, f"{name}_r{k}"), "--json", "--no-plot", "--seed", str(seed)],
                                 capture_output=True, text=True)
            m = json.loads(run.stdout)["metrics"]
            cells.append("%.1f s %.2f / %.2f mm fb %d viol %d resteers %d%s" % (
                m["completion_time"], m["rms_cross_track"] * 1e3, m["max_cross_track"] * 1e3, m["fallbacks"],
                m["limit_violations"], m["resteers"], "" if m["finished"] else " NOT finished"))
        print(" | ".join(cells), flush=True)


if __name__ == "__main__":
    main()

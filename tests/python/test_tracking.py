"""References, trackers and the closed loop from Python: a tracker stepped in the caller's own
loop, track() equal to `fourws track`, replay() of a recorded file, bad input as ValueError."""

import json

import numpy as np
import pytest

import fourws
from conftest import run_cli


def l_path():
    """2 m straight, then 1 m sideways while turning a quarter: a crab-and-turn path."""
    s = np.linspace(0.0, 1.0, 21)
    leg1 = np.column_stack([1.0 + 2.0 * s, np.full_like(s, 1.0), np.zeros_like(s)])
    leg2 = np.column_stack([np.full_like(s, 3.0), 1.0 + s, 0.5 * np.pi * s])[1:]
    return np.vstack([leg1, leg2])


def test_reference_from_a_path():
    ref = fourws.Reference.from_path(l_path())
    assert ref.duration > 0 and ref.length == pytest.approx(3.0, rel=1e-3)
    assert ref.nodes.shape == (41, 3)
    s = ref.sample(0.0)
    np.testing.assert_allclose(s["pose"], (1.0, 1.0, 0.0), atol=1e-12)
    poses = ref.poses(np.array([0.0, ref.duration]))
    np.testing.assert_allclose(poses[-1], l_path()[-1], atol=1e-9)


def test_reference_bad_input():
    with pytest.raises(ValueError, match=r"path: expected an array of shape \(N, 3\)"):
        fourws.Reference.from_path(np.zeros((5, 2)))
    p = l_path()
    p[3, 2] = np.nan
    with pytest.raises(ValueError, match=r"poses\[3\]\.yaw"):
        fourws.Reference.from_path(p)
    with pytest.raises(ValueError, match=r"times: expected shape \(41,\)"):
        fourws.Reference.from_timed_path(l_path(), np.arange(3.0))
    with pytest.raises(ValueError, match=r'tracker = "fast"'):
        fourws.Tracker(fourws.Reference.from_path(l_path()), kind="fast")


@pytest.mark.parametrize("kind", ["nlopt", "ipopt"])
def test_tracker_step_loop_on_a_plant(kind):
    ref = fourws.Reference.from_path(l_path())
    trk = fourws.Tracker(ref, kind=kind)
    plant = fourws.Plant(robot=ref.robot, start=tuple(l_path()[0]))
    steps = int((2 * ref.duration + 10) / trk.dt)
    for _ in range(steps):
        out = trk.step(plant.tracker_input())
        assert out.status in fourws.TRACKER_STATUSES[:4]
        assert np.all(np.isfinite(out.delta)) and np.all(np.isfinite(out.V))
        if out.status == "finished":
            break
        plant.step(out.delta, out.V, trk.dt)
    assert out.status == "finished"
    assert np.hypot(*(np.array(plant.state["pose"][:2]) - l_path()[-1, :2])) < 0.05
    assert trk.stats["steps"] > 10


def test_tracker_answers_bad_input_with_a_stop():
    trk = fourws.Tracker(fourws.Reference.from_path(l_path()), kind="direct")
    out = trk.step(fourws.TrackerInput(t=0.0, pose=(np.nan, 1.0, 0.0)))
    assert out.status == "error_invalid_input"
    np.testing.assert_array_equal(out.V, np.zeros(4))
    with pytest.raises(ValueError, match=r"delta: expected 4 values"):
        fourws.TrackerInput(delta=(0.0, 0.0))


def test_track_equals_the_cli(tmp_path):
    path = l_path()
    csv = tmp_path / "path.csv"
    np.savetxt(csv, path, delimiter=",", header="x,y,yaw", comments="", fmt="%.17g")
    run = tmp_path / "run"
    cli = run_cli("track", "--path", str(csv), "--tracker", "nlopt", "--out", str(run),
                  "--no-plot", "--quiet")
    assert cli.returncode == 0, cli.stderr
    res = fourws.track(path, tracker="nlopt")
    assert res.finished
    assert res.trajectory.shape == (res.commands.shape[0], len(fourws.TRAJECTORY_COLUMNS))
    assert res.commands.shape[1] == len(fourws.COMMANDS_COLUMNS)
    assert np.all(np.isfinite(res.trajectory))
    expected = np.genfromtxt(run / "trajectory.csv", delimiter=",", names=True)
    assert expected.dtype.names == fourws.TRAJECTORY_COLUMNS
    got = res.trajectory
    assert got.shape[0] == expected.shape[0]
    for k, name in enumerate(fourws.TRAJECTORY_COLUMNS):
        np.testing.assert_allclose(got[:, k], expected[name], rtol=1e-9, atol=1e-11, err_msg=name)
    expected_m = np.genfromtxt(run / "measurements.csv", delimiter=",", names=True)
    assert expected_m.dtype.names == fourws.MEASUREMENTS_COLUMNS
    for k, name in enumerate(fourws.MEASUREMENTS_COLUMNS):
        np.testing.assert_allclose(res.measurements[:, k], expected_m[name], rtol=1e-9,
                                   atol=1e-11, err_msg=name)
    cli_metrics = json.loads((run / "summary.json").read_text())["metrics"]
    timing = {"solve_p50", "solve_p99", "solve_max", "step_max"}
    for key, value in cli_metrics.items():
        if key not in timing:
            assert res.summary["metrics"][key] == value, key


def test_track_on_both_plants_sees_measurements():
    mj = fourws.track(l_path(), tracker="nlopt")  # the defaults: MuJoCo, default sensors
    assert mj.finished
    assert mj.summary["plant"] == "mujoco" and mj.summary["sensors"] == "default"
    util = [fourws.TRAJECTORY_COLUMNS.index(f"utilization{w}") for w in "1234"]
    assert mj.trajectory[:, util].max() > 0.0  # tyres on a floor
    xy = [fourws.TRAJECTORY_COLUMNS.index(c) for c in ("x", "y")]
    assert np.abs(mj.measurements[:, xy] - mj.trajectory[:, xy]).max() > 1e-4  # not the truth
    kin = fourws.track(l_path(), tracker="nlopt", plant="kinematic", sensors="ideal")
    assert kin.finished
    assert kin.trajectory[:, util].max() == 0.0
    np.testing.assert_array_equal(kin.measurements[:, xy], kin.trajectory[:, xy])


def test_track_bad_settings_name_the_field():
    with pytest.raises(ValueError, match=r"sensors = 'perfect'"):
        fourws.track(l_path(), tracker="direct", sensors="perfect")
    with pytest.raises(ValueError, match=r"plant = 'gazebo'"):
        fourws.track(l_path(), tracker="direct", plant="gazebo")
    with pytest.raises(ValueError, match=r"actuators = 'perfect'"):
        fourws.track(l_path(), tracker="direct", actuators="perfect")


def test_replay_of_a_recorded_file(tmp_path):
    csv = tmp_path / "recorded.csv"
    rows = np.vstack([l_path()[:5], l_path()[4:5], l_path()[5:]])  # one duplicate row
    np.savetxt(csv, rows, delimiter=",", header="x,y,yaw", comments="", fmt="%.17g")
    with pytest.raises(ValueError, match=r"recorded\.csv:\d+"):
        fourws.replay(csv, tracker="direct")
    res = fourws.replay(csv, tracker="nlopt", repair=True)
    assert res.finished
    assert res.summary["repairs"]["duplicate_rows"] == 1
    assert res.summary["input"]["rows"] == 41
    assert np.all(np.isfinite(np.delete(res.commands, 1, axis=1)))  # R may be inf
    assert np.all(np.isfinite(res.trajectory))
    with pytest.raises(ValueError, match=r"nothing\.csv"):
        fourws.replay(tmp_path / "nothing.csv")

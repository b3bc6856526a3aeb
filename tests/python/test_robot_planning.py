"""Robot files and planning from Python: RobotConfig.from_yaml with the library's errors, plan()
on the project's maps equal to `fourws plan`, outcomes as values, bad arguments as ValueError."""

import numpy as np
import pytest

import fourws
from conftest import run_cli


def test_robot_yaml_equals_the_paper_robot(source_dir):
    robot = fourws.RobotConfig.from_yaml(source_dir / "robots" / "paper.yaml")
    paper = fourws.RobotConfig.paper()
    assert robot.name == "paper"
    assert (robot.geometry.L, robot.geometry.W) == (paper.geometry.L, paper.geometry.W)
    assert robot.footprint == paper.footprint == (0.65, 0.70, 0.05)
    assert robot.limits.v_max == paper.limits.v_max
    again = fourws.RobotConfig.from_yaml_text(robot.to_yaml(), "again.yaml")
    assert again.to_yaml() == robot.to_yaml()


def test_robot_yaml_errors_name_file_and_key(tmp_path, source_dir):
    bad = tmp_path / "bad.yaml"
    text = (source_dir / "robots" / "paper.yaml").read_text()
    bad.write_text(text.replace("v_max: 1.0", "v_max: -1.0"))
    with pytest.raises(ValueError, match=r"bad\.yaml.*v_max"):
        fourws.RobotConfig.from_yaml(bad)
    bad.write_text(text + "\nwheel_radius: 0.1\n")
    with pytest.raises(ValueError, match=r"bad\.yaml.*wheel_radius"):
        fourws.RobotConfig.from_yaml(str(bad))
    with pytest.raises(ValueError, match=r"missing\.yaml"):
        fourws.RobotConfig.from_yaml(tmp_path / "missing.yaml")
    with pytest.raises(ValueError, match=r"missing\.yaml"):
        fourws.plan(source_dir / "maps" / "doorway.yaml", (2, 1.5, 0), (3, 1.5, 0),
                    robot=tmp_path / "missing.yaml")


def test_plan_on_a_project_map(source_dir):
    r = fourws.plan(source_dir / "maps" / "doorway.yaml", (2.0, 1.5, 0.0), (12.0, 8.0, 0.0),
                    time=1.0, seed=3)
    assert r.ok and r.status == "exact" and bool(r)
    assert r.path.ndim == 2 and r.path.shape[1] == 3 and r.path.shape[0] > 10
    np.testing.assert_allclose(r.path[0], (2.0, 1.5, 0.0), atol=1e-9)
    np.testing.assert_allclose(r.path[-1], (12.0, 8.0, 0.0), atol=1e-9)
    steps = np.hypot(*np.diff(r.path[:, :2], axis=0).T)
    assert r.length == pytest.approx(steps.sum(), rel=1e-9)
    assert r.footprint == (0.65, 0.70, 0.05)
    assert r.min_clearance >= 0.0


def test_plan_equals_the_cli(tmp_path, source_dir):
    mp = source_dir / "maps" / "doorway.yaml"
    out = tmp_path / "path.csv"
    cli = run_cli("plan", "--map", str(mp), "--start", "2,1.5,0", "--goal", "3,2.5,0.5",
                  "--planner", "RRTConnect", "--seed", "5", "--out", str(out), "--quiet")
    assert cli.returncode == 0, cli.stderr
    expected = np.loadtxt(out, delimiter=",", skiprows=1)
    r = fourws.plan(mp, (2, 1.5, 0), (3, 2.5, 0.5), planner="RRTConnect", seed=5)
    assert r.ok
    np.testing.assert_allclose(r.path, expected, rtol=0, atol=1e-9)


def test_counted_work_plans_the_cli_repeatable_path(tmp_path, source_dir):
    # The default planner (otherwise stopped by the clock) with counted work: the same path
    # as `fourws plan --repeatable`, twice, and the result says so.
    mp = source_dir / "maps" / "doorway.yaml"
    out = tmp_path / "path.csv"
    cli = run_cli("plan", "--map", str(mp), "--start", "2,1.5,0", "--goal", "12,8,0",
                  "--repeatable", "--out", str(out), "--quiet")
    assert cli.returncode == 0, cli.stderr
    expected = np.loadtxt(out, delimiter=",", skiprows=1)
    a = fourws.plan(mp, (2, 1.5, 0), (12, 8, 0), work=True)
    b = fourws.plan(mp, (2, 1.5, 0), (12, 8, 0), work=(50000, 1000))
    assert a.ok and a.repeatable and b.repeatable
    assert a.planner_polls > 50000 and a.refine_evaluations >= 1000
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_allclose(a.path, expected, rtol=0, atol=1e-9)
    assert not fourws.plan(mp, (2, 1.5, 0), (3, 2.5, 0.5), time=0.3).repeatable
    for bad in [(0, 10), (10, -1), (1.5, 10), (10,), "many"]:
        with pytest.raises(ValueError, match=r"work = "):
            fourws.plan(mp, (2, 1.5, 0), (3, 1.5, 0), work=bad)


def test_plan_outcomes_are_values(source_dir):
    mp = source_dir / "maps" / "doorway.yaml"
    wall = fourws.plan(mp, (0.0, 0.0, 0.0), (3.0, 1.5, 0.0))  # the start is in the border wall
    assert not wall.ok and wall.status == "invalid_start" and wall.message
    assert wall.path.shape == (0, 3)


def test_plan_bad_arguments_raise(source_dir, tmp_path):
    mp = source_dir / "maps" / "doorway.yaml"
    with pytest.raises(ValueError, match=r"start: expected \(x, y, yaw\)"):
        fourws.plan(mp, (1.0, 2.0), (3.0, 1.5, 0.0))
    with pytest.raises(ValueError, match=r"seed = 0"):
        fourws.plan(mp, (2, 1.5, 0), (3, 1.5, 0), seed=0)
    with pytest.raises(ValueError, match=r"time = -1"):
        fourws.plan(mp, (2, 1.5, 0), (3, 1.5, 0), time=-1.0)
    with pytest.raises(ValueError, match=r"Dijkstra"):
        fourws.plan(mp, (2, 1.5, 0), (3, 1.5, 0), planner="Dijkstra")
    with pytest.raises(ValueError, match=r"nowhere\.yaml"):
        fourws.plan(tmp_path / "nowhere.yaml", (2, 1.5, 0), (3, 1.5, 0))
    with pytest.raises(ValueError, match=r"start.*nan"):
        fourws.plan(mp, (float("nan"), 1.5, 0), (3, 1.5, 0))


def test_a_planner_plans_as_plan_does(source_dir):
    mp = source_dir / "maps" / "doorway.yaml"
    planner = fourws.Planner(mp, robot=source_dir / "robots" / "paper.yaml")
    assert planner.footprint == (0.65, 0.70, 0.05)
    a = planner.plan((2, 1.5, 0), (3, 2.5, 0.5), planner="RRTConnect", seed=5)
    b = fourws.plan(mp, (2, 1.5, 0), (3, 2.5, 0.5), planner="RRTConnect", seed=5)
    np.testing.assert_array_equal(a.path, b.path)
    with pytest.raises(ValueError, match=r"goal: expected \(x, y, yaw\)"):
        planner.plan((2, 1.5, 0), (3, 2.5))

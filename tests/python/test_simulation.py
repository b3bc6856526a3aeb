"""Plants and open-loop simulation from Python: simulate() equal to `fourws simulate`, the exact
circle of the kinematic plant, the MuJoCo plant, bad input as ValueError."""

import numpy as np
import pytest

import fourws
from conftest import run_cli


def test_simulate_equals_the_cli(tmp_path, geom):
    out = tmp_path / "traj.csv"
    cli = run_cli("simulate", "--icr", "1.5,0.3,1", "--V", "0.6", "--duration", "2",
                  "--dt", "0.02", "--seed", "4", "--out", str(out), "--quiet")
    assert cli.returncode == 0, cli.stderr
    expected = np.genfromtxt(out, delimiter=",", names=True)
    # The CLI saturates to the robot's limits (keeping the ICR) and uses its actuator model.
    cmd, _ = fourws.saturate(fourws.maneuver(geom, 1.5, 0.3, 1, 0.6), fourws.RobotLimits.paper())
    sim = fourws.simulate(cmd.delta, cmd.V, dt=0.02, steps=100, seed=4)
    got = sim.trajectory
    assert got.shape == (101, len(fourws.SIMULATION_COLUMNS))
    assert sim.commands.shape == (100, 9)
    first = 0 if expected.shape[0] == 101 else 1  # whether the CLI writes the start row
    for name in expected.dtype.names:
        k = fourws.SIMULATION_COLUMNS.index(name)
        np.testing.assert_allclose(got[first:, k], expected[name], rtol=1e-5, atol=1e-6,
                                   err_msg=name)


def test_kinematic_plant_drives_the_exact_circle(geom):
    R, beta = 0.8, -2.0
    delta, V = fourws.constrained_maneuver(geom, R, beta, 0, 0.5)
    sim = fourws.simulate(delta, V, dt=0.05, steps=200, actuators="ideal", start_delta=delta)
    t = sim.trajectory
    icr = R * np.array([np.cos(beta), np.sin(beta)])  # world = body at the start pose (0, 0, 0)
    np.testing.assert_allclose(np.hypot(t[:, 1] - icr[0], t[:, 2] - icr[1]), R, rtol=1e-9)
    np.testing.assert_allclose(t[1:, 6], 0.5 / R, rtol=1e-9)  # omega
    assert sim.summary["plant"] == "kinematic" and sim.summary["steps"] == 200


def test_per_step_commands_equal_a_held_command(geom):
    delta, V = fourws.constrained_maneuver(geom, 2.0, 1.0, 1, 0.4)
    held = fourws.simulate(delta, V, steps=30, seed=2)
    rows = fourws.simulate(np.tile(delta, (30, 1)), np.tile(V, (30, 1)), seed=2)
    np.testing.assert_array_equal(held.trajectory, rows.trajectory)


def test_mujoco_plant_runs_and_reports_contacts(geom):
    delta, V = fourws.constrained_maneuver(geom, fourws.inf, np.pi / 2, 0, 0.5)
    sim = fourws.simulate(delta, V, dt=0.02, steps=50, plant="mujoco", start_delta=delta)
    t = sim.trajectory
    assert np.all(np.isfinite(t))
    assert sim.summary["plant"] == "mujoco"
    assert t[-1, 1] > 0.2  # drove forward
    normal = t[-1, [fourws.SIMULATION_COLUMNS.index(f"normal_force{w}") for w in "1234"]]
    assert np.all(normal > 0)
    plant = fourws.Plant(kind="mujoco")
    plant.step(delta, V, 0.02)
    assert plant.name == "mujoco" and plant.state["t"] == pytest.approx(0.02)


def test_simulation_bad_input(geom):
    delta, V = fourws.constrained_maneuver(geom, 1.0, 0.0, 0, 0.3)
    with pytest.raises(ValueError, match=r"plant = 'gazebo'"):
        fourws.simulate(delta, V, steps=3, plant="gazebo")
    with pytest.raises(ValueError, match=r"dt = 0"):
        fourws.simulate(delta, V, dt=0.0, steps=3)
    with pytest.raises(ValueError, match=r"steps: required"):
        fourws.simulate(delta, V)
    with pytest.raises(ValueError, match=r"delta: expected an array of shape \(4,\) or \(N, 4\)"):
        fourws.simulate(delta[:3], V[:3], steps=3)
    bad = np.tile(delta, (3, 1))
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"step 1: delta_cmd3"):
        fourws.simulate(bad, np.tile(V, (3, 1)))
    with pytest.raises(ValueError, match=r"start: expected \(x, y, yaw\)"):
        fourws.Plant(start=(0.0, 0.0))

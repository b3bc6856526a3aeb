"""fourws: planning, tracking and the ICR maneuver algorithm of 4WS4WD robots, from Python.

The C++ library (docs/architecture.md) through pybind11; conventions of docs/kinematics.md
(SI units, radians, wheels 1..4 = index 0..3: front-left, front-right, rear-left, rear-right).
Batch functions take scalars or numpy arrays and loop in C++; bad input raises ValueError with
the library's message, which names the field. See docs/python.md.
"""

from __future__ import annotations

from typing import Any, NamedTuple, Optional

import numpy as np

from ._fourws import (  # noqa: F401  (re-exported)
    Plant,
    Planner,
    PlanResult,
    Reference,
    RobotConfig,
    RobotGeometry,
    RobotLimits,
    Tracker,
    TrackerInput,
    TrackerOutput,
    inf,
    plan,
    twist_from_wheels,
)
from . import _fourws

__all__ = [
    "Plant", "Planner", "PlanResult", "Reference", "RobotConfig", "RobotGeometry", "RobotLimits",
    "Tracker", "TrackerInput", "TrackerOutput", "WheelCommands", "Saturation", "IcrEstimate",
    "IcrMotion",
    "TrackResult", "SimulationResult", "constrained_maneuver", "generic_maneuver", "maneuver",
    "saturate", "icr_from_steering", "icr_from_twist", "twist_from_wheels", "plan", "track",
    "replay", "simulate", "TRAJECTORY_COLUMNS", "COMMANDS_COLUMNS", "MEASUREMENTS_COLUMNS",
    "SIMULATION_COLUMNS",
    "TRACKER_STATUSES", "inf",
]

_WHEELS = ("1", "2", "3", "4")
_STATE_COLUMNS = ("t", "x", "y", "yaw", "vx", "vy", "omega", "slip", "cross_track",
                  "heading_error") + tuple("delta" + w for w in _WHEELS) + tuple(
                      "V" + w for w in _WHEELS)
#: Columns of TrackResult.trajectory (those of a run's trajectory.csv: the true state, then the
#: tyres, zero on the kinematic plant).
TRAJECTORY_COLUMNS = _STATE_COLUMNS + tuple(
    f"{q}{w}" for q in ("slip_speed", "slip_angle", "utilization") for w in _WHEELS)
#: Columns of TrackResult.measurements (measurements.csv: what the tracker was given, the
#: estimated pose, the odometry twist and residual, the encoder readings, then the rates).
MEASUREMENTS_COLUMNS = (_STATE_COLUMNS + tuple("delta_rate" + w for w in _WHEELS) + ("pose_age",)
                        + tuple("drive_torque" + w for w in _WHEELS))
#: Columns of TrackResult.commands (commands.csv; mode 0 tracking / 1 resteering, result an
#: index into TRACKER_STATUSES).
COMMANDS_COLUMNS = ("t", "R", "beta", "d") + tuple("delta" + w for w in _WHEELS) + tuple(
    "V" + w for w in _WHEELS) + ("mode", "result", "solve_us", "iterations")
#: Columns of SimulationResult.trajectory (the tyre columns are zero on the kinematic plant).
SIMULATION_COLUMNS = ("t", "x", "y", "yaw", "vx", "vy", "omega", "slip") + tuple(
    "delta" + w for w in _WHEELS) + tuple("V" + w for w in _WHEELS) + tuple(
        f"{q}{w}" for q in ("slip_speed", "slip_angle", "normal_force", "utilization")
        for w in _WHEELS)
#: TrackerOutput.status values, in the order of the commands' `result` column.
TRACKER_STATUSES = ("working", "finished", "fallback_shifted", "fallback_geometric",
                    "error_invalid_input")
_ICR_KINDS = np.array(["finite", "infinite", "inconsistent"])
_LIMIT_NAMES = np.array(["none", "v_max", "friction"])


class WheelCommands(NamedTuple):
    """Commands of the four wheels, shape (4,) for one ICR or (N, 4) for N.

    delta: steering angles (rad); V: signed wheel speeds (m/s); r: contact point - ICR
    distances (m, inf for R = inf); singular: the ICR on that wheel's contact point;
    omega: signed yaw rate, () or (N,) (0 for R = inf).
    """
    delta: np.ndarray
    V: np.ndarray
    r: np.ndarray
    singular: np.ndarray
    omega: np.ndarray


class Saturation(NamedTuple):
    """What saturate() scaled: scale in [0, 1], the binding wheel (0-based, -1 when none) and
    limit ('none', 'v_max', 'friction'); shape () or (N,)."""
    scale: np.ndarray
    wheel: np.ndarray
    limit: np.ndarray


class IcrEstimate(NamedTuple):
    """The common ICR of the wheels' axle lines (icr_from_steering): kind 'finite',
    'infinite' or 'inconsistent'; R (inf for infinite), beta, the RMS residual (m) of the
    least-squares point and the number of wheels used; shape () or (N,)."""
    kind: np.ndarray
    R: np.ndarray
    beta: np.ndarray
    residual: np.ndarray
    wheels_used: np.ndarray


class IcrMotion(NamedTuple):
    """The ICR motion of a body twist (icr_from_twist): R, beta, d, V, omega."""
    R: np.ndarray
    beta: np.ndarray
    d: np.ndarray
    V: np.ndarray
    omega: np.ndarray


class TrackResult(NamedTuple):
    """A closed-loop run (track, replay): trajectory (N, 30), TRAJECTORY_COLUMNS (the truth);
    commands (N, 16), COMMANDS_COLUMNS; summary dict (its "metrics" are those of the CLI's
    summary.json); finished: the tracker reached the path's end within its tolerances;
    measurements (N, 27), MEASUREMENTS_COLUMNS (what the tracker was given)."""
    trajectory: np.ndarray
    commands: np.ndarray
    summary: dict
    finished: bool
    measurements: np.ndarray


class SimulationResult(NamedTuple):
    """An open-loop run (simulate): trajectory (N + 1, 32), SIMULATION_COLUMNS, row 0 the
    start; commands (N, 9): t, delta1..4, V1..4 as sent; summary dict."""
    trajectory: np.ndarray
    commands: np.ndarray
    summary: dict


def constrained_maneuver(geom: RobotGeometry, R: Any, beta: Any, d: Any, V: Any = None, *,
                         omega: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """The constrained algorithm (paper section 5): delta_i in [-pi/2, pi/2], V_i signed.

    R (>= 0, inf for a translation), beta (rad), d (0 anticlockwise, 1 clockwise) and the rate
    are scalars or arrays of shape (N,) (scalars broadcast). The rate is V, the speed of the body
    origin (m/s, >= 0), or omega (rad/s, its sign agreeing with d; needed for R = 0): exactly
    one. Returns (delta, V), each (4,) for scalar input or (N, 4). Raises ValueError naming the
    field ("element 3: R = nan: must be >= 0 (or inf)").

    >>> delta, V = fourws.constrained_maneuver(geom, R=np.array([0.733, inf]),
    ...                                        beta=-1.932, d=0, V=0.3)
    """
    return _fourws._maneuver(geom, R, beta, d, V, omega, "constrained", False)


def generic_maneuver(geom: RobotGeometry, R: Any, beta: Any, d: Any, V: Any = None, *,
                     omega: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """The generic algorithm (paper section 4): delta_i in (-pi, pi], V_i = |omega| r_i >= 0.
    Arguments and result as constrained_maneuver."""
    return _fourws._maneuver(geom, R, beta, d, V, omega, "generic", False)


def maneuver(geom: RobotGeometry, R: Any, beta: Any, d: Any, V: Any = None, *,
             omega: Any = None, algorithm: str = "constrained") -> WheelCommands:
    """Either algorithm ('constrained' or 'generic') with every field of the commands: a
    WheelCommands of delta, V, r, singular and omega (input as constrained_maneuver)."""
    return WheelCommands(*_fourws._maneuver(geom, R, beta, d, V, omega, algorithm, True))


def saturate(commands: WheelCommands, limits: RobotLimits) -> tuple[WheelCommands, Saturation]:
    """Saturation that keeps the ICR (eqs. 44/56): each ICR's wheel speeds and omega scaled by
    the largest s in [0, 1] with |V_i| <= v_max and |V_i| <= sqrt(mu g r_i). Steering angles are
    unchanged. Returns (the scaled commands, Saturation)."""
    V, scale, wheel, limit = _fourws._saturate(commands.V, commands.r, limits)
    scaled = commands._replace(V=V, omega=np.asarray(commands.omega) * scale)
    return scaled, Saturation(scale, wheel, _LIMIT_NAMES[limit])


def icr_from_steering(geom: RobotGeometry, delta: Any, ignore: Optional[Any] = None) -> IcrEstimate:
    """The forward problem (paper section 3): the common ICR of the axle lines of steering
    angles delta, shape (4,) or (N, 4); ignore: 4 booleans, wheels that constrain nothing."""
    kind, R, beta, residual, used = _fourws._icr_from_steering(geom, delta, ignore)
    return IcrEstimate(_ICR_KINDS[kind], R, beta, residual, used)


def icr_from_twist(vx: Any, vy: Any, omega: Any) -> IcrMotion:
    """The ICR of a body twist: C = (-vy/omega, vx/omega), R = |v|/|omega|; omega = 0 gives a
    translation (R = inf). Scalars or (N,) arrays."""
    return IcrMotion(*_fourws._icr_from_twist(vx, vy, omega))


def _reference(reference: Any, robot: Any) -> Reference:
    if isinstance(reference, Reference):
        if robot is not None:
            raise ValueError("robot: a Reference carries its robot; give robot= only with a path")
        return reference
    return Reference.from_path(reference, robot=robot)


def track(reference: Any, *, robot: Any = None, tracker: str = "ipopt",
          plant: str = "mujoco", sensors: str = "default", actuators: str = "robot",
          seed: int = 0, time_limit: float = 0.0) -> TrackResult:
    """Drives the robot along a reference in closed loop with a tracker on a simulated plant.

    reference: a Reference, or an (N, 3) path (timed for `robot`: None the paper robot, a
    RobotConfig or a YAML path). tracker: 'ipopt', 'nlopt', 'direct', 'swerve'. plant:
    'mujoco' (the physical plant, as `fourws track`) or 'kinematic'. sensors: 'default' (noisy,
    late pose fixes and quantised encoders, docs/plant.md) or 'ideal' (the truth). actuators:
    'robot', 'default' or 'ideal'; seed: their and the sensors' noise. time_limit: s, 0 = 2 x
    duration + 10 s.
    """
    ref = _reference(reference, robot)
    out = _fourws._track(ref, tracker, plant, sensors, actuators, seed, time_limit)
    return TrackResult(out["trajectory"], out["commands"], out["summary"], out["finished"],
                       out["measurements"])


def replay(path: Any, *, robot: Any = None, tracker: str = "ipopt", plant: str = "kinematic",
           sensors: str = "ideal", actuators: str = "robot", seed: int = 0, repair: bool = False,
           speed_margin: float = 0.1, max_step: float = 1.0,
           max_yaw_step: float = float(np.deg2rad(45.0)), time_limit: float = 0.0) -> TrackResult:
    """`fourws replay` without the run folder: reads a recorded path CSV (x, y, yaw, optional
    t; docs/replay.md) with the strict reader (repair=True fixes and counts the repairable
    problems), times it for the robot and tracks it as track() does. Raises ValueError
    "FILE:LINE: ..." for a bad file."""
    out = _fourws._replay(path, robot, tracker, plant, sensors, actuators, seed, repair,
                          speed_margin, max_step, max_yaw_step, time_limit)
    return TrackResult(out["trajectory"], out["commands"], out["summary"], out["finished"],
                       out["measurements"])


def simulate(delta: Any, V: Any, *, dt: float = 0.02, steps: Optional[int] = None,
             robot: Any = None, plant: str = "kinematic", actuators: str = "robot",
             seed: int = 0, start: Any = (0.0, 0.0, 0.0),
             start_delta: Optional[Any] = None) -> SimulationResult:
    """Drives a plant ('kinematic' or 'mujoco') open loop: commands delta, V of shape (N, 4),
    one per control period dt, or one command of shape (4,) held for `steps` periods.

    >>> delta, V = fourws.constrained_maneuver(geom, 1.0, 0.0, 0, V=0.5)
    >>> sim = fourws.simulate(delta, V, dt=0.02, steps=500, plant="mujoco")
    """
    out = _fourws._simulate(delta, V, dt, steps, robot, plant, actuators, seed, start, start_delta)
    traj = out["trajectory"]
    d = np.asarray(delta, dtype=float)
    v = np.asarray(V, dtype=float)
    n = traj.shape[0] - 1
    cmds = np.empty((n, 9))
    cmds[:, 0] = traj[:-1, 0]
    cmds[:, 1:5] = np.broadcast_to(d, (n, 4))
    cmds[:, 5:9] = np.broadcast_to(v, (n, 4))
    return SimulationResult(traj, cmds, out["summary"])

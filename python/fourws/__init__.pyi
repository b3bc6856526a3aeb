# Type stub of the fourws package (python/fourws/__init__.py and the compiled fourws._fourws).
# Conventions: docs/kinematics.md (SI units, radians, wheels 1..4 = index 0..3).
from os import PathLike
from typing import Any, NamedTuple, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Path = Union[str, PathLike[str]]
Robot = Union[None, "RobotConfig", Path]
Pose = Sequence[float]

inf: float
TRAJECTORY_COLUMNS: tuple[str, ...]
MEASUREMENTS_COLUMNS: tuple[str, ...]
COMMANDS_COLUMNS: tuple[str, ...]
SIMULATION_COLUMNS: tuple[str, ...]
TRACKER_STATUSES: tuple[str, ...]

class RobotGeometry:
    def __init__(self, L: float, W: float) -> None: ...
    @staticmethod
    def paper() -> RobotGeometry: ...
    @property
    def L(self) -> float: ...
    @property
    def W(self) -> float: ...
    @property
    def p(self) -> float: ...
    @property
    def gamma0(self) -> float: ...
    @property
    def wheels(self) -> np.ndarray: ...

class RobotLimits:
    def __init__(self, v_max: float = ..., mu: float = ..., g: float = ...,
                 steer_min: float = ..., steer_max: float = ..., steer_rate_max: float = ...,
                 steer_accel_max: float = ..., steer_lag_tau: float = ...,
                 drive_accel_max: float = ...) -> None: ...
    @staticmethod
    def paper() -> RobotLimits: ...
    @staticmethod
    def unlimited() -> RobotLimits: ...
    @staticmethod
    def wheel_only(v_max: float, mu: float, g: float = 9.81) -> RobotLimits: ...
    v_max: float
    mu: float
    g: float
    steer_min: float
    steer_max: float
    steer_rate_max: float
    steer_accel_max: float
    steer_lag_tau: float
    drive_accel_max: float

class RobotConfig:
    def __init__(self) -> None: ...
    @staticmethod
    def paper() -> RobotConfig: ...
    @staticmethod
    def from_yaml(path: Path) -> RobotConfig: ...
    @staticmethod
    def from_yaml_text(text: str, source_name: str = "robot.yaml") -> RobotConfig: ...
    def to_yaml(self) -> str: ...
    name: str
    geometry: RobotGeometry
    limits: RobotLimits
    @property
    def footprint(self) -> tuple[float, float, float]: ...
    @property
    def dt(self) -> float: ...

class WheelCommands(NamedTuple):
    delta: np.ndarray
    V: np.ndarray
    r: np.ndarray
    singular: np.ndarray
    omega: np.ndarray

class Saturation(NamedTuple):
    scale: np.ndarray
    wheel: np.ndarray
    limit: np.ndarray

class IcrEstimate(NamedTuple):
    kind: np.ndarray
    R: np.ndarray
    beta: np.ndarray
    residual: np.ndarray
    wheels_used: np.ndarray

class IcrMotion(NamedTuple):
    R: np.ndarray
    beta: np.ndarray
    d: np.ndarray
    V: np.ndarray
    omega: np.ndarray

def constrained_maneuver(geom: RobotGeometry, R: ArrayLike, beta: ArrayLike, d: ArrayLike,
                         V: Optional[ArrayLike] = None, *,
                         omega: Optional[ArrayLike] = None) -> tuple[np.ndarray, np.ndarray]: ...
def generic_maneuver(geom: RobotGeometry, R: ArrayLike, beta: ArrayLike, d: ArrayLike,
                     V: Optional[ArrayLike] = None, *,
                     omega: Optional[ArrayLike] = None) -> tuple[np.ndarray, np.ndarray]: ...
def maneuver(geom: RobotGeometry, R: ArrayLike, beta: ArrayLike, d: ArrayLike,
             V: Optional[ArrayLike] = None, *, omega: Optional[ArrayLike] = None,
             algorithm: str = "constrained") -> WheelCommands: ...
def saturate(commands: WheelCommands, limits: RobotLimits) -> tuple[WheelCommands, Saturation]: ...
def icr_from_steering(geom: RobotGeometry, delta: ArrayLike,
                      ignore: Optional[Sequence[bool]] = None) -> IcrEstimate: ...
def icr_from_twist(vx: ArrayLike, vy: ArrayLike, omega: ArrayLike) -> IcrMotion: ...
def twist_from_wheels(geom: RobotGeometry, delta: ArrayLike,
                      V: ArrayLike) -> tuple[np.ndarray, np.ndarray]: ...

class PlanResult:
    ok: bool
    status: str
    message: str
    planner: str
    path: np.ndarray
    waypoints: np.ndarray
    length: float
    footprint: tuple[float, float, float]
    goal_distance: float
    min_clearance: float
    first_solution_time: float
    solve_time: float
    total_time: float
    def __bool__(self) -> bool: ...

class Planner:
    def __init__(self, map_yaml: Path, robot: Robot = None) -> None: ...
    def plan(self, start: Pose, goal: Pose, time: float = 1.0, planner: Optional[str] = None,
             seed: int = 1) -> PlanResult: ...
    footprint: tuple[float, float, float]

def plan(map_yaml: Path, start: Pose, goal: Pose, time: float = 1.0,
         planner: Optional[str] = None, robot: Robot = None, seed: int = 1) -> PlanResult: ...

class Reference:
    @staticmethod
    def from_path(path: ArrayLike, robot: Robot = None,
                  start_delta: Optional[Sequence[float]] = None) -> Reference: ...
    @staticmethod
    def from_timed_path(path: ArrayLike, times: ArrayLike, robot: Robot = None,
                        start_delta: Optional[Sequence[float]] = None) -> Reference: ...
    duration: float
    length: float
    nodes: np.ndarray
    legs: int
    robot: RobotConfig
    def sample(self, t: float) -> dict[str, Any]: ...
    def poses(self, t: ArrayLike) -> np.ndarray: ...

class TrackerInput:
    def __init__(self, t: float = 0.0, pose: Pose = (0.0, 0.0, 0.0),
                 delta: Optional[Sequence[float]] = None,
                 delta_rate: Optional[Sequence[float]] = None,
                 V: Optional[Sequence[float]] = None) -> None: ...
    t: float
    pose: tuple[float, float, float]
    delta: np.ndarray
    delta_rate: np.ndarray
    V: np.ndarray

class TrackerOutput:
    status: str
    delta: np.ndarray
    V: np.ndarray
    icr: tuple[float, float, int]
    twist: tuple[float, float, float]
    mode: str
    reference_time: float
    iterations: int
    limited: bool
    solver_ran: bool
    step_seconds: float

class Tracker:
    def __init__(self, reference: Reference, kind: str = "ipopt") -> None: ...
    def step(self, input: TrackerInput) -> TrackerOutput: ...
    def reset(self) -> None: ...
    def set_reference(self, reference: Reference) -> None: ...
    name: str
    dt: float
    stats: dict[str, int]

class Plant:
    def __init__(self, robot: Robot = None, kind: str = "kinematic", actuators: str = "robot",
                 seed: int = 0, start: Pose = (0.0, 0.0, 0.0),
                 start_delta: Optional[Sequence[float]] = None) -> None: ...
    def step(self, delta: Sequence[float], V: Sequence[float], dt: float) -> None: ...
    def reset(self, pose: Pose = (0.0, 0.0, 0.0),
              start_delta: Optional[Sequence[float]] = None) -> None: ...
    def tracker_input(self) -> TrackerInput: ...
    state: dict[str, Any]
    slip: float
    name: str

class TrackResult(NamedTuple):
    trajectory: np.ndarray
    commands: np.ndarray
    summary: dict[str, Any]
    finished: bool
    measurements: np.ndarray

class SimulationResult(NamedTuple):
    trajectory: np.ndarray
    commands: np.ndarray
    summary: dict[str, Any]

def track(reference: Union[Reference, ArrayLike], *, robot: Robot = None, tracker: str = "ipopt",
          plant: str = "mujoco", sensors: str = "default", actuators: str = "robot",
          seed: int = 0, time_limit: float = 0.0) -> TrackResult: ...
def replay(path: Path, *, robot: Robot = None, tracker: str = "ipopt", plant: str = "kinematic",
           sensors: str = "ideal", actuators: str = "robot", seed: int = 0, repair: bool = False,
           speed_margin: float = 0.1, max_step: float = 1.0, max_yaw_step: float = ...,
           time_limit: float = 0.0) -> TrackResult: ...
def simulate(delta: ArrayLike, V: ArrayLike, *, dt: float = 0.02, steps: Optional[int] = None,
             robot: Robot = None, plant: str = "kinematic", actuators: str = "robot",
             seed: int = 0, start: Pose = (0.0, 0.0, 0.0),
             start_delta: Optional[Sequence[float]] = None) -> SimulationResult: ...

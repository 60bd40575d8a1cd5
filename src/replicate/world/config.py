"""The world's parameters: the paper's values where it gives them (Sec. II), pinned ones elsewhere."""

from __future__ import annotations

import math
from dataclasses import dataclass, field


def check_range(name: str, value: float, low: float = -math.inf, high: float = math.inf,
                low_open: bool = False, high_open: bool = False) -> None:
    """Raise ``ValueError`` naming ``name`` unless ``value`` lies in the given interval.

    :param name: parameter name used in the message
    :param value: the value to check (NaN always fails)
    :param low: lower bound
    :param high: upper bound
    :param low_open: exclude ``low`` itself
    :param high_open: exclude ``high`` itself
    """
    too_low = value <= low if low_open else value < low
    too_high = value >= high if high_open else value > high
    if not isinstance(value, (int, float)) or math.isnan(value) or too_low or too_high:
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
        raise ValueError(f"{name} must be in {interval}, got {value!r}")


@dataclass(frozen=True)
class CameraConfig:
    """Pinhole depth camera of Sec. II-C (the agile_flight Unity camera)."""

    width: int = 160
    """image width in pixels"""
    height: int = 120
    """image height in pixels"""
    vfov_deg: float = 70.0
    """vertical field of view in degrees; square pixels give ≈ 86° horizontally"""
    max_depth: float = 10.0
    """depth is clipped here; nothing hit within it reads max_depth"""
    pool: int = 10
    """min-pooling block size: 160 × 120 -> 16 × 12"""

    def __post_init__(self) -> None:
        check_range("camera.width", self.width, 1)
        check_range("camera.height", self.height, 1)
        check_range("camera.vfov_deg", self.vfov_deg, 0, 180, low_open=True, high_open=True)
        check_range("camera.max_depth", self.max_depth, 0, low_open=True)
        check_range("camera.pool", self.pool, 1)
        if self.width % self.pool or self.height % self.pool:
            raise ValueError(
                f"camera.pool must divide camera.width and camera.height "
                f"(got pool={self.pool} for a {self.width} x {self.height} image)"
            )

    @property
    def focal(self) -> float:
        """Focal length in pixels, ``f = (height / 2) / tan(vfov / 2)``."""
        return 0.5 * self.height / math.tan(math.radians(self.vfov_deg) / 2)

    @property
    def pooled_shape(self) -> tuple[int, int]:
        """(rows, columns) of the min-pooled image."""
        return self.height // self.pool, self.width // self.pool


@dataclass(frozen=True)
class WorldConfig:
    """A swarm in a forest of vertical cylinders (Sec. II-A, II-B; pinned values in the README)."""

    speed: float = 3.0
    """target forward speed v_ref,x in m/s (the paper trains 3, 5 and 7)"""
    length: float = 80.0
    """map length L in x, m (80 for training, 45 for evaluation)"""
    width: float = 20.0
    """map width in y, m; the map spans y in [-width/2, width/2]"""
    height: float = 12.0
    """map height in z, m; the map spans z in [0, height]"""
    obstacle_start: float = 5.0
    """cylinders stand in x in [obstacle_start, length]"""
    density: float = 0.04
    """cylinders per m^2 of the obstacle zone"""
    radius_range: tuple[float, float] = (0.4, 1.0)
    """cylinder radii are drawn uniformly from this range, m"""
    cylinder_height: float = 12.0
    """cylinders stand on z = 0 and are this tall, m"""
    jitter: float = 1.0
    """at every reset each cylinder moves by U[-jitter, jitter] in x and y, m"""
    n_drones: int = 5
    """drones per swarm"""
    drone_radius: float = 0.25
    """collision radius of a drone, m"""
    spacing: float = 2.0
    """distance between neighbours in the starting line across y, m"""
    start_x: float = 1.0
    """x of the starting line, m"""
    start_z: float = 5.0
    """starting altitude, inside the rewarded 2-8 m band, m"""
    start_jitter: float = 0.5
    """each drone's start is offset by U[-start_jitter, start_jitter] in x and y, m"""
    dt: float = 0.02
    """time step, s (Eq. 1)"""
    control_steps: int = 1
    """physics steps each policy action is held for: 1 is one action per dt as in Eq. (1); the
    pipeline uses 5 (a 10 Hz policy over 50 Hz dynamics), our deviation (README)"""
    max_acceleration: float = 15.0
    """per-axis acceleration limit, m/s^2; actions in [-1, 1] are scaled by it"""
    time_limit_factor: float = 2.0
    """an episode lasts time_limit_factor * length / speed seconds"""
    goal_margin: float = 1.0
    """the goal is reached at x >= length - goal_margin"""
    sensing_range: float = 10.0
    """obstacles farther than this are reported at [range, range]"""
    n_obstacles_observed: int = 6
    """closest cylinders in the teacher observation"""
    observe_position: bool = True
    """o_quad also holds the drone's lateral position and altitude (p_y, p_z), 12 values instead
    of Sec. II-B's 10: our deviation, since the map's -1000 walls are otherwise unobservable
    (README); False gives the paper's observation"""
    camera: CameraConfig = field(default_factory=CameraConfig)
    """the student's depth camera"""

    def __post_init__(self) -> None:
        check_range("speed", self.speed, 0, low_open=True)
        check_range("length", self.length, 0, low_open=True)
        check_range("width", self.width, 0, low_open=True)
        check_range("height", self.height, 0, low_open=True)
        check_range("obstacle_start", self.obstacle_start, 0, self.length)
        check_range("density", self.density, 0, low_open=True)
        low, high = self.radius_range
        check_range("radius_range[0]", low, 0, low_open=True)
        check_range("radius_range[1]", high, low)
        check_range("cylinder_height", self.cylinder_height, self.height)
        check_range("jitter", self.jitter, 0)
        check_range("n_drones", self.n_drones, 1)
        check_range("drone_radius", self.drone_radius, 0)
        check_range("spacing", self.spacing, 0)
        check_range("start_x", self.start_x, 0, self.length)
        check_range("start_z", self.start_z, 0, self.height, low_open=True, high_open=True)
        check_range("start_jitter", self.start_jitter, 0)
        check_range("dt", self.dt, 0, low_open=True)
        check_range("control_steps", self.control_steps, 1)
        check_range("max_acceleration", self.max_acceleration, 0, low_open=True)
        check_range("time_limit_factor", self.time_limit_factor, 0, low_open=True)
        check_range("goal_margin", self.goal_margin, 0, self.length)
        check_range("sensing_range", self.sensing_range, 0, low_open=True)
        check_range("n_obstacles_observed", self.n_obstacles_observed, 1)

    @property
    def quad_obs_dim(self) -> int:
        """Length of o_quad: [v_ref, v, psi, a] (10) and, if observed, [p_y, p_z]."""
        return 12 if self.observe_position else 10

    @property
    def n_cylinders(self) -> int:
        """Cylinders per forest: density times the obstacle zone's area."""
        return max(1, round(self.density * (self.length - self.obstacle_start) * self.width))

    @property
    def max_steps(self) -> int:
        """Episode time limit in steps."""
        return math.ceil(self.time_limit_factor * self.length / self.speed / self.dt)

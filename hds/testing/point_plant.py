"""A pure-Python plant: a point moving in a walled rectangle, its contacts with the walls.

Notation: the room is ``[0, width_m] × [0, height_m]`` in metres, the point's position ``(x, y)``
and the command a velocity ``(vx, vy)`` in m/s. Motion into a wall is stopped in that direction and
slides along it, so contact formations are pairs ``[p, left]``, ``[p, bottom]`` … (the point ``p``
touching a wall) and corners are two such pairs. It exists to exercise ψ, α, ξ, φ and
:class:`~hds.runtime.HybridSystem` quickly and deterministically.
"""

from __future__ import annotations

from dataclasses import dataclass

from hds.contacts import ContactFormation
from hds.context import RunContext
from hds.control import TransitionPolicy
from hds.monitor import EventDetector
from hds.runtime import Plant

POINT = "p"
WALLS = ("left", "bottom", "right", "top")


@dataclass(frozen=True)
class PointObservation:
    """What the point's sensors report: its position in metres and the plant time."""

    x_m: float
    y_m: float
    time_s: float


class PointAmongWalls(Plant[PointObservation, tuple[float, float]]):
    """A point integrated with explicit Euler at ``dt_s``, clipped to the room."""

    def __init__(
        self,
        start_m: tuple[float, float],
        *,
        width_m: float = 1.0,
        height_m: float = 1.0,
        dt_s: float = 0.01,
        sticky: tuple[str, ...] = (),
    ) -> None:
        """``sticky`` walls hold the point: in contact with one it cannot slide along it."""
        x, y = start_m
        if not (0.0 <= x <= width_m and 0.0 <= y <= height_m):
            raise ValueError(f"start {start_m} is outside the {width_m} x {height_m} m room")
        self.x_m, self.y_m = float(x), float(y)
        self.width_m, self.height_m, self.dt_s = width_m, height_m, dt_s
        self.time_s = 0.0
        self.velocity = (0.0, 0.0)
        self.sticky = sticky

    def sense(self) -> PointObservation:
        return PointObservation(self.x_m, self.y_m, self.time_s)

    def command(self, command: tuple[float, float]) -> None:
        self.velocity = (float(command[0]), float(command[1]))

    def step(self) -> float:
        vx, vy = self.velocity
        if ("left" in self.sticky and self.x_m <= 0.0) or (
            "right" in self.sticky and self.x_m >= self.width_m
        ):
            vy = 0.0
        if ("bottom" in self.sticky and self.y_m <= 0.0) or (
            "top" in self.sticky and self.y_m >= self.height_m
        ):
            vx = 0.0
        self.x_m = min(max(self.x_m + vx * self.dt_s, 0.0), self.width_m)
        self.y_m = min(max(self.y_m + vy * self.dt_s, 0.0), self.height_m)
        self.time_s += self.dt_s
        return self.time_s


class WallContactDetector(EventDetector[PointObservation]):
    """ψ for the point: the walls within ``tolerance_m`` of the observed position."""

    def __init__(self, width_m: float = 1.0, height_m: float = 1.0, tolerance_m: float = 1e-9):
        self.width_m, self.height_m, self.tolerance_m = width_m, height_m, tolerance_m

    def detect(self, observation: PointObservation, context: RunContext) -> ContactFormation:
        distance = {
            "left": observation.x_m,
            "bottom": observation.y_m,
            "right": self.width_m - observation.x_m,
            "top": self.height_m - observation.y_m,
        }
        return ContactFormation.of(
            (POINT, wall) for wall in WALLS if distance[wall] <= self.tolerance_m
        )


class ConstantVelocity(TransitionPolicy[PointObservation, tuple[float, float]]):
    """φ for one transition: a constant velocity, as a demonstrator's straight push."""

    def __init__(self, vx_m_s: float, vy_m_s: float) -> None:
        self.velocity = (vx_m_s, vy_m_s)

    def command(self, context: RunContext, observation: PointObservation) -> tuple[float, float]:
        return self.velocity

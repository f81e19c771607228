"""The human's way in, as a waypoint program for the stage (DESIGN §6): put the plunger end into
its recess tilted, push to compress, swing the other end in line about the tip, and let the
plunger push it home. Used to check the cell and as the backbone of scripted demonstrations.

Waypoints are spindle poses ``(x_m, y_m, theta_rad)``; the stage follows each with a saturated
proportional velocity command for a given time (:func:`hds_tasks.planar.waypoints.follow`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.waypoints import GAIN_PER_S, Segment
from hds_tasks.planar.waypoints import follow as follow_segments
from hds_tasks.planar.world import PlanarWorld
from hds_tasks.spindle.cell import landmarks


def pose_for_tip(
    tip_m: tuple[float, float], theta_rad: float, compression_m: float = 0.0
) -> tuple[float, float, float]:
    """The spindle pose that puts the plunger tip at ``tip_m`` with heading ``theta_rad``."""
    d = landmarks().tip_offset_m - compression_m
    return (tip_m[0] + d * math.cos(theta_rad), tip_m[1] + d * math.sin(theta_rad), theta_rad)


@dataclass(frozen=True)
class Waypoint:
    """A target pose and how long to servo towards it (s)."""

    pose: tuple[float, float, float]
    duration_s: float
    gain_per_s: float = GAIN_PER_S


def reference_insertion(tilt_rad: float = 0.35) -> list[Waypoint]:
    """The insertion as a human does it, from a free start above the left recess."""
    marks = landmarks()
    face, bottom = marks.face_x_m, marks.recess_bottom_x_m
    plan = [
        Waypoint(pose_for_tip((face + 0.01, 0.09), tilt_rad), 0.2),
        Waypoint(pose_for_tip((face + 0.01, 0.0), tilt_rad), 1.0),  # in front of the recess
        Waypoint(pose_for_tip((face - 0.007, 0.0), tilt_rad), 1.0),  # tip into the recess
        Waypoint(pose_for_tip((bottom - 0.03, 0.0), tilt_rad), 1.0),  # push: compress
    ]
    for theta in np.linspace(tilt_rad, 0.0, 6)[1:]:  # swing about the tip, still pushing
        plan.append(Waypoint(pose_for_tip((bottom - 0.03, 0.0), float(theta)), 0.4))
    plan += [
        Waypoint((0.0, 0.0, 0.0), 1.5, 3.0),  # release: the plunger extends
        Waypoint((0.02, 0.0, 0.0), 1.0, 3.0),
    ]  # and pushes the far end home
    return plan


def segments(plan: Sequence[Waypoint], speed_m_s: float) -> list[Segment]:
    """The program as servo segments of the stage: fixed durations, ``speed_m_s`` the linear
    speed limit, the stage's force limits."""
    return [
        Segment(np.array(w.pose), speed_m_s, None, w.duration_s, w.duration_s, w.gain_per_s)
        for w in plan
    ]


def follow(
    world: PlanarWorld,
    plan: Sequence[Waypoint],
    on_sample: Callable[[PlanarSample], None] | None = None,
) -> PlanarSample:
    """Servo the stage through ``plan``; call ``on_sample`` at every physics step."""
    return follow_segments(world, segments(plan, float(world.max_velocity[0])), on_sample)

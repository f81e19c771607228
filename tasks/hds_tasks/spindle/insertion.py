"""The human's way in, as a waypoint program for the stage (DESIGN §6): put the plunger end into
its recess tilted, push to compress, swing the other end in line about the tip, and let the
plunger push it home. Used to check the cell and as the backbone of scripted demonstrations.

Waypoints are spindle poses ``(x_m, y_m, theta_rad)``; the stage follows each with a saturated
proportional velocity command for a given time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from hds_tasks.spindle.geometry import GAP_M, RECESS_DEPTH_M, plunger_tip_offset_m
from hds_tasks.spindle.scene import SpindleSample, SpindleScene

GAIN_PER_S = 5.0
MAX_VELOCITY = np.array([0.08, 0.08, 0.8])
"""Velocity limits of the stage: m/s, m/s, rad/s."""


def pose_for_tip(
    tip_m: tuple[float, float], theta_rad: float, compression_m: float = 0.0
) -> tuple[float, float, float]:
    """The spindle pose that puts the plunger tip at ``tip_m`` with heading ``theta_rad``."""
    d = plunger_tip_offset_m(compression_m)
    return (tip_m[0] + d * math.cos(theta_rad), tip_m[1] + d * math.sin(theta_rad), theta_rad)


@dataclass(frozen=True)
class Waypoint:
    """A target pose and how long to servo towards it (s)."""

    pose: tuple[float, float, float]
    duration_s: float
    gain_per_s: float = GAIN_PER_S


def reference_insertion(tilt_rad: float = 0.35) -> list[Waypoint]:
    """The insertion as a human does it, from a free start above the left recess."""
    face = -GAP_M / 2
    bottom = face - RECESS_DEPTH_M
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


def follow(
    scene: SpindleScene,
    plan: list[Waypoint],
    on_sample: Callable[[SpindleSample], None] | None = None,
) -> SpindleSample:
    """Servo the stage through ``plan``; call ``on_sample`` at every physics step."""
    sample = scene.sense()
    for waypoint in plan:
        target = np.array(waypoint.pose)
        for _ in range(round(waypoint.duration_s / scene.sim.dt_s)):
            pose = np.array([sample.pose.x_m, sample.pose.y_m, sample.pose.theta_rad])
            velocity = np.clip(waypoint.gain_per_s * (target - pose), -MAX_VELOCITY, MAX_VELOCITY)
            scene.command(velocity)
            scene.step()
            sample = scene.sense()
            if on_sample is not None:
                on_sample(sample)
    return sample

"""A scripted demonstrator standing in for the blindfolded human of paper 1.

Five strategies, each a waypoint program for the stage with human-like variation drawn from the
seed (speed, hesitations, small corrections of a millimetre or a degree):

- ``tilt-in``: the textbook way — plunger end into its recess tilted about 20°, push to compress,
  swing the far end in line, release;
- ``steep``: a steeper, slower entry with hesitations before the swing;
- ``wasteful-loop``: after compressing, it lifts the far end away and comes back before swinging
  — a loop through formations like the paper's 8-38-8;
- ``slide-in``: it finds the left support's front face first and slides the plunger tip along it
  into the recess;
- ``shallow``: a shallow entry whose swing only stays in contact because the demonstrator keeps
  pushing (the compressed plunger would otherwise throw the spindle off, like the paper's 27→33).

A demonstration is recorded as a :class:`~hds_tasks.planar.logs.PlanarLog` of the channels a
real cell records at 48 Hz — time, spindle pose, plunger compression (joint state), support
forces — plus, separately marked as ground truth for measuring the process monitor, the
simulator's contact formation.
"""

from __future__ import annotations

import difflib
from pathlib import Path

import numpy as np

from hds.errors import UnknownNameError
from hds.planar import Pose2
from hds_tasks.planar.logs import PlanarLog, record_on
from hds_tasks.spindle.cell import landmarks, world
from hds_tasks.spindle.insertion import Waypoint, follow, pose_for_tip

STRATEGIES = ("tilt-in", "steep", "wasteful-loop", "slide-in", "shallow")


def strategy_program(name: str, rng: np.random.Generator) -> list[Waypoint]:
    """The waypoint program of a strategy, with variation drawn from ``rng``."""
    marks = landmarks()
    face, bottom = marks.face_x_m, marks.recess_bottom_x_m
    speed = rng.uniform(0.8, 1.25)

    def wp(pose: tuple[float, float, float], duration_s: float, gain: float = 5.0) -> Waypoint:
        jitter = rng.normal(0.0, [0.0007, 0.0007, 0.01])
        return Waypoint(tuple(np.array(pose) + jitter), duration_s / speed, gain)

    def hesitate(pose: tuple[float, float, float]) -> list[Waypoint]:
        return [wp(pose, rng.uniform(0.2, 0.6))] if rng.random() < 0.6 else []

    tilt = {"tilt-in": 0.35, "steep": 0.5, "wasteful-loop": 0.35, "slide-in": 0.3, "shallow": 0.28}[
        name
    ] + rng.uniform(-0.03, 0.03)
    push_tip = (bottom - 0.03, 0.0)
    plan = [wp(pose_for_tip((face + 0.01, 0.09), tilt), 0.3)]
    if name == "slide-in":  # touch the front face above the recess, slide down along it
        plan += [
            wp(pose_for_tip((face + 0.002, 0.04), tilt), 1.0),
            wp(pose_for_tip((face - 0.002, 0.02), tilt), 0.8),
            wp(pose_for_tip((face - 0.003, 0.0), tilt), 0.8),
        ]
    else:
        plan += [wp(pose_for_tip((face + 0.01, 0.0), tilt), 1.0)]
    plan += [wp(pose_for_tip((face - 0.007, 0.0), tilt), 1.0 if name != "steep" else 1.6)]
    plan += [wp(pose_for_tip(push_tip, tilt), 1.0)]
    if name == "steep":
        plan += hesitate(pose_for_tip(push_tip, tilt)) + hesitate(pose_for_tip(push_tip, tilt))
    if name == "wasteful-loop":  # lift the far end away and come back: a loop
        plan += [
            wp(pose_for_tip(push_tip, tilt + 0.25), 0.6),
            wp(pose_for_tip(push_tip, tilt), 0.6),
        ]
    steps = 6 if name != "shallow" else 4
    for theta in np.linspace(tilt, 0.0, steps)[1:]:
        plan += [wp(pose_for_tip(push_tip, float(theta)), 0.4 if name != "steep" else 0.6)]
    plan += hesitate(pose_for_tip(push_tip, 0.0))
    plan += [
        Waypoint((0.0, 0.0, 0.0), 1.5 / speed, 3.0),
        Waypoint((0.02, 0.0, 0.0), 1.0, 3.0),
        Waypoint((0.015, 0.0, 0.0), 0.3, 3.0),
    ]
    return plan


def demonstrate(name: str, seed: int = 0) -> PlanarLog:
    """Record one demonstration of strategy ``name`` (randomised cell, seeded)."""
    if name not in STRATEGIES:
        close = difflib.get_close_matches(name, STRATEGIES, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise UnknownNameError(f"unknown strategy {name!r} (known: {', '.join(STRATEGIES)}){hint}")
    rng = np.random.default_rng([seed, STRATEGIES.index(name)])
    plan = strategy_program(name, rng)
    cell = world(seed, randomise=True)
    return record_on(
        cell,
        Pose2(*plan[0].pose),
        lambda keep: follow(cell, plan, keep),
        {"task": "spindle", "strategy": name, "seed": seed},
    )


def save(log: PlanarLog, out_dir: Path) -> Path:
    """Write a demonstration as ``STRATEGY-seedSEED.npz`` (+ ``.json``) in ``out_dir``."""
    return log.save(Path(out_dir) / f"{log.metadata['strategy']}-seed{log.metadata['seed']}")

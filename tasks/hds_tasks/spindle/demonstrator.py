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

A demonstration is recorded as a log of the channels a real cell records at 48 Hz — time, spindle
pose, plunger compression (joint state), support forces — plus, separately marked as ground truth
for measuring the process monitor, the simulator's contact formation. Files are written
atomically: ``NAME.npz`` with the arrays and ``NAME.json`` with metadata.
"""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from hds.errors import HdsError
from hds.io import read_log, write_log
from hds.planar import Pose2
from hds_tasks.spindle.geometry import GAP_M, RECESS_DEPTH_M
from hds_tasks.spindle.insertion import Waypoint, follow, pose_for_tip
from hds_tasks.spindle.scene import SpindleSample, SpindleScene

LOG_RATE_HZ = 48.0
STRATEGIES = ("tilt-in", "steep", "wasteful-loop", "slide-in", "shallow")

Array = NDArray[np.float64]


class SpindleLogError(HdsError, ValueError):
    """A spindle demonstration log is missing or malformed."""


@dataclass(frozen=True)
class SpindleLog:
    """One recorded demonstration."""

    time_s: Array
    pose: Array  # T × 3: x m, y m, θ rad
    compression_m: Array
    support_forces_n: Array  # T × 2: left, right
    truth: tuple[str, ...]  # ground-truth formation per sample (simulator only)
    metadata: dict[str, object]

    def samples(self) -> list[SpindleSample]:
        return [
            SpindleSample(
                float(t),
                Pose2(*map(float, p)),
                float(q),
                {"left": float(f[0]), "right": float(f[1])},
            )
            for t, p, q, f in zip(
                self.time_s, self.pose, self.compression_m, self.support_forces_n, strict=True
            )
        ]

    def save(self, base: str | os.PathLike[str]) -> Path:
        meta = {
            **self.metadata,
            "format": "hds-spindle-log",
            "version": 1,
            "channels": ["time_s", "pose", "compression_m", "support_forces_n"],
            "ground_truth": "truth (simulator contact list; not a sensor channel)",
        }
        meta.pop("source", None)
        arrays = {
            "time_s": self.time_s,
            "pose": self.pose,
            "compression_m": self.compression_m,
            "support_forces_n": self.support_forces_n,
            "truth": np.array(self.truth),
        }
        return write_log(base, arrays, meta)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> SpindleLog:
        npz = Path(path)
        arrays, metadata = read_log(
            npz, ("time_s", "pose", "compression_m", "support_forces_n"), SpindleLogError
        )
        samples = len(arrays["time_s"])
        shapes = {
            "pose": (samples, 3),
            "compression_m": (samples,),
            "support_forces_n": (samples, 2),
        }
        for key, shape in shapes.items():
            if arrays[key].shape != shape:
                raise SpindleLogError(f"{npz}: {key} is {arrays[key].shape}, expected {shape}")
        if samples < 2 or not np.all(np.diff(arrays["time_s"]) > 0):
            raise SpindleLogError(f"{npz}: time_s must hold 2 or more increasing times")
        truth = tuple(str(t) for t in arrays.get("truth", np.array([""] * samples)))
        return cls(
            arrays["time_s"].astype(float),
            arrays["pose"].astype(float),
            arrays["compression_m"].astype(float),
            arrays["support_forces_n"].astype(float),
            truth,
            metadata,
        )


def strategy_program(name: str, rng: np.random.Generator) -> list[Waypoint]:
    """The waypoint program of a strategy, with variation drawn from ``rng``."""
    face = -GAP_M / 2
    bottom = face - RECESS_DEPTH_M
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


def demonstrate(name: str, seed: int = 0) -> SpindleLog:
    """Record one demonstration of strategy ``name`` (randomised cell, seeded)."""
    if name not in STRATEGIES:
        close = difflib.get_close_matches(name, STRATEGIES, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise SpindleLogError(f"unknown strategy {name!r} (known: {', '.join(STRATEGIES)}){hint}")
    scene = SpindleScene(seed=seed, randomise=True)
    try:
        rng = np.random.default_rng([seed, STRATEGIES.index(name)])
        plan = strategy_program(name, rng)
        scene.reset(Pose2(*plan[0].pose))
        every = max(1, round(1 / LOG_RATE_HZ / scene.sim.dt_s))
        rows: list[tuple[SpindleSample, str]] = []
        count = [0]

        def record(sample: SpindleSample) -> None:
            count[0] += 1
            if count[0] % every == 0:
                rows.append((sample, str(scene.ground_truth_formation(sample))))

        follow(scene, plan, record)
        friction = scene.friction
        offsets = scene.support_offsets_m
    finally:
        scene.close()
    return SpindleLog(
        np.array([s.time_s for s, _ in rows]),
        np.array([[s.pose.x_m, s.pose.y_m, s.pose.theta_rad] for s, _ in rows]),
        np.array([s.compression_m for s, _ in rows]),
        np.array([[s.support_forces_n["left"], s.support_forces_n["right"]] for s, _ in rows]),
        tuple(t for _, t in rows),
        {
            "task": "spindle",
            "strategy": name,
            "seed": seed,
            "rate_hz": LOG_RATE_HZ,
            "friction": friction,
            "support_offsets_m": offsets,
        },
    )

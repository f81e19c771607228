"""Demonstration logs of a planar cell: the channels a real cell records at ``LOG_RATE_HZ`` —
time, moving-part pose, compliant-joint compression, the horizontal force on every fixed part's
sensor — plus, marked as ground truth for measuring ψ, the simulator's contact formation.

A log is ``NAME.npz`` (arrays) and ``NAME.json`` (metadata: the fixed parts' names in the force
columns' order, their placement in the recording cell, the seed, and a digest of the scene and
the waypoints it was recorded from), each written atomically.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from hds.errors import HdsError
from hds.io import read_log, write_log
from hds.planar import Pose2
from hds_tasks.planar.cell import Array, PlanarSample

if TYPE_CHECKING:
    from hds_tasks.planar.world import PlanarWorld

LOG_RATE_HZ = 48.0
FORMAT = "hds-planar-log"


class PlanarLogError(HdsError, ValueError):
    """A planar demonstration log is missing, malformed or stale."""


@dataclass(frozen=True)
class PlanarLog:
    """One recorded demonstration."""

    time_s: Array
    pose: Array  # T × 3: x m, y m, θ rad
    compression_m: Array  # T
    forces_n: Array  # T × P × 2: (fx, fy) on each fixed part's sensor
    truth: tuple[str, ...]  # ground-truth formation per sample (simulator only)
    metadata: dict[str, object]

    @property
    def part_names(self) -> list[str]:
        parts = self.metadata["parts"]
        if not isinstance(parts, list):  # checked on load
            raise PlanarLogError("the log's metadata 'parts' is not a list of names")
        return [str(name) for name in parts]

    @property
    def offsets_m(self) -> dict[str, list[float]] | None:
        placement = self.metadata.get("placement_m")
        if placement is None:
            return None
        if not isinstance(placement, dict):
            raise PlanarLogError("the log's metadata 'placement_m' is not a mapping of parts")
        return {str(name): [float(v) for v in offset] for name, offset in placement.items()}

    def samples(self) -> list[PlanarSample]:
        names = self.part_names
        return [
            PlanarSample(
                float(t),
                Pose2(*map(float, p)),
                float(q),
                {name: (float(f[k][0]), float(f[k][1])) for k, name in enumerate(names)},
            )
            for t, p, q, f in zip(
                self.time_s, self.pose, self.compression_m, self.forces_n, strict=True
            )
        ]

    def save(self, base: str | os.PathLike[str]) -> Path:
        meta = {
            **self.metadata,
            "format": FORMAT,
            "version": 1,
            "channels": ["time_s", "pose", "compression_m", "forces_n"],
            "ground_truth": "truth (simulator contact list; not a sensor channel)",
        }
        meta.pop("source", None)
        arrays = {
            "time_s": self.time_s,
            "pose": self.pose,
            "compression_m": self.compression_m,
            "forces_n": self.forces_n,
            "truth": np.array(self.truth),
        }
        return write_log(base, arrays, meta)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> PlanarLog:
        npz = Path(path)
        arrays, metadata = read_log(
            npz, ("time_s", "pose", "compression_m", "forces_n"), PlanarLogError
        )
        if not isinstance(metadata.get("parts"), list):
            raise PlanarLogError(
                f"{npz}: its metadata ({npz.with_suffix('.json').name}) does not name the fixed "
                "parts of the force columns; record it again with hds demonstrate"
            )
        if arrays["time_s"].ndim != 1:
            raise PlanarLogError(
                f"{npz}: time_s is {arrays['time_s'].shape}, expected one time per sample"
            )
        placement = metadata.get("placement_m")
        if placement is not None and not (
            isinstance(placement, dict)
            and all(
                isinstance(offset, list)
                and len(offset) in (2, 3)
                and all(isinstance(v, int | float) and math.isfinite(v) for v in offset)
                for offset in placement.values()
            )
        ):
            raise PlanarLogError(
                f"{npz}: its metadata's placement_m must map each fixed part to [dx, dy] or "
                "[dx, dy, dθ] (finite numbers); record it again with hds demonstrate"
            )
        samples = len(arrays["time_s"])
        shapes = {
            "pose": (samples, 3),
            "compression_m": (samples,),
            "forces_n": (samples, len(metadata["parts"]), 2),
        }
        for key, shape in shapes.items():
            if arrays[key].shape != shape:
                raise PlanarLogError(f"{npz}: {key} is {arrays[key].shape}, expected {shape}")
        if samples < 2 or not np.all(np.diff(arrays["time_s"]) > 0):
            raise PlanarLogError(f"{npz}: time_s must hold 2 or more increasing times")
        truth_array = arrays.get("truth", np.array([""] * samples))
        if truth_array.shape != (samples,):
            raise PlanarLogError(
                f"{npz}: truth is {truth_array.shape}, expected ({samples},) (one formation "
                "label per sample)"
            )
        truth = tuple(str(t) for t in truth_array)
        return cls(
            arrays["time_s"].astype(float),
            arrays["pose"].astype(float),
            arrays["compression_m"].astype(float),
            arrays["forces_n"].astype(float),
            truth,
            metadata,
        )


def log_digest(name: str, log: PlanarLog) -> str:
    """SHA-256 of a loaded log's content under ``name``: its channels, the simulator's ground
    truth and its metadata (what a cache of anything computed from it is keyed by)."""
    hasher = hashlib.sha256(name.encode())
    for channel in (log.time_s, log.pose, log.compression_m, log.forces_n):
        hasher.update(np.ascontiguousarray(channel, dtype=np.float64).tobytes())
    hasher.update("\0".join(log.truth).encode())
    hasher.update(json.dumps(log.metadata, sort_keys=True, default=str).encode())
    return hasher.hexdigest()


def record_on(
    world: PlanarWorld,
    start: Pose2,
    drive: Callable[[Callable[[PlanarSample], None]], object],
    metadata: Mapping[str, object],
) -> PlanarLog:
    """Record a demonstration on ``world``: reset it to ``start``, call ``drive(on_sample)``
    (which moves the stage and calls ``on_sample`` after every physics step) and keep every
    sample at ``LOG_RATE_HZ`` with the simulator's formation as ground truth. The metadata
    gets the fixed parts' names, their placement in this cell and its friction. Closes
    ``world``."""
    try:
        world.reset(start)
        every = max(1, round(1 / LOG_RATE_HZ / world.sim.dt_s))
        first = world.sense()
        rows: list[tuple[PlanarSample, str]] = [(first, str(world.ground_truth_formation(first)))]
        count = [0]

        def keep(sample: PlanarSample) -> None:
            count[0] += 1
            if count[0] % every == 0:
                rows.append((sample, str(world.ground_truth_formation(sample))))

        drive(keep)
        placement, friction = world.offsets_m(), world.friction
    finally:
        world.close()
    names = [part.name for part in world.scene.fixed]
    samples = [sample for sample, _ in rows]
    return PlanarLog(
        np.array([s.time_s for s in samples]),
        np.array([s.pose_vector() for s in samples]),
        np.array([s.compression_m for s in samples]),
        np.array([[s.forces_n[name] for name in names] for s in samples]),
        tuple(truth for _, truth in rows),
        {
            **metadata,
            "rate_hz": LOG_RATE_HZ,
            "friction": friction,
            "parts": names,
            "placement_m": placement,
        },
    )

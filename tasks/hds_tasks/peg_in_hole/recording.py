"""Joint-state logs, like a ROS ``/joint_states`` topic: files, validation and ROS bag import.

A log is two files written atomically: ``NAME.npz`` with ``time_s`` (T), ``position`` (T × J,
rad), ``velocity`` (T × J, rad/s), ``effort`` (T × J, N·m) and ``names`` (J), and ``NAME.json``
with metadata (task, strategy, seed, hole position, rates). :func:`read_bag` imports the
``/joint_states`` messages of a ROS 1 bag or a ROS 2 bag folder with the ``rosbags`` package.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, cast

import numpy as np
from numpy.typing import NDArray

from hds.errors import HdsError
from hds.io import read_log, write_log

Array = NDArray[np.float64]


class DemonstrationFileError(HdsError, ValueError):
    """A demonstration log is missing, malformed or inconsistent."""


@dataclass(frozen=True)
class JointStateLog:
    """Sampled joint states of one demonstration."""

    names: tuple[str, ...]
    time_s: Array
    position: Array
    velocity: Array
    effort: Array
    metadata: Mapping[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        where = self.metadata.get("source", "log")
        samples = len(self.time_s)
        if samples < 3:
            raise DemonstrationFileError(f"{where}: {samples} samples; a log needs at least 3")
        for name in ("position", "velocity", "effort"):
            array = getattr(self, name)
            if array.shape != (samples, len(self.names)):
                raise DemonstrationFileError(
                    f"{where}: {name} is {array.shape}, expected ({samples}, {len(self.names)}) "
                    "(one row per sample, one column per joint)"
                )
            if not np.all(np.isfinite(array)):
                raise DemonstrationFileError(f"{where}: {name} holds NaN or infinite values")
        if not np.all(np.diff(self.time_s) > 0):
            raise DemonstrationFileError(f"{where}: time_s must increase strictly")

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])

    def select(self, names: Sequence[str]) -> JointStateLog:
        """The same log with joints in the order of ``names``."""
        missing = [n for n in names if n not in self.names]
        if missing:
            raise DemonstrationFileError(
                f"{self.metadata.get('source', 'log')}: joints {missing} are not in the log "
                f"(it has {list(self.names)})"
            )
        index = [self.names.index(n) for n in names]
        return JointStateLog(
            tuple(names),
            self.time_s,
            self.position[:, index],
            self.velocity[:, index],
            self.effort[:, index],
            self.metadata,
        )

    def save(self, path_without_suffix: str | os.PathLike[str]) -> Path:
        """Write ``NAME.npz`` and ``NAME.json`` atomically; return the ``.npz`` path."""
        meta = {
            **self.metadata,
            "format": "hds-joint-states",
            "version": 1,
            "joints": list(self.names),
            "samples": len(self.time_s),
        }
        meta.pop("source", None)
        arrays = {
            "time_s": self.time_s,
            "position": self.position,
            "velocity": self.velocity,
            "effort": self.effort,
            "names": np.array(self.names),
        }
        return write_log(path_without_suffix, arrays, meta)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> JointStateLog:
        """Read a log written by :meth:`save` (give the ``.npz``); errors name the file."""
        arrays, metadata = read_log(
            path,
            ("time_s", "position", "velocity", "effort", "names"),
            DemonstrationFileError,
            text=("names",),
        )
        times, names = arrays["time_s"], arrays["names"]
        if times.ndim != 1 or names.ndim != 1:
            raise DemonstrationFileError(
                f"{path}: time_s {times.shape} and names {names.shape} must be one-dimensional"
            )
        for key in ("position", "velocity", "effort"):
            if arrays[key].shape != (len(times), len(names)):
                raise DemonstrationFileError(
                    f"{path}: {key} is {arrays[key].shape}, expected "
                    f"{(len(times), len(names))} (one row per time, one column per joint)"
                )
        return cls(
            tuple(str(n) for n in arrays["names"]),
            arrays["time_s"].astype(np.float64),
            arrays["position"].astype(np.float64),
            arrays["velocity"].astype(np.float64),
            arrays["effort"].astype(np.float64),
            metadata,
        )


class _Stamp(Protocol):
    sec: int
    nanosec: int


class _Header(Protocol):
    stamp: _Stamp


class _JointState(Protocol):
    """What :func:`read_bag` reads of a ``sensor_msgs/msg/JointState`` message."""

    header: _Header
    name: Sequence[str]
    position: Sequence[float]
    velocity: Sequence[float]
    effort: Sequence[float]


def read_bag(path: str | os.PathLike[str], topic: str = "/joint_states") -> JointStateLog:
    """Import ``sensor_msgs/JointState`` messages of ``topic`` from a ROS 1 or ROS 2 bag, timed
    by their header stamps (which must increase). Not resampled: a DMP is learned on the log's
    own times, so an uneven or lower rate is kept as recorded."""
    from rosbags.highlevel import AnyReader

    from hds.bags import unsorted_stamp

    bag = Path(path)
    if not bag.exists():
        raise DemonstrationFileError(f"{bag}: no such bag")
    times, positions, velocities, efforts = [], [], [], []
    names: tuple[str, ...] | None = None
    try:
        with AnyReader([bag]) as reader:
            connections = [c for c in reader.connections if c.topic == topic]
            if not connections:
                topics = sorted({c.topic for c in reader.connections})
                raise DemonstrationFileError(f"{bag}: no topic {topic!r} (topics: {topics})")
            for connection, _, raw in reader.messages(connections=connections):
                # rosbags types a message as object; the topic carries sensor_msgs/JointState
                message = cast("_JointState", reader.deserialize(raw, connection.msgtype))
                stamp = message.header.stamp
                these = tuple(message.name)
                names = names or these
                if these != names:
                    raise DemonstrationFileError(f"{bag}: joint names change between messages")
                times.append(stamp.sec + stamp.nanosec * 1e-9)
                positions.append(np.asarray(message.position, dtype=np.float64))
                count = len(these)
                velocities.append(
                    np.asarray(message.velocity, dtype=np.float64)
                    if len(message.velocity)
                    else np.zeros(count)
                )
                efforts.append(
                    np.asarray(message.effort, dtype=np.float64)
                    if len(message.effort)
                    else np.zeros(count)
                )
    except DemonstrationFileError:
        raise
    except Exception as error:  # rosbags raises many kinds for damaged bags
        raise DemonstrationFileError(f"{bag}: cannot read the bag: {error}") from None
    if names is None:
        raise DemonstrationFileError(f"{bag}: topic {topic!r} has no messages")
    time_s = np.array(times)
    unsorted = unsorted_stamp(time_s, f"{bag}: topic {topic}")
    if unsorted is not None:
        raise DemonstrationFileError(unsorted)
    return JointStateLog(
        names,
        time_s - time_s[0],
        np.array(positions),
        np.array(velocities),
        np.array(efforts),
        {"source": str(bag), "topic": topic},
    )

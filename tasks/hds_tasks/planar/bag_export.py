"""A planar task's demonstrations and recorded trials as a ROS 2 bag (MCAP), for Foxglove, rviz
and the bag import (:mod:`hds_tasks.planar.bag_log`).

Every log is written one after another in time (1 s apart), each on its own topics:

- ``NS/pose`` (``PoseStamped``, cell frame ``world``) and the tf frame ``NS/moving`` it moves;
- ``NS/wrench/PART`` (``WrenchStamped``): the load on each fixed part's sensor;
- ``NS/joint_states`` (``JointState``): the compliant joint's compression, which also moves the
  tf frame ``NS/moving/COMPLIANT``;
- ``/tf_static``: each fixed part's frame ``NS/part/PART``, its placement in the cell;
- ``NS/cell`` (``MarkerArray``): every part's outline in its frame, so the scene draws itself.

A demonstration's namespace ``NS`` is ``/demo/NAME``; the report it returns is the task file's
``demonstrations:`` entries that import the bag back. A trial's is ``/hds``, shared by all
trials so that a viewer plays them in turn, with the hybrid system's discrete side beside it:
``/hds/state`` (``String``: the automaton state γ, on each change), ``/hds/event`` (``String``,
JSON: the formation ψ reported and the planned next event τ_d), ``/hds/path`` (the planned
state path ξ gave, as JSON, at the trial's start) and ``/hds/trial`` (the trial's name and
outcome as JSON, at its start).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hds.mcap_bag import Color, McapBag, Outline
from hds.spec.models import JointSpec, TfPairSpec, TopicMapSpec
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import Array, placement
from hds_tasks.planar.logs import PlanarLog

CELL_FRAME = "world"
GAP_S = 1.0
"""The pause between two logs in the bag's time line."""
START_S = 1.0
"""The first stamp (a stamp of 0 reads as 'not stamped' in ROS tools)."""
FIXED_COLOR: Color = (0.55, 0.57, 0.62, 1.0)
MOVING_COLOR: Color = (0.18, 0.45, 0.85, 1.0)
COMPLIANT_COLOR: Color = (0.95, 0.55, 0.15, 1.0)


def topic_name(text: str) -> str:
    """``text`` as one ROS name token: letters, digits and ``_``, not starting with a digit."""
    token = re.sub(r"[^A-Za-z0-9_]", "_", text)
    return token if token[:1].isalpha() else f"n_{token}"


def _planar_pose(x: float, y: float, theta: float) -> list[float]:
    return [x, y, 0.0, 0.0, 0.0, math.sin(theta / 2), math.cos(theta / 2)]


class _Channels:
    """The sensor channels of one log, as :class:`PlanarLog` holds them."""

    def __init__(
        self,
        time_s: Array,
        pose: Array,
        compression_m: Array,
        forces_n: Array,
        parts: Sequence[str],
        offsets_m: dict[str, list[float]] | None,
    ) -> None:
        self.time_s, self.pose, self.compression_m = time_s, pose, compression_m
        self.forces_n, self.parts, self.offsets_m = forces_n, list(parts), offsets_m or {}

    @classmethod
    def of(cls, log: PlanarLog) -> _Channels:
        return cls(
            log.time_s, log.pose, log.compression_m, log.forces_n, log.part_names, log.offsets_m
        )


def _write_channels(
    bag: McapBag, scene: SceneSpec, namespace: str, channels: _Channels, start_s: float
) -> TopicMapSpec:
    """Write one log's channels from ``start_s``; the topic map that reads them back."""
    frame = namespace.strip("/")
    moving = f"{frame}/moving"
    compliant = scene.moving.compliant
    fixed = {part.name: part for part in scene.fixed}
    stamps = start_s + channels.time_s - channels.time_s[0]
    placements = []
    for name in channels.parts:
        offset = channels.offsets_m.get(name, [0.0, 0.0])
        where = placement(fixed[name].vertices, offset)
        placements.append(
            (
                CELL_FRAME,
                f"{frame}/part/{name}",
                _planar_pose(where.x_m, where.y_m, where.theta_rad),
            )
        )
    bag.transforms(float(stamps[0]), placements, static=True)
    outlines = [
        Outline(name, f"{frame}/part/{name}", fixed[name].vertices, FIXED_COLOR)
        for name in channels.parts
    ]
    outlines.append(Outline(scene.moving.name, moving, scene.moving.vertices, MOVING_COLOR))
    if compliant is not None:
        outlines.append(
            Outline(
                compliant.name,
                f"{moving}/{compliant.name}",
                compliant.vertices,
                COMPLIANT_COLOR,
            )
        )
    bag.outlines(f"{namespace}/cell", float(stamps[0]), outlines)
    axis = np.zeros(2) if compliant is None else np.asarray(compliant.axis, dtype=float)
    for k, stamp in enumerate(stamps):
        x, y, theta = (float(v) for v in channels.pose[k])
        pose = _planar_pose(x, y, theta)
        bag.pose(f"{namespace}/pose", float(stamp), CELL_FRAME, pose)
        frames = [(CELL_FRAME, moving, pose)]
        for index, name in enumerate(channels.parts):
            force = channels.forces_n[k, index]
            bag.wrench(
                f"{namespace}/wrench/{topic_name(name)}",
                float(stamp),
                CELL_FRAME,
                (float(force[0]), float(force[1]), 0.0),
            )
        if compliant is not None:
            compression = float(channels.compression_m[k])
            bag.joints(f"{namespace}/joint_states", float(stamp), [compliant.name], [compression])
            shift = axis * compression
            frames.append((moving, f"{moving}/{compliant.name}", [*shift, 0.0, 0.0, 0.0, 0.0, 1.0]))
        bag.transforms(float(stamp), frames)
    return TopicMapSpec(
        pose=f"{namespace}/pose",
        wrench={name: f"{namespace}/wrench/{topic_name(name)}" for name in channels.parts},
        compliant=None
        if compliant is None
        else JointSpec(topic=f"{namespace}/joint_states", joint=compliant.name),
        placement={
            name: TfPairSpec(tf=(CELL_FRAME, f"{frame}/part/{name}")) for name in channels.parts
        },
    )


def export_logs(
    scene: SceneSpec, logs: Sequence[tuple[str, PlanarLog]], out: Path, log_name: str
) -> str:
    """Write demonstration ``logs`` (name, log) to ``out``; the ``demonstrations:`` entries of
    a task file that import them (``log: log_name``), as YAML."""
    import yaml

    entries = []
    with McapBag(out) as bag:
        start = START_S
        for name, log in logs:
            topics = _write_channels(
                bag, scene, f"/demo/{topic_name(name)}", _Channels.of(log), start
            )
            start += float(log.time_s[-1] - log.time_s[0]) + GAP_S
            entries.append(
                {
                    "name": name,
                    "log": log_name,
                    "topics": topics.model_dump(mode="json", exclude_none=True),
                }
            )
    return yaml.safe_dump(
        {"demonstrations": entries}, sort_keys=False, width=100, default_flow_style=None
    )


def export_trials(scene: SceneSpec, recordings: Sequence[Path], out: Path) -> list[list[str]]:
    """Write recorded trials (their ``.npz``) to ``out``, one after another on ``/hds``; the
    states each visited, as written on ``/hds/state``."""
    from hds.experiments import read_recording
    from hds_tasks.planar.trial_record import SENSOR_CHANNELS, TRACE_CHANNELS

    visited = []
    with McapBag(out) as bag:
        start = START_S
        for path in recordings:
            recording = read_recording(
                path,
                (*SENSOR_CHANNELS, *TRACE_CHANNELS),
                text=("trace_state", "trace_event", "trace_desired"),
            )
            arrays, metadata = recording.arrays, recording.metadata
            time_s = np.asarray(arrays["time_s"], dtype=float)
            origin = float(time_s[0])
            channels = _Channels(
                time_s,
                np.asarray(arrays["pose"], dtype=float),
                np.asarray(arrays["compression_m"], dtype=float),
                np.asarray(arrays["forces_n"], dtype=float),
                [str(p) for p in metadata.get("parts", [])],
                metadata.get("placement_m"),
            )
            bag.text(
                "/hds/trial",
                start,
                json.dumps({"name": recording.name, "outcome": metadata.get("outcome")}),
            )
            planned = metadata.get("planned")
            if isinstance(planned, list):
                bag.text("/hds/path", start, json.dumps(planned))
            _write_channels(bag, scene, "/hds", channels, start)
            states = _write_trace(bag, arrays, start - origin)
            visited.append(states)
            start += float(time_s[-1] - origin) + GAP_S
    return visited


def _write_trace(bag: McapBag, arrays: Mapping[str, NDArray[Any]], shift_s: float) -> list[str]:
    """``/hds/state`` on every change of γ and ``/hds/event`` on every change of the formation
    reported or the desired event; the states in order."""
    states: list[str] = []
    last_event: tuple[str, str] | None = None
    formation = ""
    for time_s, state, event, desired in zip(
        arrays["trace_time_s"],
        arrays["trace_state"],
        arrays["trace_event"],
        arrays["trace_desired"],
        strict=True,
    ):
        stamp = float(time_s) + shift_s
        if not states or states[-1] != str(state):
            states.append(str(state))
            bag.text("/hds/state", stamp, str(state))
        formation = str(event) or formation
        if (formation, str(desired)) != last_event:
            last_event = (formation, str(desired))
            bag.text(
                "/hds/event",
                stamp,
                json.dumps({"formation": formation, "next": str(desired) or None}),
            )
    return states

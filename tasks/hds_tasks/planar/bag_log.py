"""A planar demonstration log from a ROS bag: the channels of :class:`~hds_tasks.planar.logs.
PlanarLog` read by a demonstration's topic map (:func:`hds.bags.read_topic_map`).

The moving part's pose gives x, y and the heading θ (its rotation about z); each fixed part's
``WrenchStamped`` gives the force (fx, fy) on its sensor, in the cell's frame; the compliant
joint's ``JointState`` position is the compression; each fixed part's placement frame, if
mapped, is its placement error. Stamps come from the headers and every channel is resampled at
``LOG_RATE_HZ``. A gap the monitor cannot bridge is one longer than the
``DEBOUNCE_SAMPLES`` samples in which ψ confirms a state: a state that short would be missed.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hds.bags import BagChannels, BagError, read_topic_map
from hds.debounce import DEBOUNCE_SAMPLES
from hds.spec.models import TopicMapSpec
from hds.spec.scene import SceneSpec
from hds_tasks.planar.cell import Array, centroid
from hds_tasks.planar.logs import LOG_RATE_HZ, PlanarLog

MAX_GAP_S = DEBOUNCE_SAMPLES / LOG_RATE_HZ
"""The longest gap between two messages of a topic that ψ's debouncing bridges."""


def _headings(quaternions: Array) -> Array:
    from scipy.spatial.transform import Rotation

    return np.unwrap(Rotation.from_quat(quaternions).as_euler("ZYX")[:, 0])


def _wrench_topics(topics: TopicMapSpec, scene: SceneSpec, source: str) -> None:
    names = [part.name for part in scene.fixed]
    wrench = topics.wrench
    if wrench is None:
        raise BagError(
            f"{source}: the topic map has no 'wrench'; map each fixed part's force sensor "
            f"({', '.join(names)}) to its WrenchStamped topic: wrench: {{PART: TOPIC}}",
            ("wrench",),
        )
    if isinstance(wrench, str):
        if len(names) != 1:
            raise BagError(
                f"{source}: one wrench topic cannot tell which of the {len(names)} fixed parts "
                f"({', '.join(names)}) is touched; map one WrenchStamped topic per part: "
                "wrench: {PART: TOPIC}",
                ("wrench",),
            )
        return
    unknown = sorted(set(wrench) - set(names))
    missing = [name for name in names if name not in wrench]
    if unknown or missing:
        raise BagError(
            f"{source}: the wrench map must name every fixed part of the scene once ("
            f"{', '.join(names)}); "
            + "; ".join(
                text
                for text in (
                    unknown and f"not a fixed part: {', '.join(unknown)}",
                    missing and f"missing: {', '.join(missing)}",
                )
                if text
            ),
            ("wrench", (unknown or missing)[0]),
        )


def _offset(scene: SceneSpec, name: str, pose: Array) -> list[float]:
    """A fixed part's placement frame (7 pose values) as its offset ``[dx, dy, dθ]`` about its
    centroid (:func:`~hds_tasks.planar.cell.placement` inverted)."""
    theta = float(_headings(pose[None, 3:7])[0])
    part = next(part for part in scene.fixed if part.name == name)
    cx, cy = (float(v) for v in centroid(part.vertices))
    c, s = math.cos(theta), math.sin(theta)
    dx = float(pose[0]) - cx + (c * cx - s * cy)
    dy = float(pose[1]) - cy + (s * cx + c * cy)
    return [dx, dy, theta]


def planar_log(bag: Path, topics: TopicMapSpec, scene: SceneSpec, name: str) -> PlanarLog:
    """The demonstration ``name`` recorded in ``bag`` as a planar log of ``scene``."""
    source = str(bag)
    if topics.pose is None:
        raise BagError(
            f"{source}: the topic map has no 'pose'; map the moving part's pose to a "
            "PoseStamped topic or a tf frame pair {tf: [CELL_FRAME, PART_FRAME]}",
            ("pose",),
        )
    _wrench_topics(topics, scene, source)
    if scene.moving.compliant is not None and topics.compliant is None:
        raise BagError(
            f"{source}: the moving part has a compliant joint ({scene.moving.compliant.name}); "
            "map its JointState topic: compliant: {topic: TOPIC, joint: NAME}",
            ("compliant",),
        )
    unknown = sorted(set(topics.placement or {}) - {part.name for part in scene.fixed})
    if unknown:
        raise BagError(
            f"{source}: placement names {', '.join(unknown)}, not a fixed part of the scene",
            ("placement", unknown[0]),
        )
    channels = read_topic_map(bag, topics, LOG_RATE_HZ, MAX_GAP_S)
    return _as_log(channels, scene, name)


def _as_log(channels: BagChannels, scene: SceneSpec, name: str) -> PlanarLog:
    if channels.pose is None:  # checked above: the map has a pose
        raise BagError(f"{channels.source}: no pose read", ("pose",))
    count = len(channels.time_s)
    names = [part.name for part in scene.fixed]
    single = channels.wrenches.get("")
    forces = np.stack(
        [(single if single is not None else channels.wrenches[part])[:, :2] for part in names],
        axis=1,
    )
    compression = np.zeros(count) if channels.compliant is None else channels.compliant
    pose = np.column_stack([channels.pose[:, :2], _headings(channels.pose[:, 3:7])])
    placement = {part: _offset(scene, part, frame) for part, frame in channels.placement.items()}
    return PlanarLog(
        channels.time_s,
        pose,
        compression,
        forces,
        ("",) * count,
        {
            "demonstration": name,
            "source": channels.source,
            "rate_hz": LOG_RATE_HZ,
            "parts": names,
            "bag_start_stamp_s": channels.start_stamp_s,
            **({"placement_m": placement} if placement else {}),
        },
    )

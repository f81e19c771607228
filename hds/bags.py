"""Demonstration channels from ROS 1 and ROS 2 bags (read with ``rosbags``), by a topic map.

A task file's demonstration names its bag as ``log:`` and maps each channel to a topic
(:class:`~hds.spec.models.TopicMapSpec`): the moving part's pose (``geometry_msgs/PoseStamped``
or a tf frame pair), wrenches (``geometry_msgs/WrenchStamped``), joints
(``sensor_msgs/JointState``) and the fixed parts' placement (tf frames). :func:`read_topic_map`
reads them with the stamps of their message headers, checks every topic (there, of the expected
type, stamps increasing, no gap the monitor cannot bridge) and resamples all of them onto one
grid at the monitor's rate over the span every channel covers. Any problem is a
:class:`BagError` that names the topic, where it sits in the topic map, and the fix; nothing is
returned half-read.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from hds.errors import HdsError

if TYPE_CHECKING:
    from scipy.spatial.transform import Rotation

    from hds.spec.models import TopicMapSpec

Array = NDArray[np.float64]
POSE = "geometry_msgs/msg/PoseStamped"
WRENCH = "geometry_msgs/msg/WrenchStamped"
JOINT_STATE = "sensor_msgs/msg/JointState"
TF = "tf2_msgs/msg/TFMessage"
TF_TOPICS = ("/tf", "/tf_static")


class BagError(HdsError, ValueError):
    """A bag, or a topic of it, that cannot give a demonstration's channel; ``where`` is the
    channel's place in the topic map (``("wrench", "left")``, empty for the bag itself)."""

    def __init__(self, message: str, where: tuple[str, ...] = ()) -> None:
        super().__init__(message)
        self.where = where


def is_bag(path: Path) -> bool:
    """Whether ``path`` is a ROS bag: a ROS 1 ``.bag``, a ROS 2 ``.mcap`` / ``.db3`` file, or a
    ROS 2 bag folder (with its ``metadata.yaml``)."""
    from hds.spec.models import is_bag_log

    if path.is_dir():
        return (path / "metadata.yaml").is_file()
    return is_bag_log(path.name)


@dataclass
class _Series:
    """One topic's messages: header stamps (s) and a row of values per message."""

    topic: str
    where: tuple[str, ...]
    is_pose: bool
    """Rows are poses (position and quaternion), interpolated by slerp."""
    stamps: list[float] = field(default_factory=list)
    rows: list[list[float]] = field(default_factory=list)

    def arrays(self) -> tuple[Array, Array]:
        return np.asarray(self.stamps, dtype=float), np.asarray(self.rows, dtype=float)


@dataclass(frozen=True)
class BagChannels:
    """A demonstration's channels resampled onto one grid at the monitor's rate."""

    time_s: Array
    """Grid times from 0 (the first instant every channel covers)."""
    start_stamp_s: float
    """The header stamp of ``time_s[0]``."""
    pose: Array | None
    """T × 7: position x, y, z (m) and orientation quaternion x, y, z, w."""
    wrenches: dict[str, Array]
    """T × 6 per wrench channel (force N, torque N·m); the key is the part ('' for one sensor)."""
    compliant: Array | None
    """T: the compliant joint's position."""
    placement: dict[str, Array]
    """Per fixed part, its frame's pose (7 values as ``pose``) at the grid's start."""
    source: str


def _stamp(message: Any) -> float:
    stamp = message.header.stamp
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)


def _pose_row(position: Any, orientation: Any) -> list[float]:
    return [
        float(position.x),
        float(position.y),
        float(position.z),
        float(orientation.x),
        float(orientation.y),
        float(orientation.z),
        float(orientation.w),
    ]


@dataclass(frozen=True)
class _Request:
    """A topic wanted: its message type, where it sits in the topic map, and for a joint
    state the joint's name (None: the message's only joint)."""

    topic: str
    msgtype: str
    where: tuple[str, ...]
    joint: str | None = None


def _requests(topics: TopicMapSpec) -> list[_Request]:
    from hds.spec.models import JointSpec

    found = []
    if isinstance(topics.pose, str):
        found.append(_Request(topics.pose, POSE, ("pose",)))
    wrench = topics.wrench
    if isinstance(wrench, str):
        found.append(_Request(wrench, WRENCH, ("wrench",)))
    elif wrench is not None:
        found.extend(_Request(t, WRENCH, ("wrench", part)) for part, t in wrench.items())
    if isinstance(topics.compliant, JointSpec):
        found.append(
            _Request(topics.compliant.topic, JOINT_STATE, ("compliant",), topics.compliant.joint)
        )
    elif topics.compliant is not None:
        found.append(_Request(topics.compliant, JOINT_STATE, ("compliant",)))
    return found


class _TfTree:
    """The transforms of ``/tf`` (timed) and ``/tf_static`` (fixed), by (parent, child)."""

    def __init__(self) -> None:
        self.edges: dict[tuple[str, str], _Series] = {}
        self.static: dict[tuple[str, str], list[float]] = {}
        self.parent: dict[str, str] = {}

    def add(self, message: Any, static: bool) -> None:
        for transform in message.transforms:
            parent = str(transform.header.frame_id).lstrip("/")
            child = str(transform.child_frame_id).lstrip("/")
            row = _pose_row(transform.transform.translation, transform.transform.rotation)
            self.parent[child] = parent
            if static:
                self.static[(parent, child)] = row
            else:
                series = self.edges.setdefault(
                    (parent, child), _Series(f"/tf {parent} -> {child}", (), True)
                )
                series.stamps.append(_stamp(transform))
                series.rows.append(row)

    def chain(self, frame: str, where: tuple[str, ...], source: str) -> list[tuple[str, str]]:
        """The edges from the root of ``frame``'s tree down to ``frame``."""
        edges: list[tuple[str, str]] = []
        seen = {frame}
        while frame in self.parent:
            edges.append((self.parent[frame], frame))
            frame = self.parent[frame]
            if frame in seen:
                raise BagError(f"{source}: the tf frames loop at {frame!r}", where)
            seen.add(frame)
        return edges[::-1]

    def path(
        self, pair: tuple[str, str], where: tuple[str, ...], source: str
    ) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
        """The edges up from ``pair[0]`` and down to ``pair[1]`` through their common frame."""
        parent, child = pair
        frames = set(self.parent) | set(self.parent.values())
        for frame in pair:
            if frame not in frames:
                known = ", ".join(sorted(frames)) or "none"
                raise BagError(
                    f"{source}: no tf frame {frame!r} in /tf or /tf_static (frames: {known}); "
                    "name a frame the bag's transforms use",
                    where,
                )
        up, down = self.chain(parent, where, source), self.chain(child, where, source)
        shared = 0
        while shared < min(len(up), len(down)) and up[shared] == down[shared]:
            shared += 1
        if (up[0][0] if up else parent) != (down[0][0] if down else child):
            raise BagError(
                f"{source}: tf frames {parent!r} and {child!r} are in separate trees (no "
                "transform links them); publish the transform between them",
                where,
            )
        return up[shared:], down[shared:]

    def timed(self, edges: Sequence[tuple[str, str]]) -> list[_Series]:
        return [self.edges[edge] for edge in edges if edge not in self.static]


def _rotations(rows: Array) -> Rotation:
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(rows[:, 3:7])


def _interpolate(series: _Series, grid: Array) -> Array:
    """``series`` at the grid times: positions and forces linear, orientations by slerp."""
    stamps, rows = series.arrays()
    if not series.is_pose:
        return np.column_stack([np.interp(grid, stamps, column) for column in rows.T])
    from scipy.spatial.transform import Slerp

    positions = np.column_stack([np.interp(grid, stamps, column) for column in rows[:, :3].T])
    if len(stamps) == 1:
        return np.column_stack([positions, np.repeat(rows[:, 3:], len(grid), axis=0)])
    turn = Slerp(stamps, _rotations(rows))(np.clip(grid, stamps[0], stamps[-1]))
    return np.column_stack([positions, turn.as_quat()])


def _compose(first: Array, second: Array) -> Array:
    """Pose rows ``first ∘ second`` (``second`` expressed in ``first``'s frame)."""
    turn = _rotations(first)
    positions = first[:, :3] + turn.apply(second[:, :3])
    return np.column_stack([positions, (turn * _rotations(second)).as_quat()])


def _inverse(rows: Array) -> Array:
    turn = _rotations(rows).inv()
    return np.column_stack([-turn.apply(rows[:, :3]), turn.as_quat()])


def _tf_pose(
    tree: _TfTree, pair: tuple[str, str], grid: Array, where: tuple[str, ...], source: str
) -> Array:
    """The pose of frame ``pair[1]`` in frame ``pair[0]`` at the grid times."""
    up, down = tree.path(pair, where, source)
    identity = np.tile([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], (len(grid), 1))

    def along(edges: Sequence[tuple[str, str]]) -> Array:
        pose = identity
        for edge in edges:
            if edge in tree.static:
                step = np.tile(tree.static[edge], (len(grid), 1))
            else:
                step = _interpolate(tree.edges[edge], grid)
            pose = _compose(pose, step)
        return pose

    return _compose(_inverse(along(up)), along(down))


def unsorted_stamp(stamps: Array, what: str) -> str | None:
    """What is wrong with header ``stamps`` (s) of ``what`` (a bag and topic) that do not
    increase, with the fix; None when they do."""
    steps = np.diff(stamps)
    if not np.any(steps <= 0):
        return None
    index = int(np.argmax(steps <= 0)) + 1
    return (
        f"{what}: message {index} is stamped {stamps[index]:.6f} s, not after the one before "
        f"({stamps[index - 1]:.6f} s); the header stamps must increase (stamp each message when "
        "it is measured, not when it is written)"
    )


def _check(series: _Series, source: str, max_gap_s: float, rate_hz: float) -> None:
    """Stamps increasing and no gap longer than ``max_gap_s``."""
    stamps, _ = series.arrays()
    if len(stamps) < 2:
        raise BagError(
            f"{source}: topic {series.topic} has {len(stamps)} message(s); a channel needs 2 or "
            "more",
            series.where,
        )
    unsorted = unsorted_stamp(stamps, f"{source}: topic {series.topic}")
    if unsorted is not None:
        raise BagError(unsorted, series.where)
    steps = np.diff(stamps)
    widest = int(np.argmax(steps))
    if steps[widest] > max_gap_s:
        raise BagError(
            f"{source}: topic {series.topic} has a gap of {steps[widest]:.3f} s after "
            f"{stamps[widest] - stamps[0]:.3f} s; the monitor bridges at most {max_gap_s:.3f} s "
            f"at {rate_hz:g} Hz (a shorter state would be missed): record the topic without "
            "drops, or cut the bag to the part without the gap",
            series.where,
        )


def _messages(reader: Any, connections: Sequence[Any]) -> Iterator[tuple[Any, Any]]:
    for connection, _, raw in reader.messages(connections=connections):
        yield connection, reader.deserialize(raw, connection.msgtype)


def _open(bag: Path) -> Any:
    try:
        from rosbags.highlevel import AnyReader
    except ImportError:
        raise BagError("reading ROS bags needs rosbags: pip install 'hds[ros]'") from None

    if not bag.exists():
        raise BagError(f"{bag}: no such bag; record it, or correct the demonstration's 'log'")
    return AnyReader([bag])


def read_topic_map(
    bag: Path, topics: TopicMapSpec, rate_hz: float, max_gap_s: float
) -> BagChannels:
    """The channels ``topics`` maps, read from ``bag`` and resampled at ``rate_hz`` over the span
    every channel covers; ``max_gap_s`` is the longest gap between two messages of a topic
    the caller's monitor bridges."""
    requests = _requests(topics)
    pairs: dict[tuple[str, ...], tuple[str, str]] = {}
    if topics.pose is not None and not isinstance(topics.pose, str):
        pairs[("pose",)] = topics.pose.tf
    for part, spec in (topics.placement or {}).items():
        pairs[("placement", part)] = spec.tf
    source = str(bag)
    series = {
        request.where: _Series(request.topic, request.where, request.msgtype == POSE)
        for request in requests
    }
    tree = _TfTree()
    try:
        with _open(bag) as reader:
            by_topic = {connection.topic: connection for connection in reader.connections}
            for request in requests:
                _check_connection(request, by_topic, source)
            wanted = [by_topic[request.topic] for request in requests]
            if pairs:
                wanted += [by_topic[t] for t in TF_TOPICS if t in by_topic]
                for topic in TF_TOPICS:
                    if topic in by_topic and by_topic[topic].msgtype != TF:
                        raise BagError(
                            f"{source}: topic {topic} carries {by_topic[topic].msgtype}, "
                            f"expected {TF}",
                            next(iter(pairs)),
                        )
            by_name: dict[str, list[_Request]] = {}
            for request in requests:
                by_name.setdefault(request.topic, []).append(request)
            for connection, message in _messages(reader, wanted):
                if connection.topic in TF_TOPICS and connection.topic not in by_name:
                    tree.add(message, static=connection.topic == "/tf_static")
                    continue
                for request in by_name[connection.topic]:
                    row = _row(request, message, source)
                    series[request.where].stamps.append(_stamp(message))
                    series[request.where].rows.append(row)
    except HdsError:
        raise
    except Exception as error:  # rosbags raises many kinds for damaged bags
        raise BagError(
            f"{bag}: cannot read the bag ({error}); is it a ROS 1 or ROS 2 bag?"
        ) from None
    chains = {where: tree.path(pair, where, source) for where, pair in pairs.items()}
    timed = list(series.values())
    for where, (up, down) in chains.items():
        for edge_series in tree.timed([*up, *down]):
            timed.append(
                _Series(edge_series.topic, where, True, edge_series.stamps, edge_series.rows)
            )
    if not timed:
        raise BagError(f"{source}: the topic map names no timed channel (pose, wrench or joint)")
    for each in timed:
        _check(each, source, max_gap_s, rate_hz)
    first = max(each.stamps[0] for each in timed)
    last = min(each.stamps[-1] for each in timed)
    if last - first < 1 / rate_hz:
        raise BagError(
            f"{source}: the topics do not overlap in time (common span {max(last - first, 0):.3f}"
            " s); record every channel over the same demonstration"
        )
    grid = first + np.arange(math.floor((last - first) * rate_hz) + 1) / rate_hz
    values = {where: _interpolate(each, grid) for where, each in series.items()}
    poses = {where: _tf_pose(tree, pair, grid, where, source) for where, pair in pairs.items()}
    pose = values.get(("pose",), poses.get(("pose",)))
    compliant = values.get(("compliant",))
    return BagChannels(
        grid - first,
        float(first),
        pose,
        {
            where[1] if len(where) > 1 else "": v
            for where, v in values.items()
            if where[0] == "wrench"
        },
        None if compliant is None else compliant[:, 0],
        {where[1]: p[0] for where, p in poses.items() if where[0] == "placement"},
        source,
    )


def _check_connection(request: _Request, by_topic: Mapping[str, Any], source: str) -> None:
    connection = by_topic.get(request.topic)
    if connection is None:
        listed = ", ".join(sorted(by_topic)) or "none"
        raise BagError(
            f"{source}: no topic {request.topic} (the bag's topics: {listed}); map the channel "
            "to one of them",
            request.where,
        )
    if connection.msgtype != request.msgtype:
        raise BagError(
            f"{source}: topic {request.topic} carries {connection.msgtype}, expected "
            f"{request.msgtype}; map the channel to a topic of that type",
            request.where,
        )


def _row(request: _Request, message: Any, source: str) -> list[float]:
    if request.msgtype == POSE:
        return _pose_row(message.pose.position, message.pose.orientation)
    if request.msgtype == WRENCH:
        force, torque = message.wrench.force, message.wrench.torque
        return [float(v) for v in (force.x, force.y, force.z, torque.x, torque.y, torque.z)]
    joint_names = [str(name) for name in message.name]
    positions = [float(v) for v in message.position]
    if len(positions) != len(joint_names):
        raise BagError(
            f"{source}: topic {request.topic}: a message has {len(joint_names)} names and "
            f"{len(positions)} positions",
            request.where,
        )
    if request.joint is None:
        if len(joint_names) != 1:
            raise BagError(
                f"{source}: topic {request.topic} carries joints {joint_names}; name the "
                "compliant one: compliant: {topic: ..., joint: NAME}",
                request.where,
            )
        return positions
    if request.joint not in joint_names:
        raise BagError(
            f"{source}: topic {request.topic} has no joint {request.joint!r} (joints: "
            f"{', '.join(joint_names)})",
            request.where,
        )
    return [positions[joint_names.index(request.joint)]]

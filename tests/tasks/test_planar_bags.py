"""Planar demonstrations from ROS 1 and ROS 2 bags by a topic map, and the MCAP export of
demonstrations and recorded trials (round trips through rosbags' and mcap's readers)."""

from __future__ import annotations

import json
import math
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hds_tasks.planar.cell import PlanarCell
from hds_tasks.planar.logs import PlanarLog
from hds_tasks.spindle.cell import scene
from typer.testing import CliRunner

from hds.cli import app
from hds.errors import TaskSpecError
from hds.plugins import resolve_logs
from hds.spec import read_task_document

SPINDLE = Path(__file__).parents[2] / "tasks" / "hds_tasks" / "spindle"
DEMO = "steep-seed2"
TOPICS = {
    "pose": "/spindle/pose",
    "wrench": {"left": "/left/wrench", "right": "/right/wrench"},
    "compliant": {"topic": "/joint_states", "joint": "plunger"},
    "placement": {"left": {"tf": ["world", "left"]}, "right": {"tf": ["world", "right"]}},
}
Edit = Callable[[int, dict[str, Any]], dict[str, Any] | None]
"""``edit(k, row)``: the sample's messages as written (None drops the sample); they are
received (the bag's log time) at the sample's time whatever their header stamp."""


def _log() -> PlanarLog:
    return PlanarLog.load(SPINDLE / "demos" / f"{DEMO}.npz")


def _write_bag(
    path: Path, log: PlanarLog, ros1: bool, edit: Edit | None = None, sqlite: bool = False
) -> Path:
    """The log as a ROS 1 bag or a ROS 2 bag (its MCAP file; with ``sqlite``, its folder with
    sqlite3 storage), written with rosbags' writers: a pose, a wrench per support, the
    plunger's joint state and the supports' placement on /tf_static; stamps start at 100 s."""
    from rosbags.rosbag1 import Writer as Ros1Writer
    from rosbags.rosbag2 import StoragePlugin
    from rosbags.rosbag2 import Writer as Ros2Writer
    from rosbags.typesys import Stores, get_typestore

    types = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    if "tf2_msgs/msg/TFMessage" not in types.types:  # rosbags' ROS 1 store lacks tf2_msgs
        from rosbags.typesys import get_types_from_msg

        types.register(
            get_types_from_msg(
                "geometry_msgs/TransformStamped[] transforms", "tf2_msgs/msg/TFMessage"
            )
        )
    t = types.types
    storage = StoragePlugin.SQLITE3 if sqlite else StoragePlugin.MCAP
    bag = Ros1Writer(path) if ros1 else Ros2Writer(path, version=9, storage_plugin=storage)
    serialize = types.serialize_ros1 if ros1 else types.serialize_cdr
    connections: dict[str, Any] = {}

    def header(stamp_s: float, frame: str) -> Any:
        ns = round(stamp_s * 1e9)
        extra = {"seq": 0} if ros1 else {}
        stamp = t["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)
        return t["std_msgs/msg/Header"](**extra, stamp=stamp, frame_id=frame)

    def write(topic: str, message: Any, received_s: float) -> None:
        kind = message.__msgtype__
        if topic not in connections:
            connections[topic] = bag.add_connection(topic, kind, typestore=types)
        bag.write(connections[topic], round(received_s * 1e9), serialize(message, kind))

    def vector(x: float, y: float, z: float) -> Any:
        return t["geometry_msgs/msg/Vector3"](x=x, y=y, z=z)

    def turn(theta: float) -> Any:
        return t["geometry_msgs/msg/Quaternion"](
            x=0.0, y=0.0, z=math.sin(theta / 2), w=math.cos(theta / 2)
        )

    with bag:
        offsets = log.offsets_m or {}
        transforms = [
            t["geometry_msgs/msg/TransformStamped"](
                header=header(100.0, "world"),
                child_frame_id=part,
                transform=t["geometry_msgs/msg/Transform"](
                    translation=vector(*offsets[part][:2], 0.0), rotation=turn(0.0)
                ),
            )
            for part in log.part_names
        ]
        write("/tf_static", t["tf2_msgs/msg/TFMessage"](transforms=transforms), 100.0)
        for k in range(len(log.time_s)):
            row: dict[str, Any] | None = {
                "stamp": 100.0 + float(log.time_s[k]),
                "pose": log.pose[k],
                "forces": log.forces_n[k],
                "compression": float(log.compression_m[k]),
            }
            if edit is not None:
                row = edit(k, row)
            if row is None:
                continue
            stamp, received = row["stamp"], 100.0 + float(log.time_s[k])
            x, y, theta = (float(v) for v in row["pose"])
            pose = t["geometry_msgs/msg/Pose"](
                position=t["geometry_msgs/msg/Point"](x=x, y=y, z=0.0), orientation=turn(theta)
            )
            write(
                "/spindle/pose",
                t["geometry_msgs/msg/PoseStamped"](header=header(stamp, "world"), pose=pose),
                received,
            )
            for index, part in enumerate(log.part_names):
                fx, fy = (float(v) for v in row["forces"][index])
                wrench = t["geometry_msgs/msg/Wrench"](
                    force=vector(fx, fy, 0.0), torque=vector(0.0, 0.0, 0.0)
                )
                write(
                    f"/{part}/wrench",
                    t["geometry_msgs/msg/WrenchStamped"](
                        header=header(stamp, "world"), wrench=wrench
                    ),
                    received,
                )
            state = t["sensor_msgs/msg/JointState"](
                header=header(stamp, ""),
                name=["plunger"],
                position=np.array([row["compression"]]),
                velocity=np.zeros(0),
                effort=np.zeros(0),
            )
            write("/joint_states", state, received)
    if ros1 or sqlite:
        return path
    return next(path.glob("*.mcap"))


def _task_file(folder: Path, bag: Path, topics: dict[str, Any] = TOPICS) -> Path:
    """The spindle's task file with one demonstration: ``bag`` read by ``topics``."""
    data = yaml.safe_load((SPINDLE / "spindle.yaml").read_text())
    log = bag.relative_to(folder).as_posix()
    data["demonstrations"] = [{"name": "from-bag", "log": log, "topics": topics}]
    file = folder / "spindle-bag.yaml"
    file.write_text(yaml.safe_dump(data, sort_keys=False))
    return file


def _formations(log: PlanarLog) -> list[str]:
    cell = PlanarCell(scene(), log.offsets_m)
    return [str(cell.contact_formation(sample)) for sample in log.samples()]


@pytest.mark.parametrize(
    ("ros1", "sqlite"),
    [(False, False), (False, True), (True, False)],
    ids=["ros2-mcap", "ros2-sqlite3-folder", "ros1"],
)
def test_a_bag_imports_as_the_log_it_was_written_from(
    tmp_path: Path, ros1: bool, sqlite: bool
) -> None:
    from hds_tasks.planar.bag_log import planar_log

    log = _log()
    bag = _write_bag(tmp_path / ("demo.bag" if ros1 else "ros2"), log, ros1, sqlite=sqlite)
    document = read_task_document(_task_file(tmp_path, bag))
    demo = document.spec.demonstrations[0]
    assert demo.topics is not None
    imported = planar_log(bag, demo.topics, scene(), demo.name)
    assert imported.offsets_m is not None
    for part, offset in (log.offsets_m or {}).items():
        np.testing.assert_allclose(imported.offsets_m[part][:2], offset, atol=1e-9)
    expected, found = _formations(log), _formations(imported)
    count = min(len(expected), len(found))
    assert count >= len(expected) - 1
    agreement = sum(a == b for a, b in zip(expected[:count], found[:count], strict=True))
    assert agreement / count >= 0.95
    segmented = resolve_logs(document.spec, tmp_path, document.source)
    original = resolve_logs(
        read_task_document(SPINDLE / "spindle.yaml").spec, SPINDLE, None
    ).demonstrations
    steep = next(d for d in original if d.name == DEMO)
    assert segmented.demonstrations[0].path == steep.path


def test_a_pose_read_through_a_chain_of_tf_frames_is_the_pose_topic(tmp_path: Path) -> None:
    from hds.bags import read_topic_map
    from hds.mcap_bag import McapBag
    from hds.spec.models import TopicMapSpec

    out = tmp_path / "chain.mcap"
    base = [0.2, -0.1, 0.0, 0.0, 0.0, math.sin(0.3), math.cos(0.3)]  # world -> base, 0.6 rad
    with McapBag(out) as bag:
        bag.transforms(1.0, [("world", "base", base)], static=True)
        for k in range(60):
            stamp, theta = 1.0 + k / 50, 0.01 * k
            in_base = [0.01 * k, 0.02, 0.0, 0.0, 0.0, math.sin(theta / 2), math.cos(theta / 2)]
            bag.transforms(stamp, [("base", "tool", in_base)])
            bag.transforms(stamp, [("tool", "part", [0.05, 0, 0, 0, 0, 0, 1])])
            heading = 0.6 + theta
            x = 0.2 + math.cos(0.6) * 0.01 * k - math.sin(0.6) * 0.02
            y = -0.1 + math.sin(0.6) * 0.01 * k + math.cos(0.6) * 0.02
            x, y = x + 0.05 * math.cos(heading), y + 0.05 * math.sin(heading)
            pose = [x, y, 0.0, 0.0, 0.0, math.sin(heading / 2), math.cos(heading / 2)]
            bag.pose("/part/pose", stamp, "world", pose)
    # resampled at the rate written: grid times are message times, no interpolation between
    by_topic = read_topic_map(out, TopicMapSpec(pose="/part/pose"), 50.0, 0.1)
    by_tf = read_topic_map(
        out, TopicMapSpec.model_validate({"pose": {"tf": ["world", "part"]}}), 50.0, 0.1
    )
    assert by_topic.pose is not None and by_tf.pose is not None
    np.testing.assert_allclose(by_tf.time_s, by_topic.time_s)
    np.testing.assert_allclose(by_tf.pose[:, :2], by_topic.pose[:, :2], atol=1e-9)
    np.testing.assert_allclose(np.abs(by_tf.pose[:, 3:] @ by_topic.pose[:, 3:].T).diagonal(), 1)


def _problem(tmp_path: Path, topics: dict[str, Any], edit: Edit | None = None) -> str:
    """What ``hds db`` says of the spindle task with one bag demonstration (exit 2)."""
    bag = _write_bag(Path(tempfile.mkdtemp(dir=tmp_path)) / "ros2", _log(), ros1=False, edit=edit)
    result = CliRunner().invoke(app, ["db", str(_task_file(bag.parent, bag, topics))])
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    return result.output


def test_a_missing_topic_is_located_at_its_place_in_the_topic_map(tmp_path: Path) -> None:
    topics = {**TOPICS, "wrench": {"left": "/left/wrench", "right": "/right/force"}}
    message = _problem(tmp_path, topics)
    assert "spindle-bag.yaml:" in message and "demonstrations[0].topics.wrench.right" in message
    assert "no topic /right/force" in message and "/right/wrench" in message


def test_a_topic_of_another_type_is_refused(tmp_path: Path) -> None:
    message = _problem(tmp_path, {**TOPICS, "pose": "/joint_states"})
    assert "demonstrations[0].topics.pose" in message
    assert "carries sensor_msgs/msg/JointState, expected geometry_msgs/msg/PoseStamped" in message


def test_a_gap_longer_than_the_monitor_bridges_is_refused(tmp_path: Path) -> None:
    message = _problem(tmp_path, TOPICS, lambda k, row: None if 40 <= k < 50 else row)
    assert "has a gap of 0.22" in message and "the monitor bridges at most 0.062 s" in message


def test_an_unsorted_stamp_is_refused(tmp_path: Path) -> None:
    def swap(k: int, row: dict[str, Any]) -> dict[str, Any]:
        return {**row, "stamp": row["stamp"] - 0.05} if k == 30 else row

    message = _problem(tmp_path, TOPICS, swap)
    assert "message 30 is stamped" in message and "the header stamps must increase" in message


def test_the_wrench_map_names_every_fixed_part(tmp_path: Path) -> None:
    message = _problem(tmp_path, {**TOPICS, "wrench": {"left": "/left/wrench"}})
    assert "demonstrations[0].topics.wrench" in message and "missing: right" in message
    message = _problem(tmp_path, {**TOPICS, "wrench": "/left/wrench"})
    assert "one wrench topic cannot tell which of the 2 fixed parts" in message


def test_a_compliant_scene_needs_its_joint(tmp_path: Path) -> None:
    topics = {key: value for key, value in TOPICS.items() if key != "compliant"}
    assert "map its JointState topic" in _problem(tmp_path, topics)


def test_a_bag_log_needs_topics_and_topics_need_a_log(tmp_path: Path) -> None:
    data = yaml.safe_load((SPINDLE / "spindle.yaml").read_text())
    for demo, fragment in (
        ({"name": "a", "log": "demo.mcap"}, "is a ROS bag: give 'topics'"),
        ({"name": "a", "path": [1, 2], "durations": [1.0], "topics": TOPICS}, "give the bag"),
    ):
        data["demonstrations"] = [demo]
        file = tmp_path / "task.yaml"
        file.write_text(yaml.safe_dump(data, sort_keys=False))
        with pytest.raises(TaskSpecError, match=fragment):
            read_task_document(file)


def test_exported_demonstrations_import_to_the_same_database(tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "demos.mcap"
    result = runner.invoke(
        app, ["export", str(SPINDLE / "spindle.yaml"), "--demonstrations", "-o", str(out)]
    )
    assert result.exit_code == 0, result.output
    entries = yaml.safe_load(result.output.split("\n", 1)[1])["demonstrations"]
    data = yaml.safe_load((SPINDLE / "spindle.yaml").read_text())
    assert [entry["name"] for entry in entries] == [d["name"] for d in data["demonstrations"]]
    data["demonstrations"] = entries
    file = tmp_path / "from-bag.yaml"
    file.write_text(yaml.safe_dump(data, sort_keys=False))
    imported = runner.invoke(app, ["db", str(file), "--json"])
    original = runner.invoke(app, ["db", str(SPINDLE / "spindle.yaml"), "--json"])
    assert imported.exit_code == 0, imported.output
    assert json.loads(imported.stdout) == json.loads(original.stdout)


def _read_both(path: Path) -> dict[str, list[Any]]:
    """Every message by topic, read with the mcap reader (decoded by rosbags' CDR); checked to
    equal what rosbags' own reader reads."""
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    types = get_typestore(Stores.ROS2_HUMBLE)
    by_mcap: dict[str, list[Any]] = {}
    with path.open("rb") as stream:
        for schema, channel, message in make_reader(stream).iter_messages(log_time_order=True):
            assert schema is not None and schema.encoding == "ros2msg"
            decoded = types.deserialize_cdr(message.data, schema.name)
            by_mcap.setdefault(channel.topic, []).append(decoded)
    by_rosbags: dict[str, list[Any]] = {}
    with AnyReader([path]) as reader:
        for connection, _, raw in reader.messages():
            decoded = reader.deserialize(raw, connection.msgtype)
            by_rosbags.setdefault(connection.topic, []).append(decoded)
    assert {t: len(m) for t, m in by_mcap.items()} == {t: len(m) for t, m in by_rosbags.items()}
    return by_rosbags


def test_an_exported_trial_reads_back_with_both_readers(tmp_path: Path) -> None:
    runner = CliRunner()
    task = str(SPINDLE / "spindle.yaml")
    ran = runner.invoke(app, ["run", task, "--trials", "1", "--record", str(tmp_path), "-q"])
    assert ran.exit_code == 0, ran.output
    recording = next(tmp_path.glob("*.json"))
    outcome = json.loads(recording.read_text())["outcome"]
    out = tmp_path / "bags" / "run.mcap"
    exported = runner.invoke(app, ["export", task, "--trials", str(tmp_path), "-o", str(out)])
    assert exported.exit_code == 0, exported.output
    assert not [p for p in out.parent.iterdir() if p != out]  # no scratch left
    messages = _read_both(out)
    assert [m.data for m in messages["/hds/state"]] == [str(s) for s in outcome["visited"]]
    events = [json.loads(m.data) for m in messages["/hds/event"]]
    assert events[0]["next"] is not None and events[-1]["formation"]
    assert json.loads(messages["/hds/path"][0].data) == outcome["visited"]
    (cell,) = messages["/hds/cell"]
    assert {marker.ns for marker in cell.markers} == {"left", "right", "spindle", "plunger"}
    assert len(messages["/hds/pose"]) == len(messages["/hds/wrench/left"]) > 100
    assert {t.child_frame_id for m in messages["/tf"] for t in m.transforms} == {
        "hds/moving",
        "hds/moving/plunger",
    }
    layout = json.loads(
        (
            Path(__file__).parents[2] / "docs" / "pages" / "how-to" / "foxglove-layout.json"
        ).read_text()
    )
    panels = layout["configById"].values()
    paths = [p["value"] for panel in panels for p in panel.get("paths", [])]
    named = {
        *(panel["topicPath"] for panel in panels if "topicPath" in panel),
        *(path.split(".")[0] for path in paths),
        *(topic for panel in panels for topic in panel.get("topics", {})),
    }
    assert named <= set(messages), "the Foxglove layout shows topics the export writes"


def test_export_refuses_what_it_cannot_write(tmp_path: Path) -> None:
    runner = CliRunner()
    task = str(SPINDLE / "spindle.yaml")
    both = runner.invoke(app, ["export", task, "-o", str(tmp_path / "a.mcap")])
    assert both.exit_code == 2 and "exactly one of --demonstrations or --trials" in both.output
    suffix = runner.invoke(app, ["export", task, "--demonstrations", "-o", str(tmp_path / "a")])
    assert suffix.exit_code == 2 and "ending in .mcap" in suffix.output
    empty = tmp_path / "empty"
    empty.mkdir()
    none = runner.invoke(
        app, ["export", task, "--trials", str(empty), "-o", str(tmp_path / "b.mcap")]
    )
    assert none.exit_code == 2 and "no trial recordings" in none.output
    assert not list(tmp_path.glob("*.mcap"))


def test_segment_reads_a_bag_by_its_demonstration(tmp_path: Path) -> None:
    bag = _write_bag(tmp_path / "ros2", _log(), ros1=False)
    file = _task_file(bag.parent, bag)
    result = CliRunner().invoke(app, ["segment", str(file), str(bag), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["path"][0] == "1·c0"
    wrong = CliRunner().invoke(app, ["segment", str(file), str(bag), "--demonstration", "nope"])
    assert wrong.exit_code == 2 and "no demonstration 'nope' with topics" in wrong.output

"""Writing a ROS 2 bag with MCAP storage (``rosbags``), one ``.mcap`` file written atomically.

:class:`McapBag` takes standard messages by topic — ``geometry_msgs/PoseStamped`` and
``WrenchStamped``, ``sensor_msgs/JointState``, ``std_msgs/String``, ``tf2_msgs/TFMessage`` and
``visualization_msgs/MarkerArray`` — and writes them CDR-encoded with their schemas, so that
Foxglove, rviz (``ros2 bag play``), the ``mcap`` reader and ``rosbags`` open the file. The bag
is written in a scratch folder beside the output and its ``.mcap`` moved into place only when
complete: an interrupted export leaves no partial file.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any

from hds.errors import OutputError

Color = tuple[float, float, float, float]


@dataclass(frozen=True)
class Outline:
    """A planar part drawn as a marker: its outline (x, y in ``frame``) and a colour."""

    name: str
    frame: str
    vertices: Sequence[Sequence[float]]
    color: Color


class McapBag:
    """A ROS 2 bag being written to ``out`` (``.mcap``); use as a context manager."""

    def __init__(self, out: Path) -> None:
        try:
            from rosbags.typesys import Stores, get_typestore
        except ImportError:
            raise OutputError("writing ROS bags needs rosbags: pip install 'hds[ros]'") from None

        self.out = Path(out)
        self.types = get_typestore(Stores.ROS2_HUMBLE)
        self._connections: dict[str, Any] = {}
        self._scratch: Path | None = None
        self._writer: Any = None

    def __enter__(self) -> McapBag:
        from rosbags.rosbag2 import StoragePlugin, Writer

        folder = self.out.parent
        try:
            folder.mkdir(parents=True, exist_ok=True)
            self._scratch = Path(tempfile.mkdtemp(prefix=f".{self.out.stem}-", dir=folder))
        except OSError as error:
            raise OutputError(f"{self.out}: cannot write there ({error.strerror})") from None
        self._writer = Writer(self._scratch / "bag", version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        scratch = self._scratch
        if scratch is None:
            return
        try:
            self._writer.close()
            if kind is None:
                written = next((scratch / "bag").glob("*.mcap"))
                os.replace(written, self.out)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)

    def _write(self, topic: str, msgtype: str, stamp_s: float, message: Any) -> None:
        connection = self._connections.get(topic)
        if connection is None:
            connection = self._writer.add_connection(topic, msgtype, typestore=self.types)
            self._connections[topic] = connection
        data = self.types.serialize_cdr(message, msgtype)
        self._writer.write(connection, round(stamp_s * 1e9), data)

    def _type(self, name: str) -> Any:
        return self.types.types[name]

    def header(self, stamp_s: float, frame: str) -> Any:
        whole = int(stamp_s // 1)
        stamp = self._type("builtin_interfaces/msg/Time")(
            sec=whole, nanosec=min(round((stamp_s - whole) * 1e9), 999_999_999)
        )
        return self._type("std_msgs/msg/Header")(stamp=stamp, frame_id=frame)

    def _pose(self, pose: Sequence[float]) -> Any:
        x, y, z, qx, qy, qz, qw = (float(v) for v in pose)
        return self._type("geometry_msgs/msg/Pose")(
            position=self._type("geometry_msgs/msg/Point")(x=x, y=y, z=z),
            orientation=self._type("geometry_msgs/msg/Quaternion")(x=qx, y=qy, z=qz, w=qw),
        )

    def _vector(self, values: Sequence[float]) -> Any:
        x, y, z = (float(v) for v in values)
        return self._type("geometry_msgs/msg/Vector3")(x=x, y=y, z=z)

    def pose(self, topic: str, stamp_s: float, frame: str, pose: Sequence[float]) -> None:
        """A ``PoseStamped``: ``pose`` = x, y, z, qx, qy, qz, qw."""
        kind = "geometry_msgs/msg/PoseStamped"
        message = self._type(kind)(header=self.header(stamp_s, frame), pose=self._pose(pose))
        self._write(topic, kind, stamp_s, message)

    def wrench(
        self,
        topic: str,
        stamp_s: float,
        frame: str,
        force: Sequence[float],
        torque: Sequence[float] = (0.0, 0.0, 0.0),
    ) -> None:
        kind = "geometry_msgs/msg/WrenchStamped"
        wrench = self._type("geometry_msgs/msg/Wrench")(
            force=self._vector(force), torque=self._vector(torque)
        )
        message = self._type(kind)(header=self.header(stamp_s, frame), wrench=wrench)
        self._write(topic, kind, stamp_s, message)

    def joints(
        self, topic: str, stamp_s: float, names: Sequence[str], positions: Sequence[float]
    ) -> None:
        import numpy as np

        kind = "sensor_msgs/msg/JointState"
        message = self._type(kind)(
            header=self.header(stamp_s, ""),
            name=list(names),
            position=np.asarray(positions, dtype=np.float64),
            velocity=np.zeros(0),
            effort=np.zeros(0),
        )
        self._write(topic, kind, stamp_s, message)

    def text(self, topic: str, stamp_s: float, data: str) -> None:
        kind = "std_msgs/msg/String"
        self._write(topic, kind, stamp_s, self._type(kind)(data=data))

    def transforms(
        self,
        stamp_s: float,
        frames: Sequence[tuple[str, str, Sequence[float]]],
        static: bool = False,
    ) -> None:
        """A ``TFMessage`` on ``/tf`` (``/tf_static``): each (parent, child, pose)."""
        kind = "tf2_msgs/msg/TFMessage"
        stamped = [
            self._type("geometry_msgs/msg/TransformStamped")(
                header=self.header(stamp_s, parent),
                child_frame_id=child,
                transform=self._type("geometry_msgs/msg/Transform")(
                    translation=self._vector(pose[:3]),
                    rotation=self._pose(pose).orientation,
                ),
            )
            for parent, child, pose in frames
        ]
        topic = "/tf_static" if static else "/tf"
        self._write(topic, kind, stamp_s, self._type(kind)(transforms=stamped))

    def outlines(self, topic: str, stamp_s: float, parts: Sequence[Outline]) -> None:
        """A ``MarkerArray``: each part a filled prism (``TRIANGLE_LIST``) in its frame."""
        import numpy as np
        import shapely

        marker_type = self._type("visualization_msgs/msg/Marker")
        point = self._type("geometry_msgs/msg/Point")
        markers = []
        for index, part in enumerate(parts):
            polygon = shapely.Polygon([(float(v[0]), float(v[1])) for v in part.vertices])
            triangles = shapely.get_parts(shapely.constrained_delaunay_triangles(polygon))
            points = [
                point(x=float(x), y=float(y), z=0.0)
                for triangle in triangles
                for x, y in list(triangle.exterior.coords)[:3]
            ]
            r, g, b, a = part.color
            markers.append(
                marker_type(
                    header=self.header(stamp_s, part.frame),
                    ns=part.name,
                    id=index,
                    type=marker_type.TRIANGLE_LIST,
                    action=marker_type.ADD,
                    pose=self._pose((0, 0, 0, 0, 0, 0, 1)),
                    scale=self._vector((1.0, 1.0, 1.0)),
                    color=self._type("std_msgs/msg/ColorRGBA")(r=r, g=g, b=b, a=a),
                    lifetime=self._type("builtin_interfaces/msg/Duration")(sec=0, nanosec=0),
                    frame_locked=True,
                    points=points,
                    colors=[],
                    texture_resource="",
                    texture=self._type("sensor_msgs/msg/CompressedImage")(
                        header=self.header(stamp_s, ""), format="", data=np.zeros(0, np.uint8)
                    ),
                    uv_coordinates=[],
                    text=part.name,
                    mesh_resource="",
                    mesh_file=self._type("visualization_msgs/msg/MeshFile")(
                        filename="", data=np.zeros(0, np.uint8)
                    ),
                    mesh_use_embedded_materials=False,
                )
            )
        kind = "visualization_msgs/msg/MarkerArray"
        self._write(topic, kind, stamp_s, self._type(kind)(markers=markers))

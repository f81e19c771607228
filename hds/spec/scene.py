"""The ``scene:`` section of the task language: a planar assembly cell declared in YAML.

Seen from above (the plane x–y, z up), in metres and radians unless a field says otherwise:
fixed parts and one moving part are polygons (convex or not) whose vertices and edges are named
features, the robot is a planar ``(x, y, θ)`` stage holding the moving part, an optional
compliant joint (a spring-loaded plunger) slides a second polygon of the moving part along an
axis, and the task starts at a pose (or anywhere in a region) and ends at a goal given as a
contact formation or a pose with a tolerance. Fixed parts are in the world frame; the moving part
and its compliant part in the moving part's body frame, whose pose is what the stage commands.

Feature labels follow paper 1's style when not given: fixed parts' vertices lettered ``a, b, …``
and edges numbered ``1, 2, …`` continuing from one part to the next; the moving part's vertices
``A, B, …`` and edges ``s1, s2, …``; the compliant part's vertices continue the capitals and its
edges are ``c1, c2, …``. Every label names one feature of the whole scene.

A file with a scene needs no plugin code: the generic planar plugin (``task: planar``, the
default when a scene is given) builds the cell, explores it and executes plans on it.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable
from typing import TYPE_CHECKING, Annotated, ClassVar

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    Strict,
    ValidationError,
    field_validator,
    model_validator,
)
from pydantic_core import InitErrorDetails, PydanticCustomError

from hds.spec.yaml_source import format_loc

if TYPE_CHECKING:  # shapely is imported where a scene's geometry is used: not for a task
    import shapely  # file without a scene (``hds validate``, ``hds plan`` start faster)
    from shapely.geometry.base import BaseGeometry

SCENE_PLUGIN = "planar"
"""The task plugin that runs a file with a ``scene:`` and no ``task:``."""

Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Label = Annotated[str, Strict(), Field(min_length=1, pattern=r"^\S+$")]
MAX_COORDINATE_M = 100.0
"""Positions in a scene lie within ±100 m of the origin (a robot cell, not a map)."""
Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE_M, le=MAX_COORDINATE_M, allow_inf_nan=False)]
Point = tuple[Coordinate, Coordinate]


def _error(message: str) -> PydanticCustomError:
    return PydanticCustomError("task_spec", "{message}", {"message": message})


_Problem = tuple[tuple[str | int, ...], str, object]
"""A located problem of a scene: where (a pydantic location), what, and the offending value."""


def _raise(errors: list[_Problem], title: str) -> None:
    if errors:
        raise ValidationError.from_exception_data(
            title,
            [
                InitErrorDetails(type=_error(message), loc=loc, input=value)
                for loc, message, value in errors
            ],
        )


def unknown_feature(label: str, labels: Iterable[str]) -> str:
    """``'E' is not a feature of the scene (features: a, b, …); did you mean 'e'?``"""
    known = list(labels)
    same = [feature for feature in known if feature.lower() == label.lower()]
    close = same or difflib.get_close_matches(label, known, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    shown = ", ".join(known[:12]) + (" …" if len(known) > 12 else "")
    return f"{label!r} is not a feature of the scene (features: {shown}){hint}"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PoseSpec(_Strict):
    """A planar pose; give the heading in radians or in degrees (default 0)."""

    x_m: Coordinate = Field(0.0, description="Position along x (m).")
    y_m: Coordinate = Field(0.0, description="Position along y (m).")
    theta_rad: Finite | None = Field(
        None, description="Heading (rad); 0 when neither theta_rad nor theta_deg is given."
    )
    theta_deg: Finite | None = Field(None, description="Heading (degrees), instead of theta_rad.")

    @model_validator(mode="after")
    def _one_heading(self) -> PoseSpec:
        if self.theta_rad is not None and self.theta_deg is not None:
            raise _error("give the heading as theta_rad or theta_deg, not both")
        return self

    @property
    def theta(self) -> float:
        if self.theta_deg is not None:
            return math.radians(self.theta_deg)
        return self.theta_rad or 0.0

    def as_tuple(self) -> tuple[float, float, float]:
        return (self.x_m, self.y_m, self.theta)


class _Outline(_Strict):
    vertices: list[Point] = Field(
        min_length=3, description="Vertices [x, y] (m) in order around the polygon."
    )
    vertex_labels: list[Label] | None = Field(
        None,
        description="One feature label per vertex (default: generated in the order the "
        "vertices are written: a, b, c, … over the fixed parts in the order of fixed, one "
        "part's on from the last's; A, B, C, … on the moving part; hds render FILE draws them).",
    )
    edge_labels: list[Label] | None = Field(
        None,
        description="One label per edge; edge k runs from vertex k to vertex k + 1 "
        "(default: generated in the same order: 1, 2, 3, … over the fixed parts, s1, s2, … on "
        "the moving part; a goal's contacts name these).",
    )

    @field_validator("vertices")
    @classmethod
    def _check_simple(cls, vertices: list[tuple[float, float]]) -> list[tuple[float, float]]:
        for index, (a, b) in enumerate(zip(vertices, vertices[1:] + vertices[:1], strict=True)):
            if math.dist(a, b) < 1e-9:
                raise _error(
                    f"vertices {index} and {(index + 1) % len(vertices)} are the same point; "
                    "remove one"
                )
        return vertices  # crossing edges are checked by the scene, which knows their labels

    @model_validator(mode="after")
    def _label_counts(self) -> _Outline:
        n = len(self.vertices)
        for field in ("vertex_labels", "edge_labels"):
            labels = getattr(self, field)
            if labels is not None and len(labels) != n:
                raise _error(f"{field} has {len(labels)} labels for {n} vertices; give {n}")
        return self

    def shape(self, offset: tuple[float, float] = (0.0, 0.0)) -> shapely.Polygon:
        import shapely

        return shapely.Polygon(np.asarray(self.vertices) + np.asarray(offset))


def pose_text(pose: tuple[float, float, float]) -> str:
    """``x = 0.1 m, y = 0.02 m, θ = 15°`` for messages."""
    return f"x = {pose[0]:g} m, y = {pose[1]:g} m, θ = {math.degrees(pose[2]):g}°"


def _outline_problem(
    vertices: list[tuple[float, float]], vertex_labels: list[str], edge_labels: list[str]
) -> str | None:
    """What makes an outline no simple polygon (crossing edges, no area), or None."""
    import shapely

    polygon = shapely.Polygon(vertices)
    if not polygon.is_valid:
        crossing = _crossing(vertices, vertex_labels, edge_labels)
        return (
            f"the polygon is not simple: {crossing}; list the vertices in order around the outline"
        )
    if polygon.area < 1e-10:
        return "the polygon has no area; give at least three vertices not on one line"
    return None


def _crossing(
    vertices: list[tuple[float, float]], vertex_labels: list[str], edge_labels: list[str]
) -> str:
    """Which two edges of an outline cross or touch, by label (edge k runs from vertex k to
    k + 1)."""
    import shapely

    n = len(vertices)
    edges = [shapely.LineString([vertices[k], vertices[(k + 1) % n]]) for k in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue  # neighbours share a vertex
            meeting = edges[i].intersection(edges[j])
            if not meeting.is_empty:
                x, y = meeting.representative_point().coords[0]
                first, second = (
                    f"edge {edge_labels[k]} ({vertex_labels[k]}–{vertex_labels[(k + 1) % n]})"
                    for k in (i, j)
                )
                return f"{first} and {second} cross or touch at ({x:g}, {y:g})"
    return "its edges cross or touch each other"


class FixedPartSpec(_Outline):
    """A fixed part standing on a force sensor; its vertices are in the world frame."""

    name: Label = Field(description="Unique name of the part (names its force channel).")
    friction: NonNegative | None = Field(None, description="Friction coefficient (default: scene).")


class CompliantSpec(_Outline):
    """A part of the moving body that slides along ``axis`` against a spring (a plunger).

    Its vertices are in the moving part's body frame at zero compression; a compression ``q``
    (0 … ``stroke_m``) moves it by ``q · axis``; the spring pushes it back with
    ``preload_n + stiffness_n_m · q + damping_n_s_m · q̇``."""

    name: Label = Field("plunger", description="Name of the compliant part.")
    axis: Point = Field(description="Direction (body frame) the part moves as it compresses.")
    stroke_m: Positive = Field(description="Travel from extended to fully compressed (m).")
    stiffness_n_m: Positive = Field(description="Spring stiffness (N/m).")
    preload_n: NonNegative = Field(0.0, description="Spring force when extended (N).")
    damping_n_s_m: NonNegative = Field(1.0, description="Damping of the slide (N·s/m).")
    mass_kg: Positive = Field(0.03, description="Mass of the compliant part (kg).")

    @field_validator("axis")
    @classmethod
    def _unit(cls, axis: tuple[float, float]) -> tuple[float, float]:
        norm = math.hypot(*axis)
        if abs(norm - 1.0) <= 1e-12:  # already a unit vector: unchanged, so a file reads back
            return axis
        if norm < 1e-9:
            raise _error("the axis must not be the zero vector")
        return (axis[0] / norm, axis[1] / norm)


class MovingPartSpec(_Outline):
    """The part the robot holds; its vertices are in its body frame, whose origin and heading
    are the pose the stage commands, so the part turns about its origin (0, 0): put the origin
    where a turn should pivot (the end a part is rotated down about)."""

    name: Label = Field("moving", description="Name of the moving part.")
    mass_kg: Positive = Field(0.2, description="Mass (kg).")
    compliant: CompliantSpec | None = Field(None, description="An optional compliant joint.")


class RobotSpec(_Strict):
    """The planar (x, y, θ) stage: velocity-controlled, each axis with a force limit."""

    max_speed_m_s: Positive = Field(0.08, description="Speed limit of each linear axis (m/s).")
    max_rate_rad_s: Positive = Field(0.8, description="Rate limit of the rotation (rad/s).")
    max_force_n: Positive = Field(30.0, description="Force limit of each linear axis (N).")
    max_torque_nm: Positive = Field(3.0, description="Torque limit of the rotation (N·m).")


class RegionSpec(_Strict):
    """A box of start poses: each range [low, high]."""

    x_m: tuple[Coordinate, Coordinate] = Field(description="Range of x (m).")
    y_m: tuple[Coordinate, Coordinate] = Field(description="Range of y (m).")
    theta_deg: tuple[Finite, Finite] = Field((0.0, 0.0), description="Range of the heading (°).")

    @model_validator(mode="after")
    def _ordered(self) -> RegionSpec:
        for name in ("x_m", "y_m", "theta_deg"):
            low, high = getattr(self, name)
            if low > high:
                raise _error(f"{name} is [{low}, {high}]; give [low, high]")
        return self

    def corners(self) -> list[tuple[float, float, float]]:
        """The centre and the corners of the box, as poses (rad)."""
        xs, ys = (sum(self.x_m) / 2, *self.x_m), (sum(self.y_m) / 2, *self.y_m)
        theta = math.radians(sum(self.theta_deg) / 2)
        return [(x, y, theta) for x in xs for y in ys]


class StartSpec(_Strict):
    """Where trials and exploration start: one pose, or a region to draw from."""

    pose: PoseSpec | None = Field(None, description="The start pose.")
    region: RegionSpec | None = Field(None, description="A region of start poses.")

    @model_validator(mode="after")
    def _one(self) -> StartSpec:
        if (self.pose is None) == (self.region is None):
            raise _error("give the start as 'pose' or as 'region' (exactly one)")
        return self

    def poses(self) -> list[tuple[float, float, float]]:
        """The poses a start check looks at (the pose, or the region's centre and corners)."""
        if self.pose is not None:
            return [self.pose.as_tuple()]
        if self.region is None:
            raise ValueError("a start is a pose or a region (validated on load)")
        return self.region.corners()


class GoalSpec(_Strict):
    """The goal: a contact formation, or a pose within a tolerance."""

    contacts: list[tuple[Label | int, Label | int]] | None = Field(
        None,
        description="The contacts that must hold at the goal: pairs of feature labels, e.g. "
        "[[A, '1']]. Any formation holding them all is the goal; contacts it has besides "
        "(a corner touching in the seat) do not matter.",
    )
    pose: PoseSpec | None = Field(
        None,
        description="The goal pose of the moving part, resting against a fixed part: any "
        "formation in contact with the pose within the tolerance is the goal. The pose is "
        "written in the nominal cell; where the parts it rests against are placed otherwise "
        "(a randomised cell), it moves with them: across each face it rests on with that "
        "face's part, otherwise with the parts it touches.",
    )
    tolerance_m: Positive = Field(0.002, description="Position tolerance of a pose goal (m).")
    tolerance_deg: Positive = Field(3.0, description="Heading tolerance of a pose goal (°).")

    @model_validator(mode="after")
    def _one(self) -> GoalSpec:
        if (self.contacts is None) == (self.pose is None):
            raise _error("give the goal as 'contacts' or as 'pose' (exactly one)")
        return self

    def pairs(self) -> list[tuple[str, str]]:
        return [(str(a), str(b)) for a, b in self.contacts or []]


class VariationSpec(_Strict):
    """How randomised cells differ from the nominal one (executions, not demonstrations)."""

    friction: tuple[NonNegative, NonNegative] = Field(
        (0.3, 0.7), description="Range the friction coefficient is drawn from."
    )
    placement_error_m: NonNegative = Field(
        0.001,
        description="Each fixed part displaced in x and in y by up to this (m; drawn uniformly "
        "per axis and part, per trial): two parts placed independently may come 2 × this "
        "closer or further apart.",
    )
    actuation_noise: NonNegative = Field(
        0.02, description="Relative Gaussian noise on every stage velocity command."
    )
    calibration_error_m: NonNegative = Field(
        0.0002,
        description="σ of the robot's calibration of each fixed part's position (m; x and y, "
        "drawn per trial): where the robot believes the parts are, as a camera from above "
        "would tell it. The controllers and ψ use this belief, never the true placement.",
    )
    calibration_error_deg: NonNegative = Field(
        0.2, description="σ of the calibration of each fixed part's orientation (°)."
    )


_Part = FixedPartSpec | MovingPartSpec | CompliantSpec


class SceneSpec(_Strict):
    """A planar cell: fixed parts, the moving part, the stage, the start and the goal."""

    EXECUTION_SETTINGS: ClassVar[frozenset[str]] = frozenset(
        {"variation", "localise_from_contacts", "graze_tube_m", "graze_dwell_s", "free_clearance_m"}
    )
    """The settings only executions read (the randomised cells, the robot's belief of them,
    ψ's graze rule, the DEC's pace in free motion): a demonstration recorded on the nominal
    cell does not depend on them."""

    fixed: list[FixedPartSpec] = Field(min_length=1, description="The fixed parts.")
    moving: MovingPartSpec = Field(description="The part the robot moves.")
    robot: RobotSpec = Field(default_factory=RobotSpec, description="The planar stage.")
    start: StartSpec = Field(description="Start pose or region.")
    goal: GoalSpec = Field(description="Goal formation or pose.")
    thickness_m: Positive = Field(0.02, description="Extent of every part in z (m).")
    friction: NonNegative = Field(0.5, description="Friction coefficient of the contacts.")
    physics_dt_s: Positive = Field(1 / 480, description="Time step of the simulation (s).")
    force_filter_s: NonNegative = Field(
        1 / 48,
        description="The force channels are averaged over this long (s), as a sensor's "
        "anti-aliasing filter does before the 48 Hz process monitor samples them; 0 for raw "
        "readings.",
    )
    contact_tolerance_m: Positive | None = Field(
        None,
        description="How close a vertex must be to an edge to be in contact with it (m); ψ "
        "reads contacts geometrically from the pose. Default (null): 0.3 mm; a corner where "
        "either part has a non-rectangular convex piece may also lie inside the other part by "
        "the simulator's 1 mm rounding of it.",
    )
    contact_stiffness_n_m: Positive | None = Field(
        1e5,
        description="Stiffness of the moving part's contacts (N/m): the compliance of a real "
        "part, sensor and stage, which force control needs; null for rigid contacts.",
    )
    contact_damping_n_s_m: Positive = Field(
        1e3, description="Damping of the compliant contacts (N·s/m)."
    )
    variation: VariationSpec = Field(
        default_factory=VariationSpec, description="Randomisation of execution cells."
    )
    localise_from_contacts: bool = Field(
        True,
        description="Refine the calibrated placement of a fixed part online from contact "
        "events: while its force sensor is loaded, the touching features locate it.",
    )
    graze_tube_m: Positive = Field(
        0.003,
        description="While the robot is within this of the demonstrated course it follows (m; "
        "headings at 0.1 m per radian), a formation off the plan is a graze: it counts as an "
        "event only after lasting graze_dwell_s.",
    )
    graze_dwell_s: Positive = Field(
        0.5, description="How long a graze must last to count as an event (s)."
    )
    free_clearance_m: Positive | None = Field(
        0.001,
        description="In free motion, where the demonstrated course keeps at least this far "
        "from every fixed part as the robot knows them (m), the contact-driven and feature-frame "
        "DECs follow the course at up to the stage's top speed instead of the demonstrator's "
        "pace (its waits "
        "and slow settling); closer in, and in contact, the demonstrated pace. Null: the "
        "demonstrated pace everywhere.",
    )

    @model_validator(mode="after")
    def _check_scene(self) -> SceneSpec:
        errors: list[_Problem] = []
        for part, loc, vertex_labels, edge_labels in self._outlines():
            problem = _outline_problem(part.vertices, vertex_labels, edge_labels)
            if problem is not None:
                errors.append(((*loc, "vertices"), problem, part.vertices))
        _raise(errors, "SceneSpec")  # the checks below need simple polygons
        self._check_labels(errors)
        self._check_start(errors)
        self._check_goal(errors)
        _raise(errors, "SceneSpec")
        return self

    def labels(self) -> dict[str, tuple[str | int, ...]]:
        """Every feature label of the scene, with where it is declared (or generated)."""
        found: dict[str, tuple[str | int, ...]] = {}
        for _part, loc, vertices, edges in self._outlines():
            for kind, labels in (("vertex_labels", vertices), ("edge_labels", edges)):
                for index, label in enumerate(labels):
                    found.setdefault(label, (*loc, kind, index))
        return found

    def _outlines(self) -> list[tuple[_Part, tuple[str | int, ...], list[str], list[str]]]:
        from hds.planar.geometry import letters

        outlines: list[tuple[_Part, tuple[str | int, ...], list[str], list[str]]] = []
        first_vertex, first_edge = 0, 1
        generated = letters(sum(len(part.vertices) for part in self.fixed))
        for index, part in enumerate(self.fixed):
            n = len(part.vertices)
            vertices = part.vertex_labels or generated[first_vertex : first_vertex + n]
            edges = part.edge_labels or [str(first_edge + k) for k in range(n)]
            outlines.append((part, ("fixed", index), list(vertices), list(edges)))
            first_vertex, first_edge = first_vertex + n, first_edge + n
        n = len(self.moving.vertices)
        compliant_count = len(self.moving.compliant.vertices) if self.moving.compliant else 0
        capitals = [label.upper() for label in letters(n + compliant_count)]
        outlines.append(
            (
                self.moving,
                ("moving",),
                list(self.moving.vertex_labels or capitals[:n]),
                list(self.moving.edge_labels or [f"s{k + 1}" for k in range(n)]),
            )
        )
        compliant = self.moving.compliant
        if compliant is not None:
            m = len(compliant.vertices)
            outlines.append(
                (
                    compliant,
                    ("moving", "compliant"),
                    list(compliant.vertex_labels or capitals[n : n + m]),
                    list(compliant.edge_labels or [f"c{k + 1}" for k in range(m)]),
                )
            )
        return outlines

    def moving_names(self) -> list[str]:
        """The moving part's name, and its compliant part's."""
        compliant = self.moving.compliant
        return [self.moving.name] + ([compliant.name] if compliant is not None else [])

    def part_labels(self) -> dict[str, tuple[list[str], list[str]]]:
        """Vertex and edge labels of every part by name (generated where not given)."""
        return {part.name: (v, e) for part, _, v, e in self._outlines()}

    def features_of(self, part: str) -> set[str]:
        """Every feature label (vertices and edges) of the part named ``part``."""
        vertices, edges = self.part_labels()[part]
        return {*vertices, *edges}

    def _check_labels(self, errors: list[_Problem]) -> None:
        seen: dict[str, tuple[str | int, ...]] = {}
        names: dict[str, int] = {}
        for index, part in enumerate(self.fixed):
            if part.name in names:
                errors.append(
                    (
                        ("fixed", index, "name"),
                        f"part name {part.name!r} is already used by fixed[{names[part.name]}]",
                        part.name,
                    )
                )
            names.setdefault(part.name, index)
        for _, loc, vertices, edges in self._outlines():
            for kind, labels in (("vertex_labels", vertices), ("edge_labels", edges)):
                for index, label in enumerate(labels):
                    if label in seen:
                        where = "scene." + format_loc(seen[label])
                        errors.append(
                            (
                                (*loc, kind, index),
                                f"feature label {label!r} is already used ({where}); every "
                                "vertex and edge of the scene needs its own label",
                                label,
                            )
                        )
                    seen.setdefault(label, (*loc, kind, index))

    def moving_shape(self, pose: tuple[float, float, float]) -> BaseGeometry:
        """The moving part (and its extended compliant part) placed at ``pose``: a polygon, or
        several where the compliant part does not touch the body."""
        import shapely
        import shapely.affinity

        shapes = [self.moving.shape()]
        if self.moving.compliant is not None:
            shapes.append(self.moving.compliant.shape())
        union = shapely.union_all(shapes)
        x, y, theta = pose
        c, s = math.cos(theta), math.sin(theta)
        return shapely.affinity.affine_transform(union, [c, -s, s, c, x, y])

    def overlap(
        self, pose: tuple[float, float, float], inset_m: float = 0.0
    ) -> tuple[str, float] | None:
        """The first fixed part the moving part overlaps at ``pose`` (shrunk by ``inset_m``
        all round) and the overlap in m², or None when it is clear of every one."""
        moving = self.moving_shape(pose)
        if inset_m > 0:
            moving = moving.buffer(-inset_m)
        for part in self.fixed:
            area = moving.intersection(part.shape()).area
            if area > 1e-9:
                return part.name, area
        return None

    def _check_start(self, errors: list[_Problem]) -> None:
        for pose in self.start.poses():
            found = self.overlap(pose)
            if found is not None:
                loc = ("start", "pose") if self.start.pose is not None else ("start", "region")
                errors.append(
                    (
                        loc,
                        f"the moving part starts inside fixed part {found[0]!r} (overlap "
                        f"{found[1] * 1e6:.1f} mm² at {pose_text(pose)}); move the start clear "
                        "of it",
                        list(pose),
                    )
                )
                return

    def start_offset(self, pose: tuple[float, float, float]) -> float:
        """How far ``pose`` lies from the start (m): from the start pose, or outside the start
        region's box (0 inside it); headings are not compared."""
        if self.start.pose is not None:
            return math.hypot(pose[0] - self.start.pose.x_m, pose[1] - self.start.pose.y_m)
        region = self.start.region
        assert region is not None  # a start is a pose or a region (validated)
        dx = max(region.x_m[0] - pose[0], 0.0, pose[0] - region.x_m[1])
        dy = max(region.y_m[0] - pose[1], 0.0, pose[1] - region.y_m[1])
        return math.hypot(dx, dy)

    def _check_goal(self, errors: list[_Problem]) -> None:
        if self.goal.pose is not None:
            pose = self.goal.pose.as_tuple()
            found = self.overlap(pose, inset_m=self.goal.tolerance_m)
            shape = self.moving_shape(pose)
            gap = min(shape.distance(part.shape()) for part in self.fixed)
            if gap > self.goal.tolerance_m:
                errors.append(
                    (
                        ("goal", "pose"),
                        f"the goal pose touches no fixed part (the nearest is {gap * 1e3:.1f} mm "
                        f"away, beyond the goal's {self.goal.tolerance_m * 1e3:g} mm tolerance): "
                        "a pose goal is where the part comes to rest against the fixed parts; "
                        "move it onto them or give a larger tolerance_m",
                        list(pose),
                    )
                )
            if found is not None:
                errors.append(
                    (
                        ("goal", "pose"),
                        f"the goal pose puts the moving part inside fixed part {found[0]!r} "
                        f"(overlap {found[1] * 1e6:.1f} mm² at {pose_text(pose)}, more than "
                        f"its {self.goal.tolerance_m * 1e3:g} mm tolerance); no trial can "
                        "reach it: move the goal clear of the part",
                        list(pose),
                    )
                )
        labels = self.labels()
        moving = {
            label
            for name, (v, e) in self.part_labels().items()
            for label in (*v, *e)
            if name in self.moving_names()
        }
        vertices = {label for v, _ in self.part_labels().values() for label in v}
        for index, pair in enumerate(self.goal.pairs()):
            if all(label in labels for label in pair):
                sides = sum(label in moving for label in pair)
                kinds = sum(label in vertices for label in pair)
                if sides != 1 or kinds != 1:
                    errors.append(
                        (
                            ("goal", "contacts", index),
                            f"contact {list(pair)} must pair a vertex with an edge, one of the "
                            "moving part and one of a fixed part",
                            list(pair),
                        )
                    )
            for end, label in enumerate(pair):
                if label not in labels:
                    errors.append(
                        (("goal", "contacts", index, end), unknown_feature(label, labels), label)
                    )

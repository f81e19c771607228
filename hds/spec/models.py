"""The task language, version 1 (DESIGN §3), as strict pydantic models.

A task declares the automaton of contact formations (states with their dof ``A_i``, and arcs), its
default start and goal, demonstrated state paths with durations, and named dispositions (weights
of the planner's cost terms). Structure is checked field by field; cross-references (a transition
naming an undeclared state, a demonstrated step that is not an arc, …) are checked by field
validators that report the exact location of each problem, so one pass reports every problem in
every section whose own structure is sound.
"""

from __future__ import annotations

import difflib
import functools
import itertools
from collections.abc import Iterable, Mapping
from typing import Annotated, Literal

import numpy as np
import scipy.sparse
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    PlainValidator,
    Strict,
    ValidationError,
    ValidationInfo,
    WithJsonSchema,
    field_validator,
    model_validator,
)
from pydantic_core import InitErrorDetails, PydanticCustomError
from scipy.sparse.csgraph import breadth_first_order

from hds.contacts import ContactFormation
from hds.planning.costs import cost_term_names, unknown_term_message
from hds.planning.weights import MAX_WEIGHT
from hds.spec.controllers import ControllerSpec
from hds.spec.ids import StateId, StateIdPairs, check_state_id, describe
from hds.spec.refinement import RefinementSpec, refine_applies
from hds.spec.scene import SCENE_PLUGIN, PoseSpec, SceneSpec, pose_text, unknown_feature

LANGUAGE_VERSION = 1

FAR_START_M = 0.005
"""A waypoint demonstration starting further than this from the scene's start is warned of (a
heading turned in free space is not: the stage turns it on the way)."""


def check_feature(value: object) -> str:
    """A contact feature label (``a``, ``7``); integers become strings."""
    if isinstance(value, int) and not isinstance(value, bool):
        return str(value)
    if isinstance(value, str) and value.strip():
        return value
    raise PydanticCustomError(
        "feature",
        "expected a feature label (a letter or number such as a or 7), not {what}",
        {"what": describe(value)},
    )


Feature = Annotated[
    str,
    PlainValidator(check_feature),
    WithJsonSchema({"anyOf": [{"type": "string", "minLength": 1}, {"type": "integer"}]}),
]
Name = Annotated[str, Strict(), Field(min_length=1, pattern=r"\S")]


def _file_name(name: str) -> str:
    """A task's and a demonstration's names become file names (``demos/TASK/NAME.npz``): no
    folder separators, no leading dot, nothing a file system cannot hold."""
    unsafe = set(name) & set('/\\:*?"<>|\0') or name.startswith(".") or len(name) > 100
    if unsafe or any(ord(c) < 32 for c in name):
        raise PydanticCustomError(
            "task_spec",
            "{message}",
            {
                "message": f"{name!r} cannot name a file, and this name becomes one "
                "(demos/TASK/NAME.npz): use letters, digits, spaces, '-', '_' and '.', without "
                "a leading '.' and at most 100 characters"
            },
        )
    return name


FileName = Annotated[Name, AfterValidator(_file_name)]
Weight = Annotated[float, Strict(), Field(ge=0, le=MAX_WEIGHT, allow_inf_nan=False)]
MAX_DURATION_S = 1e6
"""A demonstrated step longer than this (11.6 days) is a typo."""
MAX_DOF = 6
"""A rigid part has at most six degrees of freedom."""
Duration = Annotated[float, Strict(), Field(gt=0, le=MAX_DURATION_S, allow_inf_nan=False)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _Problems:
    """Collects located problems and raises them as one ``ValidationError``."""

    def __init__(self) -> None:
        self.errors: list[InitErrorDetails] = []

    def add(self, loc: tuple[str | int, ...], message: str, value: object) -> None:
        error = PydanticCustomError("task_spec", "{message}", {"message": message})
        self.errors.append(InitErrorDetails(type=error, loc=loc, input=value))

    def raise_if_any(self, title: str) -> None:
        if self.errors:
            raise ValidationError.from_exception_data(title, self.errors)


def _undeclared(value: object, declared: Iterable[int | str]) -> str:
    """``99 is not a declared state (declared: 1, 2, 5 …); did you mean 9?``"""
    declared = list(declared)
    shown = ", ".join(str(d) for d in declared[:8]) + (" …" if len(declared) > 8 else "")
    message = f"{value!r} is not a declared state (declared: {shown})"
    same_text = [d for d in declared if str(d) == str(value)]
    if same_text:
        kind = "an integer" if isinstance(same_text[0], int) else "a string"
        return message + f"; did you mean {same_text[0]!r} ({kind})?"
    by_text = {str(d): d for d in declared}
    close = difflib.get_close_matches(str(value), list(by_text), n=1)
    return message + (f"; did you mean {by_text[close[0]]!r}?" if close else "")


class StateSpec(_Strict):
    """A discrete state γ: one contact formation and the dof ``A_i`` the moving part keeps in it."""

    id: StateId = Field(description="Unique id of the state, an integer or a string.")
    label: Annotated[str, Strict()] | None = Field(
        None, description="Optional human-readable name, e.g. 'free'."
    )
    contacts: list[tuple[Feature, Feature]] = Field(
        default_factory=list,
        description="The contact formation: pairs of features in contact, e.g. [[a, 7], [b, 3]]; "
        "[] is free motion. Pairs are unordered and so is the list.",
    )
    dof: Annotated[int, Strict()] = Field(
        ge=0, le=MAX_DOF, description="Degrees of freedom A_i of the moving part in this state."
    )
    bands: list[Annotated[str, Strict(), Field(min_length=1)]] = Field(
        default_factory=list,
        description="With a 'refine:' section: the band of each refinement that splits this "
        "formation, in declaration order (for example [c1]); [] for an unsplit state.",
    )

    @field_validator("contacts")
    @classmethod
    def _check_pairs(cls, pairs: list[tuple[str, str]]) -> list[tuple[str, str]]:
        if len(pairs) == 1 and pairs[0][0] != pairs[0][1]:
            return pairs  # the common case (one contact) without a set
        keys = {frozenset(pair) for pair in pairs}
        if len(keys) == len(pairs) and all(len(key) == 2 for key in keys):
            return pairs
        problems = _Problems()
        seen: dict[frozenset[str], int] = {}
        for index, pair in enumerate(pairs):
            key = frozenset(pair)
            if len(key) == 1:
                problems.add((index,), f"a feature cannot touch itself: {list(pair)}", list(pair))
            elif key in seen:
                problems.add(
                    (index,),
                    f"contact {'-'.join(pair)} is listed twice (also at contacts[{seen[key]}])",
                    list(pair),
                )
            seen.setdefault(key, index)
        problems.raise_if_any("StateSpec")
        return pairs

    @functools.cached_property
    def formation(self) -> ContactFormation:
        return ContactFormation.of(self.contacts, self.bands)


class WaypointSpec(PoseSpec):
    """A pose of a scripted demonstration and how the stage gets there from the previous one."""

    speed_m_s: Annotated[float, Field(gt=0, allow_inf_nan=False)] | None = Field(
        None,
        description="The speed of this segment (default: the stage's): the stage moves along "
        "the straight line from the previous waypoint to this one at this speed (it servos at "
        "5/s to a reference point that runs along the line), its heading turning in proportion "
        "(at most the stage's rate).",
    )
    force_n: Annotated[float, Field(gt=0, allow_inf_nan=False)] | None = Field(
        None,
        description="The most the stage pushes with while the segment's motion is held back by "
        "a contact, in the direction it is held back (default: the stage's limit on each "
        "axis): put the pose beyond a contact to press into it — ahead along the travel to push "
        "into it, or across the travel (the line held a few mm beyond a surface) to press on the "
        "surface with this force while sliding along it; sliding, the push and the friction it "
        "overcomes share this force (the push along the surface's normal is force_n/√(1 + μ²)).",
    )
    duration_s: Duration | None = Field(
        None,
        description="How long to servo towards the pose (default: until it is reached, within "
        "0.2 mm and 0.3°, or the motion stalls against a contact, slower than 0.5 mm/s for "
        "0.3 s; at most 1.5 times the segment's travel time at its speed plus 1 s).",
    )


Topic = Annotated[str, Strict(), Field(pattern=r"^/\S*$", description="A ROS topic name.")]
Frame = Annotated[str, Strict(), Field(min_length=1, pattern=r"^\S+$")]
BAG_SUFFIXES = (".bag", ".mcap", ".db3")
"""A ``log:`` ending in one of these is a ROS bag (ROS 1 ``.bag``; a ROS 2 bag's ``.mcap`` or
``.db3`` file, or its folder when the demonstration has ``topics:``)."""


class TfPairSpec(_Strict):
    """A pose read from the bag's ``/tf`` and ``/tf_static``: ``tf: [parent, child]``, the
    child frame in the parent frame (through any chain of frames between them)."""

    tf: tuple[Frame, Frame] = Field(description="The parent frame and the child frame.")


class JointSpec(_Strict):
    """One joint of a ``sensor_msgs/JointState`` topic."""

    topic: Topic = Field(description="The JointState topic.")
    joint: Name = Field(description="The joint's name in the message's 'name' list.")


class TopicMapSpec(_Strict):
    """Which topics of a ROS bag carry a demonstration's channels. Stamps are the messages'
    header stamps; the plugin resamples every channel to its monitor's rate."""

    pose: Topic | TfPairSpec | None = Field(
        None,
        description="The moving part's pose: a geometry_msgs/PoseStamped topic, or a tf frame "
        "pair {tf: [cell frame, part frame]}.",
    )
    wrench: Topic | dict[Name, Topic] | None = Field(
        None,
        description="geometry_msgs/WrenchStamped topics, the force in the cell's frame: one per "
        "fixed part ({part: topic}), or one topic for a cell of one fixed part.",
    )
    compliant: Topic | JointSpec | None = Field(
        None,
        description="The compliant joint: a sensor_msgs/JointState topic (its only joint), or "
        "{topic, joint}.",
    )
    placement: dict[Name, TfPairSpec] | None = Field(
        None,
        description="Where each fixed part truly is: a tf frame pair per part, the part's frame "
        "being the cell frame moved with the part (identity: the part is where the scene "
        "declares it).",
    )


def is_bag_log(log: str) -> bool:
    """Whether a ``log:`` names a ROS bag file (by its suffix)."""
    return log.lower().endswith(BAG_SUFFIXES)


class DemonstrationSpec(_Strict):
    """One demonstration: a state path with the duration of each transition, a log file that
    the task's plugin segments into one (ψ, α on the recorded channels), or waypoints that the
    plugin executes in simulation and records as a log (``hds demonstrate FILE --all``)."""

    name: FileName = Field(
        description="Unique name of the demonstration (its recording's file name)."
    )
    path: list[StateId] | None = Field(
        None, min_length=2, description="The demonstrated state path; states may repeat."
    )
    durations: list[Duration] | None = Field(
        None, description="Seconds per transition, len(path) - 1 of them, each > 0."
    )
    log: Annotated[str, Strict(), Field(min_length=1)] | None = Field(
        None,
        description="A recorded demonstration log, relative to the task file, instead of "
        "path and durations; needs 'task' (the plugin that segments it). With waypoints: where "
        "their recording goes (default demos/TASK-NAME/DEMO-NAME.npz).",
    )
    waypoints: list[WaypointSpec] | None = Field(
        None,
        min_length=2,
        description="A scripted demonstration on the scene: the first pose is where it starts, "
        "the stage then servos through the others.",
    )
    topics: TopicMapSpec | None = Field(
        None,
        description="For a log that is a ROS 1 or ROS 2 bag: the topics of its channels (pose, "
        "wrench, compliant joint, joint states, fixed parts' placement).",
    )

    @field_validator("durations")
    @classmethod
    def _check_length(
        cls, durations: list[float] | None, info: ValidationInfo
    ) -> list[float] | None:
        path = info.data.get("path")
        if path is not None and durations is not None and len(durations) != len(path) - 1:
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {
                    "message": f"{len(durations)} duration{'s' * (len(durations) != 1)} for "
                    f"a path of {len(path)} states; give one per transition ({len(path) - 1})"
                },
            )
        return durations

    @model_validator(mode="after")
    def _path_or_log(self) -> DemonstrationSpec:
        if self.topics is not None and (self.log is None or self.waypoints is not None):
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {
                    "message": "'topics' maps the channels of a recorded bag: give the bag as "
                    "'log' (and no 'waypoints')"
                },
            )
        if self.log is not None and is_bag_log(self.log) and self.topics is None:
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {
                    "message": f"{self.log!r} is a ROS bag: give 'topics', the topic of each "
                    "channel (for example topics: {pose: /part/pose, wrench: {left: "
                    "/left/wrench}})"
                },
            )
        if self.waypoints is not None:
            if self.path is not None or self.durations is not None:
                raise PydanticCustomError(
                    "task_spec",
                    "{message}",
                    {"message": "give either 'waypoints' or 'path' with 'durations', not both"},
                )
            return self
        if self.log is not None and (self.path is not None or self.durations is not None):
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {"message": "give either 'log' or 'path' with 'durations', not both"},
            )
        if self.log is None and (self.path is None or self.durations is None):
            missing = "'path'" if self.path is None else "'durations'"
            raise PydanticCustomError(
                "task_spec",
                "{message}",
                {"message": f"{missing} is missing: give 'path' and 'durations', or a 'log'"},
            )
        return self

    def recording(self, task_name: str) -> str | None:
        """The log this demonstration is read from, relative to the task file: ``log``, or for
        waypoints ``demos/TASK-NAME/DEMO-NAME.npz`` (None for a path with durations)."""
        if self.log is not None:
            return self.log
        if self.waypoints is not None:
            return f"demos/{task_name}/{self.name}.npz"
        return None

    @property
    def steps(self) -> list[tuple[int | str, int | str]]:
        """The demonstrated transitions ``(i, j)`` in order (none for an unsegmented log)."""
        path = self.path or []
        return list(itertools.pairwise(path))


def check_term_name(value: object) -> str:
    """A disposition key must name a registered cost term (checked when the file is read)."""
    if isinstance(value, str) and value in cost_term_names():
        return value
    name = value if isinstance(value, str) else describe(value)
    raise PydanticCustomError("task_spec", "{message}", {"message": unknown_term_message(name)})


TermName = Annotated[
    str, PlainValidator(check_term_name), WithJsonSchema({"type": "string", "minLength": 1})
]
Dispositions = dict[Name, dict[TermName, Weight]]


class TaskSpec(_Strict):
    """A task: its automaton, default start and goal, demonstrations and dispositions."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=True,
        json_schema_extra={
            "anyOf": [{"required": ["states", "start", "goal"]}, {"required": ["scene"]}]
        },
    )

    hds: Literal[1] = Field(description="Language version; this hds reads version 1.")
    name: FileName = Field(description="Name of the task (its recordings' folder name).")
    description: Annotated[str, Strict()] | None = Field(None, description="Free text.")
    task: Annotated[str, Strict(), Field(min_length=1)] | None = Field(
        None, description="The task plugin (see hds tasks) that segments demonstration logs."
    )
    scene: SceneSpec | None = Field(
        None,
        description="A planar cell declared in the file (parts, stage, start, goal): run by "
        f"the '{SCENE_PLUGIN}' plugin unless 'task' names another; 'hds discover' fills the "
        "states and transitions.",
    )
    refine: list[RefinementSpec] = Field(
        default_factory=list,
        description="Channels whose bands split the states (compression, theta, region): a "
        "state is then a contact formation in one band of each.",
    )
    states: list[StateSpec] = Field(
        default_factory=list,
        description="The states of the automaton (at least one; with a scene, hds discover "
        "writes them).",
    )
    transitions: StateIdPairs = Field(
        default_factory=list, description="Arcs of the automaton, each [from, to]."
    )
    start: StateId | None = Field(None, description="Default start state (required with states).")
    goal: StateId | None = Field(None, description="Default goal state (required with states).")
    demonstrations: list[DemonstrationSpec] = Field(
        default_factory=list, description="Demonstrated state paths with durations."
    )
    dispositions: Dispositions = Field(
        default_factory=dict,
        description="Named weight sets of the cost terms (count, time, reliability, length, and "
        "any registered term); unnamed terms weigh 1.",
    )
    controllers: list[ControllerSpec] = Field(
        default_factory=list,
        description="Force strategies of the force DEC, one per transition (guarded-move, "
        "force-slide, compliant-insertion, spiral-search).",
    )

    @field_validator("states")
    @classmethod
    def _check_unique_states(cls, states: list[StateSpec]) -> list[StateSpec]:
        problems = _Problems()
        ids: dict[int | str, int] = {}
        texts: dict[str, int] = {}
        formations: dict[ContactFormation, int] = {}
        for index, state in enumerate(states):
            if state.id in ids:
                first = ids[state.id]
                problems.add(
                    (index, "id"),
                    f"duplicate state id {state.id!r} (first declared "
                    f"at states[{first}]); give each state its own id",
                    state.id,
                )
            elif str(state.id) in texts:
                other = states[texts[str(state.id)]].id
                problems.add(
                    (index, "id"),
                    f"state id {state.id!r} reads the same as state "
                    f"{other!r} (states[{texts[str(state.id)]}]); rename one of them",
                    state.id,
                )
            ids.setdefault(state.id, index)
            texts.setdefault(str(state.id), index)
            formation = state.formation
            if formation in formations:
                earlier = states[formations[formation]]
                problems.add(
                    (index, "contacts"),
                    f"contact formation {formation} is already state {earlier.id!r} "
                    f"(states[{formations[formation]}]); a state is a unique contact formation",
                    state.contacts,
                )
            formations.setdefault(formation, index)
        problems.raise_if_any("TaskSpec.states")
        return states

    @field_validator("transitions")
    @classmethod
    def _check_transitions(
        cls, transitions: list[tuple[int | str, int | str]], info: ValidationInfo
    ) -> list[tuple[int | str, int | str]]:
        declared = _declared(info)
        ends = set(itertools.chain.from_iterable(transitions))
        if (
            (declared is None or ends <= declared.keys())
            and len(set(transitions)) == len(transitions)
            and not any(source == target for source, target in transitions)
        ):
            return transitions  # the common case, checked in bulk
        problems = _Problems()
        seen: dict[tuple[int | str, int | str], int] = {}
        for index, (source, target) in enumerate(transitions):
            for end, state in enumerate((source, target)):
                if declared is not None and state not in declared:
                    problems.add((index, end), _undeclared(state, declared), state)
            if source == target:
                problems.add(
                    (index,),
                    f"[{source}, {target}] is a self-loop; a transition "
                    "changes the contact formation",
                    [source, target],
                )
            elif (source, target) in seen:
                problems.add(
                    (index,),
                    f"transition [{source}, {target}] is already listed at "
                    f"transitions[{seen[source, target]}]",
                    [source, target],
                )
            seen.setdefault((source, target), index)
        problems.raise_if_any("TaskSpec.transitions")
        return transitions

    @field_validator("start", "goal")
    @classmethod
    def _check_declared(cls, state: int | str | None, info: ValidationInfo) -> int | str | None:
        declared = _declared(info)
        if state is not None and declared is not None and state not in declared:
            raise PydanticCustomError(
                "task_spec", "{message}", {"message": _undeclared(state, declared)}
            )
        return state

    @field_validator("demonstrations")
    @classmethod
    def _check_demonstrations(
        cls, demonstrations: list[DemonstrationSpec], info: ValidationInfo
    ) -> list[DemonstrationSpec]:
        declared = _declared(info)
        arcs = set(info.data["transitions"]) if "transitions" in info.data else None
        problems = _Problems()
        names: dict[str, int] = {}
        scene_declared = (info.context or {}).get("declares_scene", False)  # maybe invalid
        plain_logs = [i for i, d in enumerate(demonstrations) if d.log and d.waypoints is None]
        no_scene = info.data.get("scene") is None and not scene_declared
        if plain_logs and not info.data.get("task") and no_scene:
            problems.add(
                (plain_logs[0], "log"),
                "a demonstration log needs the top-level field 'task' naming the plugin "
                "that segments it (for example 'task: spindle')",
                None,
            )
        for index, demo in enumerate(demonstrations):
            if demo.waypoints is not None and no_scene:
                problems.add(
                    (index, "waypoints"),
                    "waypoint demonstrations run on a simulated scene: add a 'scene:' section",
                    None,
                )
            if demo.name in names:
                problems.add(
                    (index, "name"),
                    f"duplicate demonstration name {demo.name!r} "
                    f"(first at demonstrations[{names[demo.name]}])",
                    demo.name,
                )
            names.setdefault(demo.name, index)
            undeclared = False
            for step, state in enumerate(demo.path or []):
                if declared is not None and state not in declared:
                    problems.add((index, "path", step), _undeclared(state, declared), state)
                    undeclared = True
            if arcs is None or undeclared:
                continue
            for step, (source, target) in enumerate(demo.steps):
                if (source, target) not in arcs:
                    problems.add(
                        (index, "path", step + 1),
                        f"the demonstrated step {source} -> {target} is not a transition of the "
                        f"automaton; add [{source}, {target}] to transitions or fix the path",
                        target,
                    )
        problems.raise_if_any("TaskSpec.demonstrations")
        return demonstrations

    @field_validator("controllers")
    @classmethod
    def _check_controllers(
        cls, controllers: list[ControllerSpec], info: ValidationInfo
    ) -> list[ControllerSpec]:
        declared = _declared(info)
        arcs = set(info.data["transitions"]) if "transitions" in info.data else None
        problems = _Problems()
        seen: dict[tuple[int | str, int | str], int] = {}
        for index, controller in enumerate(controllers):
            source, target = controller.transition
            undeclared = False
            for end, state in enumerate((source, target)):
                if declared is not None and state not in declared:
                    problems.add((index, "transition", end), _undeclared(state, declared), state)
                    undeclared = True
            if not undeclared and arcs is not None and (source, target) not in arcs:
                problems.add(
                    (index, "transition"),
                    f"{source} -> {target} is not a transition of the automaton; a strategy "
                    "drives one of the declared transitions",
                    [source, target],
                )
            elif (source, target) in seen:
                problems.add(
                    (index, "transition"),
                    f"transition [{source}, {target}] already has a strategy at "
                    f"controllers[{seen[source, target]}]",
                    [source, target],
                )
            seen.setdefault((source, target), index)
        problems.raise_if_any("TaskSpec.controllers")
        return controllers

    @property
    def plugin(self) -> str | None:
        """The task plugin that runs this file: ``task``, or the planar plugin for a scene."""
        return self.task or (SCENE_PLUGIN if self.scene is not None else None)

    @property
    def discovered(self) -> bool:
        """Whether the automaton is declared (a scene file has none until hds discover)."""
        return bool(self.states)

    @model_validator(mode="after")
    def _check_scene_features(self) -> TaskSpec:
        if self.scene is None:
            return self
        labels = self.scene.labels()
        problems = _Problems()
        for index, demo in enumerate(self.demonstrations):
            if demo.waypoints is None:
                continue
            first = demo.waypoints[0].as_tuple()
            found = self.scene.overlap(first)
            if found is not None:
                problems.add(
                    ("demonstrations", index, "waypoints", 0),
                    f"the first waypoint puts the moving part inside fixed part {found[0]!r} "
                    f"(overlap {found[1] * 1e6:.1f} mm² at {pose_text(first)}); the "
                    "simulator would fling the part out: start the demonstration clear of it",
                    demo.waypoints[0].model_dump(exclude_none=True),
                )
        for index, state in enumerate(self.states):
            for pair_index, pair in enumerate(state.contacts):
                for end, feature in enumerate(pair):
                    if feature not in labels:
                        problems.add(
                            ("states", index, "contacts", pair_index, end),
                            unknown_feature(feature, labels),
                            feature,
                        )
        problems.raise_if_any("TaskSpec")
        return self

    @model_validator(mode="after")
    def _check_refinement(self) -> TaskSpec:
        problems = _Problems()
        channels: dict[str, int] = {}
        for index, refinement in enumerate(self.refine):
            if refinement.channel in channels:
                problems.add(
                    ("refine", index, "channel"),
                    f"channel {refinement.channel!r} is already refined at "
                    f"refine[{channels[refinement.channel]}]; give all its bands there",
                    refinement.channel,
                )
            channels.setdefault(refinement.channel, index)
            compliant = self.scene is not None and self.scene.moving.compliant is not None
            if refinement.channel == "compression" and self.scene is not None and not compliant:
                problems.add(
                    ("refine", index, "channel"),
                    "channel 'compression' needs a compliant joint (scene.moving.compliant)",
                    refinement.channel,
                )
        for index, state in enumerate(self.states):
            splitting = [r for r in self.refine if refine_applies(r, state.formation)]
            if not state.bands:
                continue
            if not self.refine:
                problems.add(
                    ("states", index, "bands"),
                    "the state names bands but the task declares no 'refine:' section",
                    state.bands,
                )
            elif len(state.bands) != len(splitting):
                problems.add(
                    ("states", index, "bands"),
                    f"{len(state.bands)} bands for {len(splitting)} refinement"
                    f"{'s' * (len(splitting) != 1)} splitting this formation; give one band "
                    "of each, in the order of 'refine:', or none (after changing 'refine:', "
                    "run 'hds discover FILE --in-place' again)",
                    state.bands,
                )
            else:
                for step, (band, refinement) in enumerate(zip(state.bands, splitting, strict=True)):
                    labels = refinement.band_labels()
                    if band not in labels:
                        same = [label for label in labels if label.lower() == band.lower()]
                        close = same or difflib.get_close_matches(band, labels, n=1)
                        hint = f"; did you mean {close[0]!r}?" if close else ""
                        problems.add(
                            ("states", index, "bands", step),
                            f"{band!r} is not a band of channel {refinement.channel!r} "
                            f"(bands: {', '.join(labels)}){hint}",
                            band,
                        )
        problems.raise_if_any("TaskSpec.refine")
        return self

    @model_validator(mode="after")
    def _check_goal_reachable(self) -> TaskSpec:
        problems = _Problems()
        if not self.states:
            if self.scene is None:
                problems.add(
                    ("states",),
                    "a task needs at least one state (or a 'scene:' section, from which "
                    "'hds discover FILE -o FILE' writes them)",
                    [],
                )
            for field in ("start", "goal"):
                if getattr(self, field) is not None:
                    problems.add((field,), f"'{field}' names a state, but none is declared", None)
            problems.raise_if_any("TaskSpec")
            return self
        for field in ("start", "goal"):
            if getattr(self, field) is None:
                problems.add(
                    (field,),
                    f"required field {field!r} is missing; add it (for example "
                    f"'{field}: {self.states[0].id!r}')",
                    None,
                )
        problems.raise_if_any("TaskSpec")
        start, goal = self.start, self.goal
        assert start is not None and goal is not None  # both required just above
        if goal not in self.reachable_states:
            problems = _Problems()
            problems.add(
                ("goal",),
                f"goal {self.goal!r} cannot be reached from start {self.start!r} over the "
                "declared transitions; add the missing transitions or change start/goal",
                self.goal,
            )
            problems.raise_if_any("TaskSpec")
        return self

    @functools.cached_property
    def reachable_states(self) -> frozenset[int | str]:
        """The states the start reaches over the declared transitions (itself included)."""
        if self.start is None:
            return frozenset()
        ids = [state.id for state in self.states]
        index = {state_id: i for i, state_id in enumerate(ids)}
        count = len(self.transitions)
        ends = np.fromiter(
            map(index.__getitem__, itertools.chain.from_iterable(self.transitions)),
            np.int64,
            2 * count,
        ).reshape(count, 2)
        graph = scipy.sparse.csr_array(
            (np.ones(count, dtype=np.int8), (ends[:, 0], ends[:, 1])), shape=(len(ids), len(ids))
        )
        order = breadth_first_order(graph, index[self.start], return_predecessors=False)
        return frozenset(ids[i] for i in order)

    def _far_starts(self) -> list[tuple[tuple[str | int, ...], str]]:
        """Waypoint demonstrations that start away from the scene's start (maybe meant)."""
        found: list[tuple[tuple[str | int, ...], str]] = []
        if self.scene is None:
            return found
        for index, demo in enumerate(self.demonstrations):
            if demo.waypoints is None:
                continue
            first = demo.waypoints[0].as_tuple()
            distance_m = self.scene.start_offset(first)
            if distance_m > FAR_START_M:
                found.append(
                    (
                        ("demonstrations", index, "waypoints", 0),
                        f"demonstration {demo.name!r} starts {distance_m * 1e3:.1f} mm from "
                        "the scene's start; trials start there, so its "
                        "first segment may not fit them (start it at the scene's start, or "
                        "ignore this if the detour is meant)",
                    )
                )
        return found

    def state(self, state_id: int | str) -> StateSpec:
        """The declared state with this id (``KeyError`` if there is none)."""
        for state in self.states:
            if state.id == state_id:
                return state
        raise KeyError(state_id)

    def warnings(self) -> list[tuple[tuple[str | int, ...], str]]:
        """Located warnings about the input: logs read from outside the task file's folder,
        waypoint demonstrations that start away from the scene's start."""
        outside: list[tuple[tuple[str | int, ...], str]] = [
            (
                ("demonstrations", index, "log"),
                f"reads {demo.log!r}, outside the task file's folder (a shared task file "
                "carries its logs beside it)",
            )
            for index, demo in enumerate(self.demonstrations)
            if demo.log is not None and leaves_folder(demo.log)
        ]
        return outside + self._far_starts()

    def shape_warnings(self) -> list[tuple[tuple[str | int, ...], str]]:
        """Located warnings about the automaton's shape: dead-end states (no arc leaves them and
        they are not the goal) and states the start cannot reach. ``hds validate`` prints them;
        for an automaton ``hds discover`` wrote, its summary says them once."""
        if not self.states or self.start is None:
            return []
        reachable = self.reachable_states
        dead_ends = set(self.dead_ends())
        found: list[tuple[tuple[str | int, ...], str]] = []
        for index, state in enumerate(self.states):
            if state.id in dead_ends:
                found.append(
                    (
                        (("states", index, "id")),
                        f"state {state.id!r} is a dead end: no "
                        "transition leaves it and it is not the goal",
                    )
                )
            if state.id not in reachable:
                found.append(
                    (
                        (("states", index, "id")),
                        f"state {state.id!r} cannot be reached from start {self.start!r}",
                    )
                )
        return found

    def dead_ends(self) -> list[int | str]:
        """States no transition leaves, other than the goal."""
        leaving = {source for source, _ in self.transitions}
        return [s.id for s in self.states if s.id != self.goal and s.id not in leaving]


def leaves_folder(relative: str) -> bool:
    """Whether a path written in a task file leads outside the file's folder (absolute, or
    climbing out with ``..``)."""
    import os.path

    normal = os.path.normpath(relative)
    return os.path.isabs(relative) or normal == ".." or normal.startswith(".." + os.sep)


def _declared(info: ValidationInfo) -> Mapping[int | str, object] | None:
    """The declared states by id, or None when they cannot be known.

    When ``states`` itself failed validation, the ids a reader found in the raw entries (passed
    as ``context={"declared_ids": [...]}``) stand in, so references are still checked.
    """
    states = info.data.get("states")
    if states is not None:
        return {state.id: state for state in states}
    raw = (info.context or {}).get("declared_ids")
    return None if raw is None else dict.fromkeys(raw)


def raw_state_ids(data: object) -> list[int | str] | None:
    """The valid ids among raw state entries, for checking references when states fail."""
    states = data.get("states") if isinstance(data, dict) else None
    if not isinstance(states, list):
        return None
    ids: list[int | str] = []
    for entry in states:
        if isinstance(entry, dict) and "id" in entry:
            try:
                ids.append(check_state_id(entry["id"]))
            except PydanticCustomError:
                continue
    return ids

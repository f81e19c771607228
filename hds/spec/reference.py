"""The task-language reference in Markdown, generated from the models so it cannot drift."""

from __future__ import annotations

from pydantic import BaseModel
from pydantic.fields import FieldInfo

from hds.planning.costs import cost_term_names
from hds.spec.controllers import CONTROLLER_MODELS, STRATEGY_MODELS
from hds.spec.loader import MAX_FILE_BYTES
from hds.spec.models import (
    DemonstrationSpec,
    JointSpec,
    StateSpec,
    TaskSpec,
    TfPairSpec,
    TopicMapSpec,
    WaypointSpec,
)
from hds.spec.refinement import BoxSpec, RefinementSpec
from hds.spec.scene import (
    CompliantSpec,
    FixedPartSpec,
    GoalSpec,
    MovingPartSpec,
    PoseSpec,
    RegionSpec,
    RobotSpec,
    SceneSpec,
    StartSpec,
    VariationSpec,
)
from hds.spec.yaml_source import MAX_ALIAS_VALUES, MAX_DEPTH, MAX_VALUES

_TYPE_NAMES = {
    ("TaskSpec", "hds"): "the integer 1",
    ("TaskSpec", "name"): "text",
    ("TaskSpec", "description"): "text",
    ("TaskSpec", "task"): "plugin name",
    ("TaskSpec", "states"): "list of [states](#states)",
    ("TaskSpec", "transitions"): "list of [from, to] state-id pairs",
    ("TaskSpec", "start"): "state id",
    ("TaskSpec", "goal"): "state id",
    ("TaskSpec", "demonstrations"): "list of [demonstrations](#demonstrations)",
    ("TaskSpec", "dispositions"): "mapping: name → {cost term: weight ≥ 0}",
    ("StateSpec", "id"): "integer or text",
    ("StateSpec", "label"): "text",
    ("StateSpec", "contacts"): "list of [feature, feature] pairs",
    ("StateSpec", "dof"): "integer ≥ 0",
    ("DemonstrationSpec", "name"): "text",
    ("DemonstrationSpec", "path"): "list of ≥ 2 state ids",
    ("DemonstrationSpec", "durations"): "list of seconds > 0",
    ("DemonstrationSpec", "log"): "file path",
    ("TaskSpec", "controllers"): "list of [controllers](#controllers)",
    ("TaskSpec", "scene"): "[scene](#scene)",
    ("DemonstrationSpec", "waypoints"): "list of ≥ 2 [waypoints](#waypoints)",
    ("DemonstrationSpec", "topics"): "[topic map](#topic-maps)",
    ("TopicMapSpec", "pose"): "topic, or [tf pair](#tf-pairs)",
    ("TopicMapSpec", "wrench"): "topic, or mapping: fixed part → topic",
    ("TopicMapSpec", "compliant"): "topic, or [joint](#joints)",
    ("TopicMapSpec", "placement"): "mapping: fixed part → [tf pair](#tf-pairs)",
    ("TfPairSpec", "tf"): "[parent frame, child frame]",
    ("JointSpec", "topic"): "topic",
    ("JointSpec", "joint"): "text",
    ("TaskSpec", "refine"): "list of [refinements](#refinements)",
    ("StateSpec", "bands"): "list of band names",
    ("RefinementSpec", "channel"): "`compression`, `theta` or `region`",
    ("RefinementSpec", "bands_m"): "list of metres, increasing",
    ("RefinementSpec", "hysteresis_m"): "metres ≥ 0",
    ("RefinementSpec", "bands_deg"): "list of degrees, increasing",
    ("RefinementSpec", "hysteresis_deg"): "degrees ≥ 0",
    ("RefinementSpec", "regions"): "mapping: name → [region](#regions)",
    ("RefinementSpec", "margin_m"): "metres ≥ 0",
    ("RefinementSpec", "states"): "`all`, `contact` or `free`",
    ("BoxSpec", "x_m"): "[low, high] metres",
    ("BoxSpec", "y_m"): "[low, high] metres",
    ("RegionSpec", "x_m"): "[low, high] metres",
    ("RegionSpec", "y_m"): "[low, high] metres",
    ("RegionSpec", "theta_deg"): "[low, high] degrees",
    ("VariationSpec", "friction"): "[low, high], each ≥ 0",
}
SCENE_SECTIONS: list[tuple[str, type[BaseModel]]] = [
    ("Scene", SceneSpec),
    ("Fixed parts", FixedPartSpec),
    ("Moving part", MovingPartSpec),
    ("Compliant joint", CompliantSpec),
    ("Robot", RobotSpec),
    ("Start", StartSpec),
    ("Start region", RegionSpec),
    ("Goal", GoalSpec),
    ("Poses", PoseSpec),
    ("Variation", VariationSpec),
    ("Waypoints", WaypointSpec),
]
_SCENE_TYPES = {
    "fixed": "list of [fixed parts](#fixed-parts)",
    "moving": "[moving part](#moving-part)",
    "compliant": "[compliant joint](#compliant-joint)",
    "robot": "[robot](#robot)",
    "start": "[start](#start)",
    "goal": "[goal](#goal)",
    "variation": "[variation](#variation)",
    "pose": "[pose](#poses)",
    "region": "[start region](#start-region)",
    "vertices": "list of ≥ 3 [x, y] (m)",
    "vertex_labels": "list of labels",
    "edge_labels": "list of labels",
    "name": "text",
    "axis": "[x, y]",
    "contacts": "list of [feature, feature] pairs",
    "friction": "number ≥ 0",
    "x_m": "metres",
    "y_m": "metres",
    "theta_deg": "degrees",
    "theta_rad": "radians",
    "contact_stiffness_n_m": "N/m > 0, or null",
    "contact_tolerance_m": "m > 0, or null (derived)",
    "localise_from_contacts": "true or false",
}
for _title, _model in SCENE_SECTIONS:
    for _name in _model.model_fields:
        _TYPE_NAMES.setdefault((_model.__name__, _name), _SCENE_TYPES.get(_name, "number"))
_CONTROLLER_TYPES = {
    "transition": "[from, to] state-id pair",
    "timeout_s": "seconds > 0",
    "strategy": "the strategy's name",
    "direction": "vector",
    "normal": "vector",
    "axis": "vector",
    "compliant": "list of vectors",
    "plane": "two vectors",
    "anchor": "`entry` or `goal`",
}
for _model in CONTROLLER_MODELS:
    for _name in _model.model_fields:
        _TYPE_NAMES[(_model.__name__, _name)] = _CONTROLLER_TYPES.get(_name, "number > 0")

RULES = [
    "Unknown keys are errors, with the valid keys and a did-you-mean suggestion.",
    "State ids are unique integers or non-empty strings; `5` and `'5'` may not both be used. "
    "Booleans are never ids: YAML 1.1 reads bare `on`, `off`, `yes`, `no` as booleans, so "
    "quote such words.",
    "Contact formations are compared as unordered sets of unordered pairs: `[[a, 7], [b, 3]]` "
    "and `[[3, b], [7, a]]` are the same formation, and two states may not share one.",
    "A transition, `start`, `goal` or demonstrated path may only name declared states; a "
    "transition may not loop on one state or be listed twice.",
    "Every demonstrated step must be a transition of the automaton, and a demonstration has "
    "one duration (> 0 s) per step.",
    "Disposition weights are numbers from 0 to 10^6 for registered cost terms; unnamed terms "
    "weigh 1.",
    "Numbers are bounded to what a robot cell can mean: a state's dof 0–6, a demonstrated "
    "step's duration up to 10^6 s, a scene's coordinates within ±100 m.",
    "A controller names a transition of the automaton, at most one controller per "
    "transition; its directions are non-zero vectors with the same number of components.",
    "The goal must be reachable from the start over the declared transitions. States with no "
    "way out (other than the goal) and states the start cannot reach are warnings.",
    "A scene's polygons are simple (no crossing or touching edges, no repeated vertex, some "
    "area); every feature label of the scene is unique; the moving part does not start inside a "
    "fixed part (checked at the start pose, or the start region's centre and corners); a goal "
    "contact pairs a vertex with an edge, one of the moving part and one of a fixed part, both "
    "declared (or generated) labels. Waypoint demonstrations need a scene; "
    "a waypoint demonstration's first pose is clear of every fixed part (one more than 5 mm "
    "from the scene's start is a warning); a pose goal does not put the moving part into a fixed "
    "part by more than its tolerance: all checked before anything is simulated.",
    "A `refine:` section refines each channel once (compression needs the scene's compliant "
    "joint); band boundaries increase strictly and the hysteresis is under half the narrowest "
    "band; a state's `bands` name one band of each refinement that splits its formation, in the "
    "order of `refine:` (or none, for an unsplit state such as the goal).",
    "YAML is read safely: tags (`!!python/...`), merge keys and duplicate keys are errors. "
    f"Limits, each enforced while the file is read and named in its message: "
    f"{MAX_FILE_BYTES // 2**20} MiB per file, {MAX_VALUES:,} values (scalars, sequences, "
    f"mappings and keys; a file of 10^5 states and 10^6 transitions holds about "
    f"4,200,000), nesting {MAX_DEPTH} levels deep, and {MAX_ALIAS_VALUES:,} values added by "
    "expanding aliases (an alias bomb is refused in milliseconds).",
]


def _default(field: FieldInfo) -> str:
    """How a field's default reads in the table (``required`` when it has none)."""
    if field.is_required():
        return "required"
    value = field.get_default(call_default_factory=True, validated_data={})
    if value is None:
        return "—"
    if isinstance(value, bool):
        return f"`{str(value).lower()}`"
    if isinstance(value, BaseModel):
        return "see below"
    if isinstance(value, tuple):
        value = list(value)
    return f"`{value}`"


def _field_row(model: type[BaseModel], name: str, field: FieldInfo) -> str:
    kind = _TYPE_NAMES.get((model.__name__, name), "")
    return f"| `{name}` | {kind} | {_default(field)} | {field.description or ''} |"


def _table(model: type[BaseModel]) -> list[str]:
    lines = ["| field | type | default | meaning |", "| --- | --- | --- | --- |"]
    lines += [_field_row(model, name, field) for name, field in model.model_fields.items()]
    return lines


def markdown_reference() -> str:
    """The reference page body: one table per model, the cost terms and the load-time rules."""
    sections: list[tuple[str, type[BaseModel]]] = [
        ("Top level", TaskSpec),
        ("States", StateSpec),
        ("Demonstrations", DemonstrationSpec),
        ("Topic maps", TopicMapSpec),
        ("Tf pairs", TfPairSpec),
        ("Joints", JointSpec),
        ("Refinements", RefinementSpec),
        ("Regions", BoxSpec),
    ]
    lines: list[str] = []
    for title, model in sections:
        lines += [f"## {title}", "", (model.__doc__ or "").strip(), "", *_table(model), ""]
    lines += [
        "## Controllers",
        "",
        "Each entry of `controllers:` gives one transition a force strategy of the force DEC, "
        "chosen by `strategy:`. Vectors are in the task's command frame; forces are those the "
        "robot applies, positive along the given vector.",
        "",
    ]
    for name, model in STRATEGY_MODELS.items():
        lines += [f"### `{name}`", "", (model.__doc__ or "").strip(), "", *_table(model), ""]
    for title, model in SCENE_SECTIONS:
        lines += [f"## {title}", "", (model.__doc__ or "").strip(), "", *_table(model), ""]
    terms = ", ".join(f"`{name}`" for name in cost_term_names())
    lines += ["## Cost terms", "", f"Registered cost terms a disposition may weigh: {terms}.", ""]
    lines += ["## Rules checked when a file is read", ""]
    lines += [f"- {rule}" for rule in RULES]
    return "\n".join(lines) + "\n"

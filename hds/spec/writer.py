"""Writing task files: a validated :class:`TaskSpec` as readable YAML, atomically."""

from __future__ import annotations

import os
from pathlib import Path

import yaml

from hds.io import write_atomic
from hds.spec.loader import parse_task
from hds.spec.models import TaskSpec


def _flow(value: object) -> str:
    """``value`` as one line of flow YAML that reads back as ``value``: Unicode as it is, or
    escaped where PyYAML would write a character YAML reads as a line break (U+0085)."""
    text = _dumped(value, readable=True)
    return text if yaml.safe_load(text) == value else _dumped(value, readable=False)


def _dumped(value: object, *, readable: bool) -> str:
    text = yaml.safe_dump(
        value, default_flow_style=True, width=10_000, sort_keys=False, allow_unicode=readable
    )
    return text.removesuffix("\n...\n").rstrip("\n")  # a bare scalar ends its document


def dump_task(spec: TaskSpec, header: str = "") -> str:
    """YAML text of a task: one line per state, transition and demonstration."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    lines += [f"hds: {spec.hds}", f"name: {_flow(spec.name)}"]
    if spec.description is not None:
        lines.append(f"description: {_flow(spec.description)}")
    if spec.task is not None:
        lines.append(f"task: {_flow(spec.task)}")
    if spec.scene is not None:
        scene = yaml.safe_dump(
            {"scene": spec.scene.model_dump(mode="json", exclude_unset=True)},
            default_flow_style=None,
            width=100,
            sort_keys=False,
        )
        lines += scene.rstrip("\n").splitlines()
    if spec.refine:
        lines.append("refine:")
        lines += [
            f"  - {_flow(r.model_dump(mode='json', exclude_unset=True))}" for r in spec.refine
        ]
    lines.append("states:" if spec.states else "states: []")
    for state in spec.states:
        entry: dict[str, object] = {"id": state.id}
        if state.label:
            entry["label"] = state.label
        entry["contacts"] = [list(pair) for pair in state.contacts]
        entry["dof"] = state.dof
        if state.bands:
            entry["bands"] = list(state.bands)
        lines.append(f"  - {_flow(entry)}")
    lines.append("transitions:" if spec.transitions else "transitions: []")
    lines += [f"  - {_flow(list(arc))}" for arc in spec.transitions]
    lines += [
        f"{field}: {_flow(getattr(spec, field))}"
        for field in ("start", "goal")
        if getattr(spec, field) is not None
    ]
    if spec.demonstrations:
        lines.append("demonstrations:")
        for demo in spec.demonstrations:
            if demo.waypoints is None:
                lines.append(f"  - {_flow(demo.model_dump(exclude_none=True))}")
                continue
            lines.append(f"  - name: {_flow(demo.name)}")
            if demo.log is not None:
                lines.append(f"    log: {_flow(demo.log)}")
            lines.append("    waypoints:")
            lines += [
                f"      - {_flow(w.model_dump(mode='json', exclude_unset=True))}"
                for w in demo.waypoints
            ]
    if spec.dispositions:
        lines.append("dispositions:")
        lines += [
            f"  {_flow(name)}: {_flow(weights)}" for name, weights in spec.dispositions.items()
        ]
    return "\n".join(lines) + "\n"


def check_reads_back(spec: TaskSpec, path: str | os.PathLike[str], header: str = "") -> str:
    """The text of ``spec``, checked to read back to ``spec`` (a writer bug otherwise)."""
    text = dump_task(spec, header)
    if parse_task(text, os.fspath(path)).spec != spec:
        raise ValueError(f"{path}: the written task would not read back to the same task")
    return text


def write_task(spec: TaskSpec, path: str | os.PathLike[str], header: str = "") -> Path:
    """Write ``spec`` to ``path`` atomically, after checking the text reads back to ``spec``."""
    return write_atomic(path, check_reads_back(spec, path, header))


AUTOMATON_SECTIONS = ("states", "transitions", "start", "goal", "demonstrations", "dispositions")
"""The top-level sections ``hds discover`` writes; the others are the user's."""


def merge_in_place(original: str, discovered: str) -> str:
    """The text of a task file ``original`` with the automaton sections of ``discovered`` (a
    task written by :func:`dump_task`) put in: a section whose value is unchanged keeps its text
    and comments, a changed one is replaced where it stands, a new one goes at the end; every
    other section, the file's comments and its key order stay (a round-trip YAML writer,
    ruamel.yaml)."""
    import io
    import json

    from ruamel.yaml import YAML

    def normal(value: object) -> object:  # 4 and 4.0 are the same number in a task file
        if isinstance(value, bool) or value is None or isinstance(value, str):
            return value
        if isinstance(value, int | float):
            return float(value)
        if isinstance(value, dict):
            return {str(k): normal(v) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [normal(v) for v in value]
        return str(value)

    def plain(value: object) -> str:
        return json.dumps(normal(value), sort_keys=True)

    round_trip = YAML()
    round_trip.width = 4096  # one line per state, as hds writes them
    round_trip.indent(mapping=2, sequence=4, offset=2)  # the style hds writes (and its examples)
    document = round_trip.load(original)
    written = round_trip.load(discovered)
    for key, value in written.items():
        if key in AUTOMATON_SECTIONS and (
            key not in document or plain(document[key]) != plain(value)
        ):
            document[key] = value
    text = io.StringIO()
    round_trip.dump(document, text)
    return text.getvalue()


def write_in_place(spec: TaskSpec, path: str | os.PathLike[str]) -> Path:
    """Write ``spec`` into the task file at ``path`` keeping its comments and key order
    (:func:`merge_in_place`), after checking the text reads back to ``spec``."""
    target = Path(path)
    text = merge_in_place(target.read_text(encoding="utf-8"), dump_task(spec))
    if parse_task(text, os.fspath(target)).spec != spec:
        raise ValueError(
            f"{target}: the task written in place would not read back to the same task"
        )
    return write_atomic(target, text)

"""Writing task files: a validated :class:`TaskSpec` as readable YAML, atomically."""

from __future__ import annotations

import os
from pathlib import Path

import yaml

from hds.io import write_atomic
from hds.spec.loader import parse_task
from hds.spec.models import TaskSpec


def _flow(value: object) -> str:
    text = yaml.safe_dump(
        value, default_flow_style=True, width=10_000, sort_keys=False, allow_unicode=True
    )
    return text.removesuffix("\n...\n").strip()  # a bare scalar ends its document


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

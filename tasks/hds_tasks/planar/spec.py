"""The task files the planar plugin acts on: a :class:`~hds.spec.TaskSpec` with its scene.

A task file's ``scene:`` section is optional in the language (a task of another plugin has
none); everything in this plugin needs it. :func:`planar_spec` narrows a spec once, where the
plugin reads a task file, so the modules after it take a :class:`PlanarSpec` whose ``scene`` is
there and never check again.
"""

from __future__ import annotations

from pathlib import Path

from hds.automaton import StateId
from hds.errors import UsageError
from hds.spec.models import TaskSpec
from hds.spec.scene import SceneSpec


class PlanarSpec(TaskSpec):
    """A task file with a ``scene:`` section (built by :func:`planar_spec`, not validated
    again). Pydantic compares models of one class only: compare a ``PlanarSpec`` with a
    ``TaskSpec`` through ``model_dump()``."""

    scene: SceneSpec


def planar_spec(spec: TaskSpec, source: str | Path) -> PlanarSpec:
    """``spec`` as a :class:`PlanarSpec`; a usage error naming ``source`` when it declares no
    scene."""
    if isinstance(spec, PlanarSpec):
        return spec
    if spec.scene is None:
        raise UsageError(
            f"{source}: the planar plugin runs task files with a 'scene:' section (the cell's "
            "parts, start and goal); add one"
        )
    values = {name: getattr(spec, name) for name in TaskSpec.model_fields}
    return PlanarSpec.model_construct(_fields_set=set(spec.model_fields_set), **values)


def endpoints(spec: TaskSpec, source: str | Path) -> tuple[StateId, StateId]:
    """The start and goal states of a discovered task file; a usage error naming ``source``
    before discovery (a file with a scene and no states yet)."""
    if spec.start is None or spec.goal is None:
        raise UsageError(
            f"{source}: the task has no states yet; run 'hds discover FILE -o FILE' to explore "
            "its scene and write them"
        )
    return spec.start, spec.goal

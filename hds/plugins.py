"""Task plugins, found through the ``hds.tasks`` entry-point group and loaded only on demand.

First-party tasks register exactly as third-party ones do, in their distribution's metadata::

    [project.entry-points."hds.tasks"]
    spindle = "hds_tasks.spindle:plugin"

Nothing here runs at ``import hds``; a plugin that fails to import raises :class:`PluginError`
naming its distribution and the import error.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points

from hds.errors import PluginError, UnknownNameError

GROUP = "hds.tasks"


@dataclass(frozen=True)
class TaskEntry:
    """An installed task plugin, not yet imported."""

    name: str
    target: str
    distribution: str


def _entry_points() -> dict[str, EntryPoint]:
    return {point.name: point for point in entry_points(group=GROUP)}


def installed_tasks() -> list[TaskEntry]:
    """Every task plugin installed, sorted by name, without importing any of them."""
    found = []
    for name, point in sorted(_entry_points().items()):
        distribution = point.dist.name if point.dist is not None else "unknown distribution"
        found.append(TaskEntry(name, point.value, distribution))
    return found


def load_task(name: str) -> object:
    """Import and return the plugin object registered as ``name``."""
    points = _entry_points()
    point = points.get(name)
    if point is None:
        known = ", ".join(sorted(points)) or "none installed"
        close = difflib.get_close_matches(name, list(points), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise UnknownNameError(f"unknown task {name!r} (installed: {known}){hint}")
    try:
        return point.load()
    except Exception as error:
        distribution = point.dist.name if point.dist is not None else "unknown distribution"
        raise PluginError(
            f"task plugin {name!r} ({point.value}, from distribution {distribution!r}) failed "
            f"to load: {type(error).__name__}: {error}"
        ) from error

"""Reading task files: YAML → located plain data → :class:`TaskSpec`, every problem reported."""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass
from pathlib import Path

from pydantic import ValidationError

from hds.bulk import paused_collection
from hds.errors import Diagnostic, TaskSpecError
from hds.spec.diagnostics import diagnostics_from
from hds.spec.models import TaskSpec, raw_state_ids
from hds.spec.yaml_source import YamlDocument, format_loc, read_yaml

MAX_FILE_BYTES = 64 * 1024 * 1024


@dataclass(frozen=True)
class TaskDocument:
    """A validated task with the file it came from and its located warnings."""

    spec: TaskSpec
    file: str
    warnings: tuple[Diagnostic, ...]
    """About the input (every command prints them)."""
    source: YamlDocument
    shape_warnings: tuple[Diagnostic, ...] = ()
    """About the automaton's shape: dead ends, unreachable states (``hds validate`` prints
    them)."""


AUTOMATON_FIELDS = ("states", "transitions", "start", "goal")
"""What ``hds discover`` writes into a task file with a scene (and replaces when run again)."""


def parse_task(
    text: str, file: str = "<string>", *, without_automaton: bool = False
) -> TaskDocument:
    """Validate task-language text; raise :class:`TaskSpecError` listing every problem. With
    ``without_automaton`` the file's states, transitions, start and goal are left out (what
    discovery reads: an automaton discovered under another ``refine:`` section is replaced,
    not checked)."""
    document = read_yaml(text, file)
    if without_automaton and isinstance(document.data, dict):
        for field in AUTOMATON_FIELDS:
            document.data.pop(field, None)
    if not isinstance(document.data, dict):
        raise TaskSpecError(
            [
                Diagnostic(
                    file,
                    1,
                    1,
                    "",
                    "a task file is a mapping of fields starting with "
                    f"'hds: 1', not a {type(document.data).__name__}",
                )
            ]
        )
    try:
        context = {
            "declared_ids": raw_state_ids(document.data),
            "declares_scene": isinstance(document.data, dict) and "scene" in document.data,
        }
        with paused_collection():
            spec = TaskSpec.model_validate(document.data, context=context)
    except ValidationError as error:
        raise TaskSpecError(diagnostics_from(error, document, TaskSpec)) from None

    def located(found: list[tuple[tuple[str | int, ...], str]]) -> tuple[Diagnostic, ...]:
        marks = ((loc, message, document.mark_for(loc)) for loc, message in found)
        return tuple(
            Diagnostic(file, mark.line, mark.column, format_loc(loc), message, "warning")
            for loc, message, mark in marks
        )

    return TaskDocument(
        spec, file, located(spec.warnings()), document, located(spec.shape_warnings())
    )


def read_task_document(
    path: str | os.PathLike[str], *, without_automaton: bool = False
) -> TaskDocument:
    """Read and validate a task file (see :func:`parse_task`)."""
    file = os.fspath(path)
    try:
        status = Path(file).stat()
        if (
            stat.S_ISFIFO(status.st_mode)
            or stat.S_ISCHR(status.st_mode)
            or stat.S_ISBLK(status.st_mode)
        ):
            raise TaskSpecError(
                [Diagnostic(file, 0, 0, "", "not a regular file (a pipe or a device); give a file")]
            )
        size = status.st_size
        if size > MAX_FILE_BYTES:
            raise TaskSpecError(
                [
                    Diagnostic(
                        file,
                        0,
                        0,
                        "",
                        f"the file is {size} bytes; task "
                        f"files are limited to {MAX_FILE_BYTES} bytes",
                    )
                ]
            )
        text = Path(file).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TaskSpecError([Diagnostic(file, 0, 0, "", "no such file")]) from None
    except IsADirectoryError:
        raise TaskSpecError(
            [Diagnostic(file, 0, 0, "", "is a directory, not a task file")]
        ) from None
    except UnicodeDecodeError as error:
        raise TaskSpecError(
            [Diagnostic(file, 0, 0, "", f"not UTF-8 text (byte {error.start}); save it as UTF-8")]
        ) from None
    except OSError as error:
        raise TaskSpecError(
            [Diagnostic(file, 0, 0, "", f"cannot read: {error.strerror}")]
        ) from None
    return parse_task(text, file, without_automaton=without_automaton)


def read_task(path: str | os.PathLike[str], *, without_automaton: bool = False) -> TaskSpec:
    """Read a task file and return its validated :class:`TaskSpec`."""
    return read_task_document(path, without_automaton=without_automaton).spec

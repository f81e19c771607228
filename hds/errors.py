"""The one exception hierarchy of hds.

Every error a user can cause derives from :class:`HdsError` and from the builtin it resembles, so
``except ValueError`` keeps working for callers who do not know hds. The command line catches
:class:`HdsError` once, prints it without a traceback and exits with :attr:`HdsError.exit_code`
(2 for invalid input, 1 for a valid request without an answer).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


class HdsError(Exception):
    """Base of every hds error; ``exit_code`` is what the CLI exits with."""

    exit_code: int = 2


@dataclass(frozen=True)
class Diagnostic:
    """One problem (or warning) in a task file, located by line and column (1-based; 0: none)."""

    file: str
    line: int
    column: int
    field: str
    message: str
    severity: str = "error"

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}" if self.line else self.file
        kind = "warning: " if self.severity == "warning" else ""
        field = f"{self.field}: " if self.field else ""
        return f"{where}: {kind}{field}{self.message}"


class TaskSpecError(HdsError, ValueError):
    """A task file (or task data) breaks the task language; carries every problem found."""

    def __init__(self, diagnostics: Sequence[Diagnostic]) -> None:
        self.diagnostics = tuple(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class NoPathError(HdsError, LookupError):
    """The request is valid but the goal cannot be reached over demonstrated transitions."""

    exit_code = 1


class UnknownNameError(HdsError, KeyError):
    """An unknown name (state, disposition, cost term, plugin); the message suggests one."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


class MappingContractError(HdsError, TypeError):
    """A user's mapping hook returned something its contract does not allow."""


class PluginError(HdsError, ImportError):
    """A task plugin could not be loaded; names the distribution and the import error."""


class OutputError(HdsError, OSError):
    """An output file cannot be written where it was asked for; names the path and the reason."""


class UsageError(HdsError, ValueError):
    """A command-line or API argument is malformed (for example ``--weight time`` without ``=``)."""

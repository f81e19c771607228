"""The command-line reference in Markdown, generated from the typer app so it cannot drift.

Typer carries its own copy of click, so commands and parameters are read by duck typing.
"""

from __future__ import annotations

from typing import Any

import typer.core
import typer.main

from hds.cli import app


def _param_rows(command: Any) -> list[str]:
    rows = ["| argument or option | meaning |", "| --- | --- |"]
    for param in command.params:
        if param.param_type_name == "argument":
            name = f"`{param.name.upper()}`" if param.name else ""
            meaning = getattr(param, "help", "") or ""
        else:
            names = ", ".join(f"`{opt}`" for opt in param.opts)
            value = param.metavar or (param.name or "value").upper()
            name = names + ("" if param.is_flag else f" `{value}`")
            meaning = (param.help or "").strip() + _default_text(param)
        rows.append(f"| {name} | {meaning.strip()} |")
    return rows


def _default_text(param: Any) -> str:
    """`` Default: V.`` for an option with a value by default that its help shows (a flag's
    default is its absence; a list's, none)."""
    default = param.default
    if param.is_flag or param.show_default is False or default in (None, (), []):
        return ""
    shown = default.value if hasattr(default, "value") else default
    return f" Default: `{shown}`."


def markdown_cli_reference() -> str:
    """One section per command: what it does, its usage line and its parameters."""
    root = typer.main.get_command(app)
    if not isinstance(root, typer.core.TyperGroup):
        raise TypeError("the hds app has subcommands: typer builds a click group for it")
    context = root.context_class(root, info_name="hds")
    lines = [
        "Exit codes: `0` done; `1` the request is valid but has no answer (for example an "
        "unreachable goal); `2` invalid input or usage; `3` an internal error (rerun with "
        "`--debug` and report it).",
        "",
        "Global options: `--debug` shows tracebacks, `--version` prints the version.",
        "",
    ]
    for name in root.list_commands(context):
        command = root.get_command(context, name)
        if command is None:
            continue
        arguments = [p.name.upper() for p in command.params if p.param_type_name == "argument"]
        usage = " ".join(["[OPTIONS]", *arguments])
        lines += [
            f"## `hds {name}`",
            "",
            (command.help or "").strip(),
            "",
            "```text",
            f"hds {name} {usage}",
            "```",
            "",
            *_param_rows(command),
            "",
        ]
    return "\n".join(lines)

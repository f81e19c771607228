"""Run the code blocks of the docs: the harness behind tests/test_docs.py.

Conventions inside docs/pages/**/*.md:

- a fenced block preceded by ``<!-- file: NAME -->`` is written to NAME in the page's folder;
- a ``console`` block holds ``$ hds ...`` commands, each followed by its exact output;
- ``python`` blocks run in order in one namespace per page;
- every block runs in a fresh temporary folder holding a copy of ``examples/``;
- a console output is compared with the page's up to wall-clock figures (``(16.0 s wall)``,
  :func:`comparable`): the rest of it is deterministic.

``python tests/doc_examples.py --update`` rewrites the console outputs in place after a
deliberate change of output.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shlex
import shutil
import sys
import tempfile
import types
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGES = ROOT / "docs" / "pages"
FENCE = re.compile(
    r"(?:<!-- file: (?P<file>\S+) -->\n)?```(?P<lang>\w*)\n(?P<body>.*?)^```$", re.S | re.M
)


@dataclass
class Block:
    lang: str
    body: str
    file: str | None
    start: int
    end: int


WALL_CLOCK = re.compile(r"\(\d+(?:\.\d+)? s wall\)")


def comparable(output: str) -> str:
    """``output`` with its wall-clock figures masked."""
    return WALL_CLOCK.sub("(… s wall)", output)


def blocks(page: Path) -> list[Block]:
    text = page.read_text(encoding="utf-8")
    return [
        Block(m["lang"], m["body"], m["file"], m.start("body"), m.end("body"))
        for m in FENCE.finditer(text)
    ]


def _console(command: str) -> str:
    """Run one ``hds`` command line in-process; return what it printed (stdout and stderr)."""
    from typer.testing import CliRunner

    from hds.cli import app

    words = shlex.split(command)
    if words[0] != "hds":
        raise ValueError(f"console blocks run hds commands only, not {command!r}")
    result = CliRunner().invoke(app, words[1:])
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return "\n".join(line.rstrip() for line in result.output.splitlines())


def _commands(body: str) -> list[tuple[str, str]]:
    pairs: list[tuple[str, list[str]]] = []
    for line in body.rstrip("\n").splitlines():
        if line.startswith("$ "):
            pairs.append((line[2:], []))
        elif pairs:
            pairs[-1][1].append(line.rstrip())
        else:
            raise ValueError(f"console block output before any '$ ' command: {line!r}")
    return [(command, "\n".join(output)) for command, output in pairs]


def run_page(
    page: Path, update: bool = False, folder: Path | None = None
) -> list[tuple[str, str, str]]:
    """Run every block of ``page``; return (command, expected, actual) for each console command.

    The blocks run in ``folder`` when given, which is kept with what they wrote (the pictures
    the page draws), else in a temporary folder."""
    with contextlib.ExitStack() as stack:
        if folder is None:
            folder = Path(stack.enter_context(tempfile.TemporaryDirectory()))
        results, replacements = _run_blocks(page, folder)
    if update:
        text = page.read_text(encoding="utf-8")
        for start, end, body in reversed(replacements):
            text = text[:start] + body + text[end:]
        page.write_text(text, encoding="utf-8")
    return results


def _run_blocks(
    page: Path, folder: Path
) -> tuple[list[tuple[str, str, str]], list[tuple[int, int, str]]]:
    """Run the blocks of ``page`` in ``folder`` beside a copy of ``examples/``; return
    (command, expected, actual) for each console command, and each console block's span in the
    page with the body its commands print now."""
    results: list[tuple[str, str, str]] = []
    module = types.ModuleType(f"docs_{page.stem.replace('-', '_')}")
    sys.modules[module.__name__] = module  # dataclasses and pickling look modules up
    replacements: list[tuple[int, int, str]] = []
    shutil.copytree(ROOT / "examples", folder / "examples")
    previous = os.getcwd()
    os.chdir(folder)
    try:
        for block in blocks(page):
            if block.file:
                Path(block.file).write_text(block.body, encoding="utf-8")
            elif block.lang == "console":
                new_body = []
                for command, expected in _commands(block.body):
                    actual = _console(command)
                    results.append((command, expected, actual))
                    new_body.append(f"$ {command}" + (f"\n{actual}" if actual else ""))
                replacements.append((block.start, block.end, "\n".join(new_body) + "\n"))
            elif block.lang == "python":
                stdout = io.StringIO()
                with contextlib.redirect_stdout(stdout):
                    exec(compile(block.body, f"{page.name}:python", "exec"), module.__dict__)
    finally:
        os.chdir(previous)
        sys.modules.pop(module.__name__, None)
    return results, replacements


def pages() -> list[Path]:
    return sorted(PAGES.rglob("*.md"))


if __name__ == "__main__":
    for page in pages():
        run_page(page, update="--update" in sys.argv)
        print(f"ran {page.relative_to(ROOT)}")

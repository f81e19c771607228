"""MkDocs hook: fill the generated sections of pages from the code and the committed results,
so they cannot drift."""

from __future__ import annotations

import importlib
import json
import re
from pathlib import Path
from typing import Any

MARKERS = {
    "<!-- hds:yaml-reference -->": "hds.spec.reference:markdown_reference",
    "<!-- hds:cli-reference -->": "hds.cli_docs:markdown_cli_reference",
}
PEG_RESULTS = "<!-- hds:peg-results -->"
PEG_VARIANTS = (
    "joint",
    "joint-seed1",
    "joint-seed2",
    "joint-dtw",
    "joint-hoffmann",
    "joint-amplitude",
    "cartesian",
    "joint-noise2",
    "force",
    "force-noise2",
)


def peg_results(docs_dir: Path) -> str:
    from hds_tasks.peg_in_hole.plots import results_table

    folder = docs_dir / "images" / "peg"
    return results_table([json.loads((folder / f"{v}.json").read_text()) for v in PEG_VARIANTS])


SPINDLE_RESULTS = re.compile(r"<!-- hds:spindle-results (\w+) -->")


def spindle_results(docs_dir: Path, cells: str) -> str:
    from hds_tasks.spindle.plots import markdown_table

    path = docs_dir / "images" / "spindle" / f"spindle-table-{cells}.json"
    return markdown_table(json.loads(path.read_text()))


def on_page_markdown(markdown: str, config: Any = None, **_: Any) -> str:
    for marker, target in MARKERS.items():
        if marker in markdown:
            module, function = target.split(":")
            markdown = markdown.replace(
                marker, getattr(importlib.import_module(module), function)()
            )
    if PEG_RESULTS in markdown:
        markdown = markdown.replace(PEG_RESULTS, peg_results(Path(config["docs_dir"])))
    return SPINDLE_RESULTS.sub(
        lambda match: spindle_results(Path(config["docs_dir"]), match[1]), markdown
    )

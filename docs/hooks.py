"""MkDocs hook: fill the generated sections of pages from the code and the committed results,
so they cannot drift."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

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


SPINDLE_RESULTS = re.compile(r"<!-- hds:spindle-results ([\w-]+) -->")
SPINDLE_SUMMARY = "<!-- hds:spindle-summary -->"
SPINDLE_RUNS = {
    "randomised cells, seed 0": "randomised",
    "recorded cells, seed 0": "recorded",
    "randomised cells, seed 1": "randomised-seed1",
    "randomised cells, seed 2": "randomised-seed2",
}


def _spindle_run(docs_dir: Path, name: str) -> dict[str, Any]:
    path = docs_dir / "images" / "spindle" / f"spindle-table-{name}.json"
    return json.loads(path.read_text())


def spindle_results(docs_dir: Path, name: str) -> str:
    from hds_tasks.spindle.plots import markdown_table

    return markdown_table(_spindle_run(docs_dir, name))


def spindle_summary(docs_dir: Path) -> str:
    from hds_tasks.spindle.plots import summary_table

    return summary_table({run: _spindle_run(docs_dir, name) for run, name in SPINDLE_RUNS.items()})


def on_page_markdown(markdown: str, config: Any = None, **_: Any) -> str:
    if PEG_RESULTS in markdown:
        markdown = markdown.replace(PEG_RESULTS, peg_results(Path(config["docs_dir"])))
    if SPINDLE_SUMMARY in markdown:
        markdown = markdown.replace(SPINDLE_SUMMARY, spindle_summary(Path(config["docs_dir"])))
    return SPINDLE_RESULTS.sub(
        lambda match: spindle_results(Path(config["docs_dir"]), match[1]), markdown
    )

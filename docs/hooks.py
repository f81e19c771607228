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


PEG_ROBUSTNESS = "<!-- hds:peg-robustness -->"
PEG_FITS = "<!-- hds:peg-fits -->"
PEG_ROBUSTNESS_RUNS = tuple(
    f"force-seed{seed}-noise{noise}" for seed in range(5) for noise in (0, 2, 3)
)
PEG_FIT_RUNS = (
    "dmp-fit-seed0",
    "dmp-fit-tilt1-seed0",
    *(f"fit-seed{seed}" for seed in range(5)),
    "fit-seed0-tilt2",
    "fit-seed0-tilt3",
    "fit-seed0-tilt5",
    "fit-seed1-tilt5",
)


PEG_MATERIALS = "<!-- hds:peg-materials -->"
PEG_MATERIAL_RUNS = tuple(
    f"force-seed{seed}-k{stiffness}" for stiffness in (250, 100, 50, 10) for seed in range(5)
)


def _peg_runs(
    docs_dir: Path, names: tuple[str, ...], folder: str = "seeds"
) -> list[dict[str, Any]]:
    runs = docs_dir / "images" / "peg" / folder
    return [json.loads((runs / f"{name}.json").read_text()) for name in names]


def peg_materials(docs_dir: Path) -> str:
    """The force DEC, its settings unchanged, on contacts of 250, 100, 50 and 10 N/mm."""
    from hds_tasks.peg_in_hole.plots import robustness_table

    runs = _peg_runs(docs_dir, PEG_MATERIAL_RUNS, "materials")
    return robustness_table(runs, stiffness=True)


def peg_robustness(docs_dir: Path) -> str:
    """The force DEC on seeds 0–4 with 0, 2 and 3 mm of believed-hole error."""
    from hds_tasks.peg_in_hole.plots import robustness_table

    return robustness_table(_peg_runs(docs_dir, PEG_ROBUSTNESS_RUNS))


def peg_fits(docs_dir: Path) -> str:
    """The pure DMP and the force DEC on a 0.2 mm radial clearance, with a tilted hole axis."""
    from hds_tasks.peg_in_hole.plots import robustness_table

    return robustness_table(_peg_runs(docs_dir, PEG_FIT_RUNS))


PEG_REFINEMENT = "<!-- hds:peg-refinement -->"
PEG_REFINEMENT_RUNS = ("seed0", "seed2", "seed4", "seed6", "seed4-rotated")


def peg_refinement(docs_dir: Path) -> str:
    """``hds refine peg_in_hole``: the pure DMP per round, refined on one seed, measured on
    another."""
    from hds_tasks.peg_in_hole.plots import refinement_table

    folder = docs_dir / "images" / "peg" / "refine"
    return refinement_table(
        [json.loads((folder / f"{name}.json").read_text()) for name in PEG_REFINEMENT_RUNS]
    )


SPINDLE_RESULTS = re.compile(r"<!-- hds:spindle-results ([\w-]+) -->")
SPINDLE_SUMMARY = "<!-- hds:spindle-summary -->"
SPINDLE_DISPOSITIONS = re.compile(r"<!-- hds:spindle-dispositions ([\w-]+) -->")
SPINDLE_RUNS = {
    "randomised cells, seed 0": "randomised",
    "recorded cells, seed 0": "recorded",
    "randomised cells, seed 1": "randomised-seed1",
    "randomised cells, seed 2": "randomised-seed2",
    "recorded cells, seed 1": "recorded-seed1",
    "recorded cells, seed 2": "recorded-seed2",
}


def _spindle_run(docs_dir: Path, name: str) -> dict[str, Any]:
    path = docs_dir / "images" / "spindle" / f"spindle-table-{name}.json"
    return json.loads(path.read_text())


def spindle_results(docs_dir: Path, name: str) -> str:
    from hds_tasks.spindle.plots import markdown_table

    return markdown_table(_spindle_run(docs_dir, name))


def spindle_dispositions(docs_dir: Path, name: str) -> str:
    """The run ``name`` by disposition, each with the weights the shipped task file gives it."""
    from hds_tasks.spindle.cell import TASK_FILE
    from hds_tasks.spindle.plots import disposition_table

    from hds.spec import read_task

    dispositions = read_task(TASK_FILE, without_automaton=True).dispositions
    return disposition_table(_spindle_run(docs_dir, name), dispositions)


def spindle_summary(docs_dir: Path) -> str:
    from hds_tasks.spindle.plots import summary_table

    return summary_table({run: _spindle_run(docs_dir, name) for run, name in SPINDLE_RUNS.items()})


def on_page_markdown(markdown: str, config: Any = None, **_: Any) -> str:
    if PEG_RESULTS in markdown:
        markdown = markdown.replace(PEG_RESULTS, peg_results(Path(config["docs_dir"])))
    if PEG_ROBUSTNESS in markdown:
        markdown = markdown.replace(PEG_ROBUSTNESS, peg_robustness(Path(config["docs_dir"])))
    if PEG_FITS in markdown:
        markdown = markdown.replace(PEG_FITS, peg_fits(Path(config["docs_dir"])))
    if PEG_MATERIALS in markdown:
        markdown = markdown.replace(PEG_MATERIALS, peg_materials(Path(config["docs_dir"])))
    if PEG_REFINEMENT in markdown:
        markdown = markdown.replace(PEG_REFINEMENT, peg_refinement(Path(config["docs_dir"])))
    if SPINDLE_SUMMARY in markdown:
        markdown = markdown.replace(SPINDLE_SUMMARY, spindle_summary(Path(config["docs_dir"])))
    markdown = SPINDLE_DISPOSITIONS.sub(
        lambda match: spindle_dispositions(Path(config["docs_dir"]), match[1]), markdown
    )
    return SPINDLE_RESULTS.sub(
        lambda match: spindle_results(Path(config["docs_dir"]), match[1]), markdown
    )


SPHINX_ROLE = re.compile(r":(?:func|class|data|meth|mod|attr|exc|obj):(?=<code>)")
"""A Sphinx cross-reference role left in front of the code it names by the API reference."""


def on_page_content(html: str, **_: Any) -> str:
    """The API reference's docstrings without their Sphinx roles (``:func:`x``` reads ``x``)."""
    return SPHINX_ROLE.sub("", html)

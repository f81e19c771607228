"""Every code block in the docs runs, and every console block prints what the page says."""

from __future__ import annotations

import functools
import itertools
import re
from pathlib import Path
from typing import Any

import pytest
from doc_examples import PAGES, comparable, pages, run_page

from hds.cli_docs import markdown_cli_reference
from hds.spec.models import DemonstrationSpec, StateSpec, TaskSpec
from hds.spec.reference import _TYPE_NAMES, markdown_reference


@pytest.mark.parametrize("page", pages(), ids=lambda p: str(p.relative_to(PAGES)))
def test_page_blocks_run_and_outputs_match(page: Path, tmp_path: Path) -> None:
    """Every block of the page runs, its console blocks print what the page says, and the
    figures its blocks draw are the committed ones (``docs/figures.py``)."""
    for command, expected, actual in run_page(page, folder=tmp_path):
        assert comparable(actual) == comparable(expected), (
            f"$ {command}\n(run python tests/doc_examples.py --update)"
        )
    figures = _docs_figures()
    drawn = figures.drawn_by_page(str(page.relative_to(PAGES)))
    stale = _stale(figures, {image: tmp_path / name for image, name in drawn.items()})
    assert not stale, f"redraw them: python docs/figures.py {' '.join(stale)}"


def test_generated_references_cover_every_field_and_command() -> None:
    for model in (TaskSpec, StateSpec, DemonstrationSpec):
        for name in model.model_fields:
            assert (model.__name__, name) in _TYPE_NAMES, f"describe {model.__name__}.{name}"
    reference = markdown_reference()
    assert "| `dof` | integer ≥ 0 | required |" in reference
    assert "| `tolerance_m` | number | `0.002` |" in reference  # defaults are listed
    cli = markdown_cli_reference()
    for command in ("validate", "schema", "db", "plan", "draw", "tasks"):
        assert f"## `hds {command}`" in cli
    assert "| `--weight`, `-w` `TERM=VALUE` |" in cli


def test_results_page_table_is_generated_from_the_committed_runs() -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("docs_hooks", PAGES.parent / "hooks.py")
    assert spec is not None and spec.loader is not None
    hooks = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hooks)
    table = hooks.peg_results(PAGES)
    assert table.count("\n") == len(hooks.PEG_VARIANTS) + 2
    assert "| `joint` | dmp | 0 | 0 | inserted | 100.0 % | 100.0 % | 62.5 % | 62.5 % |" in table
    assert "| `joint` | force | 0 | 2 | inserted | 100.0 % | 100.0 % | 100.0 % | 100.0 % |" in table
    page = (PAGES / "results" / "peg-generalization.md").read_text()
    assert hooks.PEG_RESULTS in page
    robust = hooks.peg_robustness(PAGES)
    assert robust.count("\n") == 5 * 3 + 2 and hooks.PEG_ROBUSTNESS in page
    assert "| force | 3 | 2 | 0.9 | 0 | inserted | 100.0 % | 100.0 % | 100.0 % | 100.0 % | 0 |" in (
        robust
    )
    fits = hooks.peg_fits(PAGES)
    assert fits.count("\n") == len(hooks.PEG_FIT_RUNS) + 2 and hooks.PEG_FITS in page
    assert "| force | 2 | 2 | 0.2 | 1 | inserted | 100.0 % |" in fits
    materials = hooks.peg_materials(PAGES)
    assert materials.count("\n") == len(hooks.PEG_MATERIAL_RUNS) + 2 and hooks.PEG_MATERIALS in page
    assert "| force | 4 | 2 | 0.2 | 0 | 10 | inserted | 100.0 % | 100.0 % |" in materials
    refined = hooks.peg_refinement(PAGES)
    # 4 runs × 4 rounds × (the seed refined on + 2 evaluations), the rotated run × 4 × 2
    assert refined.count("\n") == 4 * 4 * 3 + 4 * 2 + 2 and hooks.PEG_REFINEMENT in page
    assert "| 4 | 1 | 7 | 5 | 0 | 0 | inserted | 100.0 % | 100.0 % | 100.0 % | 100.0 % |" in refined


def test_spindle_results_tables_are_generated_from_the_committed_runs() -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("docs_hooks", PAGES.parent / "hooks.py")
    assert spec is not None and spec.loader is not None
    hooks = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hooks)
    page = (PAGES / "results" / "spindle-table.md").read_text()
    for cells, decs in (("randomised", 4), ("recorded", 2)):
        assert f"<!-- hds:spindle-results {cells} -->" in page
        table = hooks.spindle_results(PAGES, cells)
        # (5 demonstrations + 5 dispositions) × replanning off/on × the DECs run (randomised
        # cells: contact, feature, replay, force; recorded: contact, feature)
        assert table.count("\n") == 20 * decs + 2
    for seed, cells in itertools.product((1, 2), ("randomised", "recorded")):
        # the default DEC's reliable EPP row, replanning off and on
        assert hooks.spindle_results(PAGES, f"{cells}-seed{seed}").count("\n") == 2 + 2
    assert hooks.SPINDLE_SUMMARY in page
    summary = hooks.spindle_summary(PAGES)
    # one line per run, DEC and replanning setting: (4 + 2 DECs) × 2 + 4 runs × 1 × 2
    assert summary.count("\n") == 12 + 8 + 2
    randomised = hooks.spindle_results(PAGES, "randomised")
    assert "| EPP reliable | contact | off |" in randomised and "| EPP reliable (replay) |" in (
        randomised
    )


def test_the_committed_reference_pages_are_current() -> None:
    from hds.reference_pages import PAGES as GENERATED
    from hds.reference_pages import stale_pages

    assert stale_pages(PAGES) == [], "regenerate them: python -m hds.reference_pages docs/pages"
    for page in GENERATED:
        assert "| --- |" in (PAGES / page).read_text()  # generated text, not a placeholder


@functools.cache
def _docs_figures() -> Any:
    """``docs/figures.py``, the table of the docs' figures and the code that redraws them."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("docs_figures", PAGES.parent / "figures.py")
    assert spec is not None and spec.loader is not None
    figures = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = figures  # its dataclasses look their module up
    spec.loader.exec_module(figures)
    return figures


def _stale(figures: Any, drawn: dict[str, Path]) -> list[str]:
    """The committed figures (paths under ``docs/pages/images/``) that differ from the file
    drawn for each today (:func:`docs/figures.py:fingerprint`)."""
    return [
        image
        for image, path in drawn.items()
        if figures.fingerprint(path) != figures.fingerprint(figures.IMAGES / image)
    ]


def test_the_plots_of_committed_results_are_drawn_by_todays_code(tmp_path: Path) -> None:
    """Each committed plot of a result is what ``docs/figures.py`` draws from it today: the same
    size and lettering (a changed layout or font redrawn and committed, not left stale)."""
    figures = _docs_figures()
    drawn = {
        image: figures.redraw_result(result, tmp_path / f"{index}.png")
        for index, (image, result) in enumerate(figures.plots().items())
    }
    assert len(drawn) >= 20
    stale = _stale(figures, drawn)
    assert not stale, f"redraw them: python docs/figures.py {' '.join(stale)}"


@pytest.mark.parametrize("group", _docs_figures().command_groups(), ids="+".join)
def test_the_figures_drawn_by_commands_are_current(group: list[str], tmp_path: Path) -> None:
    """Each committed figure that command lines draw (``docs/figures.py``: ``hds draw``,
    ``hds render`` after a discovery or a recorded trial, an example script) is what they draw
    today: a PNG's size and lettering, a GIF's size and frames, an SVG's size and labels. All
    the groups take about 50 s on one core, the recorded spindle trials 15 s of it."""
    figures = _docs_figures()
    stale = _stale(figures, figures.redraw(group, tmp_path))
    assert not stale, f"redraw them: python docs/figures.py {' '.join(stale)}"


SHOWN = re.compile(r"\((?:\.\./)*images/([^)\s]+\.(?:png|gif|svg))\)")
"""A picture a page shows or links, by its path under ``docs/pages/images/``."""


def test_every_figure_the_pages_show_is_drawn_by_code() -> None:
    """Each picture a page shows or links is a plot of a committed result or in the table of
    ``docs/figures.py``, so the tests above check it; each figure the table names exists."""
    figures = _docs_figures()
    drawn = set(figures.plots()) | set(figures.FIGURES)
    shown = {image for page in pages() for image in SHOWN.findall(page.read_text())}
    assert len(shown) >= 30
    assert not shown - drawn, f"add what draws them to docs/figures.py: {sorted(shown - drawn)}"
    assert all((figures.IMAGES / image).exists() for image in drawn)

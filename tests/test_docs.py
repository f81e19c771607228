"""Every code block in the docs runs, and every console block prints what the page says."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

import pytest
from doc_examples import PAGES, pages, run_page

from hds.cli_docs import markdown_cli_reference
from hds.spec.models import DemonstrationSpec, StateSpec, TaskSpec
from hds.spec.reference import _TYPE_NAMES, markdown_reference


@pytest.mark.parametrize("page", pages(), ids=lambda p: str(p.relative_to(PAGES)))
def test_page_blocks_run_and_outputs_match(page: Path) -> None:
    for command, expected, actual in run_page(page):
        assert actual == expected, f"$ {command}\n(run python tests/doc_examples.py --update)"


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


def _docs_figures() -> Any:
    import importlib.util

    spec = importlib.util.spec_from_file_location("docs_figures", PAGES.parent / "figures.py")
    assert spec is not None and spec.loader is not None
    figures = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(figures)
    return figures


def test_the_plots_of_committed_results_are_drawn_by_todays_code(tmp_path: Path) -> None:
    """Each committed plot of a result is what ``docs/figures.py`` draws from it today: the same
    size and lettering (a changed layout or font redrawn and committed, not left stale)."""
    import json
    import struct

    from hds.figures import lettering_px

    figures = _docs_figures()
    stale, checked = [], 0
    for result_file in sorted(figures.IMAGES.rglob("*.json")):
        committed = result_file.with_suffix(".png")
        draw = figures.plotter(json.loads(result_file.read_text()))
        if draw is None or not committed.exists():
            continue
        drawn = tmp_path / f"{checked}.png"
        draw(json.loads(result_file.read_text()), drawn)
        checked += 1
        old, new = committed.read_bytes(), drawn.read_bytes()
        if struct.unpack(">II", old[16:24]) != struct.unpack(">II", new[16:24]) or (
            lettering_px(old) != lettering_px(new)
        ):
            stale.append(str(committed.relative_to(PAGES)))
    assert checked >= 20
    assert not stale, f"redraw them: python docs/figures.py ({', '.join(stale)})"

"""Redraw the docs' figures: every picture under ``docs/pages/images/`` and what draws it.

    python docs/figures.py                      # every figure
    python docs/figures.py spindle/scene.png    # some (paths under docs/pages/images/)

A figure is drawn in one of three ways:

- a plot of a committed result: every ``.json`` result whose experiment draws a picture is
  drawn again next to it (the same name, ``.png``) with the plotting code of today (the
  spindle's ``spindle-table`` results, the peg's ``peg-generalization`` and refinement results,
  the rounds of ``hds refine``). No trial is run.
- by command lines (:class:`Commands` in :data:`FIGURES`): ``hds draw``, ``hds render`` (cells,
  and recorded trials as GIFs), ``hds discover``/``demonstrate``/``run`` before them, and
  example scripts. The lines are those the pages show with the picture (but for the names of
  the files they write, and a recorded trial run alone rather than among others), run in this
  process in a scratch folder laid out as the repository (:data:`SCRATCH_COPIES`), each line
  once however many figures need it.
- by a page's code blocks (:class:`Page` in :data:`FIGURES`): the page's blocks run as the
  docs test runs them (``tests/doc_examples.py``), and the file they write is the figure.

``tests/test_docs.py`` checks that each committed figure is what this draws today
(:func:`fingerprint`): the pixel size and lettering of a PNG, the size, frame count and frame
duration of a GIF, the size and texts of an SVG. The command lines of every figure take about
a minute on one core, most of it the two planar discoveries and the three recorded trials; the
pages' figures are checked as their pages run.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import re
import runpy
import shlex
import shutil
import struct
import sys
import tempfile
from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
PAGES = ROOT / "docs" / "pages"
IMAGES = PAGES / "images"

Plot = Callable[[Mapping[str, Any], Path], object]


def plotter(result: Mapping[str, Any]) -> Plot | None:
    """The function that draws ``result``, by the experiment it records; None for a result
    that is drawn as part of another (the peg's per-seed fits)."""
    from hds_tasks.peg_in_hole.plots import plot, plot_refinement
    from hds_tasks.spindle.plots import plot as plot_table

    from hds.refine_rounds import plot_rounds

    if "rows" in result and "settings" in result and "cells" in result["settings"]:
        return plot_table
    if "trajectories_tip_xy_m" in result:
        return plot
    if "evaluate_seed" in result:
        return plot_refinement
    if "rounds" in result and "disposition" in result:
        return plot_rounds
    return None


def plots() -> dict[str, Path]:
    """The plots of committed results: each figure (its path under ``docs/pages/images/``) with
    the result beside it that it is drawn from."""
    return {
        str(path.with_suffix(".png").relative_to(IMAGES)): path
        for path in sorted(IMAGES.rglob("*.json"))
        if path.with_suffix(".png").exists() and plotter(json.loads(path.read_text()))
    }


def redraw_result(result_file: Path, target: Path) -> Path:
    """Draw the plot of the committed result ``result_file`` with today's code, to ``target``."""
    result = json.loads(result_file.read_text())
    draw = plotter(result)
    if draw is None:
        raise ValueError(f"{result_file} is no result drawn by itself")
    draw(result, target)
    return target


@dataclass(frozen=True)
class Commands:
    """A figure that command lines draw: ``lines`` run in order in the scratch folder, the
    last one writing ``writes`` there. A line is ``hds …`` (run in this process) or
    ``python FILE`` (a script of the repository, run in this process)."""

    lines: tuple[str, ...]
    writes: str


@dataclass(frozen=True)
class Page:
    """A figure that the code blocks of ``page`` (a path under ``docs/pages/``) draw: the file
    ``writes`` in the folder they run in."""

    page: str
    writes: str


def _planar(short: str, example: str, name: str) -> dict[str, Commands]:
    """The gallery's cell, automaton with the reliable plan and recorded trial of the planar
    example ``examples/{example}.yaml`` (its task ``name`` names its trials), by its short
    name."""
    discovered = (
        f"hds discover examples/{example}.yaml -o {short}.yaml --budget-s 120",
        f"hds demonstrate {short}.yaml --all",
    )
    trials = f"{short}-trials"
    trial = f"{trials}/{name}-trial-0000.npz"
    return {
        f"gallery/{short}-cell.png": Commands(
            (f"hds render examples/{example}.yaml -o {short}-cell.png",), f"{short}-cell.png"
        ),
        f"gallery/{short}-automaton.png": Commands(
            (*discovered, f"hds draw {short}.yaml -d reliable -o {short}-automaton.png"),
            f"{short}-automaton.png",
        ),
        f"gallery/{short}-trial.gif": Commands(
            (
                *discovered,
                f"hds run {short}.yaml -d reliable --trials 1 --workers 1 --record {trials}",
                f"hds render {short}.yaml --trace {trial} -o {short}-trial.gif",
            ),
            f"{short}-trial.gif",
        ),
    }


SPINDLE = "tasks/hds_tasks/spindle/spindle.yaml"
TIME_ONLY = "-w count=0 -w reliability=0 -w length=0"
"""The refinement tutorial's poor disposition: time alone."""

FIGURES: dict[str, Commands | Page] = {
    **_planar("corner", "block_in_corner", "block-in-corner"),
    **_planar("slot", "peg_in_slot", "peg-in-chamfered-slot"),
    "gallery/peg-automaton.png": Commands(
        ("hds draw tasks/hds_tasks/peg_in_hole/peg.yaml -o peg-automaton.png",),
        "peg-automaton.png",
    ),
    "gallery/point-automaton.png": Commands(
        ("hds draw examples/point_in_corner.yaml -o point-automaton.png",), "point-automaton.png"
    ),
    "spindle-like-reliable.png": Commands(
        ("hds draw examples/spindle_like.yaml -d reliable -o plan.png",), "plan.png"
    ),
    "peg-in-slot-reliable.png": Page("tutorials/declare-and-plan.md", "peg-in-slot.png"),
    "peg/scene.png": Commands(("hds render peg_in_hole -o peg-scene.png",), "peg-scene.png"),
    "peg/demonstrations.png": Commands(
        ("python examples/run_peg_demonstrations.py",), "peg-demonstrations.png"
    ),
    "planar/approach-wedge.png": Page("tutorials/force-control.md", "approach-wedge.png"),
    "planar/contact-split.png": Page("concepts.md", "contact-split.png"),
    "planar/generated-corner.png": Page("tutorials/your-own-dec.md", "corner-1-0.png"),
    "spindle/sweep-spindle-like.png": Page("results/spindle-table.md", "sweep-spindle-like.png"),
    "spindle/sweep-spindle.png": Page("results/spindle-table.md", "sweep-spindle.png"),
    "planar/corner-automaton.png": Page("tutorials/planar-task-in-yaml.md", "automaton.png"),
    "planar/corner-scene.png": Commands(
        ("hds render examples/block_in_corner.yaml -o corner-scene.png",), "corner-scene.png"
    ),
    "planar/corner-split.png": Page("tutorials/planar-task-in-yaml.md", "split.png"),
    "spindle/scene.png": Page("tutorials/spindle.md", "scene.png"),
    "spindle/automaton-reliable.png": Page("tutorials/spindle.md", "automaton-reliable.png"),
    "spindle/first-contact.png": Page("tutorials/spindle.md", "first-contact.png"),
    "spindle/automaton.png": Commands(
        (f"hds draw {SPINDLE} --folded -o automaton.png",), "automaton.png"
    ),
    "spindle/automaton.svg": Commands((f"hds draw {SPINDLE} -o automaton.svg",), "automaton.svg"),
    "spindle/refine-before.png": Commands(
        (f"hds draw {SPINDLE} {TIME_ONLY} --folded -o before.png",), "before.png"
    ),
    "spindle/refine-after.png": Commands(
        (
            f"hds draw {SPINDLE} {TIME_ONLY} -w executed=30 --executions "
            "docs/pages/images/spindle/refine-time-only.executions.jsonl --folded -o after.png",
        ),
        "after.png",
    ),
    "spindle/trial-reliable.gif": Commands(
        (
            # trial 0 of the pages' --trials 2, recorded alone: the same trial
            "hds run spindle --disposition reliable --trials 1 --workers 1 --record trials",
            "hds render spindle --trace trials/epp-reliable-contact-strict-trial-0000.npz "
            "-o trial.gif",
        ),
        "trial.gif",
    ),
}
"""Every figure under ``docs/pages/images/`` (by its path there) that is not the plot of a
committed result, and what draws it."""

SCRATCH_COPIES = (
    "examples",
    "tasks/hds_tasks",
    "docs/pages/images/spindle/refine-time-only.executions.jsonl",
)
"""What the scratch folder of the command lines holds, each copied to its path in the
repository, so that the lines read as run from the repository's root."""


def run_line(line: str, folder: Path) -> None:
    """Run one ``hds …`` or ``python FILE`` line in ``folder``, in this process; raise with its
    output if it fails."""
    from typer.testing import CliRunner

    from hds.cli import app

    words = shlex.split(line)
    with contextlib.chdir(folder):
        if words[0] == "python" and len(words) == 2:
            runpy.run_path(words[1], run_name="__main__")
            return
        if words[0] != "hds":
            raise ValueError(f"a figure's line runs hds or python FILE, not {line!r}")
        done = CliRunner().invoke(app, words[1:])
    if done.exit_code != 0:
        raise RuntimeError(f"{line} exited {done.exit_code}:\n{done.output}") from done.exception


class Scratch:
    """The folder the command lines of figures run in (:data:`SCRATCH_COPIES`), each line once:
    a line another figure ran already is not run again."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.ran: set[str] = set()
        for copied in SCRATCH_COPIES:
            source, target = ROOT / copied, folder / copied
            target.parent.mkdir(parents=True, exist_ok=True)
            if source.is_dir():
                shutil.copytree(source, target, ignore=shutil.ignore_patterns("__pycache__"))
            else:
                shutil.copy(source, target)

    def draw(self, commands: Commands) -> Path:
        """Run the lines of ``commands`` not run yet; return the file they drew."""
        for line in commands.lines:
            if line not in self.ran:
                print(f"$ {line}", flush=True)
                run_line(line, self.folder)
                self.ran.add(line)
        return self.folder / commands.writes


def command_groups() -> list[list[str]]:
    """The figures that command lines draw, in groups that share no line: the figures of a
    group are best drawn in one scratch folder (the tests draw one group each)."""
    groups: list[tuple[set[str], list[str]]] = []
    for image, recipe in FIGURES.items():
        if not isinstance(recipe, Commands):
            continue
        lines, images = set(recipe.lines), [image]
        for group in [group for group in groups if group[0] & lines]:
            groups.remove(group)
            lines, images = lines | group[0], group[1] + images
        groups.append((lines, images))
    return [images for _, images in groups]


def doc_examples() -> ModuleType:
    """``tests/doc_examples.py``, the docs test's runner of a page's code blocks."""
    if str(ROOT / "tests") not in sys.path:
        sys.path.append(str(ROOT / "tests"))
    return importlib.import_module("doc_examples")


def drawn_by_page(page: str) -> dict[str, str]:
    """The figures (paths under ``docs/pages/images/``) that the code blocks of ``page`` (a
    path under ``docs/pages/``) draw, each with the file they write it as."""
    return {
        image: recipe.writes
        for image, recipe in FIGURES.items()
        if isinstance(recipe, Page) and recipe.page == page
    }


def redraw(images: Iterable[str], into: Path) -> dict[str, Path]:
    """Draw each of ``images`` (keys of :data:`FIGURES`) with today's code, in folders under
    ``into`` (the command lines' scratch folder, and one per page); return where each was
    drawn."""
    recipes = {image: FIGURES[image] for image in images}
    drawn: dict[str, Path] = {}
    lines = {image: recipe for image, recipe in recipes.items() if isinstance(recipe, Commands)}
    if lines:
        scratch = Scratch(into / "commands")
        drawn |= {image: scratch.draw(recipe) for image, recipe in lines.items()}
    pages = sorted({recipe.page for recipe in recipes.values() if isinstance(recipe, Page)})
    for index, page in enumerate(pages):
        folder = into / f"page-{index}"
        folder.mkdir(parents=True)
        print(f"running the blocks of {page}", flush=True)
        doc_examples().run_page(PAGES / page, folder=folder)
        drawn |= {image: folder / name for image, name in drawn_by_page(page).items()}
    return {image: drawn[image] for image in recipes}


PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SVG_SIZE = re.compile(r'<svg[^>]* width="([^"]+)" height="([^"]+)" viewBox="([^"]+)"')
SVG_TEXT = re.compile(r'<!-- (.*?) -->\s*<g transform="[^"]*scale\(([\d.]+)')
"""A text of an SVG matplotlib draws: a comment holding the text, then its glyphs' group, scaled
by the font's size (points / 100)."""
SVG_ELEMENT = re.compile(r'<g id="([a-zA-Z0-9]+)_\d+"')


def fingerprint(picture: Path) -> tuple[object, ...]:
    """What must stay the same for a committed figure to be what its code draws today, without
    comparing bytes that vary from one drawing to the next (an SVG's ids and date, a GIF's
    palette): a PNG's pixel size and recorded lettering (:func:`hds.figures.lettering_px`); a
    GIF's size, frame count and frame duration; an SVG's size, its texts in order with their
    sizes, and how many elements of each kind (patches, texts, …) it draws."""
    from hds.figures import lettering_px

    data = picture.read_bytes()
    if data.startswith(PNG_SIGNATURE):
        return ("png", *struct.unpack(">II", data[16:24]), lettering_px(data))
    if picture.suffix == ".gif":
        from PIL import Image

        with Image.open(picture) as gif:
            return ("gif", *gif.size, gif.n_frames, gif.info.get("duration"))
    if picture.suffix == ".svg":
        text = data.decode("utf-8")
        size = SVG_SIZE.search(text)
        elements = Counter(SVG_ELEMENT.findall(text))
        return ("svg", size and size.groups(), tuple(SVG_TEXT.findall(text)), elements)
    raise ValueError(f"{picture}: no PNG, GIF or SVG")


def main(images: Sequence[str]) -> None:
    """Redraw ``images`` (paths under ``docs/pages/images/``), or every figure."""
    results = plots()
    unknown = [image for image in images if image not in FIGURES and image not in results]
    if unknown:
        sys.exit(f"no code draws {', '.join(unknown)} (see docs/figures.py)")
    for image, result_file in results.items():
        if not images or image in images:
            redraw_result(result_file, IMAGES / image)
            print(f"drew {image}")
    with tempfile.TemporaryDirectory() as name:
        wanted = [image for image in FIGURES if not images or image in images]
        for image, drawn in redraw(wanted, Path(name)).items():
            shutil.copy(drawn, IMAGES / image)
            print(f"drew {image}")


if __name__ == "__main__":
    main(sys.argv[1:])

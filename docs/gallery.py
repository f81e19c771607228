"""Regenerate the gallery's pictures (``docs/pages/images/gallery/``) with the hds command line.

    python docs/gallery.py

The commands are the ones the gallery page (``docs/pages/gallery.md``) shows under each
picture. They run in a temporary folder holding a copy of ``examples/``; only the pictures are
copied back. A planar example is discovered (120 s of simulated exploration), its waypoint
demonstrations recorded, its reliable plan drawn and one trial of it recorded and animated.
"""

from __future__ import annotations

import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GALLERY = ROOT / "docs" / "pages" / "images" / "gallery"
PLANAR_EXAMPLES = {"corner": "block_in_corner", "slot": "peg_in_slot"}
"""Short name of each planar example → its task file in ``examples/`` (without ``.yaml``)."""


def hds(command: str, folder: Path) -> None:
    """Run one ``hds`` command line in ``folder``; stop with its output if it fails."""
    print(f"$ {command}", flush=True)
    words = shlex.split(command)
    done = subprocess.run(
        [sys.executable, "-m", "hds", *words[1:]], cwd=folder, capture_output=True, text=True
    )
    if done.returncode != 0:
        sys.exit(f"{command} exited {done.returncode}:\n{done.stdout}{done.stderr}")


def planar_example(short: str, example: str, folder: Path) -> list[str]:
    """The cell, the automaton with the reliable plan and one recorded trial of a planar
    example; returns the pictures written."""
    hds(f"hds render examples/{example}.yaml -o {short}-cell.png", folder)
    hds(f"hds discover examples/{example}.yaml -o {short}.yaml --budget-s 120", folder)
    hds(f"hds demonstrate {short}.yaml --all", folder)
    hds(f"hds draw {short}.yaml -d reliable -o {short}-automaton.png", folder)
    trials = f"{short}-trials"
    hds(f"hds run {short}.yaml -d reliable --trials 1 --workers 1 --record {trials} -q", folder)
    (trace,) = sorted((folder / trials).glob("*.npz"))
    hds(f"hds render {short}.yaml --trace {trials}/{trace.name} -o {short}-trial.gif", folder)
    return [f"{short}-cell.png", f"{short}-automaton.png", f"{short}-trial.gif"]


def main() -> None:
    GALLERY.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        shutil.copytree(ROOT / "examples", folder / "examples")
        shutil.copy(ROOT / "tasks" / "hds_tasks" / "peg_in_hole" / "peg.yaml", folder)
        pictures = []
        for short, example in PLANAR_EXAMPLES.items():
            pictures += planar_example(short, example, folder)
        hds("hds draw peg.yaml -o peg-automaton.png", folder)
        hds("hds draw examples/point_in_corner.yaml -o point-automaton.png", folder)
        pictures += ["peg-automaton.png", "point-automaton.png"]
        for picture in pictures:
            shutil.copy(folder / picture, GALLERY / picture)
            size_kb = (GALLERY / picture).stat().st_size / 1000
            print(f"wrote {(GALLERY / picture).relative_to(ROOT)} ({size_kb:.0f} kB)")


if __name__ == "__main__":
    main()

"""Atomic writes and automaton pictures."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hds import Automaton, read_task
from hds.drawing import AutomatonView, _shared_name, draw, layered_layout, to_dot
from hds.errors import OutputError
from hds.figures import lettering_px, write_png
from hds.io import write_atomic


def test_write_atomic_replaces_whole_files(tmp_path: Path) -> None:
    target = write_atomic(tmp_path / "sub" / "out.txt", "one")
    assert target.read_text() == "one"
    write_atomic(target, b"two")
    assert target.read_text() == "two"
    assert os.listdir(target.parent) == ["out.txt"]


def test_write_atomic_leaves_the_old_file_when_writing_fails(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
):
    target = write_atomic(tmp_path / "out.txt", "old")

    def fail(*args: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OutputError, match=r"out\.txt: cannot write the output: disk full"):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    assert os.listdir(tmp_path) == ["out.txt"]


@pytest.mark.parametrize(
    ("where", "reason"),
    [
        ("afile/out.json", "a part of the path is a regular file, not a folder"),
        ("folder.json", "it is a folder; give a file name"),
        ("a" * 250 + ".json", "the file name is too long"),
    ],
)
def test_an_output_that_cannot_be_written_is_an_input_error(
    tmp_path: Path, where: str, reason: str
) -> None:
    """``-o`` under a regular file, naming a folder, too long once the temporary suffix is on:
    exit 2 with the path and the reason, and no temporary file left."""
    (tmp_path / "afile").write_text("")
    (tmp_path / "folder.json").mkdir()
    result = subprocess.run(
        [sys.executable, "-m", "hds", "schema", "-o", str(tmp_path / where)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2, result.stderr
    assert f"cannot write the output: {reason}" in result.stderr
    assert "Traceback" not in result.stderr
    assert sorted(os.listdir(tmp_path)) == ["afile", "folder.json"]
    assert os.listdir(tmp_path / "folder.json") == []


def test_a_terminated_write_leaves_no_temporary_file(tmp_path: Path) -> None:
    """SIGTERM in the middle of an atomic write: the command exits, the old file stays whole
    and the temporary file is removed."""
    target = tmp_path / "out.txt"
    target.write_text("old")
    script = f"""
import os, signal
import hds.io
from hds.cli import exit_on_terminate
exit_on_terminate()
def fsync(fd):
    os.kill(os.getpid(), signal.SIGTERM)
os.fsync = fsync
hds.io.write_atomic({str(target)!r}, "new")
"""
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, check=False)
    assert result.returncode == 128 + 15
    assert target.read_text() == "old"
    assert os.listdir(tmp_path) == ["out.txt"]


def test_dot_highlights_the_path(spindle_file: Path) -> None:
    automaton = Automaton.from_spec(read_task(spindle_file))
    dot = to_dot(automaton, path=[2, 5, 6], demonstrated=[(6, 7)], title='a "quoted" title')
    assert dot.startswith("digraph automaton {")
    assert '"2" -> "5" [color="#d62728", penwidth=2.5];' in dot
    assert '"6" -> "7" [color="#4d4d4d"];' in dot
    assert '"2" -> "3" [color="#b0b0b0", style=dashed];' in dot
    assert 'label="a \\"quoted\\" title"' in dot


def test_layout_puts_states_in_layers_by_distance(spindle_file: Path) -> None:
    automaton = Automaton.from_spec(read_task(spindle_file))
    position = layered_layout(automaton, 2)
    assert position[2][0] == 0 and position[5][0] == 1 and position[6][0] == 2
    assert len(position) == len(automaton)


def test_png_and_svg_are_written(spindle_file: Path, tmp_path: Path) -> None:
    automaton = Automaton.from_spec(read_task(spindle_file))
    draw(automaton, tmp_path / "a.svg", start=2, path=[2, 5])
    assert "<svg" in (tmp_path / "a.svg").read_text()


def test_an_automaton_png_records_its_smallest_lettering(
    spindle_file: Path, tmp_path: Path
) -> None:
    automaton = Automaton.from_spec(read_task(spindle_file))
    draw(automaton, tmp_path / "a.png", start=2, path=[2, 5])
    # the state labels: 8 pt at the drawing's 150 dpi
    assert lettering_px((tmp_path / "a.png").read_bytes()) == pytest.approx(8 * 150 / 72, abs=0.1)


def test_lettering_counts_only_the_text_drawn(tmp_path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(3, 2))
    axes.text(0.5, 0.5, "label", fontsize=12)
    axes.text(0.5, 0.2, "", fontsize=4)  # empty: nothing drawn
    axes.tick_params(labelsize=5)
    axes.axis("off")  # its 5 pt tick labels are not drawn
    write_png(figure, tmp_path / "f.png", 100)
    assert lettering_px((tmp_path / "f.png").read_bytes()) == pytest.approx(12 * 100 / 72, abs=0.1)
    figure, axes = plt.subplots(figsize=(3, 2))
    axes.tick_params(labelsize=5)
    write_png(figure, tmp_path / "g.png", 100, tight=True)
    assert lettering_px((tmp_path / "g.png").read_bytes()) == pytest.approx(5 * 100 / 72, abs=0.1)


def test_a_picture_without_a_lettering_record_is_unknown(tmp_path: Path) -> None:
    from PIL import Image

    Image.new("RGB", (4, 4)).save(tmp_path / "plain.png")
    assert lettering_px((tmp_path / "plain.png").read_bytes()) is None
    assert lettering_px(b"not a png") is None


SPINDLE_TASK = Path(__file__).parents[1] / "tasks" / "hds_tasks" / "spindle" / "spindle.yaml"


def test_a_folded_drawing_has_one_node_per_contact_formation() -> None:
    automaton = Automaton.from_spec(read_task(SPINDLE_TASK))
    path = ["1·c0", "4·c0·t1", "4·c1·t1", "6·c1·t1", "7·c1·t0", "9·c1·t0", "10·c1·t0", 11]
    demonstrated = [("1·c0", "4·c0·t1"), ("4·c0·t1", "4·c1·t1")]
    view = AutomatonView.of(automaton, "1·c0", path, demonstrated, folded=True)
    formations = {state.formation.unrefined for state in automaton}
    assert view.graph.number_of_nodes() == len(formations) < len(automaton)
    assert view.start == "1" and view.path == ("1", "4 ×3", "6 ×2", "7", "9 ×3", "10 ×2", "11")
    assert view.demonstrated == {("1", "4 ×3")}  # a band changing inside 4 is no arc
    assert not any(a == b for a, b in view.graph.edges)


def test_a_folded_picture_of_the_spindle_fits_the_page(tmp_path: Path) -> None:
    automaton = Automaton.from_spec(read_task(SPINDLE_TASK))
    draw(automaton, tmp_path / "whole.png", start="1·c0")
    draw(automaton, tmp_path / "folded.png", start="1·c0", folded=True)
    whole, folded = (
        int.from_bytes((tmp_path / f"{name}.png").read_bytes()[16:20], "big")
        for name in ("whole", "folded")
    )
    assert folded < 1000 < whole  # 5 layers of formations against 9 of refined states


def test_formations_whose_states_share_an_id_head_stay_apart() -> None:
    assert _shared_name(["5·a", "5·b"], taken=()) == "5 ×2"
    assert _shared_name(["5·c", "5·d"], taken={"5 ×2"}) == "5·c ×2"  # another formation's
    assert _shared_name(["door", "hinge"], taken=()) == "door ×2"

"""Task files written by hds read back to the same task."""

from __future__ import annotations

from pathlib import Path

from hds.spec import read_task
from hds.spec.writer import dump_task, write_task


def test_round_trip(spindle_file: Path, tmp_path: Path) -> None:
    spec = read_task(spindle_file)
    path = write_task(spec, tmp_path / "copy.yaml", header="written by a test\nsecond line")
    assert read_task(path) == spec
    text = path.read_text()
    assert text.startswith("# written by a test\n# second line\nhds: 1\n")
    assert "  - {id: 2, label: free, contacts: [], dof: 3}" in dump_task(spec)

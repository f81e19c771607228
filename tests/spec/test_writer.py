"""Task files written by hds read back to the same task."""

from __future__ import annotations

from pathlib import Path

from hypothesis import example, given, settings
from hypothesis import strategies as st

from hds.spec import parse_task, read_task
from hds.spec.writer import dump_task, write_task


def test_round_trip(spindle_file: Path, tmp_path: Path) -> None:
    spec = read_task(spindle_file)
    path = write_task(spec, tmp_path / "copy.yaml", header="written by a test\nsecond line")
    assert read_task(path) == spec
    text = path.read_text()
    assert text.startswith("# written by a test\n# second line\nhds: 1\n")
    assert "  - {id: 2, label: free, contacts: [], dof: 3}" in dump_task(spec)


def _scene_task(
    description: str | None, axis: tuple[float, float], offset: float, size: float
) -> dict[str, object]:
    """A task with a scene: a floor, a block with a plunger along ``axis``."""
    half = size / 2
    task: dict[str, object] = {
        "hds": 1,
        "name": "generated",
        "scene": {
            "fixed": [
                {"name": "floor", "vertices": [[-1, -0.1], [1, -0.1], [1, 0], [-1, 0]]},
            ],
            "moving": {
                "name": "block",
                "vertices": [[-half, -half], [half, -half], [half, half], [-half, half]],
                "compliant": {
                    "name": "plunger",
                    "vertices": [
                        [half, -0.002],
                        [half + 0.01, -0.002],
                        [half + 0.01, 0.002],
                        [half, 0.002],
                    ],
                    "axis": list(axis),
                    "stroke_m": 0.005,
                    "stiffness_n_m": 100.0,
                },
            },
            "start": {"pose": {"x_m": offset, "y_m": half + 0.05}},
            "goal": {"pose": {"x_m": offset, "y_m": half}},
        },
    }
    if description is not None:
        task["description"] = description
    return task


@settings(max_examples=60, deadline=None)
@example(description="\xa0", axis=(0.0, 1.0), offset=0.0, size=0.0625)  # a bare no-break space
@given(
    description=st.none() | st.text(max_size=40),
    axis=st.tuples(st.floats(-1, 1, allow_nan=False), st.floats(-1, 1, allow_nan=False)).filter(
        lambda a: abs(a[0]) + abs(a[1]) > 1e-3
    ),
    offset=st.floats(-0.5, 0.5, allow_nan=False),
    size=st.floats(0.01, 0.1, allow_nan=False),
)
def test_every_valid_task_with_a_scene_reads_back(
    description: str | None, axis: tuple[float, float], offset: float, size: float
) -> None:
    """What hds discover writes must read back: any description (the empty one included), a
    compliant axis that is not a unit vector, any placement and size."""
    from hds.errors import TaskSpecError
    from hds.spec.models import TaskSpec

    try:
        spec = TaskSpec.model_validate(_scene_task(description, axis, offset, size))
    except (TaskSpecError, ValueError):
        return  # not a valid task (for example a description the language refuses)
    assert parse_task(dump_task(spec)).spec == spec


def test_a_character_yaml_reads_as_a_line_break_is_written_escaped() -> None:
    """PyYAML writes U+0085 (NEXT LINE) as it is inside quotes, where YAML reads it as a line
    break: a description holding one reads back unchanged all the same."""
    from hds.spec.models import TaskSpec

    spec = TaskSpec.model_validate(_scene_task("a\x85b", (0.0, 1.0), 0.0, 0.0625))
    assert parse_task(dump_task(spec)).spec == spec

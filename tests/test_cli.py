"""The hds command line: output shapes, exit codes 0/1/2, no tracebacks."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hds.cli import app


def _run(runner: CliRunner, *args: str) -> tuple[int, str]:
    result = runner.invoke(app, list(args))
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    assert "Traceback" not in result.output
    return result.exit_code, result.output


def test_plan_json_has_the_design_shape(runner: CliRunner, spindle_file: Path) -> None:
    code, output = _run(runner, "plan", str(spindle_file), "--disposition", "reliable", "--json")
    assert code == 0
    plan = json.loads(output)
    assert list(plan) == [
        "task",
        "disposition",
        "weights",
        "start",
        "goal",
        "path",
        "cost",
        "transitions",
    ]
    assert plan["task"] == "spindle-like" and plan["disposition"] == "reliable"
    assert plan["weights"] == {"count": 1.0, "time": 1.0, "reliability": 10.0, "length": 1.0}
    assert plan["path"] == [2, 21, 29, 28, 9, 65, 60, 55, 54, 47, 1]
    assert (plan["start"], plan["goal"]) == (2, 1)
    assert [t["from"] for t in plan["transitions"]] == plan["path"][:-1]
    assert [t["to"] for t in plan["transitions"]] == plan["path"][1:]
    assert plan["cost"] == pytest.approx(sum(t["cost"] for t in plan["transitions"]))
    first = plan["transitions"][0]
    assert set(first) == {"from", "to", "cost", "terms"}
    weighted = sum(plan["weights"][term] * value for term, value in first["terms"].items())
    assert first["cost"] == pytest.approx(weighted)


def test_plan_with_ad_hoc_weights_and_endpoints(runner: CliRunner, spindle_file: Path) -> None:
    code, output = _run(runner, "plan", str(spindle_file), "-w", "length=10", "--json")
    assert code == 0 and json.loads(output)["path"] == [2, 21, 27, 8, 54, 47, 1]
    assert json.loads(output)["disposition"] is None
    code, output = _run(runner, "plan", str(spindle_file), "--from", "9", "--to", "54", "--json")
    assert code == 0
    plan = json.loads(output)
    assert plan["path"][0] == 9 and plan["path"][-1] == 54


def test_plan_prints_a_readable_table(runner: CliRunner, spindle_file: Path) -> None:
    code, output = _run(runner, "plan", str(spindle_file), "-d", "fast")
    assert code == 0
    assert "path: 2 → 5 → 6 → 7 → 8 → 54 → 47 → 1" in output
    assert "reliability" in output


def test_unreachable_goal_exits_1(runner: CliRunner, spindle_file: Path) -> None:
    code, output = _run(runner, "plan", str(spindle_file), "--from", "1", "--to", "2", "--json")
    assert code == 1
    assert "goal 2 cannot be reached from 1 over demonstrated transitions" in output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["-d", "fsat"],
            "unknown disposition 'fsat' (declared: balanced, fast, reliable, short, "
            "familiar); did you mean 'fast'?",
        ),
        (["-w", "time"], "write TERM=VALUE"),
        (["-w", "tim=3"], "did you mean 'time'?"),
        (["-w", "time=-3"], "a number from 0 to 1e+06, not -3.0"),
        (["-w", "time=1e308"], "a number from 0 to 1e+06, not 1e+308"),
        (["--from", "99"], "unknown state '99'"),
        (["--to", "nowhere"], "unknown state 'nowhere'"),
        (["--bogus"], "No such option"),
    ],
)
def test_bad_usage_exits_2(
    runner: CliRunner, spindle_file: Path, args: list[str], message: str
) -> None:
    code, output = _run(runner, "plan", str(spindle_file), *args)
    assert code == 2
    assert message in output


def test_validate_reports_ok_and_warnings(
    runner: CliRunner, toy_file: Path, tmp_path: Path
) -> None:
    code, output = _run(runner, "validate", str(toy_file))
    assert code == 0 and "ok (3 states, 2 transitions" in output
    text = toy_file.read_text().replace("  - [5, 1]\n", "  - [5, 1]\n  - [2, 9]\n")
    text = text.replace("states:\n", "states:\n  - {id: 9, contacts: [[z, 1]], dof: 1}\n")
    warned = tmp_path / "warned.yaml"
    warned.write_text(text)
    code, output = _run(runner, "validate", str(warned))
    assert code == 0
    assert f"{warned}:4:10: warning: states[0].id: state 9 is a dead end" in output
    assert "1 warnings)" in output
    code, output = _run(runner, "plan", str(warned))
    assert code == 0 and "dead end" not in output  # validate says it; other commands do not


def test_db_lists_every_demonstrated_transition(runner: CliRunner, spindle_file: Path) -> None:
    code, output = _run(runner, "db", str(spindle_file), "--json")
    assert code == 0
    database = json.loads(output)
    assert database["N_max"] == 3
    rows = {(row["from"], row["to"]): row for row in database["transitions"]}
    assert len(rows) == 26
    assert rows[2, 21]["N"] == 3 and rows[8, 54]["R"] == 12 and rows[8, 54]["L"] == 1
    assert rows[2, 21]["terms"]["count"] == 1.0
    code, output = _run(runner, "db", str(spindle_file))
    assert code == 0 and "N_max = 3" in output


def test_schema_is_json(runner: CliRunner, tmp_path: Path) -> None:
    code, output = _run(runner, "schema")
    assert code == 0 and json.loads(output)["title"].startswith("hds task file")
    code, _ = _run(runner, "schema", "-o", str(tmp_path / "schema.json"))
    assert code == 0 and json.loads((tmp_path / "schema.json").read_text())


def test_draw_writes_png_and_dot(runner: CliRunner, spindle_file: Path, tmp_path: Path) -> None:
    code, _ = _run(
        runner, "draw", str(spindle_file), "-d", "reliable", "-o", str(tmp_path / "a.png")
    )
    assert code == 0
    assert (tmp_path / "a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, _ = _run(
        runner, "draw", str(spindle_file), "-d", "reliable", "-o", str(tmp_path / "a.dot")
    )
    assert code == 0
    dot = (tmp_path / "a.dot").read_text()
    assert '"29" -> "28" [color="#d62728", penwidth=2.5];' in dot
    code, output = _run(runner, "draw", str(spindle_file), "-o", str(tmp_path / "a.gif"))
    assert code == 2 and "choose a .png" in output
    refined = str(Path(__file__).parents[1] / "tasks" / "hds_tasks" / "spindle" / "spindle.yaml")
    widths = []
    for flags in ((), ("--folded",)):
        out = tmp_path / f"refined{len(flags)}.png"
        assert _run(runner, "draw", refined, *flags, "-o", str(out))[0] == 0
        widths.append(int.from_bytes(out.read_bytes()[16:20], "big"))
    assert widths[1] < widths[0]  # 41 formations in 5 layers against 63 states in 9
    code, output = _run(runner, "draw", refined, "--folded", "-o", str(tmp_path / "f.dot"))
    assert code == 2 and "DOT is drawn whole" in output


def test_tasks_without_plugins_says_so(runner: CliRunner, monkeypatch) -> None:
    import hds.plugins

    monkeypatch.setattr(hds.plugins, "entry_points", lambda group: [])
    code, output = _run(runner, "tasks")
    assert code == 0 and "no task plugins installed (entry-point group 'hds.tasks')" in output


def test_help_everywhere(runner: CliRunner) -> None:
    commands = (
        "validate",
        "schema",
        "db",
        "plan",
        "draw",
        "tasks",
        "experiment",
        "demonstrate",
        "render",
    )
    for command in ([], *([c] for c in commands)):
        code, output = _run(runner, *command, "--help")
        assert code == 0 and "Usage" in output


def test_console_script_runs_without_traceback(spindle_file: Path, tmp_path: Path) -> None:
    broken = tmp_path / "broken.yaml"
    broken.write_text("hds: 1\nname: x\nstates: [{id: 1, dof: 0}]\nstart: 1\ngoal: 7\n")
    result = subprocess.run(
        [sys.executable, "-m", "hds", "plan", str(broken), "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2
    assert result.stdout == ""
    assert f"{broken}:5:7: goal: 7 is not a declared state (declared: 1)" in result.stderr
    assert "Traceback" not in result.stderr


def test_the_command_line_starts_without_the_numeric_libraries() -> None:
    """``import hds`` and the CLI module load no NumPy, SciPy, networkx, matplotlib, PyBullet,
    CasADi or shapely: each command imports what it uses, so ``hds --help`` starts fast."""
    heavy = ("numpy", "scipy", "networkx", "matplotlib", "pybullet", "casadi", "shapely")
    probe = f"import sys, hds, hds.cli; print(','.join(m for m in {heavy!r} if m in sys.modules))"
    result = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == ""
    import hds

    assert hds.Automaton.__module__ == "hds.automaton" and "read_task" in dir(hds)
    assert sorted(hds.__all__) == sorted(hds._LAZY)  # every public name has its module
    assert all(getattr(hds, name) is not None for name in hds.__all__)
    with pytest.raises(AttributeError, match="module 'hds' has no attribute 'Automata'"):
        hds.Automata  # noqa: B018


def test_validate_and_plan_of_a_file_without_a_scene_load_no_geometry_nor_drawing() -> None:
    """``hds validate`` and ``hds plan`` on a task file without a ``scene:`` import NumPy and
    SciPy (the planner's graph search) but no networkx, matplotlib, PyBullet, CasADi or
    shapely."""
    heavy = ("networkx", "matplotlib", "pybullet", "casadi", "shapely")
    task = str(Path(__file__).resolve().parents[1] / "examples" / "spindle_like.yaml")
    probe = (
        "import sys\nfrom typer.testing import CliRunner\nfrom hds.cli import app\n"
        f"for words in (['validate', {task!r}], ['plan', {task!r}]):\n"
        "    assert CliRunner().invoke(app, words).exit_code == 0, words\n"
        f"print(','.join(m for m in {heavy!r} if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == ""


def test_an_installed_tasks_name_stands_for_the_file_it_ships(
    runner: CliRunner, tmp_path: Path
) -> None:
    code, output = _run(runner, "validate", "spindle")
    assert code == 0 and "spindle/spindle.yaml: ok (63 states, 134 transitions" in output
    code, output = _run(runner, "plan", "spindle", "-d", "reliable")
    assert code == 0 and "path: 1·c0 → 4·c0·t1 → 4·c1·t1" in output
    dot = tmp_path / "spindle.dot"
    code, output = _run(runner, "draw", "spindle", "-o", str(dot))
    assert code == 0 and dot.read_text().startswith("digraph")
    code, output = _run(runner, "plan", "nonesuch")
    assert code == 2 and "nonesuch: no such file" in output


def test_version_and_debug(runner: CliRunner, tmp_path: Path) -> None:
    code, output = _run(runner, "--version")
    assert code == 0 and output.startswith("hds ")
    missing = str(tmp_path / "missing.yaml")
    result = runner.invoke(app, ["--debug", "validate", missing])
    assert result.exit_code != 0 and isinstance(result.exception, Exception)
    assert not isinstance(result.exception, SystemExit)  # --debug lets the error through
    code, output = _run(runner, "validate", missing)
    assert code == 2 and "no such file" in output


def test_experiment_settings_are_listed(runner: CliRunner) -> None:
    code, output = _run(runner, "experiment", "peg-generalization", "--settings")
    assert code == 0
    assert "--variant (default 'joint')" in output and "--hole-noise-mm" in output


def test_an_experiments_boolean_setting_is_read_from_the_command_line(runner: CliRunner) -> None:
    """``--demonstrated false`` reaches the spindle table's settings; a word that is no boolean
    is refused before any trial runs."""
    from hds.cli import _extra_settings, _validate_settings
    from hds.plugins import find_experiment

    table = find_experiment("spindle-table")
    words = ["--demonstrated", "false", "--trials", "2"]
    settings = _validate_settings(table, _extra_settings(words))
    assert settings.demonstrated is False  # type: ignore[attr-defined]
    assert _validate_settings(table, _extra_settings(["--demonstrated"])).demonstrated  # type: ignore[attr-defined]
    code, output = _run(runner, "experiment", "spindle-table", "--demonstrated", "sometimes")
    assert code == 2 and "--demonstrated: Input should be a valid boolean" in output
    code, output = _run(runner, "experiment", "spindle-table", "--settings")
    assert code == 0 and "--demonstrated (default True)" in output


def test_plugin_commands_name_what_a_task_lacks(runner: CliRunner) -> None:
    code, output = _run(runner, "discover", "peg_in_hole", "-o", "x.yaml")
    assert code == 2 and "task 'peg_in_hole' cannot be explored" in output
    code, output = _run(runner, "segment", "peg_in_hole", "x.npz")
    assert code == 2 and "cannot segment logs" in output


def _long_chain(folder: Path, states: int = 1500) -> Path:
    """A task whose database and plan print far more than a pipe buffer (64 KiB) holds."""
    file = folder / "chain.yaml"
    ids = list(range(1, states + 1))
    lines = ["hds: 1", "name: chain", "states:"]
    lines += [f"  - {{id: {i}, contacts: [[a{i}, e{i}]], dof: 1}}" for i in ids]
    lines += ["transitions:", *(f"  - [{i}, {i + 1}]" for i in ids[:-1])]
    lines += [f"start: 1\ngoal: {states}", "demonstrations:"]
    lines += [f"  - {{name: d, path: {ids}, durations: {[0.5] * (states - 1)}}}"]
    file.write_text("\n".join(lines) + "\n")
    return file


@pytest.mark.parametrize("args", [["db"], ["db", "--json"], ["plan"], ["plan", "--json"]])
def test_a_closed_pipe_ends_a_command_quietly(tmp_path: Path, args: list[str]) -> None:
    """``hds … | head -1``: the reader goes away after one line; hds exits 0 (1 means "no
    answer") with nothing on stderr."""
    process = subprocess.Popen(
        [sys.executable, "-m", "hds", args[0], str(_long_chain(tmp_path)), *args[1:]],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        bufsize=0,
    )
    assert process.stdout is not None and process.stderr is not None
    process.stdout.read(1)
    process.stdout.close()
    error = process.stderr.read().decode()
    assert process.wait(timeout=120) == 0, error
    assert error == ""


def test_dot_output_quotes_ids_and_labels(tmp_path: Path) -> None:
    """A state id cannot end its DOT string and add statements of its own."""
    from hds.automaton import Automaton, State
    from hds.contacts import ContactFormation
    from hds.drawing import to_dot

    evil = 'x"]; evil [label="pwn'
    automaton = Automaton(
        [
            State(evil, ContactFormation.of([("a", "1")]), 1),
            State("line\nbreak", ContactFormation.free(), 3),
        ],
        [(evil, "line\nbreak")],
    )
    statements, current, quoted, escaped = [], "", False, False
    for character in to_dot(automaton, title='t"itle'):
        if quoted:
            quoted = escaped or character != '"'
            escaped = not escaped and character == "\\"
        elif character == '"':
            quoted = True
        elif character in ";{}\n":
            statements.append(current.strip())
            current = ""
            continue
        current += character
    assert not quoted
    assert not [s for s in statements if s.startswith("evil") or s.startswith("break")]
    assert sum(s.startswith('"x') and "->" not in s for s in statements) == 1


@pytest.mark.parametrize(
    ("command", "output", "message"),
    [
        (["schema"], "task.yaml", "this writes a JSON Schema; give a file name ending in .json"),
        (["render", "spindle"], "spindle.yaml", "this writes a PNG picture"),
        (["discover", "spindle"], "cell.png", "this writes a task file"),
    ],
)
def test_an_output_must_be_named_for_what_it_holds(
    runner: CliRunner, tmp_path: Path, command: list[str], output: str, message: str
) -> None:
    """``-o F.yaml`` cannot replace a task file with a PNG (nor a picture with a task)."""
    target = tmp_path / output
    target.write_text("precious")
    code, text = _run(runner, *command, "-o", str(target))
    assert code == 2 and message in text
    assert target.read_text() == "precious"


def test_experiment_help_lists_the_experiments_settings(runner: CliRunner) -> None:
    result = runner.invoke(app, ["experiment", "spindle-table", "--help"])
    assert result.exit_code == 0 and "Usage" in result.output
    assert "--max-time-s (default 40.0): Simulated time limit of a trial." in result.output
    general = runner.invoke(app, ["experiment", "--help"])
    assert general.exit_code == 0 and "experiments: peg-generalization, spindle-table" in (
        general.output
    )


def test_plan_output_rounds_for_display_explains_c_and_keeps_json_clean(
    runner: CliRunner, tmp_path: Path
) -> None:
    task = tmp_path / "t.yaml"
    task.write_text(
        "hds: 1\nname: t\nstates:\n  - {id: 1, dof: 2}\n  - {id: 2, contacts: [[a, 1]], dof: 0}\n"
        "transitions: [[1, 2]]\nstart: 1\ngoal: 2\ndemonstrations:\n"
        "  - {name: a, path: [1, 2], durations: [0.1]}\n"
        "  - {name: b, path: [1, 2], durations: [0.2]}\n"
        "  - {name: c, path: [1, 2], durations: [0.69997]}\n"
    )
    code, output = _run(runner, "plan", str(task), "-w", "time=100")
    assert code == 0
    assert "cost: 38.33\n" in output  # 1 + 33.3323… + 3 + 1: two decimals for display
    assert "C = 1·count + 100·time + 1·reliability + 1·length" in output
    code, output = _run(runner, "plan", str(task), "--json")
    terms = json.loads(output)["transitions"][0]["terms"]
    assert terms["time"] == 0.333323333333  # (0.1 + 0.2 + 0.69997) / 3, twelve digits


def test_help_shows_no_type_for_flags() -> None:
    """A flag takes no value: its help line has no ``<bool>`` (typer prints one for each)."""
    runner = CliRunner()
    for args in (["--help"], ["plan", "--help"], ["run", "--help"], ["validate", "--help"]):
        result = runner.invoke(app, args)
        assert result.exit_code == 0, result.output
        assert "<bool>" not in result.output and "--help" in result.output
    assert "<str>" in runner.invoke(app, ["plan", "--help"]).output  # options keep theirs

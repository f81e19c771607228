"""A user's own DEC on every shipped cell: from Python through each plugin's ``open_cell``,
from ``hds run`` and ``hds experiment`` as ``--dec path/to/file.py:Class`` beside the plugin's
DECs (the same cells, the same outcomes for a DEC that commands what a built-in one does), in
worker processes and on a Dask cluster; a class that breaks the contract is a clear error."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from hds_tasks.planar.api import open_cell
from hds_tasks.planar.cell import PlanarSample
from hds_tasks.planar.decs import StageVelocity
from hds_tasks.spindle.api import open_cell as open_spindle_cell
from typer.testing import CliRunner

from hds.cli import app
from hds.errors import MappingContractError, UsageError
from hds.experiments import Runner, RunnerOptions
from hds.plugins import RunRequest, load_task
from hds.user_mappings import load_class

DATA = Path(__file__).resolve().parents[1] / "data"
PLANAR_DECS = DATA / "user_decs" / "planar_decs.py"
PEG_DECS = DATA / "user_decs" / "peg_decs.py"
POCKET = DATA / "refine" / "wall_then_pocket.yaml"


def _run(*args: str) -> dict[str, object]:
    result = CliRunner().invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def _same_trials(mine: dict[str, object], theirs: dict[str, object]) -> None:
    for key in ("successes", "mean_time_s", "failures", "executed_paths", "path"):
        assert mine[key] == theirs[key], key
    strip = [{k: v for k, v in t.items() if k != "explanation"} for t in theirs["failed_trials"]]
    assert [{k: v for k, v in t.items() if k != "explanation"} for t in mine["failed_trials"]] == (
        strip
    )


def test_a_users_dec_runs_the_spindles_trials_in_worker_processes() -> None:
    mine = _run("run", "spindle", "--dec", f"{PLANAR_DECS}:TypedReplay", "--trials", "3",
                "--workers", "2", "--seed", "1")  # fmt: skip
    theirs = _run("run", "spindle", "--dec", "replay", "--trials", "3", "--seed", "1")
    assert mine["dec"] == f"{PLANAR_DECS}:TypedReplay"
    _same_trials(mine, theirs)


def test_a_users_dec_gets_a_row_of_table_one_beside_the_shipped_ones(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(PLANAR_DECS.parent)  # a path relative to where the command runs
    words = ["experiment", "spindle-table", "--dec", "replay,planar_decs.py:TypedReplay"]
    words += ["--trials", "2", "--dispositions", "reliable", "--demonstrated", "false"]
    result = _run(*words, "--replanning", "off", "--seed", "2")
    replay, mine = result["rows"]
    assert (replay["dec"], mine["dec"]) == ("replay", f"{PLANAR_DECS}:TypedReplay")
    for key in ("successes", "mean_time_s", "failures", "executed_paths"):
        assert mine[key] == replay[key], key
    text = CliRunner().invoke(app, [*words, "--replanning", "off", "--seed", "2"])
    assert text.exit_code == 0 and "EPP reliable (planar_decs.py:TypedReplay)" in text.output


def test_from_python_a_users_dec_sees_planar_samples_on_the_tables_own_cells() -> None:
    cell = open_spindle_cell(seed=2, trial=1, row="epp-reliable")
    assert (cell.observation_type, cell.command_type) == (PlanarSample, StageVelocity)
    assert cell.monitor.detector is not None and cell.planner is not None
    mine = load_class(f"{PLANAR_DECS}:TypedReplay", object)(cell.inputs)
    done = cell.run(mine)
    assert mine.seen == {PlanarSample}
    theirs = open_spindle_cell(seed=2, trial=1, row="epp-reliable", dec="replay").run()
    assert (done.result.success, done.result.reason, done.result.time_s) == (
        theirs.result.success,
        theirs.result.reason,
        theirs.result.time_s,
    )
    assert done.result.path == theirs.result.path and done.offsets_m == theirs.offsets_m


def test_a_planar_task_files_trial_opened_from_python_is_the_runs_trial(tmp_path: Path) -> None:
    task = tmp_path / POCKET.name
    shutil.copy(POCKET, task)
    assert CliRunner().invoke(app, ["demonstrate", str(task), "--all"]).exit_code == 0
    ran = _run("run", str(task), "--seed", "3", "--trials", "2", "--dec", "replay")
    failed = {t["trial"] for t in ran["failed_trials"]}
    users = load_class(f"{PLANAR_DECS}:TypedReplay", object)
    for k in range(2):
        cell = open_cell(task, seed=3, trial=k)
        done = cell.run(users(cell.inputs))
        assert done.result.path == ran["executed_paths"][k]
        assert done.result.success == (k not in failed)
    with pytest.raises(UsageError, match="no such task file"):
        open_cell(tmp_path / "absent.yaml")
    words = ["refine", str(task), "--rounds", "1", "--trials", "2", "--seed", "3", "--workers", "1"]
    refined = _run(*words, "--dec", f"{PLANAR_DECS}:TypedReplay")
    [first] = refined["rounds"]
    assert first["successes"] == ran["successes"]  # the same cells as the run of seed 3


def test_a_dec_that_returns_no_velocity_is_stopped_with_the_contract() -> None:
    cell = open_spindle_cell(seed=0)
    with pytest.raises(MappingContractError, match="must return a StageVelocity"):
        cell.run(load_class(f"{PLANAR_DECS}:Wordy", object)(cell.inputs))
    with pytest.raises(UsageError, match="no row 'nope'; the rows are epp-balanced"):
        open_spindle_cell(row="nope")


def test_a_users_dec_travels_to_a_dask_cluster() -> None:
    distributed = pytest.importorskip("distributed")
    from hds_tasks.spindle.experiment import run_plan

    from hds.experiments.dask_cluster import DaskCluster

    shipped = load_task("spindle").task_file
    assert shipped is not None
    request = RunRequest(shipped, None, f"{PLANAR_DECS}:TypedReplay", 2, 4)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        on_dask = run_plan(request, Runner(RunnerOptions(progress=False), DaskCluster(
            cluster.scheduler_address)))  # fmt: skip
    local = run_plan(request, Runner(RunnerOptions(workers=1, progress=False)))
    _same_trials(on_dask, local)


def test_a_users_dec_runs_the_pegs_force_phase() -> None:
    from hds_tasks.peg_in_hole.api import open_cell as open_peg_cell
    from hds_tasks.peg_in_hole.force import PegObservation, TipVelocity

    mine = _run("run", "peg_in_hole", "--dec", f"{PEG_DECS}:TypedForce", "--trials", "1")
    theirs = _run("run", "peg_in_hole", "--trials", "1")
    for key in ("successes", "mean_time_s", "failures", "executed_paths"):
        assert mine[key] == theirs[key], key
    cell = open_peg_cell(seed=0)
    assert (cell.observation_type, cell.command_type) == (PegObservation, TipVelocity)
    result = cell.run(load_class(f"{PEG_DECS}:TypedForce", object)(cell.inputs))
    assert result.success and result.path == ["free", "on-surface", "in-hole", "inserted"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", "spindle", "--dec", "mine.py:Mine"], "mine.py: no such file"),
        (["run", "spindle", "--dec", f"{PLANAR_DECS}:NoCommand"], "does not implement command"),
        (["run", "spindle", "--dec", f"{PLANAR_DECS}:NotADec"], "is not a subclass of"),
        (["run", "spindle", "--dec", "nope"], "use contact, feature, replay, force, or a class"),
        (["run", "peg_in_hole", "--dec", f"{PEG_DECS}:Absent"], "has no class 'Absent'"),
        (
            ["experiment", "peg-generalization", "--dec", f"{PEG_DECS}:NotThere"],
            "has no class 'NotThere'; it defines TypedForce",
        ),
        (
            ["experiment", "spindle-table", "--dec", f"replay,{PLANAR_DECS}:TwoArguments"],
            "cannot be called as TwoArguments(inputs)",
        ),
    ],
)
def test_a_wrong_dec_reference_is_a_usage_error(args: list[str], message: str) -> None:
    result = CliRunner().invoke(app, [*args, "--trials", "1"])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output


PLANAR_MONITORS = DATA / "user_decs" / "planar_monitors.py"


def test_a_users_monitor_reads_the_spindles_trials_as_the_plugins_does() -> None:
    theirs = _run("run", "spindle", "--trials", "2", "--seed", "1")
    for name in ("CountingDetector", "PluginMonitor"):
        mine = _run("run", "spindle", "--trials", "2", "--seed", "1", "--workers", "2",
                    "--monitor", f"{PLANAR_MONITORS}:{name}")  # fmt: skip
        _same_trials(mine, theirs)
    deaf = _run("run", "spindle", "--trials", "1", "--monitor", f"{PLANAR_MONITORS}:Deaf")
    assert deaf["successes"] == 0 and deaf["executed_paths"] == [["1·c0"]]
    words = ["experiment", "spindle-table", "--trials", "1", "--dispositions", "reliable"]
    words += ["--demonstrated", "false", "--replanning", "off"]
    table = _run(*words, "--monitor", f"{PLANAR_MONITORS}:Deaf")
    assert table["settings"]["monitor"] == f"{PLANAR_MONITORS}:Deaf"
    assert (table["rows"][0]["successes"], _run(*words)["rows"][0]["successes"]) == (0, 1)


def test_from_python_a_users_psi_replaces_the_plugins() -> None:
    from hds import ProcessMonitor

    cell = open_spindle_cell(seed=1, trial=0, row="epp-reliable")
    psi = load_class(f"{PLANAR_MONITORS}:CountingDetector", object)(cell.monitor_inputs)
    done = cell.run(monitor=ProcessMonitor(psi))
    assert done.result.success and psi.read > 1000


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", "spindle", "--monitor", f"{PLANAR_MONITORS}:Blind"], "does not implement detect"),
        (["run", "spindle", "--monitor", "contact"], "--monitor 'contact': name a class"),
        (
            ["run", "spindle", "--monitor", f"{PLANAR_DECS}:TypedReplay"],
            "is not a subclass of hds.monitor.EventDetector or hds.monitor.ProcessMonitor",
        ),
        (
            ["run", "peg_in_hole", "--monitor", f"{PLANAR_MONITORS}:PluginMonitor"],
            "peg_in_hole takes no --monitor",
        ),
        (
            ["experiment", "spindle-table", "--monitor", f"{PLANAR_MONITORS}:Absent"],
            "has no class 'Absent'; it defines CountingDetector, Deaf, PluginMonitor",
        ),
    ],
)
def test_a_wrong_monitor_is_a_usage_error(args: list[str], message: str) -> None:
    result = CliRunner().invoke(app, [*args, "--trials", "1"])
    assert result.exit_code == 2, result.output
    assert message in result.output and "Traceback" not in result.output

"""The experiment runner: local processes (spawned) and a real Dask cluster give the same
results as the trial function called directly; the result file resumes and survives a kill."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sweep_functions

from hds.errors import HdsError
from hds.experiments import ResultStore, Runner, RunnerOptions, Sweep, read_recording
from hds.experiments.executors import WorkerLostError
from hds.experiments.store import ResultStoreError


def _sweep(count: int = 12, **job: object) -> Sweep:
    return Sweep(
        "test", {"seed": 7, **job}, [{"k": k} for k in range(count)], sweep_functions.noisy_sum
    )


def _direct(sweep: Sweep) -> list[dict[str, object]]:
    return [sweep.function(sweep.job, trial, False).result for trial in sweep.trials]


def quiet(**options: object) -> Runner:
    return Runner(RunnerOptions(progress=False, **options))  # type: ignore[arg-type]


def test_local_processes_match_direct_calls_and_inherit_nothing() -> None:
    sweep_functions.INHERITED.append("parent state")
    try:
        sweep = _sweep()
        results = quiet(workers=2).run(sweep)
        assert results == [{**r, "saw_parent_global": False} for r in _direct(sweep)]
    finally:
        sweep_functions.INHERITED.clear()


def test_dask_local_cluster_gives_the_local_results() -> None:
    distributed = pytest.importorskip("distributed")
    from hds.experiments.dask_cluster import DaskCluster

    sweep = _sweep(16)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        dask = Runner(RunnerOptions(progress=False), DaskCluster(cluster.scheduler_address))
        assert dask.run(sweep) == quiet(workers=1).run(sweep)


def test_results_stream_to_the_file_and_a_rerun_resumes(tmp_path: Path) -> None:
    out, log = tmp_path / "results.jsonl", tmp_path / "ran.txt"
    first = quiet(workers=1, out=out).run(_sweep(6, log_file=str(log)))
    assert len(out.read_text().splitlines()) == 6
    bigger = _sweep(10, log_file=str(log))  # same job: the first six are finished
    runner = quiet(workers=1, out=out)
    results = runner.run(bigger)
    assert runner.resumed == 6
    assert log.read_text().split() == [str(k) for k in range(10)]  # each trial ran once
    assert results[:6] == first and results == _direct(_sweep(10))


def test_a_killed_worker_loses_no_finished_trial_and_the_rerun_completes(tmp_path: Path) -> None:
    out, kill = tmp_path / "results.jsonl", tmp_path / "kill"
    kill.touch()
    sweep = _sweep(12, kill_file=str(kill), kill_at=9)
    with pytest.raises(WorkerLostError, match="rerun the same command to resume") as caught:
        quiet(workers=2, out=out).run(sweep)
    assert caught.value.exit_code == 3
    finished = ResultStore(out).load()
    assert 0 < len(finished) < 12
    kill.unlink()
    runner = quiet(workers=2, out=out)
    assert runner.run(sweep) == _direct(sweep)
    assert runner.resumed == len(finished)
    assert len(out.read_text().splitlines()) == 12


def test_ctrl_c_keeps_the_finished_trials_and_says_how_to_resume(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "results.jsonl"
    with pytest.raises(KeyboardInterrupt):
        quiet(workers=1, out=out).run(_sweep(8, interrupt_at=5))
    assert "interrupted; the 5 finished trials are in" in capsys.readouterr().err
    assert [json.loads(line)["trial"] for line in out.read_text().splitlines()] == [
        {"k": k} for k in range(5)
    ]


def test_progress_lines_count_trials_and_successes(capsys: pytest.CaptureFixture[str]) -> None:
    sweep = _sweep(10)
    results = Runner(RunnerOptions(workers=1)).run(sweep)  # stderr is not a terminal: lines
    lines = capsys.readouterr().err.splitlines()
    successes = sum(r["success"] for r in results)  # type: ignore[misc]
    assert lines[0].startswith("test: 0/10 trials, 0 successes")
    assert lines[-1].startswith(f"test: 10/10 trials, {successes} successes")
    assert len(lines) == 11


def test_a_torn_last_line_is_dropped_and_a_foreign_line_is_located(tmp_path: Path) -> None:
    out = tmp_path / "results.jsonl"
    sweep = _sweep(4)
    quiet(workers=1, out=out).run(sweep)
    lines = out.read_text().splitlines()
    out.write_text("\n".join(lines[:3]) + "\n" + lines[3][:25])  # killed mid-write
    runner = quiet(workers=1, out=out)
    assert runner.run(sweep) == _direct(sweep) and runner.resumed == 3
    assert all(json.loads(line) for line in out.read_text().splitlines())
    out.write_text(lines[0] + "\n{}\n")
    with pytest.raises(ResultStoreError, match=r"results.jsonl:2: not a trial result"):
        quiet(workers=1, out=out).run(sweep)


def test_recordings_are_written_per_trial(tmp_path: Path) -> None:
    quiet(workers=2, record=tmp_path / "rec").run(_sweep(3))
    recording = read_recording(tmp_path / "rec" / "trial-002.npz", ("draws",))
    assert recording.metadata["seed"] == 7 and recording.arrays["draws"].shape == (5,)


def test_bad_runner_requests_are_errors_not_tracebacks(tmp_path: Path) -> None:
    with pytest.raises(HdsError, match="needs --scheduler"):
        Runner(RunnerOptions(executor="dask"))
    with pytest.raises(HdsError, match=r"\.jsonl"):
        quiet(out=tmp_path / "results.json").run(_sweep(1))
    with pytest.raises(TypeError, match="pure JSON"):
        Sweep("test", {"path": Path("x")}, [{"k": 0}], sweep_functions.noisy_sum)


def test_no_more_workers_than_pending_trials_and_none_for_one() -> None:
    sweep_functions.INHERITED.append("parent state")
    try:
        one = quiet(workers=4)
        assert one.run(_sweep(1)) == [{**_direct(_sweep(1))[0], "saw_parent_global": True}]
        assert one.executor.description == "this process"
        three = quiet(workers=4)
        assert all(not r["saw_parent_global"] for r in three.run(_sweep(3)))
        assert three.executor.description == "3 local processes"
    finally:
        sweep_functions.INHERITED.clear()

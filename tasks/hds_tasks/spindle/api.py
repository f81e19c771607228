"""The spindle's Table 1 cells from Python: trial ``k`` of a row of ``hds experiment
spindle-table``, opened (:class:`~hds_tasks.planar.api.OpenCell`), so that one's own DEC runs on
exactly the cell, start and belief the table's rows run on::

    cell = open_cell(seed=0, trial=3, row="epp-reliable")
    done = cell.run(MyDEC(cell.inputs))
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from hds.errors import UsageError
from hds_tasks.planar.api import OpenCell
from hds_tasks.planar.execution import TrialCell
from hds_tasks.spindle.cell import TASK_FILE
from hds_tasks.spindle.experiment import (
    SpindleTableSettings,
    job_of,
    load,
    trial_of,
)


def open_cell(
    seed: int = 0,
    trial: int = 0,
    *,
    row: str = "epp-balanced",
    dec: str = "contact",
    replanning: bool = False,
    cells: Literal["randomised", "recorded"] = "randomised",
    task_file: str | Path | None = None,
    record: bool = False,
) -> OpenCell:
    """Trial ``trial`` of the table's row ``row`` (``epp-DISPOSITION``, or a demonstration's
    name for its demonstrated row) with ``hds experiment spindle-table --seed SEED --cells
    CELLS`` opened; ``dec`` is the DEC :meth:`~hds_tasks.planar.api.OpenCell.run` uses when
    given none (a name or a class reference, as ``--dec`` takes)."""
    settings = SpindleTableSettings(
        seed=seed,
        trials=trial + 1,
        dec=(dec,),
        cells=cells,
        task_file=None if task_file is None else str(task_file),
    )
    path = Path(settings.task_file or TASK_FILE).resolve()
    spec, logs = load(path)
    kind = "epp" if row.startswith("epp-") else "demonstrated"
    name = row.removeprefix("epp-")
    if kind == "demonstrated" and name not in logs:
        rows = ", ".join([*(f"epp-{d}" for d in spec.dispositions or ("balanced",)), *logs])
        raise UsageError(f"{path}: no row {row!r}; the rows are {rows}")
    table, chosen, opened = trial_of(
        job_of(path, logs, settings),
        {
            "kind": kind,
            "name": name,
            "dec": settings.dec[0],
            "replanning": replanning,
            "trial": trial,
        },
    )
    return OpenCell(
        table.spec,
        table.automaton,
        chosen.planner,
        table.skills,
        opened,
        TrialCell.open(
            opened, table.spec, table.automaton, table.skills, chosen.demonstration, record=record
        ),
        chosen.demonstration,
    )

"""The PbD process monitor on a log (paper 1, section 3): a demonstration log → a state path
with durations, by ψ (the formation from pose, compression and forces) then α (the automaton's
state with that formation).

A state counts once its formation has been read in ``hds.debounce.DEBOUNCE_SAMPLES``
consecutive samples, and a formation the part only passes through (free motion, a corner on a
corner: :meth:`~hds_tasks.planar.cell.PlanarCell.passing`) once it has lasted
``PASSING_DWELL_S``;
formations that are not states of the automaton are transients, skipped and counted. The
duration of a transition i → j is the time from entering i to entering j. The same procedure
on the simulator's ground-truth formations gives the reference path the segmentation's accuracy
is measured against.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hds.contacts import ContactFormation
from hds.debounce import Debouncer, Visit
from hds.planar import classify
from hds.refinement import Refiner
from hds.spec.models import TaskSpec
from hds_tasks.planar.cell import PlanarCell, PlanarSample
from hds_tasks.planar.logs import PlanarLog, PlanarLogError
from hds_tasks.planar.spec import PlanarSpec
from hds_tasks.planar.stall import stalled_short

UNSEEN_LOAD_N = 0.5
"""A fixed part's sensor reading above this where ψ sees no contact with the part is a load ψ
missed (a firmer gate than ψ's own, so that it is a touch and not noise)."""
UNSEEN_SAMPLES = 5
NEAREST_M = 0.005
"""How far the nearest feature pair is looked for when ψ missed a load."""
PASSING_DWELL_S = 0.3
"""A return to free motion shorter than this is a contact blip, not a state of the path (the
contact formation does not record a compliant joint's compression, so a blip would otherwise
yield transitions out of the free state that only work while compressed); so is a corner
passing over a corner (a demonstration's corner slid off a block's edge meets the block's corner
for a tenth of a second, a trial's for one control step: as a state of the path, it is one no
trial reproduces)."""


@dataclass(frozen=True)
class Segmentation:
    """The state path of a log, its durations, and how it compares with the ground truth."""

    path: list[int | str]
    durations: list[float]
    truth_path: list[int | str]
    exact_agreement: float
    consistent_agreement: float
    unknown_samples: int
    warnings: list[str]


def parse_formation(text: str) -> ContactFormation:
    """``"{14-B, 2-P}"`` (as printed) back into a formation."""
    inner = text.strip().removeprefix("{").removesuffix("}").strip()
    if not inner:
        return ContactFormation.free()
    return ContactFormation.of(tuple(pair.split("-", 1)) for pair in inner.split(", "))


def passing_dwell(is_passing: Callable[[Any], bool]) -> Callable[[Any], float]:
    """The dwell rule of logs: ``PASSING_DWELL_S`` for a formation the part only passes
    through (``is_passing``), else none."""
    return lambda item: PASSING_DWELL_S if is_passing(item) else 0.0


def debounce(
    items: Sequence[Hashable | None], times: Sequence[float], is_passing: Callable[[Any], bool]
) -> list[Visit]:
    """The visits of a sampled sequence under the :class:`Debouncer` rule with the passing
    dwell."""
    debouncer = Debouncer(passing_dwell(is_passing))
    updates = (
        debouncer.update(item, time_s, index)
        for index, (item, time_s) in enumerate(zip(items, times, strict=True))
    )
    return [visit for visit in updates if visit is not None]


def flush_consistent(geometric: ContactFormation, truth: ContactFormation) -> bool:
    """Whether two formations differ only by the near-flush naming rule: the geometric one holds
    every simulator pair, and each extra pair is on a feature the simulator reports a contact
    on (PyBullet often reports one corner of a flush face; geometry names both)."""
    if not truth.pairs <= geometric.pairs:
        return False
    reported = {feature for pair in truth.pairs for feature in pair}
    return all(pair & reported for pair in geometric.pairs - truth.pairs)


def _states(
    formations: list[ContactFormation], times: list[float], spec: TaskSpec, cell: PlanarCell
) -> tuple[list[int | str], list[float], int]:
    by_formation = {state.formation: state.id for state in spec.states}
    ids = [by_formation.get(formation) for formation in formations]
    passing = {state.id for state in spec.states if cell.passing(state.formation)}
    visits = debounce(ids, times, lambda state: state in passing)
    entries = [visit.entry_s for visit in visits]
    durations = [b - a for a, b in itertools.pairwise(entries)]
    return [visit.item for visit in visits], durations, ids.count(None)


def task_refiner(spec: TaskSpec) -> Refiner:
    """A refiner of a task's states (its ``refine:`` section), the goal formation unsplit
    unless the goal state is itself a refined one. One per sequence of samples."""
    goal = [] if spec.goal is None or not spec.states else [spec.state(spec.goal).formation]
    return Refiner(spec.refine, [formation for formation in goal if not formation.bands])


def segment(log: PlanarLog, spec: PlanarSpec) -> Segmentation:
    """Segment one log against the automaton of ``spec``. The path is of states (ψ: the goal
    wherever it holds, formations in their bands); the agreement with the simulator's contacts
    is measured on the contact formations as read, before either."""
    cell = PlanarCell(spec.scene, log.offsets_m)
    samples = log.samples()
    seen = [cell.contact_formation(sample) for sample in samples]
    refiner = task_refiner(spec)
    observed = [cell.as_state(f, s, refiner) for f, s in zip(seen, samples, strict=True)]
    times = [sample.time_s for sample in samples]
    path, durations, unknown = _states(observed, times, spec, cell)
    if len(path) < 2:
        raise PlanarLogError(
            f"{log.metadata.get('source', 'log')}: the log visits fewer than two states of the "
            "automaton; nothing to learn from (does the demonstration make contact?)"
        )
    true = [parse_formation(text) for text in log.truth] if all(log.truth) else seen
    truth = [cell.as_state(f, s, refiner) for f, s in zip(true, samples, strict=True)]
    truth_path, _, _ = _states(truth, times, spec, cell)
    loaded = [i for i, s in enumerate(samples) if max(s.support_forces_n.values()) > 0.05]
    contacts = [(seen[i], true[i]) for i in loaded]
    exact = sum(a == b for a, b in contacts) / max(len(loaded), 1)
    consistent = sum(flush_consistent(a, b) for a, b in contacts) / max(len(loaded), 1)
    source = str(log.metadata.get("source", "log"))
    warnings = unseen_loads(samples, cell, seen, source)
    return Segmentation(path, durations, truth_path, exact, consistent, unknown, warnings)


def short_of_goal(log: PlanarLog, spec: PlanarSpec, reached_m: float) -> list[str]:
    """A warning when the recording of a task with states ends elsewhere than the goal (the
    planner can use it only up to where it ended), saying how far it stopped from its last
    waypoint when farther than ``reached_m`` (the stage's arrival tolerance: it stalled)."""
    if not spec.states or spec.goal is None:
        return []
    try:
        path = segment(log, spec).path
    except PlanarLogError:
        return []  # hds segment says why
    if path[-1] == spec.goal:
        return []
    source = str(log.metadata.get("source", "the log"))
    text = f"{source}: the recording ends in state {path[-1]!r}, not in the goal {spec.goal!r}"
    name = log.metadata.get("demonstration")
    demo = next((d for d in spec.demonstrations if d.name == name), None)
    if demo is not None and demo.waypoints:
        starts = log.metadata.get("waypoint_starts_s")
        stalled = stalled_short(
            PlanarCell(spec.scene, log.offsets_m),
            log.time_s,
            log.pose,
            starts if isinstance(starts, list) else None,
            log.samples()[-1],
            demo.waypoints,
            reached_m,
        )
        if stalled is not None:
            text += f"; {stalled}"
    return [text]


def unseen_loads(
    samples: Sequence[PlanarSample],
    cell: PlanarCell,
    seen: Sequence[ContactFormation],
    source: str,
) -> list[str]:
    """Warnings for fixed parts the log ``source`` shows loaded (``UNSEEN_LOAD_N``) in at least
    ``UNSEEN_SAMPLES`` of its ``samples`` where ψ saw no contact with them (``seen``: the
    contact formation of each): the parts rest farther apart there than ψ's tolerance, and the
    message says how far and what tolerance would do."""
    found = []
    for part in cell.fixed:
        own = cell.scene.features_of(part.name)
        missed = [
            index
            for index, sample in enumerate(samples)
            if sample.support_forces_n.get(part.name, 0.0) > UNSEEN_LOAD_N
            and not any(pair & own for pair in seen[index].pairs)
        ]
        if len(missed) < UNSEEN_SAMPLES:
            continue
        gaps = [
            min(
                (
                    c.distance_m
                    for m in cell.moving_parts(samples[i].pose, samples[i].compression_m)
                    for c in classify(m, [part], NEAREST_M)
                ),
                default=NEAREST_M,
            )
            for i in missed
        ]
        gap = float(np.median(gaps))
        peak = max(samples[i].support_forces_n[part.name] for i in missed)
        tolerance = cell.contact_tolerance_m(part.name)
        found.append(
            f"{source}: fixed part {part.name!r} is loaded (up to "
            f"{peak:.1f} N) in {len(missed)} samples where ψ sees no contact with it; the parts "
            f"rest {gap * 1e3:.2f} mm apart there, beyond ψ's {tolerance * 1e3:g} mm tolerance: "
            f"give the scene 'contact_tolerance_m: {math.ceil(gap * 1e4 + 1) / 1e4:g}' and "
            "record the demonstrations again"
        )
    return found

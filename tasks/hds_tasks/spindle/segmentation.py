"""The PbD process monitor (paper 1, section 3): a demonstration log → a state path with
durations, by ψ (contact formation from pose, compression and support forces) then α (the
automaton's state with that formation).

A state counts once its formation has been read in ``DEBOUNCE_SAMPLES`` consecutive samples;
formations that are not states of the automaton are transients and are skipped (and counted).
The duration of a transition i → j is the time from entering i to entering j. The same procedure
on the simulator's ground-truth formations gives the reference path that the segmentation's
accuracy is measured against.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from typing import Any

from hds.contacts import ContactFormation
from hds.spec.models import TaskSpec
from hds_tasks.spindle.demonstrator import SpindleLog, SpindleLogError
from hds_tasks.spindle.geometry import supports
from hds_tasks.spindle.scene import SpindleScene, flush_consistent

DEBOUNCE_SAMPLES = 3
FREE_DWELL_S = 0.3
"""A return to free motion shorter than this is a contact blip, not a state of the path: the
contact formation does not record the plunger's compression, so a blip would otherwise yield
transitions out of the free state that only work while compressed."""


@dataclass(frozen=True)
class Segmentation:
    """The state path of a log, its durations, and how it compares with the ground truth."""

    path: list[int | str]
    durations: list[float]
    truth_path: list[int | str]
    exact_agreement: float
    consistent_agreement: float
    unknown_samples: int


def parse_formation(text: str) -> ContactFormation:
    """``"{14-B, 2-P}"`` (as printed) back into a formation."""
    inner = text.strip().removeprefix("{").removesuffix("}").strip()
    if not inner:
        return ContactFormation.free()
    return ContactFormation.of(tuple(pair.split("-", 1)) for pair in inner.split(", "))


def debounce(
    items: Sequence[Hashable | None], times: Sequence[float], is_free: Callable[[Any], bool]
) -> list[tuple[Any, float, int]]:
    """The visits of a sampled sequence: ``(item, entry time, entry sample)`` for every item
    seen in ``DEBOUNCE_SAMPLES`` consecutive samples (``None``, an unknown item, is skipped),
    then with returns to free motion shorter than ``FREE_DWELL_S`` removed."""
    visits: list[tuple[Any, float, int]] = []
    candidate, run, first = None, 0, (0.0, 0)
    for index, (item, time_s) in enumerate(zip(items, times, strict=True)):
        if item is None:
            continue
        if item == candidate:
            run += 1
        else:
            candidate, run, first = item, 1, (time_s, index)
        if run == DEBOUNCE_SAMPLES and (not visits or visits[-1][0] != item):
            visits.append((item, *first))
    kept: list[tuple[Any, float, int]] = []
    for index, visit in enumerate(visits):
        inner = 0 < index < len(visits) - 1
        if inner and is_free(visit[0]) and visits[index + 1][1] - visit[1] < FREE_DWELL_S:
            continue
        if kept and kept[-1][0] == visit[0]:  # the blip split one visit in two
            continue
        kept.append(visit)
    return kept


def _states(
    formations: list[ContactFormation], times: list[float], spec: TaskSpec
) -> tuple[list[int | str], list[float], int]:
    by_formation = {state.formation: state.id for state in spec.states}
    ids = [by_formation.get(formation) for formation in formations]
    free = {state.id for state in spec.states if state.formation.is_free}
    visits = debounce(ids, times, lambda state: state in free)
    entries = [entry for _, entry, _ in visits]
    durations = [b - a for a, b in itertools.pairwise(entries)]
    return [state for state, _, _ in visits], durations, ids.count(None)


def segment(log: SpindleLog, spec: TaskSpec) -> Segmentation:
    """Segment one log against the automaton of ``spec``."""
    scene = SpindleScene()
    try:
        scene.parts_fixed = supports(log.metadata.get("support_offsets_m"))
        samples = log.samples()
        observed = [scene.geometric_formation(sample) for sample in samples]
    finally:
        scene.close()
    times = [sample.time_s for sample in samples]
    path, durations, unknown = _states(observed, times, spec)
    if len(path) < 2:
        raise SpindleLogError(
            f"{log.metadata.get('source', 'log')}: the log visits fewer than "
            "two states of the automaton; nothing to learn from"
        )
    truth = [parse_formation(t) for t in log.truth] if all(log.truth) else observed
    truth_path, _, _ = _states(truth, times, spec)
    loaded = [i for i, s in enumerate(samples) if max(s.support_forces_n.values()) > 0.05]
    exact = sum(observed[i] == truth[i] for i in loaded) / max(len(loaded), 1)
    consistent = sum(flush_consistent(observed[i], truth[i]) for i in loaded) / max(len(loaded), 1)
    return Segmentation(path, durations, truth_path, exact, consistent, unknown)

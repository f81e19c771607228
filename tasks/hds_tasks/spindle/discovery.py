"""Automaton discovery: explore the spindle cell and write the formations it visits as a task file.

Exploration alternates **scripted sweeps** (the human's way in at varied tilts and depths, so the
insertion's formations are covered) with **contact-biased episodes**: a guarded move brings a
random spindle vertex towards a random support feature until a support force sensor reads a
load, then the stage keeps pushing gently into the contact while sliding and rotating at random,
and makes contact again whenever it is lost. Unbiased random motion finds few formations; this
keeps the spindle in contact most of the time. Every formation is read by ψ from the recorded
channels (pose, plunger compression, support forces) and must persist for two samples before it
counts (the same debouncing as the segmentation of demonstrations); every change between two such
formations is a transition. The dof of a state is computed
from its contacts where it was first seen.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from hds.contacts import ContactFormation
from hds.debounce import DEBOUNCE_SAMPLES
from hds.planar import Pose2, classify, formation_dof
from hds.spec.models import TaskSpec
from hds_tasks.spindle.demonstrator import STRATEGIES, SpindleLog, strategy_program
from hds_tasks.spindle.geometry import moving_parts, supports
from hds_tasks.spindle.insertion import MAX_VELOCITY, Waypoint, follow, reference_insertion
from hds_tasks.spindle.scene import SpindleSample, SpindleScene
from hds_tasks.spindle.segmentation import debounce

SAMPLE_PERIOD_S = 1 / 48
PUSH_SPEED_M_S = 0.01
SLIDE_SPEED_M_S = 0.03
SPIN_RAD_S = 0.6
CONTACT_FORCE_N = 0.05
SEATED = ContactFormation.of([("P", "2"), ("S", "2"), ("B", "14"), ("C", "14")])


@dataclass
class Discovery:
    """What exploration found: formations in order of discovery, their dof, transitions."""

    formations: list[ContactFormation] = field(default_factory=list)
    dof: dict[ContactFormation, int] = field(default_factory=dict)
    transitions: dict[tuple[ContactFormation, ContactFormation], int] = field(default_factory=dict)
    first_seen_s: list[float] = field(default_factory=list)
    simulated_s: float = 0.0
    wall_s: float = 0.0
    in_contact_fraction: float = 0.0

    def coverage(self, at_s: float) -> int:
        """How many formations had been found after ``at_s`` simulated seconds."""
        return sum(1 for t in self.first_seen_s if t <= at_s)

    def to_spec(self, name: str = "spindle") -> TaskSpec:
        """The discovered automaton as a task (ids in order of discovery, 1 = free)."""
        ids = {formation: index + 1 for index, formation in enumerate(self.formations)}
        states = [
            {
                "id": ids[f],
                "contacts": [list(p) for p in f.sorted_pairs()],
                "dof": self.dof[f],
                **({"label": "free"} if f.is_free else {}),
            }
            for f in self.formations
        ]
        if SEATED in ids:
            states[ids[SEATED] - 1]["label"] = "both ends seated"
        transitions = [[ids[a], ids[b]] for a, b in self.transitions]
        free = ContactFormation.free()
        return TaskSpec.model_validate(
            {
                "hds": 1,
                "name": name,
                "description": "Spindle insertion (paper 1): automaton discovered by "
                "exploration in simulation (hds discover spindle).",
                "states": states,
                "transitions": transitions,
                "start": ids[free],
                "goal": ids.get(SEATED, ids[free]),
            }
        )


class _Recorder:
    def __init__(self, scene: SpindleScene, found: Discovery) -> None:
        self.scene, self.found = scene, found
        self.current: ContactFormation | None = None
        self.pending: ContactFormation | None = None
        self.run = 0
        self.samples = 0
        self.in_contact = 0

    def observe(self, sample: SpindleSample) -> None:
        formation = self.scene.geometric_formation(sample)
        self.samples += 1
        self.in_contact += not formation.is_free
        if formation != self.pending:
            self.pending, self.run = formation, 1
            return
        self.run += 1
        if self.run < DEBOUNCE_SAMPLES or formation == self.current:
            return
        found = self.found
        if formation not in found.dof:
            found.formations.append(formation)
            found.first_seen_s.append(sample.time_s)
            found.dof[formation] = self.dof_at(sample)
        if self.current is not None:
            arc = (self.current, formation)
            found.transitions[arc] = found.transitions.get(arc, 0) + 1
        self.current = formation

    def dof_at(self, sample: SpindleSample) -> int:
        moving = moving_parts(sample.pose, sample.compression_m)
        loaded = [
            p for p in self.scene.parts_fixed if sample.support_forces_n[p.name] > CONTACT_FORCE_N
        ]
        contacts = [c for part in moving for c in classify(part, loaded)]
        return formation_dof(moving, self.scene.parts_fixed, contacts)

    def forget(self) -> None:
        """After a teleport: the next formation starts a new chain of transitions."""
        self.current = self.pending = None


def _run(
    scene: SpindleScene,
    recorder: _Recorder,
    velocity: np.ndarray,
    duration_s: float,
    stop_on_contact: bool = False,
) -> bool:
    """Command ``velocity`` for ``duration_s``, sampling; return whether a support got loaded."""
    steps_per_sample = max(1, round(SAMPLE_PERIOD_S / scene.sim.dt_s))
    for _ in range(max(1, round(duration_s / SAMPLE_PERIOD_S))):
        scene.command(np.clip(velocity, -MAX_VELOCITY, MAX_VELOCITY))
        scene.step(steps_per_sample)
        sample = scene.sense()
        recorder.observe(sample)
        if stop_on_contact and max(sample.support_forces_n.values()) > CONTACT_FORCE_N:
            return True
    return False


def _contact_episode(
    scene: SpindleScene, recorder: _Recorder, rng: np.random.Generator, duration_s: float
) -> None:
    side = rng.choice([-1.0, 1.0])
    start = Pose2(
        float(rng.uniform(-0.03, 0.03)),
        float(side * rng.uniform(0.09, 0.13)),
        float(rng.uniform(-0.5, 0.5)),
    )
    scene.reset(start, 0.0)
    recorder.forget()
    support = scene.parts_fixed[int(rng.integers(2))]
    target = support.world_vertices()[int(rng.integers(len(support.polygon.vertices)))]
    elapsed = 0.0
    while elapsed < duration_s:
        sample = scene.sense()
        parts = moving_parts(sample.pose, sample.compression_m)
        part = parts[int(rng.integers(2))]
        vertex = part.world_vertices()[int(rng.integers(4))]
        direction = target - vertex
        direction /= max(np.linalg.norm(direction), 1e-9)
        approach = np.array([*(direction * 0.05), rng.normal(0.0, 0.2)])
        touched = _run(scene, recorder, approach, 1.5, stop_on_contact=True)
        elapsed += 1.5 if not touched else 0.3
        if not touched:
            continue
        for _ in range(int(rng.integers(3, 9))):  # stay in contact: push, slide, rotate
            tangent = np.array([-direction[1], direction[0]]) * rng.uniform(-1, 1)
            push = direction * PUSH_SPEED_M_S * rng.uniform(0.5, 3.0)
            velocity = np.array(
                [*(push + tangent * SLIDE_SPEED_M_S), rng.uniform(-SPIN_RAD_S, SPIN_RAD_S)]
            )
            _run(scene, recorder, velocity, 0.25)
            elapsed += 0.25


def _scripted_sweep(
    scene: SpindleScene, recorder: _Recorder, rng: np.random.Generator, episode: int
) -> None:
    """The human's way in: the reference insertion at a random tilt and offset, or one of the
    demonstrator's strategies with fresh variation."""
    if episode % 2 == 0:
        plan = reference_insertion(float(rng.uniform(0.25, 0.45)))
        jitter = rng.normal(0.0, 0.002, 2)
        plan = [
            Waypoint(
                (w.pose[0] + jitter[0], w.pose[1] + jitter[1], w.pose[2]),
                w.duration_s,
                w.gain_per_s,
            )
            for w in plan
        ]
    else:
        plan = strategy_program(STRATEGIES[episode // 2 % len(STRATEGIES)], rng)
    scene.reset(Pose2(*plan[0].pose), 0.0)
    recorder.forget()
    steps = [0]

    def sample_now(sample: SpindleSample) -> None:
        steps[0] += 1
        if steps[0] % max(1, round(SAMPLE_PERIOD_S / scene.sim.dt_s)) == 0:
            recorder.observe(sample)

    follow(scene, plan, sample_now)


def _read_log(scene: SpindleScene, recorder: _Recorder, log: SpindleLog) -> None:
    """Add a log's formations and transitions, debounced exactly as segmentation does."""
    samples = log.samples()
    formations = [scene.geometric_formation(sample) for sample in samples]
    visits = debounce(formations, [s.time_s for s in samples], lambda f: f.is_free)
    found = recorder.found
    previous = None
    for visit in visits:
        formation = visit.item
        if formation not in found.dof:
            found.formations.append(formation)
            found.first_seen_s.append(0.0)
            found.dof[formation] = recorder.dof_at(samples[visit.entry_index])
        if previous is not None:
            arc = (previous, formation)
            found.transitions[arc] = found.transitions.get(arc, 0) + 1
        previous = formation


def discover(budget_s: float = 300.0, seed: int = 0, logs: Sequence[SpindleLog] = ()) -> Discovery:
    """Explore for ``budget_s`` simulated seconds (deterministic for a seed), after reading the
    formations and transitions of recorded demonstration ``logs``: what a demonstrator did is
    exploration too."""
    started = time.perf_counter()
    found = Discovery()
    scene = SpindleScene(seed=seed)
    try:
        rng = scene.sim.rng
        recorder = _Recorder(scene, found)
        for log in logs:  # each in its own calibrated cell
            scene.parts_fixed = supports(log.metadata.get("support_offsets_m"))
            _read_log(scene, recorder, log)
        scene.parts_fixed = supports()
        episode = 0
        while scene.sim.time_s < budget_s:
            if episode % 4 == 0:
                _scripted_sweep(scene, recorder, rng, episode // 4)
            else:
                _contact_episode(scene, recorder, rng, float(rng.uniform(4.0, 10.0)))
            episode += 1
        found.simulated_s = scene.sim.time_s
        found.in_contact_fraction = recorder.in_contact / max(recorder.samples, 1)
    finally:
        scene.close()
    found.wall_s = time.perf_counter() - started
    return found


def coverage_table(found: Discovery, points: int = 6) -> list[tuple[float, int]]:
    """(simulated seconds, formations found) at evenly spaced times."""
    times = np.linspace(found.simulated_s / points, found.simulated_s, points)
    return [(float(t), found.coverage(float(t))) for t in times]

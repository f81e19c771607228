"""Executing an event path on a simulated planar cell through :class:`~hds.runtime.HybridSystem`:
the plant (stage velocity in, sensor channels out, a force limit), ψ/α online, ξ and the DEC φ
(the paper's replay, or the replay with the push force-controlled). A trial ends in success
(the goal state reached, and for a pose goal the pose within its tolerance) or a failure reason:
an unexpected event (without replanning), a formation the automaton lacks, no path after
replanning, the replayed motion running out (``timeout``), a fixed part's load over the limit
(``force-limit``), or a goal formation reached away from the goal pose (``goal-pose``).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TypeVar

import numpy as np

from hds.automaton import Automaton, StateId
from hds.control import ConvertedCommands, DiscreteEventController
from hds.monitor import ProcessMonitor
from hds.planar import Pose2
from hds.planning import EventPathPlanner
from hds.runtime import HybridSystem, Plant, RunResult
from hds.segment_cache import prepared
from hds.spec.models import TaskSpec
from hds_tasks.planar.calibration import CellModel, calibrate
from hds_tasks.planar.cell import Array, PlanarSample
from hds_tasks.planar.contact_driven import ContactDrivenController
from hds_tasks.planar.decs import DecInputs, build_dec
from hds_tasks.planar.explain import Explanation, Failure, explain
from hds_tasks.planar.feature_frame import FeatureSegment, feature_segments_of
from hds_tasks.planar.logs import LOG_RATE_HZ, PlanarLog, log_digest
from hds_tasks.planar.monitors import MonitorInputs, build_monitor
from hds_tasks.planar.replay import ReplaySegment, segments_of
from hds_tasks.planar.segmentation import task_refiner
from hds_tasks.planar.world import PlanarWorld

FORCE_LIMIT_FACTOR = 5.0
"""A fixed part's load (moving average over ``FORCE_FILTER_S``) above this many times the
stage's force limit ends a trial."""
FORCE_FILTER_S = 0.05
FORCE_LIMIT = "force-limit"
CALIBRATION_STREAM = 7
"""The random stream of a trial's calibration (its own, so that the cell and the noise of a
trial do not change with the calibration error)."""
GOAL_POSE = "goal-pose"
SegmentT = TypeVar("SegmentT")


class PlanarPlant(Plant[PlanarSample, Array]):
    """The cell as a plant: one physics step per control period."""

    def __init__(self, world: PlanarWorld, keep: bool = False, realtime: bool = False) -> None:
        """With ``keep`` every observation is kept in :attr:`samples` (a trial's recording);
        ``realtime`` paces the steps to the wall clock (a trial shown in the simulator's
        window)."""
        self.world = world
        self._paced_from = time.monotonic() if realtime else None
        self.samples: list[PlanarSample] | None = [] if keep else None
        self.limit_n = FORCE_LIMIT_FACTOR * world.scene.robot.max_force_n
        self._forces = np.zeros(max(1, round(FORCE_FILTER_S / world.sim.dt_s)))
        self._steps = 0
        self.peak_force_n = 0.0
        self.last: PlanarSample | None = None

    def sense(self) -> PlanarSample:
        sample = self.world.sense()
        self._forces[self._steps % len(self._forces)] = max(sample.support_forces_n.values())
        self.peak_force_n = max(self.peak_force_n, float(self._forces.mean()))
        self.last = sample
        if self.samples is not None:
            self.samples.append(sample)
        return sample

    def command(self, command: Array) -> None:
        self.world.command(command)

    def step(self) -> float:
        self._steps += 1
        now = self.world.step()
        if self._paced_from is not None:
            time.sleep(max(0.0, now - (time.monotonic() - self._paced_from)))
        return now

    def fault(self) -> str | None:
        return FORCE_LIMIT if self._forces.mean() > self.limit_n else None


@dataclass(frozen=True)
class Trial:
    """One execution: the cell's seed, the start pose, and what drives it."""

    seed: int
    start_pose: tuple[float, float, float]
    start: StateId
    goal: StateId
    max_time_s: float
    replan: bool
    skip_ahead: bool = True
    noise_seed: int | None = None
    """Its own actuation-noise stream on the cell of ``seed`` (None: the cell's stream)."""
    dec: str = "contact"
    """The DEC: one of :data:`~hds_tasks.planar.decs.DECS`, or a user's class reference
    (:func:`~hds_tasks.planar.decs.dec_choice`)."""
    randomise: bool = True
    """On a randomised cell (the scene's variation), or the nominal one."""
    placement_m: tuple[tuple[str, float, float], ...] | None = None
    """The fixed parts' true placement errors ``(name, dx, dy)`` instead of the randomised ones."""
    calibration_m: tuple[tuple[str, float, float, float], ...] | None = None
    """What the robot believes the placement errors are, ``(name, dx, dy, dθ)``, instead of a
    calibration drawn with the scene's calibration errors."""
    monitor: str | None = None
    """ψ (or ψ and α) of one's own by reference (None: the plugin's;
    :func:`~hds_tasks.planar.monitors.monitor_choice`)."""


@dataclass(frozen=True)
class Skills:
    """What the DECs replay, per demonstration: the paper's entry-relative replay segments (the
    ``replay`` and ``force`` DECs) and the feature-frame segments (the ``feature`` DEC)."""

    replay: Mapping[str, Sequence[ReplaySegment]]
    feature: Mapping[str, Sequence[FeatureSegment]]
    waypoint_starts_s: Mapping[str, Sequence[float]] = field(default_factory=dict)
    """Per waypoint demonstration: when its recording set off towards each waypoint after the
    first (what an explanation of a failure points at)."""

    @classmethod
    def of(cls, spec: TaskSpec, logs: Mapping[str, PlanarLog], automaton: Automaton) -> Skills:
        """Every demonstration log's segments, both kinds: computed once per process and kept
        in the cache by the content of the task and of the logs
        (:func:`hds.segment_cache.prepared`; ``automaton`` is the task's own)."""
        depends_on = [spec.model_dump_json(), *(log_digest(name, logs[name]) for name in logs)]
        return prepared(depends_on, "hds_tasks", lambda: cls._segmented(spec, logs, automaton))

    @classmethod
    def _segmented(
        cls, spec: TaskSpec, logs: Mapping[str, PlanarLog], automaton: Automaton
    ) -> Skills:
        starts = {
            name: [float(v) for v in times]
            for name, log in logs.items()
            if isinstance(times := log.metadata.get("waypoint_starts_s"), list)
        }
        return cls(
            {name: segments_of(log, name, automaton, spec) for name, log in logs.items()},
            {name: feature_segments_of(log, name, automaton, spec) for name, log in logs.items()},
            starts,
        )


def every_and_own(
    by_demonstration: Mapping[str, Sequence[SegmentT]], own: str | None
) -> tuple[list[SegmentT], list[SegmentT]]:
    """Every demonstration's segments, and demonstration ``own``'s in order (none without)."""
    every = [segment for segments in by_demonstration.values() for segment in segments]
    return every, [] if own is None else list(by_demonstration[own])


@dataclass(frozen=True)
class Execution:
    """A finished trial: how it ended, the peak filtered load, the last observation, the cell
    as it truly was, and (when recorded) every control step's observation."""

    result: RunResult
    peak_force_n: float
    last: PlanarSample | None
    offsets_m: Mapping[str, Sequence[float]]
    """The fixed parts' true placement errors ``(dx, dy[, dθ])`` in this trial's cell."""
    friction: float
    samples: tuple[PlanarSample, ...] = ()
    explanation: Explanation | None = None
    """Why it failed and what to change, in words (None on success)."""


def execute(
    trial: Trial,
    spec: TaskSpec,
    automaton: Automaton,
    planner: EventPathPlanner,
    skills: Skills,
    demonstration: str | None = None,
) -> tuple[RunResult, float]:
    """Run one trial on a fresh cell; the result and the peak filtered force (N) (see
    :func:`run_trial`)."""
    done = run_trial(trial, spec, automaton, planner, skills, demonstration)
    return done.result, done.peak_force_n


@dataclass
class TrialCell:
    """One trial's cell, opened: the simulated world and the plant over it, the robot's belief
    of the cell, ψ and α (the process monitor), and what its DEC is built from."""

    trial: Trial
    world: PlanarWorld
    plant: PlanarPlant
    monitor: ProcessMonitor[PlanarSample]
    inputs: DecInputs
    monitor_inputs: MonitorInputs

    @property
    def model(self) -> CellModel:
        """The robot's belief of the cell, the one its DEC and ψ share."""
        return self.inputs.model

    @classmethod
    def open(
        cls,
        trial: Trial,
        spec: TaskSpec,
        automaton: Automaton,
        skills: Skills,
        demonstration: str | None = None,
        *,
        record: bool = False,
        gui: bool = False,
    ) -> TrialCell:
        """A fresh cell for ``trial`` (close it with :meth:`close`). With ``demonstration``
        the DEC copies that demonstration's own segments along its path (until the first
        replanning); ``record`` keeps every observation; ``gui`` shows the cell in PyBullet's
        window (a display is needed)."""
        scene = spec.scene
        if scene is None:
            raise ValueError(f"task {spec.name!r} declares no scene")
        placement = (
            None if trial.placement_m is None else {n: (x, y) for n, x, y in trial.placement_m}
        )
        world = PlanarWorld(
            scene,
            seed=trial.seed,
            randomise=trial.randomise,
            noise_seed=trial.noise_seed,
            offsets_m=placement,
            gui=gui,
        )
        try:
            world.reset(Pose2(*trial.start_pose))
            every = max(1, round(1 / LOG_RATE_HZ / world.sim.dt_s))
            stream = trial.seed if trial.noise_seed is None else trial.noise_seed
            believed = (
                calibrate(
                    scene, world.offsets_m(), np.random.default_rng([stream, CALIBRATION_STREAM])
                )
                if trial.calibration_m is None
                else {name: [x, y, turn] for name, x, y, turn in trial.calibration_m}
            )
            model = CellModel(scene, believed)
            reads = MonitorInputs(spec, automaton, model, task_refiner(spec), every)
            monitor = build_monitor(trial.monitor, reads)
            features, feature_schedule = every_and_own(skills.feature, demonstration)
            replay, replay_schedule = every_and_own(skills.replay, demonstration)
            inputs = DecInputs(
                spec,
                automaton,
                features,
                feature_schedule,
                replay,
                replay_schedule,
                model,
                world.max_velocity,
                world.sim.dt_s,
                FORCE_LIMIT_FACTOR * scene.robot.max_force_n,
            )
        except BaseException:
            world.close()
            raise
        return cls(
            trial,
            world,
            PlanarPlant(world, keep=record, realtime=gui),
            monitor,
            inputs,
            reads,
        )

    def run(
        self,
        planner: EventPathPlanner,
        dec: DiscreteEventController[PlanarSample, Array],
        waypoint_starts_s: Mapping[str, Sequence[float]] | None = None,
    ) -> Execution:
        """The trial's plan executed by ``dec`` through :class:`~hds.runtime.HybridSystem`
        (ψ, α from :attr:`monitor`, ξ ``planner``); a failure explained in words (pointing at
        the waypoints of ``waypoint_starts_s`` where it can)."""
        trial, plant = self.trial, self.plant
        system = HybridSystem(self.inputs.automaton, self.monitor, planner, dec)
        result = system.run(
            plant,
            trial.start,
            trial.goal,
            max_time_s=trial.max_time_s,
            replan=trial.replan,
            skip_ahead=trial.skip_ahead,
        )
        if (
            result.success
            and plant.last is not None
            and not self.world.cell.at_goal_pose(plant.last.pose)
        ):
            result = replace(result, success=False, reason=GOAL_POSE)
        explanation = None
        if not result.success:
            inner = dec.inner if isinstance(dec, ConvertedCommands) else dec
            contact = inner if isinstance(inner, ContactDrivenController) else None
            failure = Failure(
                result,
                plant.last,
                self.model,
                None if contact is None else contact.last,
                None if contact is None else contact.notes,
                plant.peak_force_n,
                plant.limit_n,
                trial.max_time_s,
                self.world.cell.goal_pose(),
            )
            explanation = explain(failure, self.inputs.spec, waypoint_starts_s or {})
        return Execution(
            result,
            plant.peak_force_n,
            plant.last,
            self.world.offsets_m(),
            self.world.friction,
            tuple(plant.samples or ()),
            explanation,
        )

    def close(self) -> None:
        """Disconnect the cell's simulator."""
        self.world.close()


def run_trial(
    trial: Trial,
    spec: TaskSpec,
    automaton: Automaton,
    planner: EventPathPlanner,
    skills: Skills,
    demonstration: str | None = None,
    *,
    record: bool = False,
    gui: bool = False,
) -> Execution:
    """Run one trial on a fresh cell with the DEC ``trial.dec`` (see :meth:`TrialCell.open`)."""
    cell = TrialCell.open(trial, spec, automaton, skills, demonstration, record=record, gui=gui)
    try:
        return cell.run(planner, build_dec(trial.dec, cell.inputs), skills.waypoint_starts_s)
    finally:
        cell.close()

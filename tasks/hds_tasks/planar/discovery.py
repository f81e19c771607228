"""Automaton discovery for a declared planar cell: explore it in simulation and write the
formations it visits, and the transitions between them, into the task file.

Exploration alternates **scripted sweeps** — the task file's waypoint demonstrations with fresh
variation (poses jittered by ``JITTER_M``/``JITTER_RAD``, speed scaled), and for a pose goal a
straight servo towards the goal — with **contact-biased episodes**: from a start pose near the
declared start, a guarded move brings the moving part towards a random point of a random fixed
edge until a force sensor reads a load, then the stage keeps pushing gently into the contact
while sliding and rotating at random, and makes contact again whenever it is lost (unbiased
random motion finds few formations, DESIGN §7). Every formation is read by ψ from the recorded
channels and is confirmed with the debounce of segmentation (``DEBOUNCE_SAMPLES`` samples, a
return to free motion after its dwell), so a demonstration explored here and its recorded log
name the same transitions; every change between two such formations is a transition. A state's
dof is computed from its contacts where it was first seen. The goal state is the goal
formation ψ reports wherever the goal holds (:meth:`PlanarCell.reaches_goal`: every declared
contact held, or in contact within a pose goal's tolerance).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from hds.contacts import ContactFormation
from hds.debounce import Debouncer
from hds.errors import NoPathError
from hds.planar import Pose2
from hds.planning.weights import PAPER_DISPOSITIONS
from hds.refinement import Refiner, state_id
from hds.spec.models import TaskSpec, WaypointSpec
from hds.spec.scene import pose_text
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample
from hds_tasks.planar.logs import LOG_RATE_HZ, PlanarLog
from hds_tasks.planar.segmentation import debounce, passing_dwell
from hds_tasks.planar.spec import PlanarSpec
from hds_tasks.planar.stall import stalled_short
from hds_tasks.planar.waypoints import REACHED_M, Segment, follow, segments
from hds_tasks.planar.world import PlanarWorld, start_poses

SAMPLE_PERIOD_S = 1 / LOG_RATE_HZ
APPROACH_SPEED_M_S = 0.03
PUSH_SPEED_M_S = 0.01
SLIDE_SPEED_M_S = 0.02
SPIN_RAD_S = 0.5
CONTACT_FORCE_N = 0.05
JITTER_M = 0.0007
JITTER_RAD = 0.01
START_SPREAD_M = 0.02
START_SPREAD_RAD = 0.3
PUSH_FORCE_FRACTION = 0.3
"""Contact episodes push with at most this fraction of the stage's force limit."""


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
    closest: tuple[float, Pose2, ContactFormation] | None = None
    """For a pose goal: the in-contact pose that came nearest it (in units of the goal's
    tolerances: the larger of the position and heading errors over their tolerances), with its
    formation."""
    stalls: dict[str, str] = field(default_factory=dict)
    """For each waypoint demonstration that, run as written, stalled short of its last
    waypoint: where and why (:func:`~hds_tasks.planar.stall.stalled_short`)."""

    def note_pose(self, cell: PlanarCell, pose: Pose2, formation: ContactFormation) -> None:
        """Keep ``pose`` if it is the in-contact pose nearest a pose goal so far."""
        goal = cell.scene.goal
        if goal.pose is None or formation.is_free:
            return
        x, y, theta = goal.pose.as_tuple()
        heading = abs(math.degrees(math.remainder(pose.theta_rad - theta, math.tau)))
        off = max(
            math.hypot(pose.x_m - x, pose.y_m - y) / goal.tolerance_m, heading / goal.tolerance_deg
        )
        if self.closest is None or off < self.closest[0]:
            self.closest = (off, pose, formation)

    def coverage(self, at_s: float) -> int:
        """How many formations had been found after ``at_s`` simulated seconds."""
        return sum(1 for t in self.first_seen_s if t <= at_s)

    def coverage_table(self, points: int = 6) -> list[tuple[float, int]]:
        """(simulated seconds, formations found) at evenly spaced times."""
        times = np.linspace(self.simulated_s / points, self.simulated_s, points)
        return [(float(t), self.coverage(float(t))) for t in times]

    def goal(self, cell: PlanarCell) -> ContactFormation | None:
        """The goal state's formation, if exploration reached the goal."""
        wanted = cell.goal_formation()
        return wanted if wanted in self.dof else None

    def report(self) -> str:
        contacts = len({formation.unrefined for formation in self.formations})
        found = (
            f"{len(self.formations)} formations"
            if contacts == len(self.formations)
            else f"{len(self.formations)} refined states of {contacts} formations"
        )
        return "\n".join(
            [
                f"{found}, {len(self.transitions)} transitions in "
                f"{self.simulated_s:.0f} s simulated ({self.wall_s:.1f} s wall), in contact "
                f"{100 * self.in_contact_fraction:.0f} % of the time",
                "coverage (simulated s: formations): "
                + ", ".join(f"{t:.0f}: {n}" for t, n in self.coverage_table()),
            ]
        )


def discovery_refiner(spec: PlanarSpec) -> Refiner:
    """The refiner of exploration: the file's ``refine:`` section, the goal formation
    unsplit."""
    return Refiner(spec.refine, [PlanarCell(spec.scene).goal_formation()])


class _Recorder:
    """Confirms (refined) formations with the debounce rule of segmentation
    (:func:`passing_dwell`), so that a demonstration explored here and its recorded log name the
    same transitions."""

    def __init__(self, world: PlanarWorld, found: Discovery, refiner: Refiner) -> None:
        self.world, self.found, self.refiner = world, found, refiner
        self.debouncer = Debouncer(passing_dwell(world.cell.passing))
        self.samples = 0
        self.in_contact = 0

    def observe(self, sample: PlanarSample) -> None:
        cell = self.world.cell
        formation = cell.formation(sample, self.refiner)
        self.samples += 1
        self.in_contact += not formation.is_free
        self.found.note_pose(cell, sample.pose, formation)
        debouncer = self.debouncer
        previous = debouncer.current
        visit = debouncer.update(formation, sample.time_s, self.samples)
        if visit is None:
            return
        found = self.found
        if formation not in found.dof:
            found.formations.append(formation)
            found.first_seen_s.append(sample.time_s)
            found.dof[formation] = _dof(cell, formation, sample)
        if previous is not None:
            arc = (previous, formation)
            found.transitions[arc] = found.transitions.get(arc, 0) + 1

    def forget(self) -> None:
        """After a teleport: the next formation starts a new chain of transitions."""
        self.debouncer = Debouncer(passing_dwell(self.world.cell.passing))
        self.refiner.reset()


def _run(
    world: PlanarWorld,
    recorder: _Recorder,
    velocity: np.ndarray,
    duration_s: float,
    force_n: float,
    stop_on_contact: bool = False,
) -> bool:
    """Command ``velocity`` for ``duration_s``, sampling; return whether a part got loaded."""
    steps_per_sample = max(1, round(SAMPLE_PERIOD_S / world.sim.dt_s))
    for _ in range(max(1, round(duration_s / SAMPLE_PERIOD_S))):
        world.command(velocity, force_n)
        world.step(steps_per_sample)
        sample = world.sense()
        recorder.observe(sample)
        if stop_on_contact and max(sample.support_forces_n.values()) > CONTACT_FORCE_N:
            return True
    return False


def _free_start(world: PlanarWorld, rng: np.random.Generator, spread: bool) -> Pose2:
    """A start pose near the declared start that overlaps no fixed part."""
    scene = world.scene
    base = start_poses(scene, rng, 1)[0]
    for _ in range(50):
        if not spread:
            return base
        pose = (
            base.x_m + float(rng.uniform(-START_SPREAD_M, START_SPREAD_M)),
            base.y_m + float(rng.uniform(-START_SPREAD_M, START_SPREAD_M)),
            base.theta_rad + float(rng.uniform(-START_SPREAD_RAD, START_SPREAD_RAD)),
        )
        shape = scene.moving_shape(pose)
        if all(shape.intersection(part.shape()).area < 1e-12 for part in scene.fixed):
            return Pose2(*pose)
    return base


def _contact_episode(
    world: PlanarWorld, recorder: _Recorder, rng: np.random.Generator, duration_s: float
) -> float:
    world.reset(_free_start(world, rng, spread=True), 0.0)
    recorder.forget()
    part = world.cell.fixed[int(rng.integers(len(world.cell.fixed)))]
    corners = part.world_vertices()
    edge = int(rng.integers(len(corners)))
    target = corners[edge] + rng.uniform() * (corners[(edge + 1) % len(corners)] - corners[edge])
    force = PUSH_FORCE_FRACTION * world.scene.robot.max_force_n
    elapsed = 0.0
    while elapsed < duration_s:
        sample = world.sense()
        parts = world.cell.moving_parts(sample.pose, sample.compression_m)
        moving = parts[int(rng.integers(len(parts)))].world_vertices()
        vertex = moving[int(rng.integers(len(moving)))]
        direction = target - vertex
        direction /= max(float(np.linalg.norm(direction)), 1e-9)
        approach = np.array([*(direction * APPROACH_SPEED_M_S), rng.normal(0.0, 0.2)])
        touched = _run(world, recorder, approach, 1.5, force, stop_on_contact=True)
        elapsed += 1.5 if not touched else 0.3
        if not touched:
            continue
        for _ in range(int(rng.integers(3, 9))):  # stay in contact: push, slide, rotate
            tangent = np.array([-direction[1], direction[0]]) * rng.uniform(-1, 1)
            push = direction * PUSH_SPEED_M_S * rng.uniform(0.5, 3.0)
            velocity = np.array(
                [*(push + tangent * SLIDE_SPEED_M_S), rng.uniform(-SPIN_RAD_S, SPIN_RAD_S)]
            )
            _run(world, recorder, velocity, 0.25, force)
            elapsed += 0.25
    return elapsed


def _jittered(waypoints: list[WaypointSpec], rng: np.random.Generator) -> list[WaypointSpec]:
    speed = float(rng.uniform(0.8, 1.25))
    varied = []
    for waypoint in waypoints:
        x, y, theta = waypoint.as_tuple()
        dx, dy = rng.normal(0.0, JITTER_M, 2)
        varied.append(
            waypoint.model_copy(
                update={
                    "x_m": x + float(dx),
                    "y_m": y + float(dy),
                    "theta_rad": theta + float(rng.normal(0.0, JITTER_RAD)),
                    "theta_deg": None,
                    "speed_m_s": None if waypoint.speed_m_s is None else waypoint.speed_m_s * speed,
                }
            )
        )
    return varied


def _scripted_sweep(
    world: PlanarWorld,
    recorder: _Recorder,
    rng: np.random.Generator,
    spec: PlanarSpec,
    episode: int,
    sweep: Sweep | None,
) -> None:
    """A waypoint demonstration with fresh variation, or (pose goals) a servo to the goal; or
    the plugin's own ``sweep``."""
    scene = world.scene
    if sweep is not None:
        start, plan = sweep(rng, episode)
        world.reset(start, 0.0)
        recorder.forget()
        _follow_sampled(world, recorder, plan)
        return
    demonstrations = [demo for demo in spec.demonstrations if demo.waypoints]
    programs = [list(demo.waypoints or ()) for demo in demonstrations]
    if scene.goal.pose is not None:
        start = _free_start(world, rng, spread=True)
        goal = scene.goal.pose
        programs.append(
            [
                WaypointSpec(x_m=start.x_m, y_m=start.y_m, theta_rad=start.theta_rad),
                WaypointSpec(x_m=goal.x_m, y_m=goal.y_m, theta_rad=goal.theta, speed_m_s=0.02),
            ]
        )
    program = programs[episode % len(programs)]
    # each demonstration once as written (what hds demonstrate records), then varied
    waypoints = program if episode < len(programs) else _jittered(program, rng)
    world.reset(Pose2(*waypoints[0].as_tuple()), 0.0)
    recorder.forget()
    run = _follow_sampled(world, recorder, segments(scene, waypoints))
    if episode < len(demonstrations):  # as hds demonstrate records it
        times, poses, starts, end = run
        stalled = stalled_short(world.cell, times, poses, starts, end, waypoints, REACHED_M)
        if stalled is not None:
            recorder.found.stalls[demonstrations[episode].name] = stalled


def _follow_sampled(
    world: PlanarWorld, recorder: _Recorder, plan: list[Segment]
) -> tuple[Array, Array, list[float], PlanarSample]:
    """Follow ``plan``, ψ reading every sample at the log rate; the samples' times and poses,
    when each segment set off, and the last sample."""
    every = max(1, round(SAMPLE_PERIOD_S / world.sim.dt_s))
    steps = [0]
    times: list[float] = []
    poses: list[Array] = []

    def sample_now(sample: PlanarSample) -> None:
        steps[0] += 1
        if steps[0] % every == 0:
            recorder.observe(sample)
            times.append(sample.time_s)
            poses.append(sample.pose_vector())

    starts: list[float] = []
    end = follow(world, plan, sample_now, starts)
    return np.array(times), np.array(poses).reshape(-1, 3), starts, end


Sweep = Callable[[np.random.Generator, int], tuple[Pose2, list[Segment]]]
"""A scripted sweep: from the generator and the sweep's number, a start pose and a program."""


def _read_log(world: PlanarWorld, recorder: _Recorder, log: PlanarLog) -> None:
    """Add a log's formations and transitions, debounced exactly as segmentation does, with the
    fixed parts where the recording cell had them."""
    cell = PlanarCell(world.scene, log.offsets_m)
    samples = log.samples()
    recorder.refiner.reset()
    formations = [cell.formation(sample, recorder.refiner) for sample in samples]
    visits = debounce(formations, [s.time_s for s in samples], cell.passing)
    found = recorder.found
    previous = None
    for visit in visits:
        formation = visit.item
        if formation not in found.dof:
            found.formations.append(formation)
            found.first_seen_s.append(0.0)
            found.dof[formation] = _dof(cell, formation, samples[visit.entry_index])
        if previous is not None:
            arc = (previous, formation)
            found.transitions[arc] = found.transitions.get(arc, 0) + 1
        previous = formation


def explore(
    spec: PlanarSpec,
    budget_s: float,
    seed: int = 0,
    *,
    logs: Sequence[PlanarLog] = (),
    sweep: Sweep | None = None,
    progress: Callable[[float], None] | None = None,
) -> Discovery:
    """Explore the scene of ``spec`` for ``budget_s`` simulated seconds (deterministic for a
    seed), after reading the formations and transitions of recorded demonstration ``logs``
    (what a demonstrator did is exploration too). Scripted sweeps are the task file's waypoint
    demonstrations, or ``sweep`` (a plugin's own demonstrator). ``progress`` is told the
    simulated seconds spent after every episode."""
    started = time.perf_counter()
    found = Discovery()
    world = PlanarWorld(spec.scene, seed=seed)
    scripted = (
        sweep is not None
        or bool([d for d in spec.demonstrations if d.waypoints])
        or spec.scene.goal.pose is not None
    )
    try:
        rng = world.sim.rng
        recorder = _Recorder(world, found, discovery_refiner(spec))
        for log in logs:
            _read_log(world, recorder, log)
        episode = 0
        while world.sim.time_s < budget_s:
            if scripted and episode % 3 == 0:
                _scripted_sweep(world, recorder, rng, spec, episode // 3, sweep)
            else:
                _contact_episode(world, recorder, rng, float(rng.uniform(3.0, 8.0)))
            episode += 1
            if progress is not None:
                progress(world.sim.time_s)
        found.simulated_s = world.sim.time_s
        found.in_contact_fraction = recorder.in_contact / max(recorder.samples, 1)
    finally:
        world.close()
    found.wall_s = time.perf_counter() - started
    return found


def discovered_spec(spec: PlanarSpec, found: Discovery, budget_s: float) -> TaskSpec:
    """``spec`` with the discovered automaton (ids in order of discovery), its start (the
    formation at the start pose) and goal; raises :class:`NoPathError` when exploration did not
    reach the goal or found no way to it."""
    cell = PlanarCell(spec.scene)
    goal = found.goal(cell)
    if goal is None:
        stalls = "".join(
            f"; demonstration {name!r}, run as written, {text}"
            for name, text in found.stalls.items()
        )
        raise NoPathError(
            f"exploration did not reach {_goal_text(cell, found)} within {budget_s:g} "
            "simulated seconds; give a larger --budget-s, or a waypoint demonstration that "
            f"reaches the goal{stalls}"
        )
    start_pose = start_poses(spec.scene, np.random.default_rng(0), 1)[0]
    start = _start_formation(cell, start_pose, found, discovery_refiner(spec))
    numbers: dict[ContactFormation, int] = {}
    for formation in found.formations:  # refined formations of the same contacts share one
        numbers.setdefault(formation.unrefined, len(numbers) + 1)
    ids = {f: state_id(numbers[f.unrefined], f) for f in found.formations}
    states = [
        {
            "id": ids[f],
            "contacts": [list(p) for p in f.sorted_pairs()],
            "dof": found.dof[f],
            **({"bands": list(f.bands)} if f.bands else {}),
            **({"label": "·".join(("free", *f.bands))} if f.is_free else {}),
            **({"label": "goal"} if f == goal else {}),
        }
        for f in found.formations
    ]
    data = spec.model_dump(mode="json", exclude_unset=True)
    data.update(
        states=states,
        transitions=[[ids[a], ids[b]] for a, b in found.transitions],
        start=ids[start],
        goal=ids[goal],
        dispositions=data.get("dispositions") or PAPER_DISPOSITIONS,
    )
    try:
        return TaskSpec.model_validate(data)
    except ValueError:
        raise NoPathError(
            f"exploration reached the goal but found no sequence of transitions from the start "
            f"to it within {budget_s:g} simulated seconds; give a larger --budget-s"
        ) from None


def _dof(cell: PlanarCell, formation: ContactFormation, sample: PlanarSample) -> int:
    """A state's dof from its contacts where it was first seen; a pose goal's from its contacts
    at the goal pose (it is entered anywhere within the tolerance)."""
    goal = cell.scene.goal.pose
    if goal is None or formation.unrefined != cell.goal_formation():
        return cell.dof(sample)
    return cell.dof(PlanarSample(0.0, Pose2(*goal.as_tuple()), 0.0), gated=False)


def _goal_text(cell: PlanarCell, found: Discovery) -> str:
    """The goal exploration missed, with the reached formations that came closest to a goal
    given as contacts (those holding the most of its contacts)."""
    goal = cell.scene.goal
    if goal.pose is not None:
        if found.closest is None:
            return "the goal pose (no contact was made)"
        _, pose, formation = found.closest
        x, y, theta = goal.pose.as_tuple()
        heading = abs(math.degrees(math.remainder(pose.theta_rad - theta, math.tau)))
        return (
            f"the goal pose (tolerance {goal.tolerance_m * 1e3:g} mm, {goal.tolerance_deg:g}°; "
            f"closest reached in contact: {math.hypot(pose.x_m - x, pose.y_m - y) * 1e3:.1f} mm "
            f"and {heading:.1f}° from it, at {pose_text((pose.x_m, pose.y_m, pose.theta_rad))}, "
            f"formation {formation})"
        )
    wanted = cell.goal_formation()
    held = {f.unrefined: len(f.pairs & wanted.pairs) for f in found.formations}
    most = max(held.values(), default=0)
    if not most:
        return f"the goal formation {wanted}"
    closest = ", ".join(str(f) for f, n in held.items() if n == most)
    return (
        f"the goal formation {wanted} (closest reached, holding {most} of its "
        f"{len(wanted.pairs)} contacts: {closest})"
    )


def _start_formation(
    cell: PlanarCell, pose: Pose2, found: Discovery, refiner: Refiner
) -> ContactFormation:
    """The formation at the start pose (geometry, ungated): free unless it starts in contact."""
    formation = cell.formation(PlanarSample(0.0, pose, 0.0), refiner, gated=False)
    if formation not in found.dof:
        found.formations.append(formation)
        found.first_seen_s.append(0.0)
        found.dof[formation] = cell.dof(PlanarSample(0.0, pose, 0.0), gated=False)
    return formation

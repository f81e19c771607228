"""What a planar trial leaves behind: its outcome as JSON data (with where a failure happened)
and, on request, its recording (the HDS trace and the sensor channels, one ``.npz`` + ``.json``
pair read back by :func:`read_trial`)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hds.automaton import StateId
from hds.experiments import TrialRecording, read_recording
from hds.experiments.recording import RecordingError
from hds.planar import Pose2
from hds_tasks.planar.cell import Array, PlanarSample
from hds_tasks.planar.execution import Execution

SENSOR_CHANNELS = ("time_s", "pose", "compression_m", "forces_n")
TRACE_CHANNELS = ("trace_time_s", "trace_state", "trace_event", "trace_desired", "trace_command")


def _transition(transition: tuple[StateId, StateId] | None) -> str | None:
    return None if transition is None else f"{transition[0]}->{transition[1]}"


def failure_location(done: Execution) -> dict[str, Any] | None:
    """Where a failed trial was when it failed: the state, the desired transition, the
    simulated time, the pose (x m, y m, θ deg) and the formation met (None on success)."""
    result = done.result
    if result.success:
        return None
    context = result.context
    pose = None if done.last is None else done.last.pose
    return {
        "reason": result.reason,
        "state": context.state,
        "desired": _transition(context.desired_event),
        "time_s": round(result.time_s, 3),
        "pose": None
        if pose is None
        else [round(pose.x_m, 5), round(pose.y_m, 5), round(math.degrees(pose.theta_rad), 3)],
        "formation": str(context.formation),
        **({} if done.explanation is None else {"explanation": done.explanation.as_dict()}),
    }


def outcome(done: Execution) -> dict[str, Any]:
    """A trial's JSON result: success, reason, time, the states visited, replans, peak load and
    (when it failed) where."""
    result = done.result
    return {
        "success": result.success,
        "reason": result.reason,
        "time_s": result.time_s,
        "visited": list(result.path),
        "replans": result.context.replans,
        "peak_force_n": done.peak_force_n,
        "failure": failure_location(done),
    }


def recording_of(done: Execution, name: str, metadata: Mapping[str, Any]) -> TrialRecording:
    """The trial's recording: every control step of the trace (time, state, the event seen,
    the desired event, the stage command) and every observation (pose, plunger compression,
    the load on each fixed part's sensor); ``metadata`` (seed, settings, the ``planned`` state
    path) joined by the cell as it truly was and the outcome."""
    samples = done.samples
    parts = sorted(samples[0].forces_n) if samples else []
    trace = done.result.context.trace
    commands = [
        np.zeros(3) if record.command is None else np.asarray(record.command, dtype=float)
        for record in trace
    ]
    arrays: dict[str, Array | np.ndarray[Any, Any]] = {
        "time_s": np.array([s.time_s for s in samples]),
        "pose": np.array([s.pose_vector() for s in samples]).reshape(-1, 3),
        "compression_m": np.array([s.compression_m for s in samples]),
        "forces_n": np.array([[s.forces_n[p] for p in parts] for s in samples]).reshape(
            len(samples), len(parts), 2
        ),
        "trace_time_s": np.array([record.time_s for record in trace]),
        "trace_state": np.array([str(record.state) for record in trace]),
        "trace_event": np.array(
            ["" if record.event is None else str(record.event.formation) for record in trace]
        ),
        "trace_desired": np.array([_transition(record.desired) or "" for record in trace]),
        "trace_command": np.array(commands).reshape(-1, 3),
    }
    return TrialRecording(
        name,
        arrays,
        {
            **metadata,
            "parts": parts,
            "placement_m": {part: list(offset) for part, offset in done.offsets_m.items()},
            "friction": done.friction,
            "outcome": outcome(done),
            "channels": {
                "time_s": "observation time (s)",
                "pose": "stage pose x m, y m, θ rad",
                "compression_m": "plunger compression (m)",
                "forces_n": "horizontal load (fx, fy) N on each fixed part's sensor, columns "
                "in the order of 'parts'",
                "trace_time_s": "control step time (s)",
                "trace_state": "the discrete state γ(k)",
                "trace_event": "the formation of the event ψ reported at the step ('' none)",
                "trace_desired": "the desired event τ_d(k+1) 'i->j' ('' none)",
                "trace_command": "the stage velocity commanded (vx m/s, vy m/s, ω rad/s)",
            },
        },
    )


@dataclass(frozen=True)
class PlanarTrace:
    """A recorded planar trial read back: samples and the state / desired event at each."""

    samples: tuple[PlanarSample, ...]
    states: tuple[str, ...]
    desired: tuple[str, ...]
    formations: tuple[str, ...]
    """The formation of the last event ψ reported ('' before the first)."""
    metadata: Mapping[str, Any]


def read_trial(path: Path) -> PlanarTrace:
    """A recording written by :func:`recording_of`; the trace's state and desired event at each
    observation (the step at or before it)."""
    recording = read_recording(
        path,
        (*SENSOR_CHANNELS, *TRACE_CHANNELS),
        text=("trace_state", "trace_event", "trace_desired"),
    )
    arrays, metadata = recording.arrays, recording.metadata
    parts = metadata.get("parts")
    count, steps_count = len(arrays["time_s"]), len(arrays["trace_time_s"])
    if not isinstance(parts, list):
        raise RecordingError(f"{path}: its metadata names no 'parts' for forces_n")
    shapes = {
        "pose": (count, 3),
        "compression_m": (count,),
        "forces_n": (count, len(parts), 2),
        "trace_state": (steps_count,),
        "trace_event": (steps_count,),
        "trace_desired": (steps_count,),
    }
    for key, shape in shapes.items():
        if arrays[key].shape != shape:
            raise RecordingError(f"{path}: {key} is {arrays[key].shape}, expected {shape}")
    if count == 0 or steps_count == 0:
        raise RecordingError(f"{path}: the recording holds no control step")
    samples = tuple(
        PlanarSample(
            float(t),
            _pose(p),
            float(c),
            {name: (float(f[k][0]), float(f[k][1])) for k, name in enumerate(parts)},
        )
        for t, p, c, f in zip(
            arrays["time_s"],
            arrays["pose"],
            arrays["compression_m"],
            arrays["forces_n"],
            strict=True,
        )
    )
    steps = np.searchsorted(arrays["trace_time_s"], arrays["time_s"], side="right") - 1
    steps = np.clip(steps, 0, len(arrays["trace_time_s"]) - 1)
    latest, formations = "", []
    for event in arrays["trace_event"]:
        latest = str(event) or latest
        formations.append(latest)
    return PlanarTrace(
        samples,
        tuple(str(arrays["trace_state"][i]) for i in steps),
        tuple(str(arrays["trace_desired"][i]) for i in steps),
        tuple(formations[i] for i in steps),
        metadata,
    )


def _pose(values: Array) -> Pose2:
    x, y, theta = (float(v) for v in values)
    return Pose2(x, y, theta)

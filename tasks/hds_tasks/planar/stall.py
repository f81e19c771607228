"""Why a demonstration's motion stalled against a contact, and what to change in the task file.

A waypoint segment ends once its motion stalls against a contact. Whether more ``force_n``
can move it on depends on the contacts the part rests in and the direction the stage pushes
(from the part towards the waypoint it was heading for): each vertex–edge contact resists
pushes within its friction cone (the edge's normal widened by ``atan μ`` on either side, μ the
fixed part's friction coefficient), and the contacts together resist every push in the cone
their cones span. A push inside one contact's cone jams however hard it is (a waypoint held
d beyond a face is followed along it only to within μ × d: put it farther along); one inside
the span of several cones is wedged between them (lead the line round them); one outside every
cone is held back by too little force (a Coulomb test on the part's translation, its turn left
out).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.optimize import nnls

from hds.spec.models import WaypointSpec
from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample
from hds_tasks.planar.waypoints import STALL_SPEED_M_S


def friction_of(cell: PlanarCell, pair: frozenset[str]) -> float:
    """The friction coefficient of the fixed part whose feature ``pair`` names (its own, or the
    scene's)."""
    scene = cell.scene
    part = next((part for part in scene.fixed if pair & scene.features_of(part.name)), None)
    return part.friction if part is not None and part.friction is not None else scene.friction


def _rotated(direction: Array, angle_rad: float) -> Array:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])


def _in_cone(push: Array, edges: list[Array]) -> bool:
    """Whether ``push`` is a non-negative combination of the cone ``edges``."""
    weights, residual = nnls(np.column_stack(edges), push)
    return bool(residual <= 1e-9 * max(1.0, float(np.linalg.norm(push))) and weights.any())


def stall_cause(cell: PlanarCell, sample: PlanarSample, push: Array) -> str:
    """In words, why the part in ``sample`` cannot move along ``push`` (from the part to the
    waypoint the stage drives it towards, m) and what would move it on; empty when it rests in
    no contact."""
    toward, push = push, push / np.linalg.norm(push)
    pairs = sorted(cell.contact_formation(sample).pairs, key=sorted)
    if not pairs:
        return ""
    cones = []
    for pair in pairs:
        for normal in cell.press_directions(sample, [pair]):  # none for a corner on a corner
            angle = math.atan(friction_of(cell, pair))
            edges = [_rotated(normal, angle), _rotated(normal, -angle)]
            cones.append((pair, normal, angle, edges))
    for pair, normal, angle, edges in cones:
        if _in_cone(push, edges):
            off = math.degrees(math.acos(float(np.clip(push @ normal, -1.0, 1.0))))
            friction = math.tan(angle)
            beyond = float(toward @ normal)  # how deep beyond the face the stage aims
            return (
                f"the stage pushed into the contact {'-'.join(sorted(pair))} {off:.0f}° off "
                f"its normal, inside its friction angle ({math.degrees(angle):.0f}°, "
                f"μ = {friction:.2g}), where no force slides the part along the face: the "
                f"waypoint it was heading for lies {1000 * beyond:.1f} mm beyond the face, and "
                "a waypoint held d beyond a face is followed along it only to within μ × d "
                f"({1000 * friction * beyond:.1f} mm here); put it at least that much farther "
                "along the face than where the part should stop, or nearer the face"
            )
    if len(cones) > 1 and _in_cone(push, [edge for *_, edges in cones for edge in edges]):
        held = ", ".join("-".join(sorted(pair)) for pair, *_ in cones)
        return (
            f"the part is wedged: the stage pushed between the contacts {held}, which hold it "
            "together however hard it pushes; lead the line round them (a waypoint before "
            "them, clear of one of them)"
        )
    return (
        "the push was too weak to slide the part on: give the waypoint it was heading for "
        "more force_n, or put the last one past the goal along the slide"
    )


def stop_of(time_s: Array, pose: Array, starts_s: Sequence[float]) -> tuple[int, int]:
    """Where a run of waypoint segments stopped moving for good: the sample (of ``time_s``,
    ``pose``) of the last moment the part moved faster than a stall (``STALL_SPEED_M_S``), and
    the index of the waypoint it was heading for then (``starts_s``: when the stage set off
    towards each waypoint after the first; 1: the second)."""
    speeds = np.linalg.norm(np.diff(pose[:, :2], axis=0), axis=1) / np.diff(time_s)
    moving = np.nonzero(speeds >= STALL_SPEED_M_S)[0]
    index = int(moving[-1]) + 1 if len(moving) else 0
    return index, sum(1 for start in starts_s if start <= float(time_s[index]) + 1e-9)


def stalled_short(
    cell: PlanarCell,
    time_s: Array,
    pose: Array,
    starts_s: Sequence[float] | None,
    end: PlanarSample,
    waypoints: Sequence[WaypointSpec],
    reached_m: float,
) -> str | None:
    """In words, how far short of its last waypoint a run of ``waypoints`` ended (at ``end``,
    the samples ``time_s``, ``pose`` before it), where it stopped for good and why
    (:func:`stall_cause`); None when it ended within ``reached_m`` of its last waypoint.
    Without ``starts_s`` (a recording made before they were kept) it says how far only."""
    last = waypoints[-1]
    gap = math.hypot(end.pose.x_m - last.x_m, end.pose.y_m - last.y_m)
    if gap <= reached_m:
        return None
    where, heading = "", last
    if starts_s is not None and len(time_s) > 1:
        index, towards = stop_of(time_s, pose, starts_s)
        heading = waypoints[towards]
        x, y = pose[index, :2]
        where = (
            f"; the motion stopped for good at t = {float(time_s[index]):.2f} s, at "
            f"({x:.4g}, {y:.4g}) m, on its way to waypoint {towards + 1} of {len(waypoints)}"
        )
    push = np.array([heading.x_m - end.pose.x_m, heading.y_m - end.pose.y_m])
    cause = stall_cause(cell, end, push) if np.linalg.norm(push) > 0 else ""
    return (
        f"it stalled {1000 * gap:.1f} mm short of its last waypoint{where} (a segment ends "
        "once the motion stalls against a contact)" + (f": {cause}" if cause else "")
    )

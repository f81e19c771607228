"""Why a demonstration's motion stalled against a contact, and what to change in the task file.

A waypoint segment ends once its motion stalls against a contact. Whether more ``force_n``
can move it on depends on the contacts the part rests in and the direction the stage pushes
(from the part towards the waypoint it was heading for): each vertex–edge contact resists
pushes within its friction cone (the edge's normal widened by ``atan μ`` on either side, μ the
fixed part's friction coefficient), and the contacts together resist every push in the cone
their cones span. A push inside one contact's cone jams however hard it is (steer the line
along the face); one inside the span of several cones is wedged between them (lead the line
round them); one outside every cone is held back by too little force (a Coulomb test on the
part's translation, its turn left out).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import nnls

from hds_tasks.planar.cell import Array, PlanarCell, PlanarSample


def friction_of(cell: PlanarCell, pair: frozenset[str]) -> float:
    """The friction coefficient of the fixed part whose feature ``pair`` names (its own, or the
    scene's)."""
    scene = cell.scene
    labels = scene.part_labels()
    for part in scene.fixed:
        own = {label for group in labels[part.name] for label in group}
        if pair & own:
            return part.friction if part.friction is not None else scene.friction
    return scene.friction


def _rotated(direction: Array, angle_rad: float) -> Array:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])


def _in_cone(push: Array, edges: list[Array]) -> bool:
    """Whether ``push`` is a non-negative combination of the cone ``edges``."""
    weights, residual = nnls(np.column_stack(edges), push)
    return bool(residual <= 1e-9 * max(1.0, float(np.linalg.norm(push))) and weights.any())


def stall_cause(cell: PlanarCell, sample: PlanarSample, push: Array) -> str:
    """In words, why the part in ``sample`` cannot move along ``push`` (a direction in the
    plane, where the stage drives it) and what would move it on; empty when it rests in no
    contact."""
    push = push / np.linalg.norm(push)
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
            return (
                f"the stage pushed into the contact {'-'.join(sorted(pair))} {off:.0f}° off "
                f"its normal, inside its friction angle ({math.degrees(angle):.0f}°, "
                f"μ = {math.tan(angle):.2g}), where no force slides the part along it: steer "
                f"the line more along that face (more than {math.degrees(angle):.0f}° off "
                "its normal), or end the demonstration where it stopped"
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

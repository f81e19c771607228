"""The spindle cell of paper 1 as declared in ``spindle.yaml``'s ``scene:`` section: two
supports facing each other across a gap, each with a recess in its inner face, and the spindle
with its spring-loaded plunger on a planar stage (DESIGN §6). Everything geometric is read from
the task file; this module names the few landmarks the scripted demonstrator aims at.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hds.contacts import ContactFormation
from hds.spec.loader import read_task
from hds.spec.scene import SceneSpec
from hds_tasks.planar.spec import planar_spec
from hds_tasks.planar.world import PlanarWorld

TASK_FILE = Path(__file__).with_name("spindle.yaml")


@functools.cache
def scene() -> SceneSpec:
    """The cell declared in the shipped task file."""
    return planar_spec(read_task(TASK_FILE, without_automaton=True), TASK_FILE).scene


def world(seed: int = 0, *, randomise: bool = False, noise_seed: int | None = None) -> PlanarWorld:
    """A simulated spindle cell (randomised within the scene's variation when asked)."""
    return PlanarWorld(scene(), seed=seed, randomise=randomise, noise_seed=noise_seed)


def seated() -> ContactFormation:
    """The goal: both ends seated (the scene's goal formation)."""
    return ContactFormation.of(scene().goal.pairs())


@dataclass(frozen=True)
class Landmarks:
    """Where the demonstrator aims, from the declared geometry (metres): the left support's
    inner face and its recess bottom, and the plunger tip's distance from the spindle centre
    when extended."""

    face_x_m: float
    recess_bottom_x_m: float
    tip_offset_m: float

    @classmethod
    def of(cls, cell: SceneSpec) -> Landmarks:
        left = np.asarray(cell.fixed[0].vertices)
        face, bottom = sorted(set(left[:, 0]))[-1], sorted(set(left[:, 0]))[-2]
        plunger = cell.moving.compliant
        outline = np.asarray(plunger.vertices if plunger is not None else cell.moving.vertices)
        return cls(float(face), float(bottom), float(-outline[:, 0].min()))


def landmarks() -> Landmarks:
    return Landmarks.of(scene())

"""Fixtures for the peg-in-hole plugin tests: one scene and one recorded demonstration."""

from __future__ import annotations

import pytest
from hds_tasks.peg_in_hole.recording import JointStateLog
from hds_tasks.peg_in_hole.scene import PegScene
from hds_tasks.peg_in_hole.teacher import teach


@pytest.fixture(scope="module")
def scene():
    cell = PegScene()
    yield cell
    cell.close()


@pytest.fixture(scope="module")
def demo(scene: PegScene) -> JointStateLog:
    return teach(scene, "overshoot", seed=0)

"""Registers the Gymnasium environments of the first-party tasks (on import; Gymnasium 1.x
finds no third-party environments by itself): ``hds/Planar-v0``, a declared planar cell
(:class:`hds_tasks.planar.gym_env.PlanarEnv`; ``task=`` a planar task file, or ``"spindle"``).

>>> import gymnasium, hds_tasks.gym  # doctest: +SKIP
>>> env = gymnasium.make("hds/Planar-v0", task="spindle")  # doctest: +SKIP
"""

from __future__ import annotations

import gymnasium

PLANAR_ID = "hds/Planar-v0"


def register() -> None:
    """Register the environments (again on a second call: Gymnasium keeps the newest)."""
    if PLANAR_ID not in gymnasium.registry:
        gymnasium.register(PLANAR_ID, entry_point="hds_tasks.planar.gym_env:PlanarEnv")


register()

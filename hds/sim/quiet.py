"""Importing PyBullet without its banner: the module prints its build time on the process's
stderr (from C, so Python's ``sys.stderr`` cannot catch it) when first imported, on every
command and in every worker process; hds keeps stderr for messages and progress."""

from __future__ import annotations

import os
import sys


def import_pybullet_quietly() -> None:
    """Import :mod:`pybullet` once with file descriptor 2 pointed at the null device."""
    if "pybullet" in sys.modules:
        return
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            import pybullet  # noqa: F401  (the import is the point)
    finally:
        os.dup2(saved, 2)
        os.close(saved)

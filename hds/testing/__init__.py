"""Helpers for testing: the conformance checker for task plugins, and a toy plant for testing
mappings and the runtime without a simulator."""

from hds.testing.conformance import ConformanceError, ConformanceReport, check_task
from hds.testing.point_plant import (
    ConstantVelocity,
    PointAmongWalls,
    PointObservation,
    WallContactDetector,
)

__all__ = [
    "ConformanceError",
    "ConformanceReport",
    "ConstantVelocity",
    "PointAmongWalls",
    "PointObservation",
    "WallContactDetector",
    "check_task",
]

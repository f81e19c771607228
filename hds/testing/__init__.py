"""Helpers for testing mappings and the runtime without a simulator."""

from hds.testing.point_plant import (
    ConstantVelocity,
    PointAmongWalls,
    PointObservation,
    WallContactDetector,
)

__all__ = ["ConstantVelocity", "PointAmongWalls", "PointObservation", "WallContactDetector"]

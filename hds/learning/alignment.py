"""Time alignment of several demonstrations before their forcing terms are averaged.

Two methods (paper 2, section II.B.1): uniform stretching, which resamples every demonstration to
the same number of samples over its own duration, and dynamic time warping (DTW), which aligns each
demonstration to a reference by the least-cost monotone matching of their samples.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


def stretch(values: Array, samples: int, time_s: Array | None = None) -> Array:
    """Resample ``values`` (T × D) linearly to ``samples`` rows evenly spaced in normalised
    time: the samples' own times ``time_s`` when given (an unevenly sampled log), else evenly
    spaced samples."""
    values = np.asarray(values, dtype=np.float64)
    if time_s is None:
        if len(values) == samples:
            return values
        source = np.linspace(0.0, 1.0, len(values))
    else:
        times = np.asarray(time_s, dtype=np.float64)
        source = (times - times[0]) / (times[-1] - times[0])
    target = np.linspace(0.0, 1.0, samples)
    return np.stack([np.interp(target, source, column) for column in values.T], axis=1)


def dtw_path(reference: Array, other: Array) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The DTW warping path between two trajectories (rows are samples), as index arrays.

    Euclidean sample distance, steps (1, 0), (0, 1), (1, 1); O(T·U) time and memory, with the
    inner recursion vectorised along anti-diagonals.
    """
    a = np.asarray(reference, dtype=np.float64)
    b = np.asarray(other, dtype=np.float64)
    n, m = len(a), len(b)
    cost = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2))
    total = np.full((n + 1, m + 1), np.inf)
    total[0, 0] = 0.0
    for diagonal in range(2, n + m + 1):
        rows = np.arange(max(1, diagonal - m), min(n, diagonal - 1) + 1)
        columns = diagonal - rows
        best = np.minimum(
            np.minimum(total[rows - 1, columns], total[rows, columns - 1]),
            total[rows - 1, columns - 1],
        )
        total[rows, columns] = cost[rows - 1, columns - 1] + best
    path_i, path_j = [n - 1], [m - 1]
    i, j = n, m
    while (i, j) != (1, 1):
        moves = (
            (total[i - 1, j - 1], i - 1, j - 1),
            (total[i - 1, j], i - 1, j),
            (total[i, j - 1], i, j - 1),
        )
        _, i, j = min(moves, key=lambda move: move[0])
        path_i.append(i - 1)
        path_j.append(j - 1)
    return np.array(path_i[::-1]), np.array(path_j[::-1])


def dtw_align(reference: Array, other: Array, values: Array | None = None) -> Array:
    """``values`` (default ``other``) warped onto the reference's time base (len(reference) rows).

    Where DTW maps several samples of ``other`` to one reference sample, they are averaged.
    """
    path_ref, path_other = dtw_path(reference, other)
    source = np.asarray(other if values is None else values, dtype=np.float64)
    sums = np.zeros((len(reference), source.shape[1]))
    counts = np.zeros(len(reference))
    np.add.at(sums, path_ref, source[path_other])
    np.add.at(counts, path_ref, 1.0)
    return sums / counts[:, None]

"""The locally weighted DMP library (Ude et al. 2010): one query, paper 2's average; a
demonstrated query, its demonstration; between, a blend."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hds.learning.dmp import Demonstration, DmpFitError, fit
from hds.learning.dmp_library import DmpLibrary


def _reach(goal: float, bump: float, samples: int = 400) -> Demonstration:
    """A 2-DoF reach from 0 to ``goal`` whose second DoF bulges by ``bump`` on the way."""
    t = np.linspace(0.0, 1.0, samples)
    s = 10 * t**3 - 15 * t**4 + 6 * t**5
    return Demonstration(t, np.stack([goal * s, goal * s + bump * np.sin(np.pi * t)], axis=1))


def test_demonstrations_sharing_one_query_give_the_plain_fit_everywhere() -> None:
    demos = [_reach(1.0, 0.1), _reach(1.1, 0.3), _reach(0.9, 0.2)]
    library = DmpLibrary(demos, np.zeros((3, 1)), bandwidth=0.1)
    plain = fit(demos)
    for query in ([0.0], [5.0], [-40.0]):
        assert np.allclose(library.model(query).weights, plain.weights)
    assert library.model([0.0]) is library.model([7.0])  # one weight vector, one fit


def test_a_demonstrated_query_gets_its_demonstration_and_between_a_blend() -> None:
    near, far = _reach(1.0, 0.0), _reach(2.0, 0.5)
    library = DmpLibrary([near, far], np.array([[0.0], [1.0]]), bandwidth=0.1)
    assert library.weights([1.0])[1] > 1 - 1e-12
    assert np.allclose(library.model([1.0]).weights, fit([far]).weights)
    rollout = library.model([1.0]).rollout(np.zeros(2), np.array([2.0, 2.0]))
    assert np.max(np.abs(rollout.position - far.values)) < 0.03 * 2.0
    middle = library.weights([0.5])
    assert np.allclose(middle, [0.5, 0.5])
    bulge = library.model([0.5]).rollout(np.zeros(2), np.array([1.5, 1.5])).position
    assert 0.05 < np.max(bulge[:, 1] - bulge[:, 0]) < 0.5  # some of the far one's bulge


def test_far_from_every_demonstration_the_nearest_holds_the_weight() -> None:
    library = DmpLibrary([_reach(1, 0), _reach(2, 0)], np.array([[0.0], [1.0]]), bandwidth=1e-3)
    assert np.allclose(library.weights([1e4]), [0.0, 1.0])


@pytest.mark.parametrize(
    ("queries", "bandwidth", "message"),
    [
        (np.zeros((1, 1)), 0.1, "1 queries for 2 demonstrations"),
        (np.array([[0.0], [math.nan]]), 0.1, "NaN or infinite"),
        (np.zeros((2, 1)), 0.0, "bandwidth must be positive"),
    ],
)
def test_a_library_that_cannot_be_learned_says_why(
    queries: np.ndarray, bandwidth: float, message: str
) -> None:
    with pytest.raises(DmpFitError, match=message):
        DmpLibrary([_reach(1, 0), _reach(2, 0)], queries, bandwidth)


def test_a_query_of_the_wrong_size_is_refused() -> None:
    library = DmpLibrary([_reach(1, 0)], np.zeros((1, 2)), bandwidth=0.1)
    with pytest.raises(DmpFitError, match="a query has 2 values, not 3"):
        library.weights([0.0, 0.0, 0.0])

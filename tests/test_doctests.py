"""Every docstring example in the hds package runs."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import hds

MODULES = sorted(
    info.name
    for info in pkgutil.walk_packages(hds.__path__, prefix="hds.")
    if info.name != "hds.__main__"
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0


def test_the_cost_term_example_is_collected() -> None:
    finder = doctest.DocTestFinder()
    tests = finder.find(importlib.import_module("hds.planning.costs"))
    assert sum(len(test.examples) for test in tests) >= 4

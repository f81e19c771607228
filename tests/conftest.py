"""Shared fixtures: paths to the bundled examples and test data, and a CLI runner."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
DATA = Path(__file__).resolve().parent / "data"

os.environ.setdefault("HDS_CACHE_DIR", tempfile.mkdtemp(prefix="hds-test-cache-"))
"""The suite's segmentation cache (:mod:`hds.segment_cache`): its own, not the user's; the
processes the tests start inherit it."""


@pytest.fixture
def spindle_file() -> Path:
    return EXAMPLES / "spindle_like.yaml"


@pytest.fixture
def toy_file() -> Path:
    return DATA / "valid" / "toy.yaml"


@pytest.fixture
def runner() -> CliRunner:
    return CliRunner()

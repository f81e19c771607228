"""Task plugins through the hds.tasks entry-point group, loaded lazily."""

from __future__ import annotations

import subprocess
import sys
from importlib.metadata import EntryPoint

import pytest
from typer.testing import CliRunner

import hds.plugins as plugins
from hds.cli import app
from hds.errors import PluginError, UnknownNameError


@pytest.fixture
def fake_plugins(monkeypatch: pytest.MonkeyPatch) -> None:
    points = [
        EntryPoint("spindle", "hds_tasks.peg_in_hole:plugin", plugins.GROUP),
        EntryPoint("broken", "hds_no_such_module:plugin", plugins.GROUP),
        EntryPoint("wrong", "json:dumps", plugins.GROUP),
    ]
    monkeypatch.setattr(plugins, "entry_points", lambda group: points)


def test_load_and_list(fake_plugins: None) -> None:
    from hds_tasks.peg_in_hole import plugin

    assert plugins.load_task("spindle") is plugin
    assert [entry.name for entry in plugins.installed_tasks()] == ["broken", "spindle", "wrong"]


def test_a_plugin_must_be_a_task_plugin(fake_plugins: None) -> None:
    with pytest.raises(
        PluginError, match=r"'wrong' .*is a function, not an hds.plugins.TaskPlugin"
    ):
        plugins.load_task("wrong")


def test_unknown_task_gets_a_suggestion(fake_plugins: None) -> None:
    with pytest.raises(UnknownNameError, match=r"unknown task 'spindel'.*did you mean 'spindle'"):
        plugins.load_task("spindel")


def test_broken_plugin_fails_loudly(fake_plugins: None) -> None:
    with pytest.raises(PluginError, match=r"'broken' .*failed to load: ModuleNotFoundError"):
        plugins.load_task("broken")


def test_cli_lists_fake_plugins(fake_plugins: None) -> None:
    result = CliRunner().invoke(app, ["tasks"])
    assert result.exit_code == 0
    assert "spindle" in result.output and "json:dumps" in result.output


def test_import_hds_loads_no_plugin_and_no_cli() -> None:
    code = (
        "import sys, hds; bad = [m for m in sys.modules if m.startswith(('hds_tasks', "
        "'hds.cli', 'typer', 'matplotlib'))]; print(bad)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "[]"


def test_comma_separated_settings_keep_spaces_inside_a_value() -> None:
    from typing import Annotated

    from pydantic import BaseModel

    from hds.plugins import CommaSeparated

    class Settings(BaseModel):
        folders: Annotated[tuple[str, ...], CommaSeparated] = ()
        radii: Annotated[tuple[float, ...], CommaSeparated] = ()

    parsed = Settings.model_validate({"folders": "my runs/round-1, b,", "radii": " 30, 60 "})
    assert parsed.folders == ("my runs/round-1", "b") and parsed.radii == (30.0, 60.0)

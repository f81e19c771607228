"""A user's own mapping named as ``module:Class`` or ``path/to/file.py:Class``: loaded once per
process (picklable by reference), checked against the mapping's base class, constructed from
the plugin's inputs; every mistake a usage error naming the reference, the file and line."""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import pytest

from hds import DiscreteEventController, RunContext
from hds.control import ConvertedCommands, PolicyTable
from hds.errors import MappingContractError, UsageError
from hds.user_mappings import (
    absolute_reference,
    construct,
    display_name,
    file_label,
    is_reference,
    load_class,
)

USER_DECS = Path(__file__).parent / "data" / "user_decs" / "planar_decs.py"


def test_a_module_and_a_file_reference_load_their_classes(monkeypatch: pytest.MonkeyPatch) -> None:
    assert load_class("hds.control:PolicyTable", DiscreteEventController) is PolicyTable
    monkeypatch.chdir(USER_DECS.parent)
    loaded = load_class("planar_decs.py:TypedReplay", DiscreteEventController)
    assert loaded.__name__ == "TypedReplay" and issubclass(loaded, DiscreteEventController)
    again = load_class(f"{USER_DECS}:TypedReplay", DiscreteEventController)
    assert again is loaded  # one module per file and process
    assert pickle.loads(pickle.dumps(loaded)) is loaded  # by reference, as workers get it
    assert absolute_reference("planar_decs.py:TypedReplay") == f"{USER_DECS}:TypedReplay"
    assert absolute_reference("hds.control:PolicyTable") == "hds.control:PolicyTable"


def test_names_for_tables_and_files() -> None:
    assert not is_reference("contact") and is_reference("mine.py:Mine")
    assert display_name("contact") == "contact"
    assert display_name("/home/me/work/mine.py:Mine") == "mine.py:Mine"
    assert display_name("my_package.decs:Mine") == "my_package.decs:Mine"
    assert file_label("/home/me/work/mine.py:Mine") == "mine.py-Mine"


def test_every_mistake_names_the_reference_and_the_fix(tmp_path: Path) -> None:
    broken = tmp_path / "broken.py"
    broken.write_text('"""Does not parse."""\n\nclass Broken(:\n    pass\n')
    failing = tmp_path / "failing.py"
    failing.write_text('"""Fails as it is imported."""\nx = 1\nraise RuntimeError("no robot")\n')
    cases = [
        ("mine", "name a class as module:Class or path/to/file.py:Class"),
        ("mine.py:", "name a class as"),
        ("mine.py:3x", "name a class as"),
        (f"{tmp_path}/absent.py:Mine", "absent.py: no such file"),
        (f"{broken}:Broken", f"{broken}:3: importing it failed: SyntaxError"),
        (f"{failing}:Mine", f"{failing}:3: importing it failed: RuntimeError: no robot"),
        ("no_such_package_here:Mine", "no module named 'no_such_package_here'"),
        (f"{USER_DECS}:Absent", "planar_decs.py has no class 'Absent'"),
        (f"{USER_DECS}:NotADec", "NotADec is not a subclass of hds.control.policies."),
        (f"{USER_DECS}:NoCommand", "NoCommand does not implement command"),
    ]
    for reference, message in cases:
        with pytest.raises(UsageError) as raised:
            load_class(reference, DiscreteEventController)
        assert message in str(raised.value), (reference, str(raised.value))
        assert str(raised.value).startswith(f"--dec {reference!r}") or "importing it" in str(
            raised.value
        )
    with pytest.raises(UsageError, match="it defines TwoArguments, TypedReplay, Wordy"):
        load_class(f"{USER_DECS}:Absent", DiscreteEventController)


def test_construction_from_the_plugins_inputs_names_the_signature() -> None:
    two = load_class(f"{USER_DECS}:TwoArguments", DiscreteEventController)
    with pytest.raises(UsageError, match=r"TwoArguments\(inputs: 'DecInputs', gain: 'float'\)"):
        construct(two, object())

    class Plain:
        def __init__(self, inputs: object) -> None:
            self.inputs = inputs

    token = object()
    assert construct(Plain, token).inputs is token


class _Inner(DiscreteEventController[int, Any]):
    def command(self, context: RunContext, observation: int) -> Any:
        return observation * 2

    def failure(self, context: RunContext) -> str | None:
        return "gave-up"

    def admits(self, state: object, observation: int, context: RunContext) -> bool:
        return observation > 0

    def on_the_way(self, state: object, observation: int, context: RunContext) -> bool:
        return True


def test_converted_commands_convert_and_keep_every_other_hook() -> None:
    def convert(command: object) -> str:
        if not isinstance(command, int):
            raise MappingContractError("an int, please")
        return f"u={command}"

    converted = ConvertedCommands(_Inner(), convert)
    context: Any = None
    assert converted(context, 21) == "u=42"
    assert converted.failure(context) == "gave-up"
    assert converted.admits("s", 1, context) and not converted.admits("s", -1, context)
    assert converted.on_the_way("s", 0, context)

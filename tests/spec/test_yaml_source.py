"""Safe YAML reading with locations."""

from __future__ import annotations

import pytest
import yaml

from hds.errors import TaskSpecError
from hds.spec import yaml_source
from hds.spec.yaml_source import Mark, format_loc, read_yaml


def test_marks_point_at_values_and_keys() -> None:
    document = read_yaml("a: 1\nb:\n  - x\n  - {c: 2}\n", "f.yaml")
    assert document.data == {"a": 1, "b": ["x", {"c": 2}]}
    assert document.mark_for(("a",)) == Mark(1, 4)
    assert document.mark_for(("b", 1, "c")) == Mark(4, 9)
    assert document.mark_for(("b", 1, "c"), key=True) == Mark(4, 6)
    assert document.mark_for(("b", 1, "missing")) == Mark(4, 5)


def test_yaml11_booleans_are_remembered_but_quoted_words_are_text() -> None:
    document = read_yaml("a: on\nb: 'no'\nc: true\n", "f.yaml")
    assert document.data == {"a": True, "b": "no", "c": True}
    assert document.yaml11_booleans == {("a",): "on"}


def test_timestamps_stay_text() -> None:
    assert read_yaml("name: 2026-12-14\n", "f.yaml").data == {"name": "2026-12-14"}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a: !!python/name:os.system x\n", "YAML tag '!!python/name:os.system' is not allowed"),
        ("a: !custom 1\n", "YAML tag '!custom' is not allowed"),
        ("a: &x [1, *x]\n", "recursive YAML alias"),
        ("a: 1\na: 2\n", "duplicate key 'a' (first at line 1)"),
        ("base: &b {x: 1}\nother:\n  <<: *b\n", "merge keys (<<) are not supported"),
        ("? [a, b]\n: 1\n", "complex keys are not supported"),
        ("a: [1, 2\n", "YAML syntax error"),
        ("a: 1\n---\nb: 2\n", "YAML syntax error"),
    ],
)
def test_unsafe_or_ambiguous_yaml_is_rejected(text: str, message: str) -> None:
    with pytest.raises(TaskSpecError) as caught:
        read_yaml(text, "f.yaml")
    assert message in str(caught.value)
    assert str(caught.value).startswith("f.yaml:")


def test_format_loc() -> None:
    assert format_loc(("transitions", 2, 1)) == "transitions[2][1]"
    assert format_loc(("states", 3, "contacts", 0)) == "states[3].contacts[0]"
    assert format_loc(()) == ""


@pytest.mark.parametrize("depth", [150, 50_000])
def test_absurd_nesting_is_an_error_not_a_crash(depth: int) -> None:
    with pytest.raises(TaskSpecError, match=r"f\.yaml:1:[0-9]+: .*nest"):
        read_yaml("a: " + "[" * depth + "]" * depth + "\n", "f.yaml")


_SAMPLE = (
    "hds: 1\nname: 'x'\nstates:\n  - {id: 1, contacts: [[a, 7]], dof: 3, label: on}\n"
    "  - id: -2\n    dof: 0.5\n    contacts: []\ntransitions: [[1, -2], [-2, 1]]\n"
    "goal: &g 017\nstart: *g\nnull: ~\nwhen: 2026-12-14\n"
)


@pytest.mark.parametrize("loader", ["C", "pure Python"])
def test_libyaml_and_the_pure_python_parser_read_the_same(
    loader: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    if loader == "pure Python":
        monkeypatch.setattr(yaml_source, "_LOADER", yaml.SafeLoader)
    elif not yaml.__with_libyaml__:
        pytest.skip("PyYAML built without libyaml")
    document = read_yaml(_SAMPLE, "f.yaml")
    assert document.data == yaml.safe_load(_SAMPLE.replace("2026-12-14", "'2026-12-14'"))
    assert document.mark_for(("states", 0, "label")) == Mark(4, 48)
    assert document.mark_for(("states", 1, "dof"), key=True) == Mark(6, 5)
    assert document.mark_for(("transitions", 1, 0)) == Mark(8, 25)
    assert document.mark_for(("start",)) == Mark(10, 8)  # an alias: where it is used
    assert document.yaml11_booleans == {("states", 0, "label"): "on"}


def test_every_limit_is_named_where_it_is_reached(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(yaml_source, "MAX_VALUES", 10)
    with pytest.raises(TaskSpecError, match=r"f\.yaml:1:\d+: the document holds more than 10 "):
        read_yaml("a: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n", "f.yaml")
    monkeypatch.setattr(yaml_source, "MAX_VALUES", 10**6)
    monkeypatch.setattr(yaml_source, "MAX_ALIAS_VALUES", 100)
    bomb = (
        "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        "c: [*b, *b]\n"
    )
    with pytest.raises(TaskSpecError, match=r"f\.yaml:3:\d+: expanding the aliases adds more"):
        read_yaml(bomb, "f.yaml")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a: *nowhere\n", "f.yaml:1:4: a: alias *nowhere names no anchor defined before it"),
        ("a: !!int abc\n", "f.yaml:1:4: a: 'abc' is not a !!int value"),
        ("a: !!float [1]\n", "f.yaml:1:4: a: YAML tag '!!float' is not allowed"),
        ("a: 1\nb: \x07\n", "f.yaml:2:4: character #x0007 is not allowed in YAML"),
        ("", "f.yaml:1:1: the file is empty"),
    ],
)
def test_reader_problems_are_located(text: str, message: str) -> None:
    with pytest.raises(TaskSpecError) as caught:
        read_yaml(text, "f.yaml")
    assert str(caught.value).startswith(message)
    assert "position" not in str(caught.value) and "<unicode string>" not in str(caught.value)


def _pairs_file(count: int, indent: str = "  ") -> str:
    pairs = "".join(f"{indent}- [{i}, {(7 * i) % 1001}]\n" for i in range(count))
    return f"hds: 1\nname: runs\ntransitions:\n{pairs}start: 0  # after the run\nfoo: [1, 2]\n"


def _same_reading(text: str) -> None:
    fast, slow = read_yaml(text, "f.yaml"), yaml_source._read(text, "f.yaml", {})
    assert fast.data == slow.data == yaml.safe_load(text)
    for name in ("lines", "columns", "sizes", "keys"):
        assert getattr(fast.positions, name) == getattr(slow.positions, name), name


def test_a_long_run_of_pairs_is_read_from_the_text_exactly_as_the_parser_reads_it() -> None:
    text = _pairs_file(yaml_source.PAIR_RUN_LINES + 5)
    shortened, runs = yaml_source._pair_runs(text)
    assert list(runs) == [3] and shortened.count("\n") == text.count("\n")
    assert len(shortened) < len(text) / 10
    _same_reading(text)
    document = read_yaml(text, "f.yaml")
    assert document.mark_for(("transitions", 1000, 1)) == Mark(1004, 12)
    assert document.mark_for(("start",)) == Mark(1009, 8)


@pytest.mark.parametrize(
    ("text", "runs"),
    [
        # the same lines in a block string: text, never pairs (read again without the runs)
        ("a: |\n" + "".join(f"  - [{i}, 2]\n" for i in range(1200)) + "b: 1\n", 1),
        # at the top level of the document, and two runs at two indentations
        (_pairs_file(1100, indent="")[27:], 1),
        (_pairs_file(1100) + "c:\n" + "".join(f"    - [{i}, 3]\n" for i in range(1100)), 2),
        # a run broken by a comment, a leading zero and a number too long for a run
        (
            _pairs_file(3500)
            .replace("- [1100, ", "# x\n  - [1100, ")
            .replace("[2300, ", "[02300, ")
            .replace("[2350, ", "[1234567890123456789012, "),
            3,
        ),
    ],
    ids=["block string", "top level", "two runs", "broken runs"],
)
def test_text_that_only_looks_like_a_run_reads_as_the_parser_reads_it(text: str, runs: int) -> None:
    assert len(yaml_source._pair_runs(text)[1]) == runs
    _same_reading(text)


def test_the_value_limit_inside_a_run_names_the_pair_where_it_is_reached(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(yaml_source, "MAX_VALUES", 1500)
    with pytest.raises(TaskSpecError, match=r"f\.yaml:501:11: the document holds more than 1,500"):
        read_yaml(_pairs_file(2000), "f.yaml")

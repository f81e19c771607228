"""Safe YAML reading with locations."""

from __future__ import annotations

import pytest

from hds.errors import TaskSpecError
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


def test_absurd_nesting_is_an_error_not_a_crash() -> None:
    with pytest.raises(TaskSpecError, match="nested too deeply"):
        read_yaml("a: " + "[" * 50_000 + "]" * 50_000 + "\n", "f.yaml")

"""Turning pydantic validation errors into located, actionable diagnostics.

Each diagnostic reads ``FILE:LINE:COL: field.path: message``; the message names the offending
value, the valid options and a did-you-mean suggestion where there is one.
"""

from __future__ import annotations

import difflib
import types
import typing
from collections.abc import Callable

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from hds.errors import Diagnostic
from hds.spec.controllers import STRATEGY_MODELS
from hds.spec.yaml_source import Loc, YamlDocument, format_loc

_EXAMPLES = {
    "hds": "hds: 1",
    "name": "name: my-task",
    "states": "states: [{id: 1, contacts: [], dof: 3}]",
    "start": "start: 1",
    "goal": "goal: 2",
    "id": "id: 5",
    "dof": "dof: 2",
    "path": "path: [2, 5, 1]",
    "durations": "durations: [0.8, 1.1]",
}
_EXAMPLES_AT: dict[Loc, str] = {
    ("scene", "start"): "start: {pose: {x_m: 0.0, y_m: 0.05}}",
    ("scene", "goal"): "goal: {pose: {x_m: 0.0, y_m: 0.0}}",
    ("scene", "fixed"): "fixed: [{vertices: [[-0.1, -0.01], [0.1, -0.01], [0.1, 0], [-0.1, 0]]}]",
    ("scene", "moving"): "moving: {vertices: [[-0.01, 0], [0.01, 0], [0.01, 0.02], [-0.01, 0.02]]}",
    ("scene", "fixed", "name"): "name: left-support",
    ("demonstrations", "name"): "name: first-try",
}
"""Examples of a missing field where its name alone would suggest the wrong one (by location,
list indices left out)."""


def _unwrap(annotation: object) -> list[object]:
    """The types an annotation may hold (through Annotated, unions, lists, tuples and dicts)."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _unwrap(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType, list, tuple, dict):
        args = typing.get_args(annotation)
        if origin is dict:
            args = args[1:]
        return [inner for arg in args for inner in _unwrap(arg)]
    return [annotation]


def _model_at(root: type[BaseModel], loc: Loc) -> type[BaseModel] | None:
    """The model class that owns the mapping at ``loc`` (None where the data is not a model)."""
    current: type[BaseModel] | None = root
    for part in loc:
        if current is None:
            return None
        if isinstance(part, int):
            continue
        field = current.model_fields.get(part)
        if field is None:
            return None
        models = [t for t in _unwrap(field.annotation) if isinstance(t, type)]
        current = next((t for t in models if issubclass(t, BaseModel)), None)
        if current is None and typing.get_origin(field.annotation) is dict:
            return None
    return current


def _suggest(word: str, options: list[str]) -> str:
    close = difflib.get_close_matches(word, options, n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


def _yaml11_hint(loc: Loc, document: YamlDocument) -> str:
    word = document.yaml11_booleans.get(loc)
    if word is None:
        return ""
    return (
        f" (YAML 1.1 reads the bare word {word} as a boolean; quote it as '{word}' "
        "to mean the text)"
    )


def _got(error: ErrorDetails) -> str:
    value = error.get("input")
    if isinstance(value, bool):
        return f"got {str(value).lower()}"
    if isinstance(value, dict | list) and len(repr(value)) > 60:
        return f"got a {type(value).__name__}"
    text = repr(value)
    return f"got {text[:77]}…" if len(text) > 80 else f"got {text}"


def _message(root: type[BaseModel], error: ErrorDetails, loc: Loc, document: YamlDocument) -> str:
    kind = error["type"]
    if kind == "union_tag_invalid":
        tag = str(error.get("input", {}).get("strategy"))
        known = list(STRATEGY_MODELS)
        return f"unknown strategy {tag!r} (known: {', '.join(known)}){_suggest(tag, known)}"
    if kind == "union_tag_not_found":
        return f"required field 'strategy' is missing; add one of {', '.join(STRATEGY_MODELS)}"
    if kind == "extra_forbidden":
        model = _tagged_model(error["loc"]) or _model_at(root, loc[:-1])
        valid = list(model.model_fields) if model else []
        key = str(loc[-1])
        return f"unknown field {key!r} (valid fields: {', '.join(valid)}){_suggest(key, valid)}"
    if kind == "missing":
        field = str(loc[-1])
        where = tuple(part for part in loc if not isinstance(part, int))
        sample = _EXAMPLES_AT.get(where) or _EXAMPLES.get(field)
        example = f" (for example '{sample}')" if sample else ""
        return f"required field {field!r} is missing; add it{example}"
    if kind == "literal_error" and loc == ("hds",):
        return (
            f"unsupported language version {error.get('input')!r}; this hds reads "
            "version 1 (write 'hds: 1')"
        )
    pair_error = kind in ("too_long", "too_short", "tuple_type")
    if pair_error and len(loc) == 4 and loc[2] == "contacts":
        return f"a contact pair names exactly two features, like [a, 7]; {_got(error)}"
    if pair_error and len(loc) == 2 and loc[0] == "transitions":
        return f"a transition is a pair [from, to], like [2, 5]; {_got(error)}"
    if kind == "too_short" and loc[-1] == "path":
        return f"a demonstrated path needs at least two states; {_got(error)}"
    if kind in ("tuple_type", "list_type", "dict_type", "model_type"):
        wanted = {
            "tuple_type": "a list",
            "list_type": "a list",
            "dict_type": "a mapping",
            "model_type": "a mapping of fields",
        }[kind]
        return f"expected {wanted}, {_got(error)}{_yaml11_hint(loc, document)}"
    if kind in ("task_spec", "state_id", "feature"):
        return error["msg"] + _yaml11_hint(loc, document)
    message = error["msg"].replace("Input should be", "must be", 1).replace(" after validation", "")
    message = message[0].lower() + message[1:]
    return f"{message}, {_got(error)}{_yaml11_hint(loc, document)}"


def _data_loc(loc: tuple[str | int, ...]) -> tuple[Loc, bool]:
    """Drop pydantic's ``[key]`` marker and the tags of tagged unions (``controllers[2]``, not
    ``controllers[2].spiral-search``); the flag says the error is about a mapping key."""
    loc = tuple(part for part in loc if part not in STRATEGY_MODELS)
    if loc and loc[-1] == "[key]":
        return tuple(loc[:-1]), True
    return tuple(loc), False


def _tagged_model(loc: tuple[str | int, ...]) -> type[BaseModel] | None:
    """The member of a tagged union an error is about, from the tag in its raw location."""
    return next((STRATEGY_MODELS[p] for p in loc if p in STRATEGY_MODELS), None)


def diagnostics_from(
    error: ValidationError,
    document: YamlDocument,
    root: type[BaseModel],
    *,
    keep: Callable[[ErrorDetails], bool] = lambda _: True,
) -> list[Diagnostic]:
    """One located diagnostic per pydantic error, in file order."""
    found: list[Diagnostic] = []
    for item in error.errors():
        if not keep(item):
            continue
        loc, about_key = _data_loc(item["loc"])
        about_key = about_key or item["type"] == "extra_forbidden"
        if item["type"] == "missing":
            mark = document.mark_for(loc[:-1])
        else:
            mark = document.mark_for(loc, key=about_key)
        message = _message(root, item, loc, document)
        found.append(Diagnostic(document.file, mark.line, mark.column, format_loc(loc), message))
    return sorted(found, key=lambda d: (d.line, d.column))

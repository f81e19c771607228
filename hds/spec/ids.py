"""State ids of the task language: integers or non-empty strings, never booleans or null."""

from __future__ import annotations

import itertools
from typing import Annotated

from pydantic import PlainValidator, ValidatorFunctionWrapHandler, WithJsonSchema, WrapValidator
from pydantic_core import PydanticCustomError


def describe(value: object) -> str:
    """How a value reads in an error message (``the boolean true``, ``null``, ``str 'x'``)."""
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if value is None:
        return "null"
    return f"{type(value).__name__} {value!r}"


def check_state_id(value: object) -> int | str:
    """A state id is an integer or a non-empty string, never a boolean or null."""
    if isinstance(value, int) and not isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip():
        return value
    raise PydanticCustomError(
        "state_id",
        "expected a state id (an integer or a non-empty string), not {what}",
        {"what": describe(value)},
    )


_ID_SCHEMA = {"anyOf": [{"type": "integer"}, {"type": "string", "minLength": 1}]}
StateId = Annotated[int | str, PlainValidator(check_state_id), WithJsonSchema(_ID_SCHEMA)]


def _pairs_in_bulk(value: object, handler: ValidatorFunctionWrapHandler) -> object:
    """Pairs of state ids as YAML gives them (lists of two valid ids) checked in one pass, a
    million in a fraction of a second; anything else is validated pair by pair, each problem
    located."""
    if type(value) is list and all(type(pair) is list and len(pair) == 2 for pair in value):
        ends = list(itertools.chain.from_iterable(value))
        kinds = set(map(type, ends))
        if kinds <= {int, str} and all(end.strip() for end in ends if type(end) is str):
            return [(source, target) for source, target in value]
    return handler(value)


StateIdPairs = Annotated[list[tuple[StateId, StateId]], WrapValidator(_pairs_in_bulk)]
"""A list of ``[from, to]`` state-id pairs (transitions)."""

"""State ids of the task language: integers or non-empty strings, never booleans or null."""

from __future__ import annotations

from typing import Annotated

from pydantic import PlainValidator, WithJsonSchema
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

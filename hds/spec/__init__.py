"""The task language: models, safe YAML reading with locations, and the JSON Schema."""

from hds.spec.loader import TaskDocument, parse_task, read_task, read_task_document
from hds.spec.models import DemonstrationSpec, StateSpec, TaskSpec

__all__ = [
    "DemonstrationSpec",
    "StateSpec",
    "TaskDocument",
    "TaskSpec",
    "json_schema",
    "parse_task",
    "read_task",
    "read_task_document",
]


def json_schema() -> dict[str, object]:
    """The JSON Schema (draft 2020-12) of the task language, for editors and other tools."""
    schema = TaskSpec.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "hds task file (language version 1)"
    return schema

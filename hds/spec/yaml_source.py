"""Safe YAML reading that remembers where every value stands in the file.

Only plain data is read: mappings, sequences, strings, numbers, booleans and null. A YAML tag such
as ``!!python/object`` is reported, never constructed. Aliases are expanded against a budget of
:data:`MAX_VALUES` values, so an alias bomb ("billion laughs") fails in milliseconds instead of
exhausting memory, and a recursive alias is reported. Duplicate mapping keys, which PyYAML would
silently resolve to the last one, are errors.

Locations are tuples of mapping keys and sequence indices (the shape of pydantic's ``loc``); lines
and columns are 1-based.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import yaml
from yaml.constructor import SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from hds.errors import Diagnostic, TaskSpecError

Loc = tuple[str | int, ...]

MAX_VALUES = 200_000
"""Most values a task file may expand to (a 10^4-state automaton needs about 10^5)."""

_YAML = "tag:yaml.org,2002:"
_PLAIN_TAGS = {f"{_YAML}{name}" for name in ("str", "int", "float", "bool", "null", "seq", "map")}
_TIMESTAMP = f"{_YAML}timestamp"
_YAML11_ONLY_BOOLEANS = {"yes", "no", "on", "off", "y", "n"}


@dataclass(frozen=True)
class Mark:
    """A 1-based position in the source text."""

    line: int
    column: int


@dataclass
class YamlDocument:
    """Plain data read from YAML, with the position of every value and mapping key."""

    data: object
    file: str
    value_marks: dict[Loc, Mark] = field(default_factory=dict)
    key_marks: dict[Loc, Mark] = field(default_factory=dict)
    yaml11_booleans: dict[Loc, str] = field(default_factory=dict)
    """Locations where a plain word such as ``on`` or ``no`` was read as a boolean (YAML 1.1)."""

    def mark_for(self, loc: Loc, *, key: bool = False) -> Mark:
        """The position of ``loc``, or of its nearest enclosing value that has one."""
        if key and loc in self.key_marks:
            return self.key_marks[loc]
        for end in range(len(loc), -1, -1):
            prefix = loc[:end]
            if prefix in self.value_marks:
                return self.value_marks[prefix]
        return Mark(1, 1)


def _mark(node: Node) -> Mark:
    return Mark(node.start_mark.line + 1, node.start_mark.column + 1)


def _display_tag(tag: str) -> str:
    return "!!" + tag[len(_YAML) :] if tag.startswith(_YAML) else tag


class _Converter:
    """Turns a composed node graph into plain Python data, recording marks as it goes."""

    def __init__(self, document: YamlDocument) -> None:
        self.document = document
        self.problems: list[Diagnostic] = []
        self.values = 0
        self.constructor = SafeConstructor()

    def problem(self, node: Node, loc: Loc, message: str) -> None:
        mark = _mark(node)
        self.problems.append(
            Diagnostic(self.document.file, mark.line, mark.column, format_loc(loc), message)
        )

    def convert(self, node: Node, loc: Loc, active: frozenset[int]) -> object:
        self.values += 1
        if self.values > MAX_VALUES:
            raise _BudgetExceeded(node)
        self.document.value_marks.setdefault(loc, _mark(node))
        if id(node) in active:
            self.problem(node, loc, "recursive YAML alias: a value cannot contain itself")
            return None
        if node.tag not in _PLAIN_TAGS and node.tag != _TIMESTAMP:
            self.problem(
                node,
                loc,
                f"YAML tag {_display_tag(node.tag)!r} is not allowed; task files hold plain data "
                "(remove the tag)",
            )
            return None
        if isinstance(node, ScalarNode):
            return self.scalar(node, loc)
        active = active | {id(node)}
        if isinstance(node, SequenceNode):
            return [self.convert(item, (*loc, i), active) for i, item in enumerate(node.value)]
        if isinstance(node, MappingNode):
            return self.mapping(node, loc, active)
        self.problem(node, loc, f"unsupported YAML node {type(node).__name__}")
        return None

    def scalar(self, node: ScalarNode, loc: Loc) -> object:
        if node.tag == _TIMESTAMP:  # YAML 1.2 has no timestamps: keep the text as written
            return node.value
        value = self.constructor.construct_object(node, deep=True)
        plain = isinstance(value, bool) and node.style is None
        if plain and node.value.lower() in _YAML11_ONLY_BOOLEANS:
            self.document.yaml11_booleans[loc] = node.value
        return value

    def mapping(self, node: MappingNode, loc: Loc, active: frozenset[int]) -> dict[object, object]:
        result: dict[object, object] = {}
        first_seen: dict[object, Mark] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode) or key_node.tag == f"{_YAML}merge":
                what = "merge keys (<<)" if key_node.tag == f"{_YAML}merge" else "complex keys"
                self.problem(key_node, loc, f"{what} are not supported; write the keys out")
                continue
            key = self.scalar(key_node, loc)
            if key in first_seen:
                seen = first_seen[key]
                self.problem(
                    key_node,
                    (*loc, str(key)),
                    f"duplicate key {key!r} (first at line {seen.line}); keep one of them",
                )
                continue
            first_seen[key] = _mark(key_node)
            child_loc = (*loc, key if isinstance(key, str | int) else str(key))
            self.document.key_marks[child_loc] = _mark(key_node)
            result[key] = self.convert(value_node, child_loc, active)
        return result


class _BudgetExceeded(Exception):
    def __init__(self, node: Node) -> None:
        self.node = node


def _too_deep(file: str) -> Diagnostic:
    return Diagnostic(file, 1, 1, "", "the document is nested too deeply to be a task file")


def format_loc(loc: Loc) -> str:
    """``('states', 3, 'contacts', 0)`` → ``states[3].contacts[0]``."""
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def _code(character: int | str) -> int:
    """A character's code point (PyYAML's reader gives an int or a one-character str)."""
    return character if isinstance(character, int) else ord(character)


def read_yaml(text: str, file: str) -> YamlDocument:
    """Read one YAML document safely; raise :class:`TaskSpecError` for anything but plain data."""
    document = YamlDocument(data=None, file=file)
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as error:
        problem = error.problem_mark or error.context_mark
        line, column = (problem.line + 1, problem.column + 1) if problem else (1, 1)
        message = " ".join(str(part) for part in (error.context, error.problem) if part)
        raise TaskSpecError(
            [Diagnostic(file, line, column, "", f"YAML syntax error: {message}")]
        ) from None
    except yaml.reader.ReaderError as error:  # a character YAML does not allow: locate it
        line = text.count("\n", 0, error.position) + 1
        column = error.position - (text.rfind("\n", 0, error.position) + 1) + 1
        raise TaskSpecError(
            [
                Diagnostic(
                    file,
                    line,
                    column,
                    "",
                    f"character #x{_code(error.character):04x} is not allowed in YAML (a "
                    "control character); remove it",
                )
            ]
        ) from None
    except yaml.YAMLError as error:
        raise TaskSpecError([Diagnostic(file, 1, 1, "", f"YAML error: {error}")]) from None
    except RecursionError:
        raise TaskSpecError([_too_deep(file)]) from None
    if root is None:
        raise TaskSpecError(
            [Diagnostic(file, 1, 1, "", "the file is empty; a task file starts with 'hds: 1'")]
        )
    converter = _Converter(document)
    try:
        document.data = converter.convert(root, (), frozenset())
    except RecursionError:
        raise TaskSpecError([_too_deep(file)]) from None
    except _BudgetExceeded as exceeded:
        mark = _mark(exceeded.node)
        raise TaskSpecError(
            [
                Diagnostic(
                    file,
                    mark.line,
                    mark.column,
                    "",
                    f"the document expands to more than {MAX_VALUES} values (an alias bomb?); "
                    "write the data out without nested aliases",
                )
            ]
        ) from None
    if converter.problems:
        raise TaskSpecError(converter.problems)
    return document

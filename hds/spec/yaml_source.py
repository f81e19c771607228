"""Safe YAML reading that remembers where every value stands in the file.

Only plain data is read: mappings, sequences, strings, numbers, booleans and null. A YAML tag such
as ``!!python/object`` is reported, never constructed. Duplicate mapping keys, which PyYAML would
silently resolve to the last one, are errors.

The file is read once, as a stream of parser events (libyaml's C parser where PyYAML was built
with it, the pure-Python one otherwise), and the data is built while reading, so the limits apply
as the file is read, never after the whole of it is in memory:

- :data:`MAX_VALUES` values (scalars, sequences, mappings and keys) in the document;
- :data:`MAX_ALIAS_VALUES` values added by expanding aliases (an alias bomb, "billion laughs",
  fails in milliseconds), and an alias inside the value it names is reported;
- :data:`MAX_DEPTH` levels of nesting.

A long run of block-sequence items that are flow pairs of plain integers, one a line (the
``transitions:`` of a big automaton, ``- [3, 7]``), is read directly from the text instead
(:func:`_pair_runs`): the parser sees one placeholder item for the run, the same lines and columns
everywhere else, and the pairs and their positions are spliced in where the placeholder stands,
the limits applied as for any value. Should a placeholder not arrive as such an item (the run was
inside a quoted or block string), the text is read again without it.

Positions are kept compactly: one line, column and subtree size per value in document order
(12 bytes a value), from which :meth:`YamlDocument.mark_for` finds a location when a message
needs it. Locations are tuples of mapping keys and sequence indices (the shape of pydantic's
``loc``); lines and columns are 1-based.
"""

from __future__ import annotations

import copy
import re
from array import array
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import yaml
from yaml.constructor import SafeConstructor
from yaml.error import Mark as YamlMark
from yaml.events import (
    AliasEvent,
    DocumentStartEvent,
    MappingEndEvent,
    MappingStartEvent,
    ScalarEvent,
    SequenceEndEvent,
    SequenceStartEvent,
    StreamEndEvent,
)
from yaml.nodes import ScalarNode

from hds.bulk import paused_collection
from hds.errors import Diagnostic, TaskSpecError

Loc = tuple[str | int, ...]

MAX_VALUES = 20_000_000
"""Most values a task file may hold (a 10^5-state, 10^6-transition file holds about 4.2·10^6)."""

MAX_ALIAS_VALUES = 1_000_000
"""Most values that expanding the file's aliases may add."""

MAX_DEPTH = 100
"""Deepest nesting of sequences and mappings (a task file needs about six levels)."""

_YAML = "tag:yaml.org,2002:"
_SCALAR_TAGS = frozenset(f"{_YAML}{name}" for name in ("str", "int", "float", "bool", "null"))
_SEQUENCE_TAGS = frozenset({f"{_YAML}seq"})
_MAPPING_TAGS = frozenset({f"{_YAML}map"})
_TIMESTAMP = f"{_YAML}timestamp"
_MERGE = f"{_YAML}merge"
_YAML11_ONLY_BOOLEANS = {"yes", "no", "on", "off", "y", "n"}
_NOT_PRINTABLE = re.compile(
    "[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]"
)
"""What YAML does not allow in a stream (PyYAML's reader's set)."""
_STR, _INT, _FLOAT = f"{_YAML}str", f"{_YAML}int", f"{_YAML}float"
_DECIMAL = re.compile(r"-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?")
"""Numbers read the same by YAML 1.1 and 1.2 and by ``int``/``float``."""
_INTEGER = rb"(?:0|[1-9][0-9]{0,17})"
_PAIR_RUN = re.compile(
    rb"^( *)- \["
    + _INTEGER
    + rb", "
    + _INTEGER
    + rb"\]\n(?:\1- \["
    + _INTEGER
    + rb", "
    + _INTEGER
    + rb"\]\n)+",
    re.MULTILINE,
)
"""Consecutive block-sequence items at one indentation, each a flow pair of plain decimal
integers written as hds writes them (``- [3, 7]``), alone on its line."""
_NOT_DIGIT = bytes(b if 48 <= b <= 57 else 32 for b in range(256))
PAIR_RUN_LINES = 1_000
"""Runs of at least this many such lines are read directly from the text (smaller files are
read by the parser alone)."""
_PLACEHOLDER = "\ue000hds-pairs-"
"""Starts the plain scalar that stands for a run of pairs (a private-use character: no task file
means it, and the run's line tells a placeholder from such text)."""
_LOADER: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_CONSTRUCTOR = SafeConstructor()
_RESOLVED_FIRST = frozenset(key for key in _LOADER.yaml_implicit_resolvers if key is not None)
"""First characters of the plain scalars the resolver may read as something other than text."""


@dataclass(frozen=True)
class _PairRun:
    """Pairs read from consecutive lines of the text, with the position and subtree size of
    every value they make, in document order (each pair's sequence, then its two integers)."""

    placeholder: str
    values: list[list[int]]
    lines: array[int]
    columns: array[int]
    sizes: array[int]


def _uints(values: np.ndarray) -> array[int]:
    found = array("I")
    found.frombytes(np.ascontiguousarray(values, dtype=np.uintc).tobytes())
    return found


def _pair_runs(text: str) -> tuple[str, dict[int, _PairRun]]:
    """The text with every run of at least :data:`PAIR_RUN_LINES` integer pairs (see
    :data:`_PAIR_RUN`) replaced by one placeholder item and as many empty lines, and each run by
    the (0-based) line of its placeholder."""
    if len(text) < 8 * PAIR_RUN_LINES or not text.isascii():
        return text, {}
    data = text.encode("ascii")
    pieces: list[str] = []
    runs: dict[int, _PairRun] = {}
    done = line = 0
    for found in _PAIR_RUN.finditer(data):
        chunk = found.group()
        count = chunk.count(b"\n")
        if count < PAIR_RUN_LINES:
            continue
        line += data.count(b"\n", done, found.start())
        tokens = np.array(chunk.translate(_NOT_DIGIT).split())
        pairs = tokens.astype(np.int64).reshape(-1, 2)
        indent = len(found.group(1))
        first = np.char.str_len(tokens[0::2])
        columns = np.stack(
            [np.full(count, indent + 2), np.full(count, indent + 3), indent + 5 + first], axis=1
        )
        placeholder = f"{_PLACEHOLDER}{len(runs)}"
        runs[line] = _PairRun(
            placeholder,
            pairs.tolist(),
            _uints(np.repeat(np.arange(line, line + count), 3)),
            _uints(columns.ravel()),
            _uints(np.tile([3, 1, 1], count)),
        )
        pieces += [text[done : found.start()], " " * indent, "- ", placeholder, "\n" * count]
        done = found.end()
        line += count
    if not runs:
        return text, {}
    pieces.append(text[done:])
    return "".join(pieces), runs


class _Reread(Exception):
    """The text must be read again without its runs of pairs (a placeholder did not arrive as a
    sequence item, or the parser stopped at an error the original text may tell otherwise)."""


@dataclass(frozen=True)
class Mark:
    """A 1-based position in the source text."""

    line: int
    column: int


@dataclass
class _Positions:
    """Where each value stands, in document order, with the size of the subtree it starts."""

    lines: array[int] = field(default_factory=lambda: array("I"))
    columns: array[int] = field(default_factory=lambda: array("I"))
    sizes: array[int] = field(default_factory=lambda: array("I"))
    keys: dict[int, dict[object, int]] = field(default_factory=dict)
    """Per mapping (by its index), each key and the index of the key's own node (its value's
    node follows it: a key is a scalar)."""
    children: dict[int, list[int]] = field(default_factory=dict)
    """Per container looked into, the indices of its children (filled on demand)."""

    def mark(self, node: int) -> Mark:
        return Mark(self.lines[node] + 1, self.columns[node] + 1)

    def child_nodes(self, node: int) -> list[int]:
        found = self.children.get(node)
        if found is None:
            found = []
            child, end = node + 1, node + self.sizes[node]
            while child < end:
                found.append(child)
                child += self.sizes[child]
            self.children[node] = found
        return found


@dataclass
class YamlDocument:
    """Plain data read from YAML, with the position of every value and mapping key."""

    data: object
    file: str
    yaml11_booleans: dict[Loc, str] = field(default_factory=dict)
    """Locations where a plain word such as ``on`` or ``no`` was read as a boolean (YAML 1.1)."""
    positions: _Positions = field(default_factory=_Positions, repr=False)

    def mark_for(self, loc: Loc, *, key: bool = False) -> Mark:
        """The position of ``loc`` (of its mapping key with ``key``), or of its nearest
        enclosing value that has one."""
        positions = self.positions
        if not positions.sizes:
            return Mark(1, 1)
        node, key_node = 0, None
        for depth, part in enumerate(loc):
            keys = positions.keys.get(node)
            if keys is not None:
                key_node = _key_node(keys, part)
                if key_node is None:
                    break
                node = key_node + 1
            else:
                children = positions.child_nodes(node)
                if not (isinstance(part, int) and 0 <= part < len(children)):
                    break
                key_node, node = None, children[part]
            if depth == len(loc) - 1 and key and key_node is not None:
                return positions.mark(key_node)
        return positions.mark(node)


def _key_node(keys: dict[object, int], part: str | int) -> int | None:
    """The node of the key a location part names (a key that is neither text nor an integer,
    such as ``null``, is named by its text)."""
    found = keys.get(part)
    if found is not None:
        return found
    return next(
        (n for k, n in keys.items() if not isinstance(k, str | int) and str(k) == part), None
    )


def _display_tag(tag: str) -> str:
    return "!!" + tag[len(_YAML) :] if tag.startswith(_YAML) else tag


_SKIP = object()
"""The key of a mapping entry that was reported (complex, merge or duplicate): left out."""


class _Frame:
    """An open sequence or mapping while its events are read."""

    __slots__ = (
        "anchor",
        "expect_key",
        "key",
        "keys",
        "node",
        "tagged",
        "value",
        "values",
    )

    def __init__(self, value: list[Any] | dict[Any, Any], node: int, values: int) -> None:
        self.value = value
        self.node = node
        self.values = values
        self.anchor: str | None = None
        self.tagged = False
        self.keys: dict[object, int] | None = None
        """For a mapping: each key read so far and its node (None for a sequence)."""
        self.expect_key = True
        self.key: object = _SKIP


class _Builder:
    """Builds plain data from parser events, recording positions, enforcing the limits."""

    def __init__(
        self, file: str, loader: yaml.SafeLoader, pair_runs: dict[int, _PairRun] | None = None
    ) -> None:
        self.file = file
        self.loader = loader
        self.pair_runs = pair_runs or {}
        self.spliced = 0
        self.problems: list[Diagnostic] = []
        self.positions = _Positions()
        self.yaml11_booleans: dict[Loc, str] = {}
        self.stack: list[_Frame] = []
        self.anchors: dict[str, tuple[object, int]] = {}
        self.open_anchors: set[str] = set()
        self.alias_values = 0
        self.root: object = None

    def loc(self, extra: Loc = ()) -> Loc:
        """The location of the value being read (from the open containers)."""
        parts: list[str | int] = []
        for frame in self.stack:
            if frame.keys is None:
                parts.append(len(frame.value))
            elif not frame.expect_key and frame.key is not _SKIP:
                key = frame.key
                parts.append(key if isinstance(key, str | int) else str(key))
        return (*parts, *extra)

    def problem(self, node: int, loc: Loc, message: str) -> None:
        mark = self.positions.mark(node)
        self.problems.append(
            Diagnostic(self.file, mark.line, mark.column, format_loc(loc), message)
        )

    def start(self, event: Any) -> int:
        """Record a value's position; its index in document order."""
        positions = self.positions
        node = len(positions.sizes)
        if node >= MAX_VALUES:
            raise _Limit(
                event.start_mark,
                f"the document holds more than {MAX_VALUES:,} values, the most a task file may "
                "hold; split the task",
            )
        positions.lines.append(event.start_mark.line)
        positions.columns.append(event.start_mark.column)
        positions.sizes.append(1)
        return node

    def tag_allowed(self, tag: str | None, node: int, allowed: frozenset[str]) -> bool:
        if tag is None or tag == "!" or tag in allowed:
            return True
        self.problem(
            node,
            self.loc(),
            f"YAML tag {_display_tag(tag)!r} is not allowed; task files hold plain data "
            "(remove the tag)",
        )
        return False

    def splice(self, event: Any) -> bool:
        """Put the run of pairs a placeholder stands for where it stands; False when ``event``
        is no placeholder standing as a plain item of a sequence."""
        run = self.pair_runs.get(event.start_mark.line)
        if (
            run is None
            or event.value != run.placeholder
            or event.style
            or event.tag is not None
            or event.anchor is not None
            or not self.stack
            or self.stack[-1].keys is not None
        ):
            return False
        positions = self.positions
        room = MAX_VALUES - len(positions.sizes)
        if len(run.sizes) > room:  # at the first value that does not fit
            raise _Limit(
                YamlMark(self.file, 0, run.lines[room], run.columns[room], None, 0),
                f"the document holds more than {MAX_VALUES:,} values, the most a task file may "
                "hold; split the task",
            )
        self.stack[-1].value.extend(run.values)  # type: ignore[union-attr]
        positions.lines.extend(run.lines)
        positions.columns.extend(run.columns)
        positions.sizes.extend(run.sizes)
        self.spliced += 1
        return True

    def scalar(self, event: Any) -> None:
        if event.value.startswith(_PLACEHOLDER) and self.splice(event):
            return
        node = self.start(event)
        text: str = event.value
        tag = event.tag
        plain = not event.style
        value: object
        if tag is None and (not plain or (text and text[0] not in _RESOLVED_FIRST)):
            value, tag = text, _STR  # quoted, or a word no implicit type starts with
        elif tag is None and _DECIMAL.fullmatch(text):  # without the resolver's regexes
            value, tag = (float(text), _FLOAT) if "." in text else (int(text), _INT)
        else:
            if tag is None or tag == "!":
                tag = self.loader.resolve(  # type: ignore[no-untyped-call]
                    ScalarNode, text, event.implicit
                )
            value = self.construct(tag, text, event.style, node)
            if isinstance(value, bool) and plain and text.lower() in _YAML11_ONLY_BOOLEANS:
                self.yaml11_booleans[self.loc()] = text
        if event.anchor is not None:
            self.anchors[event.anchor] = (value, 1)
        self.deliver(value, node, is_key=tag != _MERGE)

    def construct(self, tag: str, text: str, style: str | None, node: int) -> object:
        if tag in (_TIMESTAMP, _MERGE):  # YAML 1.2 has no timestamps: keep the text as written
            return text
        if not self.tag_allowed(tag, node, _SCALAR_TAGS):
            return None
        constructor = _CONSTRUCTOR.yaml_constructors[tag]
        try:
            return constructor(_CONSTRUCTOR, ScalarNode(tag, text, style=style))
        except (ValueError, yaml.YAMLError):
            self.problem(node, self.loc(), f"{text!r} is not a {_display_tag(tag)} value")
            return None

    def open(self, event: Any, value: list[Any] | dict[Any, Any]) -> None:
        node = self.start(event)
        if len(self.stack) >= MAX_DEPTH:
            raise _Limit(
                event.start_mark,
                f"the document is nested more than {MAX_DEPTH} levels deep, deeper than a task "
                "file can be",
            )
        frame = _Frame(value, node, len(self.positions.sizes) + self.alias_values)
        allowed = _MAPPING_TAGS if isinstance(value, dict) else _SEQUENCE_TAGS
        frame.tagged = not self.tag_allowed(event.tag, node, allowed)
        if isinstance(value, dict):
            frame.keys = self.positions.keys[node] = {}
        if event.anchor is not None:
            frame.anchor = event.anchor
            self.open_anchors.add(event.anchor)
        self.stack.append(frame)

    def close(self) -> None:
        frame = self.stack.pop()
        positions = self.positions
        positions.sizes[frame.node] = len(positions.sizes) - frame.node
        value: object = None if frame.tagged else frame.value
        if frame.anchor is not None:
            self.open_anchors.discard(frame.anchor)
            count = len(positions.sizes) + self.alias_values - frame.values
            self.anchors[frame.anchor] = (value, count)
        self.deliver(value, frame.node, is_key=False)

    def alias(self, event: Any) -> None:
        node = self.start(event)
        name = event.anchor
        value: object = None
        if name in self.open_anchors:
            self.problem(node, self.loc(), "recursive YAML alias: a value cannot contain itself")
        elif name not in self.anchors:
            self.problem(node, self.loc(), f"alias *{name} names no anchor defined before it")
        else:
            anchored, count = self.anchors[name]
            self.alias_values += count
            if self.alias_values > MAX_ALIAS_VALUES:
                raise _Limit(
                    event.start_mark,
                    f"expanding the aliases adds more than {MAX_ALIAS_VALUES:,} values (an "
                    "alias bomb?); write the data out without nested aliases",
                )
            value = copy.deepcopy(anchored)
        self.deliver(value, node, is_key=False)

    def deliver(self, value: object, node: int, *, is_key: bool) -> None:
        """Hand a finished value to the container it is in (as a key or a value in a mapping);
        ``is_key`` says whether it may be a mapping key (a scalar that is not ``<<``)."""
        if not self.stack:
            self.root = value
            return
        frame = self.stack[-1]
        if frame.keys is None:
            frame.value.append(value)  # type: ignore[union-attr]
        elif not frame.expect_key:
            if frame.key is not _SKIP:
                frame.value[frame.key] = value  # type: ignore[call-overload]
            frame.expect_key = True
        else:
            self.key(frame, value, node, is_key=is_key)

    def key(self, frame: _Frame, key: object, node: int, *, is_key: bool) -> None:
        assert frame.keys is not None
        frame.key, frame.expect_key = _SKIP, False
        if not is_key:
            what = "merge keys (<<)" if key == "<<" else "complex keys"
            self.problem(node, self.loc(), f"{what} are not supported; write the keys out")
        elif key in frame.keys:
            seen = self.positions.mark(frame.keys[key])
            self.problem(
                node,
                self.loc((str(key),)),
                f"duplicate key {key!r} (first at line {seen.line}); keep one of them",
            )
        else:
            frame.keys[key] = node
            frame.key = key


class _Limit(Exception):
    """A limit of :data:`MAX_VALUES`, :data:`MAX_ALIAS_VALUES` or :data:`MAX_DEPTH` reached."""

    def __init__(self, mark: Any, message: str) -> None:
        self.line, self.column, self.message = mark.line + 1, mark.column + 1, message


def format_loc(loc: Loc) -> str:
    """``('states', 3, 'contacts', 0)`` → ``states[3].contacts[0]``."""
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def _not_printable(text: str, file: str) -> Diagnostic | None:
    """A character YAML does not allow (a control character), located, or None."""
    found = _NOT_PRINTABLE.search(text)
    if found is None:
        return None
    position = found.start()
    line = text.count("\n", 0, position) + 1
    column = position - (text.rfind("\n", 0, position) + 1) + 1
    return Diagnostic(
        file,
        line,
        column,
        "",
        f"character #x{ord(found.group()):04x} is not allowed in YAML (a control character); "
        "remove it",
    )


def _read_events(loader: yaml.SafeLoader, builder: _Builder) -> bool:
    """Feed every parser event to ``builder``; whether the stream held a document. A plain
    scalar inside a container that is a decimal integer, a decimal fraction or a word no
    implicit type starts with (most of a big automaton: ids, keys, labels, durations) is handled
    inline, as :meth:`_Builder.scalar` would."""
    get_event = loader.get_event
    scalar, open_, close, alias = builder.scalar, builder.open, builder.close, builder.alias
    deliver = builder.deliver
    stack, positions = builder.stack, builder.positions
    lines, columns, sizes = positions.lines, positions.columns, positions.sizes
    decimal = _DECIMAL.fullmatch
    words_start = _RESOLVED_FIRST | {_PLACEHOLDER[0]}
    documents = 0
    while True:
        event = get_event()  # type: ignore[no-untyped-call]
        kind = type(event)
        if kind is ScalarEvent:
            text = event.value
            if (
                not stack
                or event.tag is not None
                or event.anchor is not None
                or event.style
                or not text
                or len(sizes) >= MAX_VALUES
            ):
                scalar(event)
                continue
            value: object
            if text.isdigit() and text.isascii() and text[0] != "0":
                value = int(text)
            elif text[0] not in words_start:
                value = text
            elif "." in text and decimal(text):
                value = float(text)
            else:
                scalar(event)
                continue
            node = len(sizes)
            mark = event.start_mark
            lines.append(mark.line)
            columns.append(mark.column)
            sizes.append(1)
            deliver(value, node, is_key=True)
        elif kind is SequenceStartEvent:
            if event.tag is None and event.anchor is None and len(stack) < MAX_DEPTH:
                node = len(sizes)
                if node >= MAX_VALUES:
                    builder.start(event)  # raises the limit
                mark = event.start_mark
                lines.append(mark.line)
                columns.append(mark.column)
                sizes.append(1)
                stack.append(_Frame([], node, node + builder.alias_values))
                continue
            open_(event, [])
        elif kind is MappingStartEvent:
            open_(event, {})
        elif kind is SequenceEndEvent or kind is MappingEndEvent:
            frame = stack[-1]
            if frame.anchor is None and not frame.tagged and len(stack) > 1:
                parent = stack[-2]
                if parent.keys is None:
                    stack.pop()
                    sizes[frame.node] = len(sizes) - frame.node
                    parent.value.append(frame.value)  # type: ignore[union-attr]
                    continue
            close()
        elif kind is AliasEvent:
            alias(event)
        elif kind is DocumentStartEvent:
            documents += 1
            if documents > 1:
                raise _Limit(
                    event.start_mark,
                    "YAML syntax error: a task file is one YAML document, and another starts "
                    "here; remove the '---' and what follows, or merge the two",
                )
        elif kind is StreamEndEvent:
            return documents > 0


def read_yaml(text: str, file: str) -> YamlDocument:
    """Read one YAML document safely; raise :class:`TaskSpecError` for anything but plain data."""
    unprintable = _not_printable(text, file)
    if unprintable is not None:
        raise TaskSpecError([unprintable])
    with paused_collection():
        shortened, runs = _pair_runs(text)
    if runs:
        try:
            return _read(shortened, file, runs)
        except _Reread:
            pass
    return _read(text, file, {})


def _read(text: str, file: str, runs: dict[int, _PairRun]) -> YamlDocument:
    """Read ``text`` with its ``runs`` of pairs spliced in where their placeholders stand."""
    loader = _LOADER(text)
    builder = _Builder(file, loader, runs)
    try:
        with paused_collection():
            found = _read_events(loader, builder)
        if builder.spliced != len(runs):
            raise _Reread
    except yaml.MarkedYAMLError as error:
        if runs:
            raise _Reread from None
        problem = error.problem_mark or error.context_mark
        line, column = (problem.line + 1, problem.column + 1) if problem else (1, 1)
        message = " ".join(str(part) for part in (error.context, error.problem) if part)
        raise TaskSpecError(
            [Diagnostic(file, line, column, "", f"YAML syntax error: {message}")]
        ) from None
    except yaml.YAMLError as error:
        raise TaskSpecError([Diagnostic(file, 1, 1, "", f"YAML error: {error}")]) from None
    except _Limit as limit:
        raise TaskSpecError(
            [Diagnostic(file, limit.line, limit.column, "", limit.message)]
        ) from None
    finally:
        loader.dispose()
    if not found:
        raise TaskSpecError(
            [Diagnostic(file, 1, 1, "", "the file is empty; a task file starts with 'hds: 1'")]
        )
    if builder.problems:
        raise TaskSpecError(builder.problems)
    return YamlDocument(builder.root, file, builder.yaml11_booleans, builder.positions)

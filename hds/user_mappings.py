"""A user's own mapping (ψ, α, ξ or φ) named on the command line, as ``module:Class`` (an
importable module) or ``path/to/file.py:Class`` (a file, imported by its path), and built by a
plugin from what the plugin's own mappings of that kind are built from.

A reference travels to worker processes as text and each worker imports it again
(:func:`absolute_reference` first, so that a worker in another folder finds the file); every
problem is a :class:`~hds.errors.UsageError` naming the reference, the file (and line) and what
to change.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import inspect
import sys
import traceback
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any, TypeVar

from hds.errors import UsageError

REFERENCE_FORM = "module:Class or path/to/file.py:Class"
T = TypeVar("T")


def is_reference(text: str) -> bool:
    """Whether ``text`` names a user's class (``module:Class``) rather than a plugin's name."""
    return ":" in text


def _split(text: str, option: str) -> tuple[str, str]:
    origin, _, name = text.rpartition(":")
    if not origin or not name.isidentifier():
        raise UsageError(f"{option} {text!r}: name a class as {REFERENCE_FORM}")
    return origin, name


def _is_path(origin: str) -> bool:
    return origin.endswith(".py") or "/" in origin or "\\" in origin


def absolute_reference(text: str, option: str = "--dec") -> str:
    """``text`` with a file's path made absolute (a module reference as it is)."""
    origin, name = _split(text, option)
    return f"{Path(origin).resolve()}:{name}" if _is_path(origin) else text


def _module_of_file(path: Path, text: str, option: str) -> ModuleType:
    """The module of ``path``, imported once per process under a name of its own (registered,
    so that classes defined in it can be pickled by reference)."""
    resolved = path.resolve()
    if not resolved.is_file():
        raise UsageError(f"{option} {text!r}: {path}: no such file")
    digest = hashlib.sha256(str(resolved).encode()).hexdigest()[:10]
    name = f"hds_user_{resolved.stem.replace('-', '_')}_{digest}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, resolved)
    if spec is None or spec.loader is None:
        raise UsageError(f"{option} {text!r}: {path}: not a Python file")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as error:
        del sys.modules[name]
        raise UsageError(
            f"{_where(error, resolved)}: importing it failed: {type(error).__name__}: {error} "
            f"(from {option} {text!r})"
        ) from None
    return module


def _where(error: BaseException, path: Path) -> str:
    """``path:line`` of the last frame of ``error`` in ``path`` (the line a syntax error names)."""
    if isinstance(error, SyntaxError) and error.lineno is not None:
        return f"{path}:{error.lineno}"
    lines = [f.lineno for f in traceback.extract_tb(error.__traceback__) if f.filename == str(path)]
    return f"{path}:{lines[-1]}" if lines else str(path)


def _module(origin: str, text: str, option: str) -> ModuleType:
    if _is_path(origin):
        return _module_of_file(Path(origin), text, option)
    try:
        return importlib.import_module(origin)
    except ModuleNotFoundError as error:
        if error.name is not None and origin.startswith(error.name):
            raise UsageError(
                f"{option} {text!r}: no module named {origin!r}; give the path of a .py file "
                "(path/to/file.py:Class) or install the module"
            ) from None
        raise UsageError(
            f"{option} {text!r}: importing {origin} failed: {type(error).__name__}: {error}"
        ) from None
    except Exception as error:
        raise UsageError(
            f"{option} {text!r}: importing {origin} failed: {type(error).__name__}: {error}"
        ) from None


def load_class(text: str, base: type | tuple[type, ...], option: str = "--dec") -> type[Any]:
    """The class ``text`` names, checked to be a concrete subclass of ``base`` (of one of them,
    given several; every abstract hook implemented)."""
    origin, name = _split(text, option)
    module = _module(origin, text, option)
    found = getattr(module, name, None)
    if found is None:
        offered = sorted(
            n
            for n, v in vars(module).items()
            if inspect.isclass(v)
            and v.__module__ == module.__name__
            and issubclass(v, base)
            and not inspect.isabstract(v)
        )
        hint = f"; it defines {', '.join(offered)}" if offered else ""
        raise UsageError(f"{option} {text!r}: {origin} has no class {name!r}{hint}")
    bases = base if isinstance(base, tuple) else (base,)
    if not inspect.isclass(found) or not issubclass(found, bases):
        wanted = " or ".join(f"{b.__module__}.{b.__name__}" for b in bases)
        raise UsageError(
            f"{option} {text!r}: {name} is not a subclass of {wanted}; subclass it and "
            "implement its hooks"
        )
    missing = sorted(getattr(found, "__abstractmethods__", ()))
    if missing:
        of = next(b for b in bases if issubclass(found, b))
        raise UsageError(
            f"{option} {text!r}: {name} does not implement {', '.join(missing)}, the "
            f"abstract hook(s) of {of.__name__}"
        )
    return found


def checked_reference(text: str, base: type | tuple[type, ...], option: str = "--dec") -> str:
    """``text`` as a reference workers can import: its class loaded and checked now
    (:func:`load_class`; errors name the reference as given), its file's path made absolute."""
    load_class(text, base, option)
    return absolute_reference(text, option)


def construct(cls: Callable[..., T], inputs: object, option: str = "--dec") -> T:
    """``cls(inputs)``: a user's mapping built from what the plugin builds its own from; a
    constructor that cannot take that one argument is a usage error naming its signature."""
    name = getattr(cls, "__name__", repr(cls))
    try:
        inspect.signature(cls).bind(inputs)
    except TypeError:
        raise UsageError(
            f"{option}: {name}{inspect.signature(cls)} cannot be called as {name}(inputs): a "
            f"user's class is constructed from one argument, the plugin's "
            f"{type(inputs).__name__}"
        ) from None
    return cls(inputs)


def display_name(text: str) -> str:
    """A DEC or mapping as a table shows it: a plugin's name as it is, a user's class as
    ``file.py:Class`` (or ``module:Class``), without the folders."""
    if not is_reference(text):
        return text
    origin, _, name = text.rpartition(":")
    return f"{Path(origin).name}:{name}" if _is_path(origin) else text


def file_label(text: str) -> str:
    """:func:`display_name` fit for a file's name (``mine.py-MyDEC``)."""
    return display_name(text).replace(":", "-").replace("/", "-")

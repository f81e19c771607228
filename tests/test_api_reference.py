"""The Python API reference (docs/pages/reference/api/) documents every public name of ``hds``,
and every name it documents has a docstring of its own."""

from __future__ import annotations

import importlib
import inspect
import re
from pathlib import Path

import yaml

import hds

API = Path(__file__).resolve().parent.parent / "docs" / "pages" / "reference" / "api"
DIRECTIVE = re.compile(r"^::: (?P<module>[\w.]+)\n(?P<options>(?:    .*\n)*)", re.M)


def documented() -> dict[str, list[str]]:
    """Per module the API pages render, the members they list (every public one when none)."""
    found: dict[str, list[str]] = {}
    for page in sorted(API.glob("*.md")):
        for match in DIRECTIVE.finditer(page.read_text(encoding="utf-8")):
            options = yaml.safe_load(match["options"]) if match["options"].strip() else None
            members = (options or {}).get("options", {}).get("members")
            module = importlib.import_module(match["module"])
            if members is None:
                members = [
                    name
                    for name, value in vars(module).items()
                    if not name.startswith("_")
                    and getattr(value, "__module__", None) == module.__name__
                ]
            found.setdefault(match["module"], []).extend(members)
    return found


def test_every_public_name_of_hds_is_on_an_api_page() -> None:
    pages = documented()
    shown = {
        name
        for module, members in pages.items()
        for name in members
        if getattr(importlib.import_module(module), name) is getattr(hds, name, None)
    }
    missing = sorted(set(hds.__all__) - shown)
    assert not missing, f"add to a page of docs/pages/reference/api/: {missing}"


def test_every_documented_name_has_its_own_docstring() -> None:
    bare = []
    for module, members in documented().items():
        for name in members:
            value = getattr(importlib.import_module(module), name)
            own = value.__dict__.get("__doc__") if inspect.isclass(value) else value.__doc__
            if not (own or "").strip():
                bare.append(f"{module}.{name}")
    assert not bare, f"give these a docstring: {bare}"

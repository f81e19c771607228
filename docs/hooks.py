"""MkDocs hook: fill the generated reference sections from the code, so they cannot drift."""

from __future__ import annotations

from typing import Any

MARKERS = {
    "<!-- hds:yaml-reference -->": "hds.spec.reference:markdown_reference",
    "<!-- hds:cli-reference -->": "hds.cli_docs:markdown_cli_reference",
}


def on_page_markdown(markdown: str, **_: Any) -> str:
    import importlib

    for marker, target in MARKERS.items():
        if marker in markdown:
            module, function = target.split(":")
            markdown = markdown.replace(
                marker, getattr(importlib.import_module(module), function)()
            )
    return markdown

"""The generated reference pages (the task language, the command line), committed under
``docs/pages/reference/`` so that they read on GitHub as on the built site.

``python -m hds.reference_pages docs/pages`` rewrites the generated part of each page (between
:data:`START` and :data:`END`); a test fails, saying so, when a page is out of date.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

from hds.cli_docs import markdown_cli_reference
from hds.io import write_atomic
from hds.spec.reference import markdown_reference

START = "<!-- generated: start (python -m hds.reference_pages docs/pages rewrites this part) -->"
END = "<!-- generated: end -->"

PAGES: dict[str, Callable[[], str]] = {
    "reference/yaml.md": markdown_reference,
    "reference/cli.md": markdown_cli_reference,
}
"""Each page (relative to the docs' pages folder) and what generates its body."""


def refreshed(text: str, body: str) -> str:
    """``text`` with its generated part replaced by ``body``."""
    if START not in text or END not in text:
        raise ValueError(f"the page has no generated part: add the lines {START} and {END}")
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{START}\n\n{body.strip()}\n\n{END}{tail}"


def stale_pages(pages_dir: Path) -> list[Path]:
    """The reference pages whose generated part differs from what the code generates."""
    return [
        pages_dir / page
        for page, generate in PAGES.items()
        if refreshed((pages_dir / page).read_text(), generate()) != (pages_dir / page).read_text()
    ]


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        sys.stderr.write("usage: python -m hds.reference_pages DOCS_PAGES_FOLDER\n")
        return 2
    pages_dir = Path(argv[0])
    for page, generate in PAGES.items():
        path = pages_dir / page
        text = path.read_text()
        updated = refreshed(text, generate())
        if updated != text:
            write_atomic(path, updated)
            sys.stdout.write(f"wrote {path}\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

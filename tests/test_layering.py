"""The package layering stays true: hds never imports a task, only ``hds.sim`` imports PyBullet,
and the modules of hds import one another without a circle (``TYPE_CHECKING`` and function-level
imports included: a circle hidden from the interpreter is still one for the reader)."""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = {"hds": ROOT / "hds", "hds_tasks": ROOT / "tasks" / "hds_tasks"}


def modules(package: str, folder: Path) -> dict[str, Path]:
    """Every module of a package folder, by dotted name."""
    found = {}
    for path in folder.rglob("*.py"):
        parts = [package, *path.relative_to(folder).with_suffix("").parts]
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


def imports(path: Path) -> list[tuple[str, int]]:
    """Every absolute import in a module (the module, or ``module.name`` for ``from module
    import name``), at any depth, with its line."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.module, node.lineno))
            found += [(f"{node.module}.{alias.name}", node.lineno) for alias in node.names]
    return found


def import_graph(package: str, folder: Path) -> nx.DiGraph:
    """Module → imported module of the same package (the deepest module a name resolves to)."""
    known = modules(package, folder)
    graph = nx.DiGraph()
    graph.add_nodes_from(known)
    for name, path in known.items():
        for imported, line in imports(path):
            target = imported
            while target and target not in known:
                target = target.rpartition(".")[0]
            if target and target != name:
                graph.add_edge(name, target, line=line)
    return graph


def describe(cycle: list[str], graph: nx.DiGraph) -> str:
    steps = zip(cycle, [*cycle[1:], cycle[0]], strict=True)
    return " -> ".join(f"{a} (line {graph.edges[a, b]['line']})" for a, b in steps)


def cycles(package: str, folder: Path) -> list[str]:
    graph = import_graph(package, folder)
    return [describe(cycle, graph) for cycle in nx.simple_cycles(graph)]


def offenders(folder: Path, package: str, forbidden: str, allowed: str | None = None) -> list[str]:
    """Modules of ``package`` that import ``forbidden`` (outside the ``allowed`` subpackage)."""
    found = []
    for name, path in modules(package, folder).items():
        if allowed is not None and (name == allowed or name.startswith(allowed + ".")):
            continue
        for imported, line in imports(path):
            if imported == forbidden or imported.startswith(forbidden + "."):
                found.append(f"{name} (line {line}) imports {imported}")
    return found


def test_hds_never_imports_a_task() -> None:
    assert offenders(PACKAGES["hds"], "hds", "hds_tasks") == []


@pytest.mark.parametrize("package", PACKAGES)
def test_only_hds_sim_imports_pybullet(package: str) -> None:
    assert offenders(PACKAGES[package], package, "pybullet", allowed="hds.sim") == []


def test_hds_has_no_import_cycles() -> None:
    assert cycles("hds", PACKAGES["hds"]) == []


def test_the_checks_see_a_cycle_and_a_forbidden_import(tmp_path: Path) -> None:
    """The checks above can fail: a circle through a ``TYPE_CHECKING`` import and a
    function-level import of pybullet are both found."""
    (tmp_path / "__init__.py").write_text("")
    (tmp_path / "loop.py").write_text("from pkg.context import RunContext\n")
    (tmp_path / "context.py").write_text(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from pkg.loop import Loop\n"
    )
    (tmp_path / "world.py").write_text("def build():\n    import pybullet\n")
    (found,) = cycles("pkg", tmp_path)
    assert "pkg.loop (line 1)" in found and "pkg.context (line 3)" in found
    assert offenders(tmp_path, "pkg", "pybullet", allowed="pkg.sim") == [
        "pkg.world (line 2) imports pybullet"
    ]

"""The import graph of tbsim's own source, read with ``ast`` (no module is imported).

Every ``import`` counts, at module level or inside a function (a lazy import is still a
dependency); imports under ``if TYPE_CHECKING:`` do not (they never run).
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: source folder -> the package name it installs as (setup.cfg's mapping)
SOURCES = {"tbsim": "tbsim", "controllers": "tbsim.controllers"}


@dataclass(frozen=True)
class Import:
    module: str  # the importing module
    target: str  # the module (or module.attribute) it names
    line: int
    lazy: bool  # inside a function


def module_files() -> Iterator[tuple[str, Path]]:
    for folder, package in SOURCES.items():
        base = ROOT / folder
        for path in sorted(base.rglob("*.py")):
            rel = path.relative_to(base).with_suffix("").parts
            parts = [package, *rel]
            if parts[-1] == "__init__":
                parts.pop()
            yield ".".join(parts), path


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for sub in node.body:
                skip.update(id(n) for n in ast.walk(sub))
    return skip


def imports_of(module: str, path: Path) -> list[Import]:
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    skip = _type_checking_nodes(tree)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    lazy_nodes: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            lazy_nodes.update(id(n) for n in ast.walk(node) if n is not node)
    out = []
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        lazy = id(node) in lazy_nodes
        if isinstance(node, ast.Import):
            out += [Import(module, a.name, node.lineno, lazy) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            out.append(Import(module, target, node.lineno, lazy))
            out += [Import(module, f"{target}.{a.name}", node.lineno, lazy) for a in node.names]
    return out


def graph() -> dict[str, list[Import]]:
    """module -> its imports (of anything: stdlib, third party, tbsim)."""
    return {module: imports_of(module, path) for module, path in module_files()}


def resolve(target: str, modules: set[str]) -> str | None:
    """The tbsim module an import target names (``pkg.mod.attr`` -> ``pkg.mod``), or None."""
    while target:
        if target in modules:
            return target
        target = target.rpartition(".")[0]
    return None

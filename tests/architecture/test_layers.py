"""docs/architecture.md's layer table is a contract: every import in tbsim's source must obey it.

The table is read from the document itself, so changing the architecture means changing the
document. A module that no row places fails the test too: a new package must say where it stands.
"""

from __future__ import annotations

import fnmatch
import re

import pytest

from importgraph import ROOT, graph, resolve

DOC = ROOT / "docs" / "architecture.md"
#: the only layer that may parse command lines
ARGPARSE_LAYERS = {"command line"}


def read_layers() -> tuple[dict[str, list[str]], dict[str, set[str]]]:
    """(layer -> module patterns, layer -> the layers it may import), from the table."""
    text = DOC.read_text(encoding="utf-8")
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("|")][2:]  # skip the header
    patterns: dict[str, list[str]] = {}
    allowed: dict[str, set[str]] = {}
    for row in rows:
        layer, modules, may = (cell.strip() for cell in row.strip("|").split("|"))
        patterns[layer] = re.findall(r"`([^`]+)`", modules)
        allowed[layer] = {m.strip() for m in may.split(",")} - {"—", ""}
    everything = set(patterns)
    for layer, may in allowed.items():
        if may == {"everything"}:
            allowed[layer] = everything
        unknown = allowed[layer] - everything
        assert not unknown, f"layer {layer!r} may import unknown layers {unknown}"
    return patterns, allowed


def _matches(module: str, pattern: str) -> bool:
    return fnmatch.fnmatchcase(module, pattern) or fnmatch.fnmatchcase(module, pattern + ".*")


def layer_of(module: str, patterns: dict[str, list[str]]) -> str | None:
    """The layer of the most specific pattern (most dotted parts) matching ``module``."""
    best: tuple[int, str] | None = None
    for layer, pats in patterns.items():
        for pat in pats:
            if _matches(module, pat) and (best is None or pat.count(".") > best[0]):
                best = (pat.count("."), layer)
    return best[1] if best else None


GRAPH = graph()
MODULES = set(GRAPH)
PATTERNS, ALLOWED = read_layers()


def test_the_table_places_every_module():
    unplaced = sorted(m for m in MODULES if m != "tbsim" and layer_of(m, PATTERNS) is None)
    assert not unplaced, f"add these to the layer table in docs/architecture.md: {unplaced}"


def test_every_import_is_allowed_by_the_layer_table():
    bad = []
    for module, imports in GRAPH.items():
        if module == "tbsim":
            continue
        mine = layer_of(module, PATTERNS)
        for imp in imports:
            target = resolve(imp.target, MODULES)
            if target is None or target == "tbsim":
                continue
            theirs = layer_of(target, PATTERNS)
            if theirs != mine and theirs not in ALLOWED[mine]:
                bad.append(f"{module}:{imp.line} ({mine}) imports {target} ({theirs})")
    assert not bad, "imports the layer table forbids:\n" + "\n".join(sorted(set(bad)))


def test_only_the_command_line_parses_arguments():
    bad = sorted({f"{m}:{i.line}" for m, imports in GRAPH.items() for i in imports
                  if i.target.split(".")[0] == "argparse"
                  and layer_of(m, PATTERNS) not in ARGPARSE_LAYERS})
    assert not bad, f"argparse outside tbsim.commands / tbsim.cli: {bad}"


def _cycle(nodes: set[str], edges: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(edges.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(nodes):
        if n not in state and (found := visit(n)):
            return found
    return None


PACKAGES = sorted({m.rpartition(".")[0] for m in MODULES if "." in m})


@pytest.mark.parametrize("package", PACKAGES)
def test_no_import_cycle_between_a_packages_modules(package):
    """Lazy imports count: a cycle through a function-level import is still a cycle. A package's
    ``__init__`` (which gathers its modules' names) is left out."""
    nodes = {m for m in MODULES if m.rpartition(".")[0] == package}
    edges: dict[str, set[str]] = {}
    for m in nodes:
        for imp in GRAPH[m]:
            target = resolve(imp.target, MODULES)
            if target in nodes and target != m:
                edges.setdefault(m, set()).add(target)
    cycle = _cycle(nodes, edges)
    assert cycle is None, " -> ".join(cycle or ())


def test_the_contract_is_not_vacuous():
    """The reader finds the table and the graph finds the imports the table is about."""
    assert {"foundation", "kernel", "world", "command line"} <= set(PATTERNS)
    assert layer_of("tbsim.soccer.builtins", PATTERNS) == "domain plugins"
    assert layer_of("tbsim.soccer.ball", PATTERNS) == "world"
    assert layer_of("tbsim.controllers.soccer.basicteam", PATTERNS) == "controllers"
    kernel_imports = {resolve(i.target, MODULES) for i in GRAPH["tbsim.kernel.loader"]}
    assert "tbsim.dsc.model" in kernel_imports

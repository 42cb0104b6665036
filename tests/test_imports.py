"""The package's import structure (issue 26): no import circle through the derivation or
the run-time path of Walton's law, counting imports inside functions too, and every
derivation module importable on its own."""

import ast
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

#: package -> its folder
PACKAGES = {"roughdisks": REPO / "src/roughdisks", "roughdisks.friction": REPO / "src/roughdisks/friction",
            "roughdisks.derivation": REPO / "derivation"}
#: the parts whose import graph must have no cycle: the whole package (was: the derivation, and
#: api -> kinetic -> kinetic_table -> kinetic, scene <-> figure at run time)
ACYCLIC = ("roughdisks",)


def _modules() -> dict:
    """Module name -> (file, its package)."""
    out = {}
    for pkg, folder in PACKAGES.items():
        for path in sorted(folder.glob("*.py")):
            out[pkg if path.stem == "__init__" else f"{pkg}.{path.stem}"] = (path, pkg)
    return out


def import_graph() -> dict:
    """Module -> the modules of the package it imports (at the top or inside a function):
    ``from . import x`` and ``from .x import y`` name module x; a package only where what
    is imported from it is not a module of its own."""
    mods = _modules()
    edges = {m: set() for m in mods}
    for name, (path, pkg) in mods.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = pkg.split(".")[:len(pkg.split(".")) - node.level + 1]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in mods]
                names = subs if len(subs) == len(node.names) else [target, *subs]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            else:
                continue
            edges[name].update(n for n in names if n in mods and n != name)
    return edges


def cycles(edges: dict) -> list:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while not component or component[-1] != v:
                component.append(stack.pop())
                on.discard(component[-1])
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_the_cycle_finder_finds_a_circle_through_a_function_level_import():
    """(The check can fail: a circle of three, one edge of it inside a function.)"""
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_circle_through_the_derivation_or_the_friction_path():
    """Was: cache -> printed -> closure -> steps -> cache, codegen <-> printed, cache <->
    friction, through imports inside functions (six files of derivation/)."""
    graph = import_graph()
    assert len(graph) > 30 and graph["roughdisks.derivation.writer"]  # (the graph is read)
    bad = [c for c in cycles(graph) if any(m.startswith(ACYCLIC) for m in c)]
    assert bad == []


_ALONE = """
import importlib, sys
failed = []
for name in sys.argv[1:]:
    for m in [m for m in sys.modules if m.startswith("roughdisks")]:
        del sys.modules[m]
    try:
        importlib.import_module(name)
    except Exception as exc:
        failed.append(f"{name}: {type(exc).__name__}: {exc}")
print("\\n".join(failed))
"""


def test_each_derivation_module_imports_on_its_own():
    """Each module of derivation/ imported first, in an interpreter where nothing of the
    package is loaded yet (SymPy stays loaded between them: what matters is the
    package's own order)."""
    names = [f"roughdisks.derivation.{p.stem}" for p in sorted(PACKAGES["roughdisks.derivation"].glob("*.py"))
             if p.stem != "__init__"]
    done = subprocess.run([sys.executable, "-c", _ALONE, *names], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "", done.stdout

"""Which modules of the package a workflow task runs: the import closure of its script.

A rule's code inputs are the package's modules that its script imports, directly or through
other modules, so that editing one reruns exactly the rules whose results it can change.
"""

from __future__ import annotations

import ast
from functools import lru_cache
from pathlib import Path

PACKAGE = "replicate"


def _module_file(root: Path, parts: list[str]) -> Path | None:
    """The file of module ``parts`` (relative to the package root), or None if there is none."""
    base = root.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imports(path: Path, root: Path) -> set[Path]:
    """The package modules one file imports (absolute ``replicate.x`` or relative)."""
    stat = path.stat()
    return _parsed_imports(path, root, stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=4096)
def _parsed_imports(path: Path, root: Path, mtime_ns: int, size: int) -> frozenset[Path]:
    """:func:`_imports` of one version of a file (its time and size): each module is parsed once
    however many closures hold it (the workflow asks for one closure per rule)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    inside = path.resolve().is_relative_to(root.resolve())
    here = list(path.resolve().parent.relative_to(root.resolve()).parts) if inside else []
    found: set[Path] = set()
    for node in ast.walk(tree):
        targets: list[list[str]] = []
        if isinstance(node, ast.Import):
            targets = [a.name.split(".")[1:] for a in node.names if a.name.split(".")[0] == PACKAGE]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[: len(here) - (node.level - 1)] if node.level > 1 else here
                mod = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.split(".")[0] == PACKAGE:
                mod = node.module.split(".")[1:]
            else:
                continue
            targets = [mod] + [[*mod, a.name] for a in node.names]  # `from . import x` names a module
        for parts in targets:
            for k in range(1, len(parts) + 1):  # each package on the way is imported too
                f = _module_file(root, parts[:k])
                if f is not None:
                    found.add(f)
            if not parts:
                found.add(root / "__init__.py")
    return frozenset(found)


def closure(script: str | Path, root: str | Path = "src/replicate") -> list[str]:
    """Every package module that ``script`` runs, sorted: its imports, theirs, and so on."""
    root = Path(root)
    todo, seen = [Path(script)], set()
    while todo:
        path = todo.pop()
        for dep in _imports(path, root):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return sorted(str(p) for p in seen)

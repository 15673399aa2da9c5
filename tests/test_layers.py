"""The package's layers, checked on every module's imports (those inside functions included).

Order, lowest first; a module may import its own package and anything in a lower layer, never a
higher layer and never a peer package of its own layer (sim and llm, evaluate and finetune are
independent of each other). docs/architecture.md explains why each package sits where it does.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "cas"

LAYERS: list[set[str]] = [
    {"errors", "actions", "settings", "version", "files", "db", "textindex"},  # one layer: these may use each other
    {"domain"},
    {"sim", "llm"},
    {"pipeline"},
    {"datasets"},
    {"evaluate", "finetune"},
    {"web"},
    {"cli"},
    {"__main__", "__init__"},  # `python -m cas`, and the facade `cas` (lazy: importing it loads nothing)
]
BASE = LAYERS[0]
LAYER_OF = {name: i for i, names in enumerate(LAYERS) for name in names}


def unit_of(module_path: Path) -> str:
    """The top-level part of the package a source file belongs to: `llm` for cas/llm/hf.py."""
    rel = module_path.relative_to(SRC)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def imported_units(tree: ast.AST) -> list[tuple[int, str]]:
    """(line, unit) for every `cas...` import anywhere in the module; `import cas` itself is `__init__`."""
    found = []
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"relative import at line {node.lineno}: use absolute `cas.` imports"
            if node.module == "cas":
                names = [f"cas.{alias.name}" for alias in node.names]
            elif node.module:
                names = [node.module]
        for name in names:
            parts = name.split(".")
            if parts[0] != "cas":
                continue
            unit = parts[1] if len(parts) > 1 else "__init__"
            if len(parts) == 2 and unit not in LAYER_OF:  # `from cas import Action`: the facade
                unit = "__init__"
            found.append((node.lineno, unit))
    return found


def _modules() -> list[Path]:
    return sorted(p for p in SRC.rglob("*.py") if "node_modules" not in p.parts)


def test_every_package_has_a_layer():
    units = {unit_of(p) for p in _modules()}
    assert units <= set(LAYER_OF), f"give these a layer in tests/test_layers.py: {sorted(units - set(LAYER_OF))}"


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_imports_respect_the_layers(path: Path):
    unit = unit_of(path)
    mine = LAYER_OF[unit]
    bad = []
    for line, target in imported_units(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        theirs = LAYER_OF[target]
        same_package = target == unit or (unit in BASE and target in BASE)
        if same_package:
            continue
        if theirs > mine:
            bad.append(f"line {line}: imports cas.{target} (layer {theirs}) from layer {mine}")
        elif theirs == mine:
            bad.append(f"line {line}: imports its peer cas.{target} (both layer {mine})")
    assert not bad, "\n".join(bad)


def test_no_sibling_import_is_hidden_behind_import_error():
    """`try: import cas.x except ImportError` hides real errors; optional third-party extras are fine."""
    offenders = []
    for path in _modules():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Try):
                continue
            catches = {getattr(h.type, "id", None) for h in node.handlers}
            if not catches & {"ImportError", "ModuleNotFoundError"}:
                continue
            for unit in imported_units(ast.Module(body=node.body, type_ignores=[])):
                offenders.append(f"{path.relative_to(SRC)}:{unit[0]}")
    assert not offenders, offenders

"""The house rules of docs/architecture.md, checked on kille's real import graph (ast, every
import statement, lazy ones in functions included)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "kille"

FOUNDATION = {
    "kille.errors",
    "kille.frame",
    "kille.yaml_reader",
    "kille.yaml_limits",
    "kille.files",
    "kille.memory_folder",
    "kille.colour_temperature",
    "kille.kinect_depth",
}
"""Top-level modules every part may use: the errors, the RGB-D frame, the YAML reader and its
limits, the one file writer, the checked memory folder, the colour of light, the depth sensor's
steps."""

BELOW_AGENT = ("engine", "parser", "perception", "backends", "speech")


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module)
            found.update(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
    return {name for name in found if name == "kille" or name.startswith("kille.")}


GRAPH = {_module_name(path): _imports(path) for path in PACKAGE.rglob("*.py")}


def _part(module: str) -> str:
    """The package (or top-level module) of kille a module belongs to: ``kille.engine``."""
    return ".".join(module.split(".")[:2])


def _imported_modules(module: str) -> set[str]:
    """What ``module`` imports, as modules of kille (names imported from a module dropped)."""
    return {name for name in GRAPH[module] if name in GRAPH}


def _violations(allowed: set[str], parts: tuple[str, ...]) -> list[str]:
    bad = []
    for module in sorted(GRAPH):
        if _part(module) not in {f"kille.{p}" for p in parts}:
            continue
        for target in sorted(_imported_modules(module)):
            if _part(target) != _part(module) and target not in allowed:
                bad.append(f"{module} imports {target}")
    return bad


def test_the_graph_was_read() -> None:
    assert "kille.engine.system" in GRAPH
    assert "kille.errors" in _imported_modules("kille.engine.system")
    assert "kille.agent.agent" in _imported_modules("kille.agent.scenario")


@pytest.mark.parametrize("part", ["engine", "parser", "backends"])
def test_engine_parser_and_backends_import_only_the_foundation(part: str) -> None:
    assert _violations(FOUNDATION, (part,)) == []


def test_perception_imports_no_backend_engine_parser_or_agent() -> None:
    forbidden = ("kille.backends", "kille.engine", "kille.parser", "kille.agent")
    bad = [
        f"{module} imports {target}"
        for module in GRAPH
        if _part(module) == "kille.perception"
        for target in _imported_modules(module)
        if _part(target) in forbidden
    ]
    assert bad == []


def test_nothing_below_the_agent_imports_it() -> None:
    bad = [
        f"{module} imports {target}"
        for module in GRAPH
        if _part(module) in {f"kille.{p}" for p in BELOW_AGENT}
        for target in _imported_modules(module)
        if _part(target) == "kille.agent"
    ]
    assert bad == []


def test_only_the_cli_imports_commands() -> None:
    bad = [
        f"{module} imports {target}"
        for module in GRAPH
        for target in _imported_modules(module)
        if target.startswith("kille.commands")
        and target != "kille.commands"
        and module != target
        and not module.startswith("kille.cli")
    ]
    assert bad == []


def test_the_foundation_imports_nothing_but_itself() -> None:
    for module in FOUNDATION & set(GRAPH):
        assert _imported_modules(module) <= FOUNDATION, module


def _reachable(module: str) -> set[str]:
    """Every kille module ``module`` may load, lazy imports included (parent packages too)."""
    seen: set[str] = set()
    todo = [module]
    while todo:
        current = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        parts = current.split(".")
        parents = {".".join(parts[:n]) for n in range(1, len(parts))} & set(GRAPH)
        todo += [*(_imported_modules(current) | parents) - seen]
    return seen


def test_the_camera_node_loads_no_engine_parser_agent_or_scenario_runner() -> None:
    loaded = {_part(module) for module in _reachable("kille.net.camera_node")}
    assert loaded.isdisjoint({"kille.engine", "kille.parser", "kille.agent", "kille.perception"})
    assert "kille.backends" in loaded

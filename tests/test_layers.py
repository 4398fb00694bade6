"""The architecture holds: layers import only downwards, no module imports itself round a
cycle, no module grows past 600 lines, and the physics imports without gymnasium, torch
or stable-baselines3 (``docs/architecture.md``).

Every ``import`` counts, function-local ones included (they are found in the syntax tree,
not by importing).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "bridgewalk_env"

#: layer of each unit (a top-level module or subpackage of bridgewalk_env, or ``agents``);
#: a unit may import itself and the units of lower layers only (docs/architecture.md)
LAYERS = {
    "bridgewalk_env._version": 0,
    "bridgewalk_env._numba_cache": 0,
    "bridgewalk_env.config": 1,
    "bridgewalk_env.io": 1,
    "bridgewalk_env.distributed": 1,
    "bridgewalk_env.human": 2,
    "bridgewalk_env.bridge": 2,
    "bridgewalk_env.dynamics": 3,
    "bridgewalk_env.gait": 4,
    "bridgewalk_env.control": 4,
    "bridgewalk_env.sim": 5,
    "bridgewalk_env.analysis": 6,
    "bridgewalk_env.envs": 7,
    "bridgewalk_env.experiments": 8,
    "bridgewalk_env.cli": 9,
    "bridgewalk_env": 9,  # the package root: registers the env
    "agents": 10,
}
#: the physics layers: importable without the RL stack
PHYSICS = ("human", "bridge", "dynamics", "gait", "control", "sim", "analysis", "config", "io")
RL_PACKAGES = ("gymnasium", "torch", "stable_baselines3")
MAX_LINES = 600


def _modules() -> dict[str, Path]:
    out = {}
    for base in (PKG, ROOT / "agents"):
        for p in base.rglob("*.py"):
            parts = p.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            out[name] = p
    return out


MODULES = _modules()


def _imports(name: str, path: Path) -> set[str]:
    """Project modules imported anywhere in the file (package-relative resolved)."""
    is_pkg = path.name == "__init__.py"
    package = name if is_pkg else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            for alias in node.names:
                full = f"{mod}.{alias.name}"
                found.add(full if full in MODULES else mod)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
    return {m for m in found if m in MODULES or m.split(".")[0] in ("bridgewalk_env", "agents")}


GRAPH = {name: _imports(name, path) for name, path in MODULES.items()}


def _unit(module: str) -> str:
    parts = module.split(".")
    if parts[0] == "agents":
        return "agents"
    return ".".join(parts[:2]) if len(parts) > 1 else parts[0]


def test_every_unit_has_a_layer():
    missing = sorted({_unit(m) for m in MODULES} - set(LAYERS))
    assert not missing, f"add {missing} to LAYERS here and to docs/architecture.md"


def test_layers_import_only_downwards():
    bad = []
    for mod, deps in GRAPH.items():
        u = _unit(mod)
        for dep in deps:
            v = _unit(dep)
            if v != u and LAYERS.get(v, 99) >= LAYERS[u]:
                bad.append(f"{mod} (layer {LAYERS[u]}) imports {dep} (layer {LAYERS.get(v)})")
    assert not bad, "upward or sideways imports:\n" + "\n".join(sorted(bad))


def test_analysis_never_runs_a_simulator():
    """analysis is pure NumPy on trajectories and given maps: no import of sim (a study that
    needs both lives in experiments)."""
    bad = sorted(f"{m} imports {d}" for m, deps in GRAPH.items() if _unit(m) == "bridgewalk_env.analysis"
                 for d in deps if _unit(d) == "bridgewalk_env.sim")
    assert not bad, bad


def _cycles() -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in GRAPH.get(v, ()):
            if w not in GRAPH:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10_000)
    for v in GRAPH:
        if v not in index:
            visit(v)
    return out


def test_no_import_cycles():
    assert not _cycles()


def test_the_checks_can_fail():
    """An upward import and a cycle, injected into a copy of the graph, are caught."""
    saved = {k: set(v) for k, v in GRAPH.items()}
    try:
        GRAPH["bridgewalk_env.human.body"].add("bridgewalk_env.sim.simulator")
        with pytest.raises(AssertionError, match="upward"):
            test_layers_import_only_downwards()
        assert any("bridgewalk_env.human.body" in c for c in _cycles())
    finally:
        GRAPH.clear()
        GRAPH.update(saved)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_over_600_lines(name):
    n = len(MODULES[name].read_text().splitlines())
    assert n <= MAX_LINES, f"{MODULES[name].relative_to(ROOT)} has {n} lines; split it by responsibility"


def test_physics_imports_without_the_rl_stack():
    """In a fresh interpreter where gymnasium, torch and stable-baselines3 cannot be
    imported, every physics package (and the package root) imports and a walk runs."""
    blocked = ", ".join(repr(p) for p in RL_PACKAGES)
    mods = "; ".join(f"import bridgewalk_env.{m}" for m in PHYSICS)
    code = f"""
import sys, importlib.abc
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in ({blocked},):
            raise ImportError('blocked: ' + name)
sys.meta_path.insert(0, Block())
import bridgewalk_env; {mods}
import bridgewalk_env.sim.crossing, bridgewalk_env.sim.stride_map, bridgewalk_env.experiments.floquet
from bridgewalk_env.sim.simulator import WalkSimulator
assert WalkSimulator('normal').run(2)['steps_completed'] == 2
bad = sorted(m for m in sys.modules if m.split('.')[0] in ({blocked},))
assert not bad, bad
print('ok')
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), r.stderr[-3000:]


def test_the_env_still_registers_on_import():
    code = "import gymnasium as gym, bridgewalk_env; env = gym.make('BridgeWalk-v0'); env.reset(seed=0); print('ok')"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), r.stderr[-3000:]


def test_the_map_lists_every_module_and_layer():
    """docs/architecture.md names every module once and gives each unit its layer here."""
    import re

    text = (ROOT / "docs" / "architecture.md").read_text()
    missing = [str(p.relative_to(ROOT)) for p in MODULES.values() if f"`{p.relative_to(ROOT)}`" not in text]
    assert not missing, f"add to docs/architecture.md: {missing}"
    listed = re.findall(r"^- `((?:bridgewalk_env|agents)/[\w/]+\.py)`", text, flags=re.M)
    gone = [p for p in listed if not (ROOT / p).is_file()]
    assert not gone, f"docs/architecture.md lists modules that do not exist: {gone}"
    rows = dict(re.findall(r"^\| (\d+) \| ([^|]+) \|", text, flags=re.M))
    doc_layer = {}
    for layer, units in rows.items():
        for unit in re.findall(r"`(\w+)`", units):
            doc_layer[unit] = int(layer)
    for unit, layer in LAYERS.items():
        short = unit.rpartition(".")[2] if unit != "bridgewalk_env" else None
        if short is not None:
            assert doc_layer.get(short) == layer, f"docs/architecture.md: {short} should be layer {layer}"

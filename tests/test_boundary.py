"""The one boundary: agents, behaviors and the world model never import the simulator."""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
AGENT_SIDE = ("agent", "behaviors", "world_model")


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.mark.parametrize("package", AGENT_SIDE)
def test_no_simulator_imports_in_agent_side_sources(package):
    offenders = []
    for path in sorted((ROOT / package).rglob("*.py")):
        bad = {n for n in _imports(path) if n.split(".")[0] in ("pybullet", "sim")}
        if bad:
            offenders.append(f"{path.relative_to(ROOT)}: {sorted(bad)}")
    assert not offenders, "agent-side code imports the simulator:\n" + "\n".join(offenders)


def test_importing_the_agent_loads_no_simulator():
    modules = [p.relative_to(ROOT).with_suffix("").as_posix().replace("/", ".")
               for package in AGENT_SIDE for p in (ROOT / package).rglob("*.py")]
    code = ("import sys\n" + "".join(f"import {m}\n" for m in modules) +
            "bad = sorted(m for m in sys.modules if m.split('.')[0] in ('pybullet', 'sim'))\n"
            "print(','.join(bad))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == ""

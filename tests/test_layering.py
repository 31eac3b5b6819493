"""The architecture as checks: the layers of ars_dist import only downwards, the math imports neither Ray
nor SUMO, the worker side never reaches into the driver's pool or experiments, and the type checker is
clean on both packages."""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# Each layer may import the top-level modules (config, the package's version) and the layers before it;
# the pool and the experiments also name the worker side's actor classes, to start them.
LAYERS = ("algo", "store", "pool", "experiments")
STARTS_ACTORS = ("pool", "experiments")
SIMULATOR = ("libsumo", "traci", "sumolib", "sumo")


def _imports(path: Path) -> set[str]:
    """Every module a file imports (at any depth: lazy imports inside functions count too)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return names


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "ars_dist" and parts[1] in LAYERS else None


@pytest.mark.parametrize("layer", LAYERS)
def test_a_layer_imports_only_the_layers_below_it(layer: str) -> None:
    allowed = set(LAYERS[: LAYERS.index(layer) + 1])
    bad = {f"{path.relative_to(REPO)} imports {name}"
           for path in (REPO / "ars_dist" / layer).glob("*.py") for name in _imports(path)
           if _layer(name) is not None and _layer(name) not in allowed or name == "ars_dist.cli"
           or name.split(".")[0] == "ars_workers" and layer not in STARTS_ACTORS}
    assert not bad, sorted(bad)


def test_the_driver_never_imports_the_simulator() -> None:
    bad = {f"{path.relative_to(REPO)} imports {name}" for path in (REPO / "ars_dist").rglob("*.py")
           for name in _imports(path) if name.split(".")[0] in SIMULATOR}
    assert not bad, sorted(bad)


def test_the_worker_side_does_not_reach_into_the_pool_or_the_experiments() -> None:
    bad = {f"{path.relative_to(REPO)} imports {name}" for path in (REPO / "workers").rglob("*.py")
           for name in _imports(path)
           if name.startswith(("ars_dist.pool", "ars_dist.experiments", "ars_dist.cli"))
           or name.split(".")[0] == "workers"}
    assert not bad, sorted(bad)


def test_the_math_and_the_config_load_neither_ray_nor_sumo() -> None:
    code = ("import sys, ars_dist.config, ars_dist.algo.ars, ars_dist.algo.running_stats, ars_dist.algo.policy, "
            "ars_dist.algo.mlp_policy; "
            "print(sorted(m for m in ('ray', 'libsumo', 'traci', 'torch') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd="/")
    assert out.stdout.strip() == "[]"


def test_the_package_claims_no_generic_import_name() -> None:
    code = "import importlib.util as u; print(u.find_spec('workers') is None, u.find_spec('ars_workers') is not None)"
    old_name = {f"{path.relative_to(REPO)} imports {name}" for folder in ("ars_dist", "workers", "tests")
                for path in (REPO / folder).rglob("*.py") for name in _imports(path) if name.split(".")[0] == "workers"}
    assert not old_name, sorted(old_name)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # other tests put the checkout on it for Ray
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd="/", env=env)
    assert out.stdout.split() == ["True", "True"]


@pytest.mark.skipif(shutil.which("mypy") is None and not (Path(sys.executable).parent / "mypy").exists(),
                    reason="mypy is in the test extra")
def test_mypy_is_clean_on_both_packages(tmp_path: Path) -> None:
    # `ars_workers` is the folder workers/ (a package-dir mapping mypy cannot follow): give it its name.
    (tmp_path / "ars_dist").symlink_to(REPO / "ars_dist")
    (tmp_path / "ars_workers").symlink_to(REPO / "workers")
    env = {**os.environ, "MYPYPATH": str(tmp_path)}
    proc = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(REPO / "pyproject.toml"),
                           "--cache-dir", str(tmp_path / ".mypy_cache"), "-p", "ars_dist", "-p", "ars_workers"],
                          capture_output=True, text=True, cwd=tmp_path, env=env)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert proc.stdout.startswith("Success: no issues found")

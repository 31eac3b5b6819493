"""The package as a user installs it, not as the editable checkout the other tests use: the wheel holds every
package folder, and the install line of cluster/aws.yaml (`pip install 'ars-dist @ git+URL'`) gives a tree in
which every module imports."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

from tests.helpers import REPO

IMPORT_ALL = """
import importlib, pkgutil, sys
target = sys.argv[1]
names = []
for top in ("ars_dist", "ars_workers"):
    package = importlib.import_module(top)
    assert package.__file__.startswith(target), (top, package.__file__)  # the installed copy, not the checkout
    names += [top] + [m.name for m in pkgutil.walk_packages(package.__path__, top + ".")]
for name in names:
    importlib.import_module(name)
print(len(names))
"""


def _package_folders() -> set[str]:
    """Every folder with an __init__.py under ars_dist/ and workers/, by its import name."""
    names = set()
    for folder, name in (("ars_dist", "ars_dist"), ("workers", "ars_workers")):
        for init in (REPO / folder).rglob("__init__.py"):
            parts = init.parent.relative_to(REPO / folder).parts
            names.add(".".join((name, *parts)))
    return names


def test_the_package_list_names_every_package_folder() -> None:
    listed = set(tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    assert listed == _package_folders()


def test_the_cluster_install_line_gives_a_tree_where_every_module_imports(tmp_path: Path) -> None:
    lines = (REPO / "cluster" / "aws.yaml").read_text().splitlines()
    line = next(ln for ln in lines if "pip install 'ars-dist @" in ln)
    assert "pip install 'ars-dist @ git+<your repo url>'" in line
    target = tmp_path / "site"
    # the same requirement, pointed at this repository's committed tree; dependencies come from the test venv
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target),
                           f"ars-dist @ git+file://localhost{REPO}"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    out = subprocess.run([sys.executable, "-c", IMPORT_ALL, str(target)], capture_output=True, text=True,
                         timeout=300, cwd=tmp_path, env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"})
    assert out.returncode == 0, out.stderr
    assert int(out.stdout.split()[-1]) >= 60  # every module of both packages (60 today)


def _job_upload(root: Path) -> list[Path]:
    """The files `ray job submit --working-dir root` would upload, found by Ray's own walk (.gitignore and
    .rayignore both applied)."""
    from ray._private.runtime_env.packaging import _dir_travel

    files: list[Path] = []
    _dir_travel(root, [], lambda p: files.append(p) if p.is_file() else None, include_gitignore=True)
    return files


def test_a_job_working_dir_upload_stays_far_below_the_job_apis_limit() -> None:
    # The job API refuses a request body over 100 MiB (HTTP 413); results/ alone passed that in stop 50.
    files = _job_upload(REPO)
    size = sum(p.stat().st_size for p in files)
    names = {p.relative_to(REPO).parts[0] for p in files}
    assert size < 30 * 2**20, f"{size / 2**20:.1f} MiB would be uploaded"
    assert {"ars_dist", "workers", "configs", "pyproject.toml"} <= names
    assert not names & {"results", ".git", ".venv", "runs"}

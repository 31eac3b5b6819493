"""docs/osm.md's walkthrough, run as written: an OpenStreetMap file through the wheel's netconvert to a
trained policy, evaluated against IDM and GLOSA (real SUMO, real Ray)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def walkthrough() -> list[str]:
    text = (REPO / "docs" / "osm.md").read_text()
    block = re.search(r"<!-- walkthrough -->\n```bash\n(.*?)```\n<!-- /walkthrough -->", text, re.S)
    assert block is not None, "docs/osm.md has no walkthrough block"
    return [line for line in block.group(1).splitlines() if line.strip()]


@pytest.mark.slow
def test_the_osm_walkthrough_runs_as_written(tmp_path: Path) -> None:
    lines = walkthrough()
    assert lines[0] == "cd configs/osm_example" and lines[1].startswith("netconvert --osm-files crossing.osm")
    shutil.copytree(REPO / "configs" / "osm_example", tmp_path / "configs" / "osm_example",
                    ignore=shutil.ignore_patterns("*.net.xml", "runs"))
    env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"  # the venv's netconvert
    script = "set -e\n" + "\n".join(lines) + "\n"
    proc = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    folder = tmp_path / "configs" / "osm_example"
    assert (folder / "crossing.net.xml").is_file() and '<tlLogic id="3" type="static"' in (
        folder / "crossing.net.xml").read_text()
    assert (folder / "runs" / "osm" / "policy.npz").is_file()
    rows = {line.split("|")[1].strip(" †"): line for line in proc.stdout.splitlines()
            if line.startswith("| ") and "controller" not in line}
    assert set(rows) == {"ars", "idm", "glosa"}
    for name, line in rows.items():  # 4 episodes each; the baselines' all end with the platoon across (a policy of
        cells = [c.strip() for c in line.strip("|").split("|")]  # two iterations may not: † marks it)
        assert cells[-2] == "4" and (name == "ars" or cells[-1] == "0"), line

"""The documentation: the site builds with no warning (a broken link or a page left out of the navigation
fails), every config key has a description, and the configuration page is what the schema says."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tools import config_reference

REPO = Path(__file__).resolve().parents[1]


def test_the_site_builds_strictly(tmp_path: Path) -> None:
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=REPO, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "site" / "configuration" / "index.html").is_file()


def test_a_broken_link_fails_the_build(tmp_path: Path) -> None:
    docs = tmp_path / "docs"
    docs.mkdir()
    (docs / "index.md").write_text("# x\n\nSee [the missing page](missing.md).\n")
    (tmp_path / "mkdocs.yml").write_text((REPO / "mkdocs.yml").read_text().split("\nnav:")[0] + "\n")
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode != 0 and "missing.md" in proc.stdout + proc.stderr


def test_every_config_key_has_a_description() -> None:
    assert config_reference.missing_descriptions() == []
    keys = [key for key, _field, _model in config_reference.fields()]
    assert len(keys) >= 114 and "scenario.corridor.signals[].offset" in keys and "workers.prewarmed_states" in keys


def test_the_configuration_page_is_generated_from_the_schema() -> None:
    text = (REPO / "docs" / "configuration.md").read_text()
    block = config_reference.BLOCK.search(text)
    assert block is not None and block.group(2) == config_reference.render(), (
        "docs/configuration.md is stale: run `python -m tools.config_reference docs/configuration.md --write`")
    assert "| `baselines.glosa_min_speed` | float | `4.0` | > 0, ≤ 70 | GLOSA never advises slower" in text


def test_the_readme_is_the_front_door() -> None:
    lines = (REPO / "README.md").read_text().splitlines()
    assert len(lines) <= 300
    for page in sorted((REPO / "docs").glob("*.md")):
        if page.name != "index.md":
            assert f"(docs/{page.name})" in "\n".join(lines), f"the README does not link docs/{page.name}"

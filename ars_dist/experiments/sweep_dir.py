"""A sweep's folder: cells/<id>/run/ (the training) and cells/<id>/result.json (its evaluation, which a
re-run skips), then the tables (results.json, .csv, .md) and provenance.json. A published copy under
results/ keeps each cell's config.yaml, policy.npz and result.json flat in cells/<id>/."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

from ars_dist.config import ConfigError, load
from ars_dist.errors import BadInput
from ars_dist.experiments.sweep_grid import Sweep
from ars_dist.store.out_paths import writable_folder
from ars_dist.store.run_files import CONFIG_FILE, INPUTS_FILE, POLICY_FILE, RunFileError


@dataclass(frozen=True)
class SweepDir:
    path: Path

    TABLES: ClassVar[tuple[str, ...]] = ("results.json", "results.csv", "results.md", "provenance.json")
    # everything a sweep writes: a folder holding anything else is someone else's
    WRITTEN: ClassVar[frozenset[str]] = frozenset({"cells", "report", ".lock", *TABLES})

    @property
    def results_file(self) -> Path:
        return self.path / "results.json"

    def cell(self, cell_id: str) -> Path:
        return self.path / "cells" / cell_id

    def holds_results(self) -> bool:
        """A finished (or published) sweep, as opposed to a run folder."""
        return self.results_file.exists() and (self.path / "cells").is_dir()

    def may_write(self) -> bool:
        """A folder a sweep may write: missing, empty, or one a sweep wrote (its cells/ and tables only)."""
        if not self.path.exists():
            return True
        names = {p.name for p in self.path.iterdir()
                 if not (p.name.startswith(".") and p.name.endswith(".tmp"))} - {".lock"}
        return not names or ("cells" in names and names <= self.WRITTEN)

    def check_writable(self, what: str) -> None:
        """BadInput unless a sweep may write this folder (see may_write)."""
        writable_folder(self.path, what)
        if not self.may_write():
            raise BadInput(f"{what} {self.path} holds files that are not a sweep's (no cells/): choose another folder")

    def results(self) -> dict[str, Any]:
        """results.json, with at least one cell: RunFileError naming the file otherwise."""
        try:
            doc = json.loads(self.results_file.read_text())
            cells = [c["cell"] for c in doc["cells"]]
        except (OSError, ValueError, KeyError, TypeError):
            raise RunFileError(f"{self.results_file} is not a sweep's results file") from None
        if not cells:
            raise RunFileError(f"{self.results_file} lists no cells")
        return doc

    def cell_policy(self, cell_id: str) -> Path:
        """A cell's policy: its run directory in the sweep's own folder, its policy.npz once published."""
        run = self.cell(cell_id) / "run"
        return run if run.is_dir() else self.cell(cell_id) / POLICY_FILE

    def finished_cells(self, sweep: Sweep) -> int:
        """How many cells a re-run will skip; refuses results made with another config (e.g. another --set)."""
        done = 0
        for cell in sweep.cells:
            path = self.cell(cell.cell_id) / "result.json"
            if path.exists():
                try:
                    sha = json.loads(path.read_text()).get("config_sha256")
                    # The run's config.yaml read by this version: a field added since (with its default)
                    # does not make an old cell look different; a scenario file gone with the clone that
                    # trained it (a cell prefilled from results/) is named by the digest the run pinned.
                    saved = path.parent / "run" / CONFIG_FILE
                    sha = load(saved).sha256(_pinned(path.parent / "run" / INPUTS_FILE)) if saved.exists() else sha
                except ConfigError as err:  # its config.yaml no longer loads: say why, not just "unreadable"
                    raise ConfigError(f"finished cell {cell.cell_id}: {err}; remove the cell to train it again"
                                      ) from None
                except (OSError, ValueError):
                    raise ConfigError(f"{path} is unreadable; remove it to train that cell again") from None
                if sha != cell.config.sha256():
                    raise ConfigError(f"{path} was made with another config than this sweep's cell {cell.cell_id}; "
                                      "use another --out or remove it")
                done += 1
        return done


def _pinned(path: Path) -> dict[str, str] | None:
    """A run's inputs.json (the digests of the files it read), None when it has none; damaged: named."""
    if not path.exists():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        raise ConfigError(f"{path} is damaged (not JSON); remove the cell to train it again") from None

"""Where a command will write, checked before anything starts: a folder it can create, a file it can
replace, and never a file the same command reads."""

from __future__ import annotations

import os
from pathlib import Path

from ars_dist.errors import BadInput
from ars_dist.store.run_files import CONFIG_FILE, METRICS_FILE, POLICY_BEST_FILE, POLICY_FILE, START_EVAL_FILE


def writable_folder(folder: Path, what: str) -> None:
    """BadInput when `folder` cannot become a directory we write."""
    if folder.exists() and not folder.is_dir():
        raise BadInput(f"{what} {folder} is a file, not a directory")
    existing = next((p for p in [folder, *folder.parents] if p.exists()), Path("."))
    if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
        raise BadInput(f"{what} {folder}: {existing} is not a writable directory")


def writable_file(path: Path, what: str) -> None:
    if path.is_dir():
        raise BadInput(f"{what} {path} is a directory, not a file")
    if not path.parent.is_dir():
        raise BadInput(f"{what}: directory {path.parent} does not exist")
    if not os.access(path.parent, os.W_OK | os.X_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise BadInput(f"{what} {path}: not writable")


def not_a_file_read(out: Path, sources: list[Path]) -> None:
    """`--json` may write beside a run (the main job's `runs/quickstart/eval.json`), never over a file the
    command reads or the run keeps: its policy, config, metrics or checkpoints."""
    out = out.resolve()
    for source in sources:
        source = source.resolve()
        run_files = (POLICY_FILE, POLICY_BEST_FILE, CONFIG_FILE, METRICS_FILE, START_EVAL_FILE)
        kept = {source / n for n in run_files} if source.is_dir() else {source}
        if out in kept or (source.is_dir() and (source / "checkpoints") in out.parents):
            what = f"{out.name} of the run {source}" if source.is_dir() else "the policy file"
            raise BadInput(f"--json {out} would overwrite {what} this command reads; write the evaluation elsewhere")

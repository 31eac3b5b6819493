"""Copy a finished sweep's small files into `results/NAME`, all or nothing.

`python -m tools.publish SWEEP_DIR results/NAME`: tables, provenance, each cell's resolved
config, result (with its own provenance), file digests (inputs.json) and final policy (and best, where it
has one), the report figures — no checkpoints, no MCAP.
`python -m tools.publish --retable results/NAME…`: rewrite published tables (results.json's rows, .csv, .md)
from their cells with the current statistics, the cells untouched (publish does it on every copy).
`python -m tools.publish --bank SWEEP_DIR cluster/background/banked/NAME`: the same files of each cell that
has finished, for a sweep that has not: a machine that does not outlive its session keeps (commits) what its
sweep finished, and the queue's `prefill` puts those cells back, so the next session runs only the rest. A cell
cut mid-training is banked as `cut/ID` (its run's files and newest checkpoint, as `--bank-run`); `prefill` puts
it back as the cell's run folder, which the sweep resumes from that checkpoint to the same θ.
The copy is assembled in a hidden sibling folder and exchanged with the previous one in one atomic step, so
an interrupted publish leaves the previous `results/NAME` as it was (the README's tables are checked
against it).
`python -m tools.publish --bank-run RUN_DIR cluster/background/banked/NAME`: a training cut short (a Humanoid
seed takes longer than a session): its files and its newest checkpoint only, so the next session's
`ars-dist train --resume` on the copy continues it to the same θ.
"""

from __future__ import annotations

import ctypes
import errno
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from ars_dist.experiments.sweep_dir import SweepDir
from ars_dist.experiments.sweep_run import cells_summary
from ars_dist.experiments.sweep_tables import rebuild_tables
from ars_dist.store import checkpoints

CELL_FILES = ("run/config.yaml", "run/policy.npz", "run/policy_best.npz", "run/inputs.json", "result.json")


def publish(sweep_dir: Path, dest: Path) -> None:
    missing = [name for name in SweepDir.TABLES if not (sweep_dir / name).is_file()]
    if missing:
        raise FileNotFoundError(f"{sweep_dir} is not a finished sweep: no {', '.join(missing)}")
    dest.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", dir=dest.parent))
    try:
        if dest.is_dir():  # a republish adds and replaces files; what only the earlier one had stays
            shutil.copytree(dest, staging, dirs_exist_ok=True)
        _copy(sweep_dir, staging)
        rebuild_tables(staging)  # a sweep run at an older commit: its tables with the current statistics
        _swap_in(staging, dest)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


def _copy(sweep_dir: Path, out: Path) -> None:
    for name in SweepDir.TABLES:
        shutil.copy2(sweep_dir / name, out / name)
    prov = json.loads((out / "provenance.json").read_text())
    if "cells_wall_s" not in prov:  # written by a version before sweeps summed their cells' walls
        prov.update(cells_summary(json.loads((out / "results.json").read_text())["cells"]))
        (out / "provenance.json").write_text(json.dumps(prov, indent=1) + "\n")
    for cell in sorted((sweep_dir / "cells").iterdir()):
        (out / "cells" / cell.name).mkdir(parents=True, exist_ok=True)
        for source in (cell / name for name in CELL_FILES):
            if source.exists():
                shutil.copy2(source, out / "cells" / cell.name / source.name)
    pngs = sorted((sweep_dir / "report").glob("*.png")) if (sweep_dir / "report").is_dir() else []
    for png in pngs:
        (out / "report").mkdir(exist_ok=True)
        shutil.copy2(png, out / "report" / png.name)


def bank(sweep_dir: Path, dest: Path) -> list[str]:
    """Copy each finished cell of a (possibly unfinished) sweep to `dest/cells/ID`, each cell whole or not at
    all (staged beside it, then renamed); cells already banked stay as they are. Each cell cut mid-training
    with a checkpoint goes to `dest/cut/ID` (replacing an older cut of it), and leaves it once it is banked
    finished. The names banked now (a cut one as `ID at ckpt-N`)."""
    cells = sweep_dir / "cells"
    if not cells.is_dir():
        raise FileNotFoundError(f"{sweep_dir} is not a sweep folder: no cells/")
    banked = []
    for cell in sorted(c for c in cells.iterdir() if c.is_dir()):
        finished = (cell / "result.json").is_file() and (cell / "run/policy.npz").is_file()
        if finished:
            if _bank_cell(cell, dest / "cells" / cell.name):
                banked.append(cell.name)
            shutil.rmtree(dest / "cut" / cell.name, ignore_errors=True)  # superseded by the finished cell
        elif _has_checkpoint(cell / "run"):
            banked.append(f"{cell.name} at {bank_run(cell / 'run', dest / 'cut' / cell.name)}")
    return banked


def _has_checkpoint(run_dir: Path) -> bool:
    try:
        return checkpoints.latest(run_dir).path is not None
    except checkpoints.CheckpointError:
        return False


def _bank_cell(cell: Path, target: Path) -> bool:
    """The finished cell's files to `target`, whole or not at all; False when it is banked already."""
    if target.exists():
        return False
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{cell.name}.", dir=target.parent))
    try:
        for source in (cell / name for name in CELL_FILES):
            if source.exists():
                shutil.copy2(source, staging / source.name)
        staging.chmod(0o755)
        staging.rename(target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return True


def bank_run(run_dir: Path, dest: Path) -> str:
    """Copy a training's folder to `dest` with only its newest checkpoint (what `--resume` reads), replacing
    an earlier bank of it in one step. The checkpoint banked."""
    try:
        newest = checkpoints.latest(run_dir)
    except checkpoints.CheckpointError as exc:  # not a run folder, or cut before its first checkpoint
        raise FileNotFoundError(f"nothing to bank: {exc}") from exc
    if newest.path is None:
        raise FileNotFoundError(f"nothing to bank: {run_dir}'s newest checkpoint has no folder")
    dest.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", dir=dest.parent))
    try:
        for source in run_dir.iterdir():
            if source.is_file() and not source.name.startswith("."):  # no lock, no half-written temp file
                shutil.copy2(source, staging / source.name)
        shutil.copytree(newest.path, staging / newest.path.relative_to(run_dir))
        _swap_in(staging, dest)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return newest.path.name


def _swap_in(staging: Path, dest: Path) -> None:
    """Put the finished copy in place of `dest`: one atomic exchange where the kernel offers it, so a
    crash leaves either the old or the new folder at `dest`, never neither."""
    staging.chmod(0o755)  # mkdtemp makes it private; a results folder is as readable as its siblings
    if not dest.exists():
        staging.rename(dest)
        return
    if exchange(staging, dest):
        shutil.rmtree(staging)  # now the previous copy
        return
    old = dest.with_name(f".{dest.name}.old")  # no exchange (not Linux, or the filesystem refuses it)
    shutil.rmtree(old, ignore_errors=True)
    dest.rename(old)
    staging.rename(dest)
    shutil.rmtree(old)


def exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux renameat2 with RENAME_EXCHANGE); False where that is not offered."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):  # a C library without it (glibc < 2.28)
        return False
    at_fdcwd, rename_exchange = -100, 2
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP):  # the filesystem or kernel cannot exchange
        return False
    raise OSError(err, f"cannot put {a} in place of {b}: {os.strerror(err)}")


def retable(folders: list[Path]) -> int:
    """--retable: each folder's tables rebuilt in place; a folder that is not a sweep's is named, exit 2."""
    if not folders:
        print("usage: python -m tools.publish --retable results/NAME…", file=sys.stderr)
        return 2
    bad = [f for f in folders if not (f / "results.json").is_file()]
    if bad:
        print(f"error: {bad[0]} holds no results.json (not a sweep's folder)", file=sys.stderr)
        return 2
    for folder in folders:
        try:
            print(f"{folder}: {'rebuilt' if rebuild_tables(folder) else 'already current'}")
        except (OSError, ValueError, KeyError) as exc:
            print(f"error: {folder}/results.json: {exc}", file=sys.stderr)
            return 2
    return 0


def main(argv: list[str] | None = None) -> int:
    args = list(argv if argv is not None else sys.argv[1:])
    banking, retabling, run = args[:1] == ["--bank"], args[:1] == ["--retable"], args[:1] == ["--bank-run"]
    args = args[1:] if banking or retabling or run else args
    if retabling:
        return retable([Path(a) for a in args])
    if len(args) != 2:
        print("usage: python -m tools.publish [--bank] SWEEP_DIR results/NAME | --bank-run RUN_DIR DEST | "
              "--retable results/NAME…", file=sys.stderr)
        return 2
    try:
        if run:
            print(f"banked {args[0]} at {bank_run(Path(args[0]), Path(args[1]))} in {args[1]}")
        elif banking:
            print(f"banked {', '.join(bank(Path(args[0]), Path(args[1]))) or 'no new cell'} in {args[1]}")
        else:
            publish(Path(args[0]), Path(args[1]))
    except (OSError, ValueError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

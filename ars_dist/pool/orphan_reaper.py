"""Stop the local Ray processes a driver started once that driver is gone, even after a SIGKILL.

Ray's GCS, raylet and workers follow a dead driver within seconds, but its dashboard and runtime-env
agents linger about a minute. `ray_session` starts this watchdog (its own session, so the driver's
death does not take it along) with the PIDs and start times of the processes the driver started; when
the driver's PID is gone it sends SIGTERM, then SIGKILL, to those still running — only those, checked
by start time so that a reused PID is never touched.

Run as: python -m ars_dist.pool.orphan_reaper DRIVER_PID:START_TICKS PID:START_TICKS ...
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

POLL_S = 0.5
GRACE_S = 2.0


def start_ticks(pid: int) -> int | None:
    """The process's start time in clock ticks since boot (field 22 of /proc/PID/stat), or None."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = stat[stat.rindex(")") + 2:].split()  # after the command name, which may contain spaces
    return int(fields[19]) if fields[0] != "Z" else None


def descendants(root: int) -> list[int]:
    """PIDs of every living descendant of `root` (from /proc)."""
    parents: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        parents.setdefault(ppid, []).append(int(entry.name))
    out, frontier = [], [root]
    while frontier:
        for child in parents.get(frontier.pop(), []):
            out.append(child)
            frontier.append(child)
    return out


def _still_ours(pid: int, ticks: int) -> bool:
    return start_ticks(pid) == ticks


def watch(driver: tuple[int, int], processes: dict[int, int]) -> None:
    while _still_ours(*driver):
        time.sleep(POLL_S)
    for sig in (signal.SIGTERM, signal.SIGKILL):
        alive = [pid for pid, ticks in processes.items() if _still_ours(pid, ticks)]
        if not alive:
            return
        for pid in alive:
            try:
                os.kill(pid, sig)
            except OSError:
                pass
        time.sleep(GRACE_S)


def main(argv: list[str]) -> int:
    pairs = [(int(pid), int(pgid)) for pid, pgid in (item.split(":") for item in argv)]
    watch(pairs[0], dict(pairs[1:]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

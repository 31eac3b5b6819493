"""One writer per run or sweep folder: an exclusive `flock` on `<folder>/.lock`.

The kernel drops the lock when its holder dies (even by SIGKILL), so a stale lock file of a dead
process is simply taken over; the file only says who holds it (PID, host) for the refusal message.
"""

from __future__ import annotations

import fcntl
import os
import socket
from pathlib import Path

from ars_dist.errors import BadInput

LOCK_FILE = ".lock"


class FolderBusy(BadInput):
    """Another live process writes this folder."""


class FolderLock:
    """Held from `acquire` to `release` (or process exit). A folder created by `acquire` and left
    holding nothing but the lock file is removed again on `release(discard_empty=True)`."""

    def __init__(self, folder: Path):
        self.folder = folder
        self._fd: int | None = None
        self._created = False

    def acquire(self) -> FolderLock:
        self._created = not self.folder.exists()
        self.folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.folder / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 200, 0).decode(errors="replace").strip() or "another process"
            os.close(fd)
            raise FolderBusy(f"{self.folder} is being written by {holder}; wait for it to finish "
                             "or use another folder") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"PID {os.getpid()} on host {socket.gethostname()}\n".encode(), 0)
        self._fd = fd
        return self

    def release(self, discard_empty: bool = False) -> None:
        if self._fd is None:
            return
        if discard_empty and self._created and [p.name for p in self.folder.iterdir()] == [LOCK_FILE]:
            (self.folder / LOCK_FILE).unlink()  # nothing of ours was written: leave no trace
            self.folder.rmdir()
        os.close(self._fd)  # closing the descriptor drops the flock
        self._fd = None


def is_only_lock(folder: Path) -> bool:
    """True when the folder is missing, empty, or holds only a lock file (a fresh run may start there)."""
    return not folder.exists() or all(p.name == LOCK_FILE for p in folder.iterdir())


_HELD: list[FolderLock] = []


def hold(folder: Path, what: str) -> None:
    """Become the only writer of `folder` until `release_held` (the command's end); `what` names the flag
    in the refusal when the folder cannot be written."""
    try:
        _HELD.append(FolderLock(folder).acquire())
    except FolderBusy:
        raise
    except OSError as err:
        raise BadInput(f"{what} {folder}: cannot write there ({err.strerror or err})") from None


def release_held() -> None:
    while _HELD:
        _HELD.pop().release(discard_empty=True)

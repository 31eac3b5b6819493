"""Start a private local Ray, or connect to an existing cluster, with a fast failure for bad addresses."""

from __future__ import annotations

import logging
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any

from ars_dist.errors import BadInput

log = logging.getLogger(__name__)

LOCAL_OBJECT_STORE_BYTES = 256 * 1024**2
PROBE_TIMEOUT_S = 5.0


class Terminated(KeyboardInterrupt):
    """SIGTERM, handled like Ctrl-C: the same clean-up paths run (a KeyboardInterrupt subclass)."""


# Set on SIGTERM: a signal sent to the whole process group kills the actors and Ray's own processes at the
# same moment, and the threads still dispatching (a sweep's cells) must stop, not re-issue their tasks.
TERMINATING = threading.Event()


def _raise_terminated(_signum: int, _frame: object) -> None:
    TERMINATING.set()
    raise Terminated()


def handle_sigterm() -> Any:
    """Turn SIGTERM into `Terminated` (returns the previous handler). Called again after `ray.init`,
    whose C++ core installs its own handler (a stack dump, exit 15) over ours."""
    if threading.current_thread() is not threading.main_thread():
        return signal.getsignal(signal.SIGTERM)
    _watch_signals()
    return signal.signal(signal.SIGTERM, _raise_terminated)


# Python runs a signal's handler in the main thread only, and only once that thread runs Python again:
# when the kernel hands the signal to one of Ray's threads, or the main thread waits for the GIL, a sweep's
# thread can see its actors die of the same SIGTERM first and re-issue their tasks to the dying raylet,
# which ends the process in Ray's core (_Exit(1), no message) instead of with 143. Python's C-level handler
# writes the signal's number to the wakeup fd at once, from whatever thread it lands in; `terminating()`
# reads it, so every thread knows the moment the signal arrives.
_wakeup_read: int | None = None


def _watch_signals() -> None:
    global _wakeup_read
    if _wakeup_read is not None:
        return
    read, write = os.pipe2(os.O_NONBLOCK | os.O_CLOEXEC)
    previous = signal.set_wakeup_fd(write, warn_on_full_buffer=False)
    if previous != -1:  # someone else's (an asyncio loop's): theirs stays, the handler alone tells us
        signal.set_wakeup_fd(previous)
        os.close(read)
        os.close(write)
        return
    _wakeup_read = read


def terminating() -> bool:
    """A SIGTERM has reached this process (its handler may not have run yet); safe from any thread."""
    if not TERMINATING.is_set() and _wakeup_read is not None:
        try:
            landed = os.read(_wakeup_read, 4096)
        except (BlockingIOError, OSError):
            landed = b""
        if signal.SIGTERM in landed:  # other signals' bytes (SIGINT) are left to their own handlers
            TERMINATING.set()
    return TERMINATING.is_set()


class ClusterUnreachable(BadInput):
    """`--address` names no reachable Ray cluster."""


def _probe(address: str) -> None:
    """Fail in seconds, not minutes, when a host:port address has nothing listening."""
    target = address.split("://", 1)[-1]
    host, sep, port = target.rpartition(":")
    if not sep or not port.isdigit():
        return
    try:
        with socket.create_connection((host or "127.0.0.1", int(port)), timeout=PROBE_TIMEOUT_S):
            pass
    except (OSError, OverflowError, ValueError) as err:
        reason = getattr(err, "strerror", None) or err
        raise ClusterUnreachable(f"--address {address}: no Ray cluster reachable ({reason})") from None
    if not _answers_grpc(host or "127.0.0.1", int(port)):
        raise ClusterUnreachable(f"--address {address}: something listens there but it is not a Ray cluster (no gRPC "
                                 f"server answered within {PROBE_TIMEOUT_S:g} s; an HTTP or SSH port?)")


def _answers_grpc(host: str, port: int) -> bool:
    """Whether the listener completes a gRPC (HTTP/2) handshake, as Ray's GCS and its client server do: an
    HTTP/1 web server or an SSH daemon does not, and `ray.init` would otherwise retry it for minutes."""
    import grpc

    channel = grpc.insecure_channel(f"{host}:{port}")
    try:
        grpc.channel_ready_future(channel).result(timeout=PROBE_TIMEOUT_S)
        return True
    except grpc.FutureTimeoutError:
        return False
    finally:
        channel.close()


def resolve(address: str) -> str:
    """`auto` (and RAY_ADDRESS behind it) → the host:port Ray itself would pick, so it can be probed
    first; a Ray client address (ray://…) or an explicit host:port is returned as given."""
    if address != "auto":
        return address
    from ray._private import services  # Ray's own lookup: RAY_ADDRESS, then the latest local cluster

    try:
        resolved = services.canonicalize_bootstrap_address(address)
    except (ConnectionError, ValueError, RuntimeError) as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise ClusterUnreachable(f"--address auto: no Ray cluster found ({first})") from None
    if not resolved:
        raise ClusterUnreachable("--address auto: no Ray cluster found (RAY_ADDRESS unset, no local cluster running)")
    return resolved


def check(address: str | None) -> None:
    """Resolve and probe an address without connecting (for checks before anything is written)."""
    if address is None:
        return
    resolved = resolve(address)
    try:
        _probe(resolved)
    except ClusterUnreachable as err:
        if resolved == address:
            raise
        env = os.environ.get("RAY_ADDRESS")
        source = f"RAY_ADDRESS={env}" if env else "the latest local cluster"
        raise ClusterUnreachable(f"--address {address} ({source} → {resolved}): "
                                 f"{str(err).split(': ', 1)[1]}") from None


class BusyMachine(RuntimeError):
    """The local Ray did not start in time, twice: the machine is too loaded (exit 1, with the remedy)."""


STARTUP_TIMEOUT_TEXT = "timed out during startup"  # Ray's own words when its raylet misses its 30 s
STARTUP_RETRY_PAUSE_S = 10.0


def _init_local(num_cpus: int) -> None:
    """`ray.init` of a private local Ray; on a loaded machine its raylet can miss Ray's fixed 30 s start
    window, so that one failure is retried once after a pause before it is reported as BusyMachine."""
    import time

    import ray

    for attempt in (1, 2):
        try:
            ray.init(address="local", num_cpus=num_cpus, include_dashboard=False,
                     object_store_memory=LOCAL_OBJECT_STORE_BYTES, log_to_driver=True)
            return
        except Exception as err:  # noqa: BLE001 — Ray raises a bare Exception for this one
            if STARTUP_TIMEOUT_TEXT not in str(err):
                raise
            ray.shutdown()
            if attempt == 2:
                load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
                raise BusyMachine(f"the local Ray did not start within its 30 s window twice (load average {load:.1f} "
                                  f"on {os.cpu_count()} cores): the machine is too busy; run fewer jobs at once or "
                                  "pass --workers 1") from None
            log.warning("the local Ray timed out during startup (a loaded machine?); retrying once in %.0f s",
                        STARTUP_RETRY_PAUSE_S)
            time.sleep(STARTUP_RETRY_PAUSE_S)


def start(address: str | None, num_cpus: int) -> None:
    """`address=None`: a local Ray with `num_cpus` CPUs that ignores RAY_ADDRESS and stale cluster files."""
    import ray

    if ray.is_initialized():
        return
    if address is None:
        _init_local(num_cpus)
        handle_sigterm()
        global _local_session_dir
        _local_session_dir = _session_dir()
        _start_orphan_reaper()
        return
    check(address)
    address = resolve(address)
    try:
        ray.init(address=address, log_to_driver=True)
        handle_sigterm()
    except (ConnectionError, RuntimeError, ValueError) as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise ClusterUnreachable(f"--address {address}: cannot connect to Ray ({first})") from None


_local_session_dir: Path | None = None


def _start_orphan_reaper() -> None:
    """A watchdog that stops this driver's local Ray processes if the driver dies without stopping
    them (SIGKILL): see orphan_reaper. Linux only (it reads /proc)."""
    from ars_dist.pool import orphan_reaper

    me = os.getpid()
    mine = orphan_reaper.start_ticks(me)
    if mine is None:
        return
    ours = [f"{pid}:{t}" for pid in orphan_reaper.descendants(me) if (t := orphan_reaper.start_ticks(pid))]
    subprocess.Popen([sys.executable, "-m", "ars_dist.pool.orphan_reaper", f"{me}:{mine}", *ours],
                     start_new_session=True, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                     stderr=subprocess.DEVNULL, close_fds=True)


def _session_dir() -> Path | None:
    try:
        from ray._private import worker  # the session folder of the node this driver started

        return Path(worker._global_node.get_session_dir_path())
    except (ImportError, AttributeError):
        return None


def stop(keep_logs: bool = False) -> None:
    """Shut Ray down; the session folder of a local Ray we started (its logs, sockets) is removed
    unless `keep_logs` (a failed command's logs are worth reading)."""
    import ray

    global _local_session_dir
    if ray.is_initialized():
        ray.shutdown()
    session, _local_session_dir = _local_session_dir, None
    if session is None or keep_logs or not session.name.startswith("session_"):
        return
    shutil.rmtree(session, ignore_errors=True)
    latest = session.parent / "session_latest"
    if latest.is_symlink() and Path(os.readlink(latest)).name == session.name:
        latest.unlink(missing_ok=True)

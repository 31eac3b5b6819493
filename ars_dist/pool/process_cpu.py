"""CPU seconds of this driver's processes (itself, Ray's daemons, the actors), read from Linux's /proc, by
role: what each Ray process costs while the rollouts run. Empty where /proc is missing."""

from __future__ import annotations

import os
from pathlib import Path

from ars_dist.pool.orphan_reaper import descendants

ROLES = (  # the first pattern found in a process's command line names its role
    ("ray::RolloutWorker", "rollout workers"), ("ray::SimBench", "bench actor"),
    ("ray::DashboardAgent", "dashboard agent"), ("dashboard/agent.py", "dashboard agent"),
    ("ray::RuntimeEnvAgent", "runtime-env agent"), ("runtime_env/agent", "runtime-env agent"),
    ("dashboard/dashboard.py", "dashboard head"), ("log_monitor.py", "log monitor"),
    ("autoscaler/_private/monitor.py", "autoscaler monitor"), ("gcs_server", "GCS"), ("raylet", "raylet"),
    ("orphan_reaper", "orphan reaper"), ("ray::", "other Ray workers"),
)


def _cpu_s(pid: int) -> float | None:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime
    except (OSError, IndexError, ValueError):
        return None


def _role(pid: int) -> str:
    if pid == os.getpid():
        return "driver"
    try:
        argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    except OSError:
        return "other"
    # the program and its first two arguments: the raylet's later arguments name the agents it starts
    command = " ".join(a.decode(errors="replace") for a in argv[:3])
    return next((role for pattern, role in ROLES if pattern in command), "other")


def snapshot() -> dict[int, tuple[str, float]]:
    """pid → (role, CPU seconds so far) for this process and every descendant."""
    out = {}
    for pid in [os.getpid(), *descendants(os.getpid())]:
        cpu = _cpu_s(pid)
        if cpu is not None:
            out[pid] = (_role(pid), cpu)
    return out


def by_role(before: dict[int, tuple[str, float]], after: dict[int, tuple[str, float]]) -> dict[str, float]:
    """CPU seconds spent between two snapshots, summed per role (processes alive at both)."""
    spent: dict[str, float] = {}
    for pid, (role, cpu) in after.items():
        if pid in before:
            spent[role] = spent.get(role, 0.0) + cpu - before[pid][1]
    return dict(sorted(spent.items(), key=lambda item: -item[1]))

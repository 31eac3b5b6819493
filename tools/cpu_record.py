"""CPU time of a training, iteration by iteration, across interruptions (issue 35's CPU-minutes record).

    python -m tools.cpu_record --metrics RUN/metrics.jsonl --log RUN.cpu.jsonl -- ars-dist train CONFIG --out RUN
    python -m tools.cpu_record --summary RUN.cpu.jsonl --metrics RUN/metrics.jsonl [--target 6000]
        [--project-episodes 142600] [--publish results/NAME/seed=N]

Runs the command and samples the user + system CPU time of its whole process tree (the driver, Ray's own
daemons and its worker actors) from /proc once a second. Each time the run's metrics.jsonl gains a row it
appends one line to the log: that iteration, the CPU seconds and wall seconds since the previous line of
this invocation (a segment), and the segment's number. The log is only appended to, so a run resumed after
an interruption (`ars-dist train … --resume` under a second cpu_record) adds a segment; the iterations the
resume re-does are counted once, at their last record, and the CPU spent on the ones a crash lost is
reported apart. The start-up of each segment (Ray, the workers) is in its first iteration's record. A process
is read while it lives: one that exits within a second of its last CPU use loses that second (a training's
processes, Ray's daemons and actors, live as long as the run).

Mania et al. (2018) count CPU-minutes as wall-clock × CPUs (Humanoid-v1 to 6000: a median 21 minutes on 48
CPUs); the summary gives both this CPU time and wall × the CPUs it ran on. A run short of its target gets a
projection (`--project-episodes`: the CPU-minutes if it reached it after that many episodes, a bracket over
how long its episodes will be), and `--publish` writes the record with its provenance as a results folder.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

TICK = os.sysconf("SC_CLK_TCK")


def tree_cpu_s(root: int, seen: dict[tuple[int, int], float]) -> float:
    """User + system CPU seconds of `root` and its living descendants, each process (pid, start time) at the
    most it was seen using, so a process that exits keeps its last reading in `seen`."""
    from ars_dist.pool.orphan_reaper import descendants

    for pid in [root, *descendants(root)]:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        utime, stime, start = int(fields[11]), int(fields[12]), int(fields[19])  # stat fields 14, 15, 22
        key = (pid, start)
        seen[key] = max(seen.get(key, 0.0), (utime + stime) / TICK)
    return sum(seen.values())


def _rows(metrics: Path) -> list[dict[str, Any]]:
    if not metrics.is_file():
        return []
    text = metrics.read_text()
    return [json.loads(line) for line in text[:text.rfind("\n") + 1].splitlines()]


def record(cmd: list[str], metrics: Path, log: Path, every_s: float = 1.0) -> int:
    """Run `cmd`, appending a line to `log` per new metrics row; its exit code."""
    lines = log.read_text().splitlines() if log.is_file() else []
    segment = 1 + max((json.loads(line)["segment"] for line in lines), default=0)
    known = len(_rows(metrics))  # rows of an earlier segment (a resume may drop some of them first)
    seen: dict[tuple[int, int], float] = {}
    proc = subprocess.Popen(cmd)
    cpu_at, wall_at, t0 = 0.0, 0.0, time.perf_counter()

    def note(final: bool) -> None:
        nonlocal known, cpu_at, wall_at
        rows = _rows(metrics)
        if len(rows) < known:  # the resume truncated the rows past its checkpoint
            known = len(rows)
        if len(rows) == known and not final:
            return
        cpu, wall = tree_cpu_s(proc.pid, seen), time.perf_counter() - t0
        with log.open("a") as out:
            for row in rows[known:] or [{"iteration": None}]:  # None: CPU after the last row (the shutdown)
                out.write(json.dumps({"segment": segment, "iteration": row["iteration"],
                                      "cpu_s": round(cpu - cpu_at, 3), "wall_s": round(wall - wall_at, 3)}) + "\n")
                cpu_at, wall_at = cpu, wall  # several rows in one sample: the first carries the sample's CPU
        known = len(rows)

    while proc.poll() is None:
        time.sleep(every_s)
        if proc.poll() is None:
            tree_cpu_s(proc.pid, seen)
            note(final=False)
    note(final=True)
    return proc.returncode


def summary(log: Path, metrics: Path, target: float | None, cpus: int, project_episodes: int | None = None,
            max_steps: int = 1000, tail: int = 5) -> dict[str, Any]:
    """CPU and wall seconds to each counted iteration (the last record of each), to the first evaluation
    reaching `target`, and what re-done or lost iterations cost; with `project_episodes`, what the run would
    cost if it reached `target` after that many training episodes (`projection`)."""
    records = [json.loads(line) for line in log.read_text().splitlines()]
    rows = _rows(metrics)
    last: dict[int, dict[str, Any]] = {}
    for r in records:
        if r["iteration"] is not None:
            last[r["iteration"]] = r
    kept = [last[row["iteration"]] for row in rows if row["iteration"] in last]
    cpu = sum(r["cpu_s"] for r in kept)
    wall = sum(r["wall_s"] for r in kept)
    hit = next((row["iteration"] for row in rows
                if target is not None and row.get("eval_return") is not None and row["eval_return"] >= target), None)
    upto = [r for r in kept if hit is not None and r["iteration"] <= hit]
    out = {"iterations": len(kept), "iterations_without_record": len(rows) - len(kept),  # trained outside it
           "cpu_s": round(cpu, 1), "wall_s": round(wall, 1),
           "segments": len({r["segment"] for r in records}),
           "cpu_s_not_counted": round(sum(r["cpu_s"] for r in records) - cpu, 1),
           "target": target, "target_iteration": hit}
    if hit is not None:
        out |= {"cpu_minutes_to_target": round(sum(r["cpu_s"] for r in upto) / 60, 1),
                "wall_minutes_to_target": round(sum(r["wall_s"] for r in upto) / 60, 1),
                "wall_x_cpus_minutes_to_target": round(cpus * sum(r["wall_s"] for r in upto) / 60, 1)}
    counted = [row for row in rows if row["iteration"] in last]
    out["curve"] = [{"iteration": row["iteration"], "episodes": sum(r.get("rollouts", 0) for r in counted[:i + 1]),
                     "eval_return": round(row["eval_return"], 1)}
                    for i, row in enumerate(counted) if row.get("eval_return") is not None]
    if project_episodes is not None:
        out["projection"] = projection(counted, cpu, wall, project_episodes, max_steps, tail)
    return out


def projection(rows: list[dict[str, Any]], cpu_s: float, wall_s: float, episodes: int, max_steps: int,
               tail: int = 5) -> dict[str, Any]:
    """CPU-minutes to a target a run has not reached, if it reached it after `episodes` training episodes (a
    published count, e.g. Mania et al.'s median): the measured CPU so far plus the remaining episodes at the
    measured CPU per env step, with episodes as long as the last `tail` iterations' (low: an episode's length
    grows as the policy learns) or every one `max_steps` long (high: the longest an episode can be). The CPU
    per env step is the whole tree's (evaluations, start-up, Ray) over the training steps, so it errs high."""
    done = sum(row["rollouts"] for row in rows)
    steps = sum(row["decision_steps"] for row in rows)
    if steps == 0:
        raise ValueError("no counted training steps to project from")
    recent = rows[-tail:]
    length = sum(row["decision_steps"] for row in recent) / sum(row["rollouts"] for row in recent)
    per_step, left = cpu_s / steps, max(0, episodes - done)
    low, high = cpu_s + left * length * per_step, cpu_s + left * max_steps * per_step
    return {"episodes": episodes, "episodes_done": done, "env_steps_done": steps,
            "cpu_ms_per_env_step": round(1000 * per_step, 3), "episode_steps_now": round(length, 1),
            "max_steps": max_steps, "cpu_minutes_low": round(low / 60), "cpu_minutes_high": round(high / 60),
            # wall on this machine at the measured CPU per wall second (a pool shared with other runs: slower)
            "wall_hours_low": round(low * wall_s / cpu_s / 3600, 1),
            "wall_hours_high": round(high * wall_s / cpu_s / 3600, 1)}


def publish(log: Path, metrics: Path, dest: Path, target: float | None, cpus: int, project_episodes: int | None,
            max_steps: int, command: list[str]) -> dict[str, Any]:
    """A CPU record as a results folder, all or nothing: the run's config, metrics and newest policy, the CPU
    log, the summary and provenance (the command, the counted wall, this checkout's commit: the log does not
    say which commit each segment ran)."""
    from ars_dist import config as config_file
    from ars_dist.store import provenance
    from tools.publish import _swap_in

    run = metrics.parent
    doc = summary(log, metrics, target, cpus, project_episodes, max_steps)
    config = config_file.load(run / "config.yaml")
    dest.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{dest.name}.", dir=dest.parent))
    try:
        for name in ("config.yaml", "metrics.jsonl", "policy.npz", "policy_best.npz"):
            if (run / name).is_file():
                shutil.copy2(run / name, staging / name)
        shutil.copy2(log, staging / "cpu.jsonl")
        (staging / "summary.json").write_text(json.dumps(doc, indent=1) + "\n")
        prov = provenance.collect(command, doc["wall_s"],
                                  {config.name: config.sha256()})
        prov["note"] = ("wall_s sums the counted iterations' wall over every segment; commit and machine are the "
                        "publishing checkout's (cpu.jsonl does not record each segment's)")
        (staging / provenance.FILE).write_text(json.dumps(prov, indent=1) + "\n")
        _swap_in(staging, dest)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return doc


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    cmd = argv[argv.index("--") + 1:] if "--" in argv else []
    own = argv[:argv.index("--")] if "--" in argv else argv
    p = argparse.ArgumentParser(prog="python -m tools.cpu_record", description=__doc__.split("\n")[0])
    p.add_argument("--metrics", type=Path, required=True, help="the run's metrics.jsonl")
    p.add_argument("--log", type=Path, help="the CPU log to append to (with -- CMD)")
    p.add_argument("--summary", type=Path, help="a CPU log to summarise")
    p.add_argument("--target", type=float, help="with --summary: the return whose first evaluation counts")
    p.add_argument("--cpus", type=int, default=os.cpu_count(), help="with --summary: the CPUs it ran on")
    p.add_argument("--project-episodes", type=int,
                   help="with --summary: the CPU-minutes if the target were reached after this many episodes")
    p.add_argument("--max-steps", type=int, default=1000, help="with --project-episodes: an episode's longest")
    p.add_argument("--publish", type=Path, help="with --summary: write the record to this results folder")
    args = p.parse_args(own)
    if args.summary is not None:
        for flag, path in (("--summary", args.summary), ("--metrics", args.metrics)):
            if not path.is_file():
                p.error(f"{flag} {path}: no such file")
        if args.publish is not None and not (args.metrics.parent / "config.yaml").is_file():
            p.error(f"--publish: {args.metrics.parent / 'config.yaml'}: no such file (the run's config)")
    elif args.log is None or not cmd:
        p.error("give --log FILE -- CMD … (or --summary FILE)")
    elif args.publish is not None or args.project_episodes is not None:
        p.error("--publish and --project-episodes go with --summary, not with --log")
    for flag, value in (("--project-episodes", args.project_episodes), ("--max-steps", args.max_steps)):
        if value is not None and value <= 0:
            p.error(f"{flag} {value}: must be a positive number")
    log = args.summary if args.summary is not None else args.log
    try:
        if args.summary is not None and args.publish is not None:
            publish(args.summary, args.metrics, args.publish, args.target, args.cpus, args.project_episodes,
                    args.max_steps, ["python", "-m", "tools.cpu_record", *argv])
            print(f"published {args.publish}")
            return 0
        if args.summary is not None:
            print(json.dumps(summary(args.summary, args.metrics, args.target, args.cpus, args.project_episodes,
                                     args.max_steps)))
            return 0
        args.log.parent.mkdir(parents=True, exist_ok=True)
        return record(cmd, args.metrics, args.log)
    except (ValueError, KeyError, TypeError) as err:  # a damaged line of the log or of metrics.jsonl
        p.error(f"{log} or {args.metrics}: not a CPU log and a metrics.jsonl ({type(err).__name__}: {err})")


if __name__ == "__main__":
    sys.exit(main())

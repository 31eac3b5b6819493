"""A model of one ARS iteration on N workers, to say how many workers are worth having for a given K.

An iteration's K rollout pairs go out as the pool sends them (`pool.worker_pool`): each idle worker gets the
next task, and each busy one a second queued behind it while at least PREFETCH_WHILE_WAITING_PER_WORKER tasks
per worker still wait; a worker runs its own queue in order and is topped up again each time it finishes one.
`dispatch` replays that order event by event over given pair durations; the iteration ends with its slowest
worker. `predict` draws K pair durations from those a real run measured (`metrics.jsonl`'s `pair_busy_s`) for
each N and K; with more workers than pairs the pool splits them, and `predict` then draws 2K rollouts from a
split run (`rollout_busy_s`). Pure Python: no Ray, no SUMO.

`python -m ars_dist.experiments.cluster_model RUN_DIR [--split SPLIT_RUN_DIR] [--json FILE] [--figure PNG]`
prints the table for a run (and, from a run whose pairs were split, what splitting buys).
"""

from __future__ import annotations

import heapq
import json
import sys
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.pool.worker_pool import PREFETCH_WHILE_WAITING_PER_WORKER, TASKS_IN_FLIGHT_PER_WORKER

WORKERS = (1, 2, 8, 32, 128, 512)
DIRECTIONS = (8, 32, 128, 230)


@dataclass(frozen=True)
class Schedule:
    """One iteration as dispatched: its wall time and each worker's busy time."""

    wall_s: float
    busy_s: tuple[float, ...]

    @property
    def utilisation(self) -> float:
        return sum(self.busy_s) / (len(self.busy_s) * self.wall_s) if self.wall_s > 0 else 1.0


def dispatch(durations: Sequence[float], workers: int, depth: int = TASKS_IN_FLIGHT_PER_WORKER,
             prefetch_while: float = PREFETCH_WHILE_WAITING_PER_WORKER) -> Schedule:
    """The pool's dispatch of tasks with these durations (in task order) on `workers` workers. `depth` 1 is a
    plain pull (no task queued behind a running one); `prefetch_while` 0 queues a second one always."""
    waiting = deque(range(len(durations)))
    queues: list[deque[int]] = [deque() for _ in range(workers)]

    def top_up() -> None:  # WorkerPool's submit: idle workers first, then one more while enough wait
        for queue in queues:
            if waiting and not queue:
                queue.append(waiting.popleft())
        for queue in queues:
            if waiting and len(waiting) >= prefetch_while * workers and len(queue) < depth:
                queue.append(waiting.popleft())

    busy = [0.0] * workers
    running: list[tuple[float, int, int]] = []  # (finish time, task, worker): ties go to the earlier task
    started = [False] * workers  # whether the head of a worker's queue is running

    def start_heads(now: float) -> None:
        for w, queue in enumerate(queues):
            if queue and not started[w]:
                started[w] = True
                heapq.heappush(running, (now + float(durations[queue[0]]), queue[0], w))

    top_up()
    start_heads(0.0)
    wall = 0.0
    while running:
        finish, task, w = heapq.heappop(running)
        queues[w].popleft()
        started[w] = False
        busy[w] += float(durations[task])
        wall = max(wall, finish)
        top_up()
        start_heads(finish)  # its next queued task starts as this one ends; an idle worker starts its new one
    return Schedule(wall, tuple(busy))


def measured_pairs(run_dir: Path) -> tuple[list[list[float]], list[float]]:
    """Per iteration of a run: its pairs' busy times (k order) and its measured rollout wall (ValueError for a
    run written before metrics kept per-pair times)."""
    pairs, walls = [], []
    for line in (run_dir / "metrics.jsonl").read_text().splitlines():
        row = json.loads(line)
        if not row.get("pair_busy_s") or None in row["pair_busy_s"]:
            raise ValueError(f"{run_dir / 'metrics.jsonl'} has no pair_busy_s (a run from before the cluster model)")
        pairs.append([float(x) for x in row["pair_busy_s"]])
        walls.append(float(row["rollout_wall_s"]))
    return pairs, walls


def driver_overhead_s(pairs: list[list[float]], walls: list[float], workers: int) -> float:
    """The median per iteration of measured wall − modelled makespan: what the driver and Ray add (the
    straggler cost is inside the makespan)."""
    return float(np.median([w - dispatch(p, workers).wall_s for p, w in zip(pairs, walls, strict=True)]))


def measured_rollouts(run_dir: Path) -> list[float]:
    """Every rollout's busy time of a run whose pairs were split (pool.split_pairs), each paying its own
    pre-load: what a pair's two halves cost on two workers."""
    rows = [json.loads(line) for line in (run_dir / "metrics.jsonl").read_text().splitlines()]
    halves = [float(x) for row in rows for x in (row.get("rollout_busy_s") or [])]
    if not halves:
        raise ValueError(f"{run_dir / 'metrics.jsonl'} has no rollout_busy_s (a run whose pairs were not split)")
    return halves


def predict(durations: Sequence[float], workers: int, directions: int, draws: int = 200,
            seed: int = 0, halves: Sequence[float] | None = None) -> dict[str, float]:
    """Mean over `draws` iterations of K pairs drawn (with replacement) from measured `durations`: the
    makespan, the utilisation, the speed-up over one worker, and the straggler share of the wall (idle
    workers waiting for the iteration's last pairs). With `halves` (rollout times of a split run) and more
    workers than pairs, the pool splits the pairs: 2K rollouts drawn from `halves` are dispatched instead,
    and the speed-up stays relative to one worker running the K unsplit pairs."""
    rng = np.random.default_rng(seed)
    pool = np.asarray(durations, dtype=float)
    split = halves is not None and workers > directions
    walls, utils, speedups, always = [], [], [], []
    for _ in range(draws):
        sample = rng.choice(pool, size=directions, replace=True)
        tasks = rng.choice(np.asarray(halves, dtype=float), size=2 * directions) if split else sample
        schedule = dispatch(tasks.tolist(), workers)
        always.append(dispatch(tasks.tolist(), workers, prefetch_while=0).wall_s)  # before the hold-back
        walls.append(schedule.wall_s)
        utils.append(schedule.utilisation)
        speedups.append(float(sample.sum()) / schedule.wall_s)
    return {"workers": workers, "directions": directions, "split": split, "wall_s": float(np.mean(walls)),
            "wall_always_queued_s": float(np.mean(always)),
            "utilisation": float(np.mean(utils)), "speedup": float(np.mean(speedups)),
            "straggler_share": 1.0 - float(np.mean(utils))}


def table(run_dir: Path, workers: Sequence[int] = WORKERS, directions: Sequence[int] = DIRECTIONS,
          split_dir: Path | None = None) -> dict[str, Any]:
    """Every (N, K) of the model from one run's measured pairs, and the driver's overhead at the run's N;
    with `split_dir` (a run of the same config whose pairs were split), also every N > K with split pairs."""
    pairs, walls = measured_pairs(run_dir)
    flat = [d for p in pairs for d in p]
    rows = [json.loads(line) for line in (run_dir / "metrics.jsonl").read_text().splitlines()]
    n = min(len(row["worker_pids"]) for row in rows)  # a restarted worker adds a PID to its iteration's row
    doc = {"run": str(run_dir), "pairs": len(flat), "pair_s_median": float(np.median(flat)),
           "pair_s_p90_over_p10": float(np.percentile(flat, 90) / np.percentile(flat, 10)),
           "measured_workers": n, "driver_overhead_s": driver_overhead_s(pairs, walls, n),
           "model": [predict(flat, w, k) for k in directions for w in workers]}
    if split_dir is not None:
        halves = measured_rollouts(split_dir)
        doc.update(split_run=str(split_dir), rollouts=len(halves), rollout_s_median=float(np.median(halves)),
                   model_split=[predict(flat, w, k, halves=halves) for k in directions for w in workers if w > k])
    return doc


def markdown(doc: dict[str, Any]) -> str:
    split = {(r["directions"], r["workers"]): r for r in doc.get("model_split", [])}
    head = "| K | workers | iteration wall (s) | speed-up | utilisation | straggler share | wall, 2 always queued (s) |"
    rule = "|---:|---:|---:|---:|---:|---:|---:|"
    if split:
        head += " split pairs: wall (s) | speed-up |"
        rule += "---:|---:|"
    rows = [head, rule]
    for r in doc["model"]:
        line = (f"| {r['directions']} | {r['workers']} | {r['wall_s']:.1f} | {r['speedup']:.1f} | "
                f"{r['utilisation']:.2f} | {r['straggler_share']:.2f} | {r['wall_always_queued_s']:.1f} |")
        if split:
            s = split.get((r["directions"], r["workers"]))
            line += f" {s['wall_s']:.1f} | {s['speedup']:.1f} |" if s else " – | – |"
        rows.append(line)
    return "\n".join(rows) + "\n"


def figure(doc: dict[str, Any], path: Path) -> None:
    """"How many workers for a given K": the modelled speed-up against N, one line per K (dashed: split
    pairs where workers outnumber them), beside the ideal N."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    workers = sorted({r["workers"] for r in doc["model"]})
    ax.plot(workers, workers, color="0.8", lw=1, label="ideal (N)")
    split = {(r["directions"], r["workers"]): r for r in doc.get("model_split", [])}
    for k in sorted({r["directions"] for r in doc["model"]}):
        rows = [r for r in doc["model"] if r["directions"] == k]
        line, = ax.plot([r["workers"] for r in rows], [r["speedup"] for r in rows], marker="o", label=f"K = {k}")
        with_split = [(r["workers"], split.get((k, r["workers"]), r)["speedup"]) for r in rows]
        if any((k, r["workers"]) in split for r in rows):
            ax.plot(*zip(*with_split, strict=True), ls="--", color=line.get_color())
    ax.set(xscale="log", yscale="log", xlabel="workers N", ylabel="speed-up over 1 worker",
           title="How many workers for a given K (dashed: pairs split when N > K)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m ars_dist.experiments.cluster_model",
                                     description="the cluster model's table from a run's measured pair times")
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--split", type=Path, metavar="SPLIT_RUN_DIR", help="a run of the same config with split pairs")
    parser.add_argument("--json", type=Path, metavar="FILE")
    parser.add_argument("--figure", type=Path, metavar="PNG")
    args = parser.parse_args(argv)  # a usage error exits 2
    command = ["python", "-m", "ars_dist.experiments.cluster_model", *(sys.argv[1:] if argv is None else argv)]
    try:
        doc = table(args.run_dir, split_dir=args.split)
        if args.json is not None:
            from ars_dist.store import provenance
            from ars_dist.store.run_files import atomic_write_bytes, json_text

            doc["provenance"] = provenance.collect(command, 0.0, {})
            atomic_write_bytes(args.json, json_text(doc, indent=1).encode())
        if args.figure is not None:
            figure(doc, args.figure)
    except (OSError, ValueError, KeyError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(markdown(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""A pool of RolloutWorker actors and a fault-tolerant dynamic-pull map over them.

Tasks are pulled as workers finish (ray.wait, no per-worker barrier). A task whose actor dies, or
that runs past `workers.task_timeout`, is re-issued; Ray restarts the actor. Results are pure
functions of their task, so a retried task returns exactly what the first attempt would have.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ars_dist.config import Config

log = logging.getLogger(__name__)

# Two tasks queued per actor, so a worker finishing one starts the next without a driver round trip.
TASKS_IN_FLIGHT_PER_WORKER = 2
_POLL_S = 1.0


class TaskFailed(RuntimeError):
    """A task failed `workers.max_task_attempts` times; the message says how to reproduce it alone."""


@dataclass
class MapStats:
    wall_s: float = 0.0
    busy_s: float = 0.0
    retries: int = 0
    restarts: int = 0
    timeouts: int = 0
    pids: set[int] = field(default_factory=set)
    node_ids: set[str] = field(default_factory=set)


@dataclass
class _Health:
    """One actor's standing, shared by every map running on the pool (guarded by the pool's lock)."""

    actor: Any
    generation: int = 0  # bumped once per death, however many tasks it failed
    ping: Any = None  # set while the actor is suspect: its answer marks the actor alive again


@dataclass
class _Slot:
    """What one map has running on one actor: refs in submission order (an actor runs them in order)."""

    health: _Health
    inflight: deque = field(default_factory=deque)  # (ref, task index, attempt, generation)
    head_since: float = 0.0

    @property
    def actor(self) -> Any:
        return self.health.actor


def _one_line(err: BaseException) -> str:
    text = [line for line in str(err).strip().splitlines() if line.strip()]
    # Ray wraps the remote traceback; its last line is the original exception.
    return text[-1].strip() if text else type(err).__name__


class WorkerPool:
    def __init__(self, config: Config, count: int, spread: bool = False):
        import ray

        from ars_workers.rollout_worker import RolloutWorker

        self.config = config
        # Ray restarts a dead actor (libsumo crash, OOM kill, lost node); we re-issue its tasks.
        options: dict[str, Any] = {"num_cpus": 1, "max_restarts": -1, "max_task_retries": 0}
        if spread:
            options["scheduling_strategy"] = "SPREAD"
        actor_cls = ray.remote(RolloutWorker).options(**options)
        self.actors = [actor_cls.remote(config.to_dict()) for _ in range(count)]
        try:
            self.descriptions = ray.get([a.describe.remote() for a in self.actors])
        except ray.exceptions.RayError as err:
            cause = getattr(err, "cause", None) or err
            raise TaskFailed(f"a rollout worker failed to start: {_one_line(cause)}") from None
        self.observation_names: list[str] = self.descriptions[0]["observation_names"]
        # Per-actor health outlives one map: an actor lost with its node stays out until it answers.
        # Several maps may run at once (the trainings of a sweep, one thread each).
        self._health = [_Health(a) for a in self.actors]
        self._lock = threading.Lock()

    def observation_names_for(self, config: Config) -> list[str]:
        """The observation layout of `config`'s env (it may differ from the pool's, e.g. another n)."""
        import ray

        if config.to_dict() == self.config.to_dict():
            return self.observation_names
        return ray.get(self.actors[0].describe.remote({"config": config.to_dict()}))["observation_names"]

    def pids(self) -> list[int]:
        import ray

        return [d["pid"] for d in ray.get([a.describe.remote() for a in self.actors])]

    def map(
        self,
        method: str,
        shared: Any,
        tasks: list[dict[str, Any]],
        describe: Callable[[dict[str, Any]], str] | None = None,
    ) -> tuple[list[Any], MapStats]:
        """Run `actor.method(shared, task)` for every task; results come back in task order."""
        import ray

        cfg = self.config.workers
        start = time.perf_counter()
        queue: deque[tuple[int, int]] = deque((i, 1) for i in range(len(tasks)))
        slots = [_Slot(h) for h in self._health]
        owner: dict[Any, _Slot] = {}
        results: list[Any] = [None] * len(tasks)
        done = 0
        stats = MapStats()
        stalled_since: float | None = None

        def submit(slot: _Slot) -> None:
            index, attempt = queue.popleft()
            ref = getattr(slot.actor, method).remote(shared, tasks[index])
            if not slot.inflight:
                slot.head_since = time.monotonic()
            slot.inflight.append((ref, index, attempt, slot.health.generation))
            owner[ref] = slot

        def fail(slot: _Slot, entry: tuple, err: BaseException) -> None:
            _ref, index, attempt, generation = entry
            with self._lock:
                if generation == slot.health.generation:  # one death fails all it ran: count it once
                    slot.health.generation += 1
                    stats.restarts += 1
                    # No new work for it until it answers: a restart on a lost node may wait for a free
                    # CPU forever, and the live workers take over its share meanwhile.
                    slot.health.ping = slot.actor.describe.remote()
            what = describe(tasks[index]) if describe else f"task {index}"
            if attempt >= cfg.max_task_attempts:
                raise TaskFailed(f"{what} failed {attempt} times, last: {_one_line(err)}")
            log.warning("%s failed (attempt %d of %d), re-issuing: %s", what, attempt, cfg.max_task_attempts,
                        _one_line(err))
            stats.retries += 1
            queue.appendleft((index, attempt + 1))

        while done < len(tasks):
            for health in self._health:
                self._check_ping(health)
            for _ in range(TASKS_IN_FLIGHT_PER_WORKER):
                for slot in slots:
                    if queue and slot.health.ping is None and len(slot.inflight) < TASKS_IN_FLIGHT_PER_WORKER:
                        submit(slot)
            if not owner:  # every worker is restarting: wait for the first to come back
                stalled_since = stalled_since or time.monotonic()
                if time.monotonic() - stalled_since > cfg.task_timeout:
                    raise TaskFailed(f"no rollout worker came back within workers.task_timeout "
                                     f"({cfg.task_timeout:.0f} s); {len(tasks) - done} tasks left")
                pings = [h.ping for h in self._health if h.ping is not None]
                if pings:
                    ray.wait(pings, num_returns=1, timeout=_POLL_S)
                continue
            stalled_since = None
            ready, _ = ray.wait(list(owner), num_returns=1, timeout=_POLL_S)
            for ref in ready:
                slot = owner.pop(ref)
                entry = next(e for e in slot.inflight if e[0] == ref)
                slot.inflight.remove(entry)
                slot.head_since = time.monotonic()
                try:
                    result = ray.get(ref)
                except (ray.exceptions.RayError, OSError) as err:
                    fail(slot, entry, err)
                    continue
                results[entry[1]] = result
                done += 1
                stats.busy_s += result.get("busy_s", 0.0)
                stats.pids.add(result.get("pid", 0))
                stats.node_ids.add(result.get("node_id", ""))
            now = time.monotonic()
            for slot in slots:
                if slot.inflight and now - slot.head_since > cfg.task_timeout:
                    # A hung simulation: kill the process; Ray restarts it and its tasks fail → re-issued.
                    _ref, index, _attempt, _gen = slot.inflight[0]
                    what = describe(tasks[index]) if describe else f"task {index}"
                    log.warning("%s exceeded workers.task_timeout (%.0f s); restarting its worker", what,
                                cfg.task_timeout)
                    stats.timeouts += 1
                    slot.head_since = now
                    ray.kill(slot.actor, no_restart=False)
        stats.wall_s = time.perf_counter() - start
        return results, stats

    def _check_ping(self, health: _Health) -> None:
        import ray

        with self._lock:
            ping = health.ping
            if ping is None or not ray.wait([ping], timeout=0)[0]:
                return
            try:
                ray.get(ping)
                health.ping = None
            except ray.exceptions.RayError:
                health.ping = health.actor.describe.remote()

    def shutdown(self) -> None:
        import ray

        closing = [a.close.remote() for a in self.actors]
        ray.wait(closing, num_returns=len(closing), timeout=10)  # best effort: a dead actor cannot close
        for actor in self.actors:
            ray.kill(actor)
        self.actors = []
        self._health = []

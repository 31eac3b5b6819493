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
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from ars_dist.config import Config
from ars_dist.pool import ray_session
from ars_dist.protocol import ConfigHandle, Done

log = logging.getLogger(__name__)

# Two tasks queued per actor, so a worker finishing one starts the next without a driver round trip, but
# only while at least PREFETCH_WHILE_WAITING_PER_WORKER × workers tasks still wait: near a map's end a task
# queued behind a long one would wait while another worker idles (the straggler the cluster model measures).
TASKS_IN_FLIGHT_PER_WORKER = 2
PREFETCH_WHILE_WAITING_PER_WORKER = 2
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
    task_busy_s: list[float | None] = field(default_factory=list)  # per task, in task order: its worker's time


@dataclass
class _Health:
    """One actor's standing, shared by every map running on the pool (guarded by the pool's lock)."""

    actor: Any
    generation: int = 0  # bumped once per death, however many tasks it failed
    ping: Any = None  # set while the actor is suspect: its answer marks the actor alive again


@dataclass
class _InFlight:
    """One submitted task: its Ray ref, which task, which attempt, and the actor generation it ran on."""

    ref: Any
    index: int
    attempt: int
    generation: int


@dataclass
class _Slot:
    """What one map has running on one actor, in submission order (an actor runs them in order)."""

    health: _Health
    inflight: deque[_InFlight] = field(default_factory=deque)
    head_since: float = 0.0  # when the task at the head of `inflight` started to be the one running

    @property
    def actor(self) -> Any:
        return self.health.actor


def _one_line(err: BaseException) -> str:
    text = [line for line in str(err).strip().splitlines() if line.strip()]
    # Ray wraps the remote traceback; its last line is the original exception.
    return text[-1].strip() if text else type(err).__name__


def _describe(task: Any, index: int) -> str:
    describe = getattr(task, "describe", None)
    return describe() if callable(describe) else f"task {index}"


class _Dispatch:
    """The state of one map: tasks waiting, tasks running on each actor, results back. The pool's loop
    is `submit → collect → reap_timeouts` until `finished`; `fail` re-queues a task or gives up."""

    def __init__(self, pool: WorkerPool, method: str, shared: Any, tasks: Sequence[Any], width: int):
        self.pool, self.method, self.shared, self.tasks = pool, method, shared, tasks
        self.cfg = pool.config.workers
        self.waiting: deque[tuple[int, int]] = deque((i, 1) for i in range(len(tasks)))  # (index, attempt)
        self.slots = [_Slot(h) for h in pool._health[:width]]
        self.running: dict[Any, _Slot] = {}  # ref → the slot it runs on
        self.results: list[Any] = [None] * len(tasks)
        self.done = 0
        self.stats = MapStats(task_busy_s=[None] * len(tasks))
        self.stalled_since: float | None = None

    @property
    def finished(self) -> bool:
        return self.done == len(self.tasks)

    def submit(self) -> None:
        """Every idle healthy actor gets the next task; then each gets a second, queued behind its running
        one, while at least PREFETCH_WHILE_WAITING_PER_WORKER tasks per actor still wait."""
        live = [slot for slot in self.slots if slot.health.ping is None]
        for slot in live:
            if self.waiting and not slot.inflight:
                self._send(slot)
        for slot in live:
            if (self.waiting and len(self.waiting) >= PREFETCH_WHILE_WAITING_PER_WORKER * len(live)
                    and len(slot.inflight) < TASKS_IN_FLIGHT_PER_WORKER):
                self._send(slot)

    def _send(self, slot: _Slot) -> None:
        index, attempt = self.waiting.popleft()
        ref = getattr(slot.actor, self.method).remote(self.shared, self.tasks[index])
        if not slot.inflight:
            slot.head_since = time.monotonic()
        slot.inflight.append(_InFlight(ref, index, attempt, slot.health.generation))
        self.running[ref] = slot

    def wait_for_a_worker(self) -> None:
        """Every worker is restarting: wait for one to answer, up to workers.task_timeout."""
        import ray

        self.stalled_since = self.stalled_since or time.monotonic()
        if time.monotonic() - self.stalled_since > self.cfg.task_timeout:
            raise TaskFailed(f"no rollout worker came back within workers.task_timeout "
                             f"({self.cfg.task_timeout:.0f} s); {len(self.tasks) - self.done} tasks left")
        pings = [h.ping for h in self.pool._health if h.ping is not None]
        if pings:
            ray.wait(pings, num_returns=1, timeout=_POLL_S)

    def collect(self) -> None:
        """Take in whatever finished within one poll: a result, or a failure to re-issue."""
        import ray

        self.stalled_since = None
        ready, _ = ray.wait(list(self.running), num_returns=1, timeout=_POLL_S)
        for ref in ready:
            slot = self.running.pop(ref)
            entry = next(e for e in slot.inflight if e.ref == ref)
            slot.inflight.remove(entry)
            slot.head_since = time.monotonic()
            try:
                answer: Done = ray.get(ref)
            except (ray.exceptions.RayError, OSError) as err:
                self.fail(slot, entry, err)
                continue
            self.results[entry.index] = answer.result
            self.done += 1
            self.stats.busy_s += answer.busy_s
            self.stats.task_busy_s[entry.index] = answer.busy_s
            self.stats.pids.add(answer.pid)
            self.stats.node_ids.add(answer.node_id)

    def fail(self, slot: _Slot, entry: _InFlight, err: BaseException) -> None:
        if ray_session.terminating():  # the actor died of the same SIGTERM as the driver: stop here
            raise ray_session.Terminated()
        with self.pool._lock:
            if entry.generation == slot.health.generation:  # one death fails all it ran: count it once
                slot.health.generation += 1
                self.stats.restarts += 1
                # No new work for it until it answers: a restart on a lost node may wait for a free
                # CPU forever, and the live workers take over its share meanwhile.
                slot.health.ping = slot.actor.describe.remote()
        what = _describe(self.tasks[entry.index], entry.index)
        if entry.attempt >= self.cfg.max_task_attempts:
            raise TaskFailed(f"{what} failed {entry.attempt} times, last: {_one_line(err)}")
        log.warning("%s failed (attempt %d of %d), re-issuing: %s", what, entry.attempt, self.cfg.max_task_attempts,
                    _one_line(err))
        self.stats.retries += 1
        self.waiting.appendleft((entry.index, entry.attempt + 1))

    def reap_timeouts(self) -> None:
        """A task running past workers.task_timeout is a hung simulation: kill its process; Ray restarts
        it, its tasks fail and are re-issued."""
        import ray

        now = time.monotonic()
        for slot in self.slots:
            if slot.inflight and now - slot.head_since > self.cfg.task_timeout:
                head = slot.inflight[0]
                log.warning("%s exceeded workers.task_timeout (%.0f s); restarting its worker",
                            _describe(self.tasks[head.index], head.index), self.cfg.task_timeout)
                self.stats.timeouts += 1
                slot.head_since = now
                ray.kill(slot.actor, no_restart=False)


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
        self._configs: dict[str, ConfigHandle] = {}
        self.split_pairs: bool | None = None  # None: split a map's pairs into rollouts when workers outnumber them

    def splits_pairs(self, pairs: int) -> bool:
        """Whether an iteration of `pairs` pairs runs each rollout as its own task (see trainer._run_pairs):
        only when workers would otherwise idle, since the split loses the pair's shared pre-load."""
        return self.split_pairs if self.split_pairs is not None else len(self.actors) > pairs

    def register(self, config: Config) -> ConfigHandle:
        """The handle tasks name `config` by: put in Ray's object store once per pool."""
        import ray

        config_id = config.sha256()
        with self._lock:
            if config_id not in self._configs:
                self._configs[config_id] = ConfigHandle(config_id, ray.put(config.to_dict()))
            return self._configs[config_id]

    def observation_names_for(self, config: Config) -> list[str]:
        """The observation layout of `config`'s env (it may differ from the pool's, e.g. another n)."""
        import ray

        if config.sha256() == self.config.sha256():
            return self.observation_names
        return ray.get(self.actors[0].describe.remote(self.register(config)))["observation_names"]

    def action_dim_for(self, config: Config) -> int:
        """How many actions `config`'s env takes (1 for the platoon env)."""
        import ray

        if config.sha256() == self.config.sha256():
            return int(self.descriptions[0].get("action_dim", 1))
        return int(ray.get(self.actors[0].describe.remote(self.register(config))).get("action_dim", 1))

    def pids(self) -> list[int]:
        import ray

        return [d["pid"] for d in ray.get([a.describe.remote() for a in self.actors])]

    def map(self, method: str, shared: Any, tasks: Sequence[Any],
            width: int | None = None) -> tuple[list[Any], MapStats]:
        """Run `actor.method(shared, task)` for every task (each answers a `Done`); the results in task
        order. A task with a `describe()` is named by it in warnings and errors. `width`: use only the
        first that many actors (the bench times 1 and 2 workers on one pool, interleaved)."""
        start = time.perf_counter()
        run = _Dispatch(self, method, shared, tasks, len(self.actors) if width is None else width)
        while not run.finished:
            # Checked every poll, not only when a task fails: a SIGTERM sent to the whole process group
            # can take Ray's daemons down before they report the actors' deaths, and a thread of a sweep
            # would otherwise poll the lost tasks until Ray's core gives up on its GCS (exit 1, a minute on).
            if ray_session.terminating():
                raise ray_session.Terminated()
            for health in self._health:
                self._check_ping(health)
            run.submit()
            if not run.running:
                run.wait_for_a_worker()
                continue
            run.collect()
            run.reap_timeouts()
        run.stats.wall_s = time.perf_counter() - start
        return run.results, run.stats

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


def start_pool(config: Config, workers: int | None, address: str | None) -> WorkerPool:
    """Ray (a local session, or the cluster at `address`) and `workers` actors (default workers.count);
    on a cluster the actors spread over its nodes."""
    from ars_dist.pool import ray_session

    count = workers or config.workers.count
    ray_session.start(address, count)
    return WorkerPool(config, count, spread=address is not None)

"""MCAP rollout logs written by the driver: JSON-schema channels Foxglove can plot, crash-tolerant.

Channels: `/rollout/step` (one message per decision step), `/rollout/episode` (one per rollout or
evaluation episode), `/training/iteration` (the metrics row). Chunked and zstd-compressed; the chunk
in progress is closed and flushed at the end of every iteration, so a killed writer loses at most the
iteration it was in, and the file stays readable up to its last complete chunk.

Log times (ns) lay episodes side by side: iteration i (counted from 1, as in metrics.jsonl) owns a
block of `slots` episode slots of `slot_s` seconds; episode r of it (training rollouts first: 2k for
θ+νδ_k, 2k+1 for θ−νδ_k; then the evaluation episodes) starts at ((i−1)·slots + r)·slot_s, and its
step messages sit at that start plus the simulation time. The iteration message closes the block.
"""

from __future__ import annotations

import json
import math
import os
import queue
import threading
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import orjson

from ars_dist.config import Config
from ars_dist.errors import BadInput
from ars_dist.protocol import VEHICLE_KEYS
from ars_dist.store.run_files import atomic_write_bytes

STEP_TOPIC, EPISODE_TOPIC, ITERATION_TOPIC = "/rollout/step", "/rollout/episode", "/training/iteration"
_NUMBER = {"type": "number"}
_VEHICLE_STEP = {"type": "object", "properties": {
    "id": {"type": "string"}, "position": _NUMBER, "speed": _NUMBER, "energy_wh": _NUMBER}}
_VEHICLE_EPISODE = {"type": "object", "properties": {
    "id": {"type": "string"}, "energy_wh": _NUMBER, "delay_s": _NUMBER,
    "depart_s": {"type": ["number", "null"]},  # null: never inserted (the entrance stayed blocked)
    "scheduled_depart_s": _NUMBER, "cross_s": _NUMBER}}
SCHEMAS: dict[str, dict[str, Any]] = {
    STEP_TOPIC: {
        "title": "ars_dist.Step", "type": "object",
        "properties": {
            "iteration": {"type": "integer"}, "episode": {"type": "integer"}, "sim_time": _NUMBER,
            "ego_distance": _NUMBER, "ego_speed": _NUMBER, "ego_accel": _NUMBER,
            "policy_accel": _NUMBER, "accel_commanded": _NUMBER, "accel_applied": _NUMBER,
            "vehicles": {"type": "array", "items": _VEHICLE_STEP},
            "signal_phase": {"type": "integer"}, "signal_remaining": _NUMBER, "reward": _NUMBER,
        },
    },
    EPISODE_TOPIC: {
        "title": "ars_dist.Episode", "type": "object",
        "properties": {
            "iteration": {"type": "integer"}, "episode": {"type": "integer"}, "kind": {"type": "string"},
            "direction": {"type": ["integer", "null"]}, "sign": {"type": "integer"}, "env_seed": {"type": "integer"},
            "return": _NUMBER, "decision_steps": {"type": ["integer", "null"]},
            "energy_per_vehicle_wh": {"type": ["number", "null"]},
            "delay_per_vehicle_s": {"type": ["number", "null"]},
            "vehicles": {"type": "array", "items": _VEHICLE_EPISODE},
        },
    },
    ITERATION_TOPIC: {
        "title": "ars_dist.Iteration", "type": "object", "properties": {"iteration": {"type": "integer"}},
    },
}
_NS = 1_000_000_000


@dataclass(frozen=True)
class Layout:
    slot_s: int
    slots: int

    @classmethod
    def of(cls, config: Config) -> Layout:
        slot = int(math.ceil(config.scenario.preload[1] + config.mdp.horizon)) + 100
        return cls(slot, 2 * config.ars.directions + config.eval.episodes + 1)

    def episode_start_ns(self, iteration: int, episode: int) -> int:
        return ((iteration - 1) * self.slots + episode) * self.slot_s * _NS

    def iteration_ns(self, iteration: int) -> int:
        return (iteration * self.slots * self.slot_s - 1) * _NS


def wants_steps(config: Config, iteration: int, kind: str) -> bool:
    """Whether the workers should send step records for a rollout of `kind` ('train'|'eval')."""
    mode = config.logging.mcap
    if mode == "none" or iteration % config.logging.every:
        return False
    return mode == "all" or (mode == "rollouts" and kind == "train") or (mode == "eval" and kind == "eval")


class RolloutLog:
    """One MCAP file per training session; a resumed run starts a new file.

    Messages are encoded and written by a background thread, in call order, so the driver goes on
    to the next iteration (the workers' rollouts) while the last one is being logged.
    """

    def __init__(self, directory: Path, config: Config, first_iteration: int):
        from mcap.writer import CompressionType, Writer

        directory.mkdir(exist_ok=True)
        path = directory / f"rollouts-from-{first_iteration:06d}.mcap"
        n = 2
        while path.exists():
            path = directory / f"rollouts-from-{first_iteration:06d}-{n}.mcap"
            n += 1
        self.path = path
        self.layout = Layout.of(config)
        self._file = open(path, "wb")
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library="ars-dist")
        self._channels = {}
        for topic, schema in SCHEMAS.items():
            sid = self._writer.register_schema(schema["title"], "jsonschema", json.dumps(schema).encode())
            self._channels[topic] = self._writer.register_channel(topic, "json", sid)
        self._writer.add_metadata("ars-dist", {"config": json.dumps(config.to_dict()),
                                               "layout": json.dumps(self.layout.__dict__)})
        self._sequence = 0
        # Bounded so logging may lag by about an iteration, not run away (a job is one episode).
        self._queue: queue.Queue = queue.Queue(maxsize=256)
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._drain, name="mcap-writer", daemon=True)
        self._thread.start()

    def _drain(self) -> None:
        while True:
            job = self._queue.get()
            try:
                if job is None:
                    return
                if self._error is None:
                    job()
            except BaseException as err:  # noqa: BLE001 — reported to the driver on its next call
                self._error = err
            finally:
                self._queue.task_done()

    def drain(self) -> None:
        """Block until everything logged so far is written and flushed."""
        self._queue.join()
        if self._error is not None:
            raise RuntimeError(f"writing {self.path} failed: {self._error}") from self._error

    def _submit(self, job) -> None:
        if self._error is not None:
            raise RuntimeError(f"writing {self.path} failed: {self._error}") from self._error
        self._queue.put(job)

    def _add(self, topic: str, log_ns: int, message: dict[str, Any]) -> None:
        self._sequence += 1
        # orjson: ~7× faster than json here, and this runs on a core the workers would otherwise use
        data = orjson.dumps(message, option=orjson.OPT_SERIALIZE_NUMPY)
        self._writer.add_message(self._channels[topic], log_time=log_ns, data=data, publish_time=log_ns,
                                 sequence=self._sequence)

    def episode(self, iteration: int, episode: int, kind: str, direction: int | None, sign: int,
                env_seed: int, total_return: float, info: dict[str, Any]) -> None:
        self._submit(lambda: self._episode(iteration, episode, kind, direction, sign, env_seed, total_return, info))

    def _episode(self, iteration: int, episode: int, kind: str, direction: int | None, sign: int,
                 env_seed: int, total_return: float, info: dict[str, Any]) -> None:
        start = self.layout.episode_start_ns(iteration, episode)
        for rec in info.get("decision_records", []):
            stamp = start + int(round(rec["sim_time"] * _NS))
            self._add(STEP_TOPIC, stamp, {"iteration": iteration, "episode": episode, **rec})
        vehicles = [{k: v[k] for k in VEHICLE_KEYS}
                    for v in info.get("vehicles", [])]
        end_s = max((v["cross_s"] for v in vehicles), default=0.0)
        self._add(EPISODE_TOPIC, start + int(round(end_s * _NS)), {
            "iteration": iteration, "episode": episode, "kind": kind, "direction": direction, "sign": sign,
            "env_seed": env_seed, "return": total_return, "decision_steps": info.get("decisions"),
            "energy_per_vehicle_wh": info.get("energy_per_vehicle_wh"),
            "delay_per_vehicle_s": info.get("delay_per_vehicle_s"), "vehicles": vehicles,
        })

    def iteration(self, iteration: int, row: dict[str, Any]) -> None:
        self._submit(lambda: self._iteration(iteration, dict(row)))

    def _iteration(self, iteration: int, row: dict[str, Any]) -> None:
        self._add(ITERATION_TOPIC, self.layout.iteration_ns(iteration), row)
        self._writer.flush()  # closes the chunk: everything up to here survives a kill
        os.fsync(self._file.fileno())

    def close(self) -> None:
        self._queue.put(None)
        self._thread.join()
        self._writer.finish()
        self._file.close()
        if self._error is not None:
            raise RuntimeError(f"writing {self.path} failed: {self._error}") from self._error


# ---------------------------------------------------------------- reading (tolerates a cut file)

@dataclass
class LoggedMessage:
    topic: str
    log_time: int
    data: dict[str, Any]


def read(path: Path) -> tuple[list[LoggedMessage], bool]:
    """All messages readable from `path`, and whether the file was complete (has its footer)."""
    from mcap import exceptions, records
    from mcap.stream_reader import StreamReader

    channels: dict[int, str] = {}
    out: list[LoggedMessage] = []
    complete = False
    with open(path, "rb") as fh:
        try:
            for record in StreamReader(fh).records:
                if isinstance(record, records.Channel):
                    channels[record.id] = record.topic
                elif isinstance(record, records.Message):
                    out.append(LoggedMessage(channels[record.channel_id], record.log_time, json.loads(record.data)))
                elif isinstance(record, records.Footer):
                    complete = True
        except (exceptions.McapError, EOFError, ValueError, KeyError):
            pass  # a writer killed mid-chunk: everything before the cut chunk was returned
    return out, complete


def log_files(run_dir: Path) -> list[Path]:
    return sorted((run_dir / "rollouts").glob("*.mcap"))


def summarise(run_dir: Path) -> list[dict[str, Any]]:
    summaries = []
    for path in log_files(run_dir):
        messages, complete = read(path)
        counts: dict[str, int] = {}
        for m in messages:
            counts[m.topic] = counts.get(m.topic, 0) + 1
        episodes = [m.data for m in messages if m.topic == EPISODE_TOPIC]
        iterations = sorted({e["iteration"] for e in episodes})
        summaries.append({
            "file": str(path), "complete": complete, "messages": counts, "episodes": len(episodes),
            "iterations": [iterations[0], iterations[-1]] if iterations else None,
            "time_range_s": [min(m.log_time for m in messages) / _NS, max(m.log_time for m in messages) / _NS]
            if messages else None,
        })
    return summaries


def episode_steps(run_dir: Path, iteration: int, episode: int) -> Iterator[dict[str, Any]]:
    """Step messages of one episode (iteration counted from 1 as in metrics.jsonl)."""
    for path in log_files(run_dir):
        for m in read(path)[0]:
            if m.topic == STEP_TOPIC and m.data["iteration"] == iteration and m.data["episode"] == episode:
                yield m.data


def steps_csv(steps: list[dict[str, Any]]) -> str:
    """One row per decision step; vehicle fields flattened as <id>_position, <id>_speed, <id>_energy_wh."""
    import csv
    import io

    flat = []
    for step in steps:
        row = {k: v for k, v in step.items() if k != "vehicles"}
        for v in step.get("vehicles", []):
            for field in ("position", "speed", "energy_wh"):
                row[f"{v['id']}_{field}"] = v[field]
        flat.append(row)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(flat[0]))
    writer.writeheader()
    writer.writerows(flat)
    return buffer.getvalue()


def export_episode(run_dir: Path, episode: str, csv_path: Path) -> int:
    """`ITERATION:EPISODE`'s steps written to `csv_path` (atomically); how many. BadInput names a bad or
    unknown episode."""
    iteration, sep, number = episode.partition(":")
    if not sep or not iteration.isdigit() or not number.isdigit():
        raise BadInput(f"--episode expects ITERATION:EPISODE (integers), got '{episode}'")
    steps = list(episode_steps(run_dir, int(iteration), int(number)))
    if not steps:
        raise BadInput(f"no step records for episode {episode} in {run_dir}/rollouts")
    atomic_write_bytes(csv_path, steps_csv(steps).encode())
    return len(steps)

"""MCAP rollout logs: standard reader, documented schemas/channels, counts, a killed writer's file."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
from mcap.reader import make_reader

from ars_dist.config import Config
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store import rollout_log
from ars_dist.store.run_files import RunDir
from tests.helpers import run_cli


@pytest.fixture(scope="module")
def logged_run(ray_local, tmp_path_factory) -> Path:
    config = Config().replace(**{
        "scenario.platoon.hdvs": 1, "ars.iterations": 2, "ars.directions": 2, "ars.top_directions": 1,
        "eval.every": 1, "eval.episodes": 2, "logging.mcap": "all", "logging.every": 1,
    })
    out = tmp_path_factory.mktemp("mcap") / "run"
    pool = WorkerPool(config, 2)
    try:
        train(config, pool, RunDir.create(out, config))
    finally:
        pool.shutdown()
    return out


def test_standard_reader_sees_documented_schemas_and_channels(logged_run: Path) -> None:
    (path,) = rollout_log.log_files(logged_run)
    with open(path, "rb") as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        topics = {c.topic: c for c in summary.channels.values()}
        assert set(topics) == {rollout_log.STEP_TOPIC, rollout_log.EPISODE_TOPIC, rollout_log.ITERATION_TOPIC}
        assert {c.message_encoding for c in topics.values()} == {"json"}
        schemas = {s.id: s for s in summary.schemas.values()}
        for topic, channel in topics.items():
            schema = schemas[channel.schema_id]
            assert schema.encoding == "jsonschema"
            assert json.loads(schema.data) == rollout_log.SCHEMAS[topic]
        chunks = summary.chunk_indexes
        assert chunks and {c.compression for c in chunks} == {"zstd"}
        messages = [(ch.topic, json.loads(m.data)) for _s, ch, m in reader.iter_messages()]
    for topic, data in messages:
        jsonschema.validate(data, rollout_log.SCHEMAS[topic])
    episodes = [d for t, d in messages if t == rollout_log.EPISODE_TOPIC]
    assert [(e["iteration"], e["episode"], e["kind"], e["sign"]) for e in episodes] == [
        (i, r, kind, sign) for i in (1, 2)
        for r, kind, sign in ((0, "train", 1), (1, "train", -1), (2, "train", 1), (3, "train", -1),
                              (4, "eval", 0), (5, "eval", 0))]
    for e in episodes:  # one step message per decision step that ran
        steps = [d for t, d in messages if t == rollout_log.STEP_TOPIC
                 and (d["iteration"], d["episode"]) == (e["iteration"], e["episode"])]
        assert len(steps) == e["decision_steps"] > 10
        assert [v["id"] for v in steps[0]["vehicles"]] == ["cav", "hdv1"]
    iterations = [d for t, d in messages if t == rollout_log.ITERATION_TOPIC]
    metrics = [json.loads(line) for line in (logged_run / "metrics.jsonl").read_text().splitlines()]
    assert iterations == metrics


def test_log_times_follow_the_documented_layout(logged_run: Path) -> None:
    messages, complete = rollout_log.read(rollout_log.log_files(logged_run)[0])
    assert complete
    small = Config().replace(**{"ars.directions": 2, "ars.top_directions": 1, "eval.episodes": 2})
    layout = rollout_log.Layout.of(small)
    for m in messages:
        if m.topic == rollout_log.STEP_TOPIC:
            start = layout.episode_start_ns(m.data["iteration"], m.data["episode"])
            assert m.log_time == start + round(m.data["sim_time"] * 1e9)


def test_logs_command_summarises_and_exports(logged_run: Path, tmp_path: Path) -> None:
    proc = run_cli("logs", str(logged_run), timeout=60)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip())
    assert summary["episodes"] == 12 and summary["iterations"] == [1, 2] and summary["complete"]
    assert summary["messages"][rollout_log.ITERATION_TOPIC] == 2
    out = tmp_path / "ep.csv"
    proc = run_cli("logs", str(logged_run), "--episode", "2:5", "--csv", str(out), timeout=60)
    assert proc.returncode == 0, proc.stderr
    lines = out.read_text().splitlines()
    assert lines[0].startswith("iteration,episode,sim_time,ego_distance,ego_speed")
    assert "hdv1_energy_wh" in lines[0] and len(lines) > 10
    assert all(line.startswith("2,5,") for line in lines[1:])


def test_wants_steps_modes() -> None:
    def cfg(mode: str, every: int) -> Config:
        return Config().replace(**{"logging.mcap": mode, "logging.every": every})

    assert [rollout_log.wants_steps(cfg("rollouts", 2), i, "train") for i in (1, 2, 3, 4)] == [False, True, False, True]
    assert not rollout_log.wants_steps(cfg("rollouts", 1), 1, "eval")
    assert rollout_log.wants_steps(cfg("eval", 1), 1, "eval")
    assert not rollout_log.wants_steps(cfg("eval", 1), 1, "train")
    assert rollout_log.wants_steps(cfg("all", 1), 3, "train") and rollout_log.wants_steps(cfg("all", 1), 3, "eval")
    assert not rollout_log.wants_steps(cfg("none", 1), 1, "train")


WRITER = """
import sys
from pathlib import Path
from ars_dist.config import Config
from ars_dist.store.rollout_log import RolloutLog
log = RolloutLog(Path(sys.argv[1]), Config(), 0)
info = {"decision_records": [{"sim_time": 200.0 + t, "ego_distance": 500.0 - t, "vehicles": []} for t in range(400)],
        "vehicles": [], "decisions": 400}
for i in range(1, 100000):
    for r in range(16):
        log.episode(i, r, "train", r // 2, 1, 7, -1.0, info)
    log.iteration(i, {"iteration": i})
    log.drain()
    print(i, flush=True)
"""


def test_killed_writer_leaves_a_readable_file(tmp_path: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    flushed = 0
    while flushed < 3:
        flushed = int(proc.stdout.readline())
    proc.kill()
    proc.wait()
    (path,) = tmp_path.glob("*.mcap")
    messages, complete = rollout_log.read(path)
    assert not complete
    iterations = [m.data["iteration"] for m in messages if m.topic == rollout_log.ITERATION_TOPIC]
    assert iterations[:flushed] == list(range(1, flushed + 1))  # everything flushed survived
    steps = [m for m in messages if m.topic == rollout_log.STEP_TOPIC]
    assert len(steps) >= flushed * 16 * 400

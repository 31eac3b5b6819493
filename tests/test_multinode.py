"""Two Ray nodes on loopback (two raylets, 1 CPU each), a training submitted with `ray job submit`:
rollouts run on both nodes, θ equals the local run's, and losing a node mid-run changes nothing."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ars_dist.config import load
from ars_dist.experiments import cluster_model
from ars_dist.experiments.trainer import train
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.store.run_files import RunDir, theta_sha256
from tests.helpers import CONFIGS, REPO

pytestmark = pytest.mark.slow

SMALL = {"ars.directions": 4, "ars.top_directions": 2, "eval.every": 0, "eval.episodes": 1,
         "scenario.platoon.hdvs": 1, "workers.task_timeout": 30, "logging.mcap": "none"}
RAY = str(Path(sys.executable).with_name("ray"))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc: subprocess.Popen) -> None:
    """Stop a `ray start --block` node and everything it started (its own process group)."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


@pytest.fixture
def two_nodes(tmp_path: Path):
    gcs, dash, client, agent, agent2 = (_free_port() for _ in range(5))
    env = dict(os.environ, RAY_USAGE_STATS_ENABLED="0")
    env.pop("RAY_ADDRESS", None)
    temp = Path("/tmp") / f"ars-mn-{os.getpid()}"  # short: Ray's socket paths must stay < 108 chars
    head = subprocess.Popen(
        [RAY, "start", "--head", "--block", f"--port={gcs}", f"--ray-client-server-port={client}",
         "--num-cpus=1", "--node-ip-address=127.0.0.1", f"--temp-dir={temp}", "--include-dashboard=true",
         "--dashboard-host=127.0.0.1", f"--dashboard-port={dash}", "--disable-usage-stats",
         # not the default 52365: another Ray on this machine (the tests' local one) may hold it
         f"--dashboard-agent-listen-port={agent}"],
        stdout=open(tmp_path / "head.log", "w"), stderr=subprocess.STDOUT, env=env, start_new_session=True,
    )
    nodes = [head]
    try:
        _wait_for(lambda: _cluster_cpus(gcs, env) >= 1, 90, head, tmp_path / "head.log")
        second = subprocess.Popen(
            [RAY, "start", "--block", f"--address=127.0.0.1:{gcs}", "--num-cpus=1", "--node-ip-address=127.0.0.1",
             f"--dashboard-agent-listen-port={agent2}"],
            stdout=open(tmp_path / "node2.log", "w"), stderr=subprocess.STDOUT, env=env, start_new_session=True,
        )
        nodes.append(second)
        _wait_for(lambda: _cluster_cpus(gcs, env) >= 2, 90, second, tmp_path / "node2.log")
        _wait_for(lambda: _job_api_ready(f"http://127.0.0.1:{dash}", env), 120, head, tmp_path / "head.log")
        yield {"dashboard": f"http://127.0.0.1:{dash}", "gcs": f"127.0.0.1:{gcs}", "env": env, "second": second}
    finally:
        for proc in reversed(nodes):
            _stop(proc)
        shutil.rmtree(temp, ignore_errors=True)


def _cluster_cpus(gcs: int, env: dict) -> float:
    out = subprocess.run([RAY, "status", f"--address=127.0.0.1:{gcs}"], capture_output=True, text=True, env=env,
                         timeout=60).stdout
    for line in out.splitlines():
        if line.strip().endswith(" CPU") and "/" in line:
            return float(line.strip().split("/")[1].split()[0])
    return 0.0


def _job_api_ready(dashboard: str, env: dict) -> bool:
    """The job agent starts after the CPUs show up: a trivial job tells when it takes submissions."""
    proc = subprocess.run([RAY, "job", "submit", f"--address={dashboard}", "--", "python", "-c", "pass"],
                          capture_output=True, text=True, env=env, timeout=120)
    return proc.returncode == 0


def _wait_for(check, seconds: float, proc: subprocess.Popen, log: Path) -> None:
    deadline = time.monotonic() + seconds
    while not check():
        assert proc.poll() is None, log.read_text()[-2000:]
        assert time.monotonic() < deadline, f"timed out; {log.read_text()[-2000:]}"
        time.sleep(1)


def _submit(cluster: dict, out: Path, iterations: int, wait: bool) -> subprocess.Popen:
    sets = [x for k, v in {**SMALL, "ars.iterations": iterations}.items() for x in ("--set", f"{k}={v}")]
    cmd = [RAY, "job", "submit", f"--address={cluster['dashboard']}", f"--working-dir={REPO}", "--",
           sys.executable, "-m", "ars_dist.cli", "train", "configs/quickstart.yaml", *sets, "--address", "auto",
           "--workers", "2", "--out", str(out)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=cluster["env"])


def _local_theta(ray_local, tmp: Path, iterations: int) -> str:
    config = load(CONFIGS / "quickstart.yaml").replace(**{**SMALL, "ars.iterations": iterations})
    pool = WorkerPool(config, 2)
    try:
        state = train(config, pool, RunDir.create(tmp, config))
    finally:
        pool.shutdown()
    return theta_sha256(state.theta)


def test_two_node_job_matches_local_and_survives_losing_a_node(ray_local, two_nodes, tmp_path: Path) -> None:
    expected3 = _local_theta(ray_local, tmp_path / "local3", 3)
    expected5 = _local_theta(ray_local, tmp_path / "local5", 5)

    t0 = time.monotonic()
    job = _submit(two_nodes, tmp_path / "job", 3, wait=True)
    log = job.communicate(timeout=600)[0]
    assert job.returncode == 0, log[-3000:]
    first_job_s = time.monotonic() - t0
    summary = json.loads([line for line in log.splitlines() if line.startswith('{"run_dir"')][-1])
    assert summary["theta_sha256"] == expected3
    rows = [json.loads(line) for line in (tmp_path / "job" / "metrics.jsonl").read_text().splitlines()]
    assert all(len(r["node_ids"]) == 2 for r in rows)  # every iteration's rollouts ran on both nodes
    # the cluster model (issue 36) replays the pool's dispatch over the job's own pair times: across two
    # nodes it reproduces each iteration's measured rollout wall within 15 %, as on one machine
    pairs, walls = cluster_model.measured_pairs(tmp_path / "job")
    for measured, wall in zip(pairs, walls, strict=True):
        assert cluster_model.dispatch(measured, 2).wall_s == pytest.approx(wall, rel=0.15)

    # What `ray submit cluster/….yaml cluster/submit_train.py -- …` runs on the head node
    sets = [x for k, v in {**SMALL, "ars.iterations": 3}.items() for x in ("--set", f"{k}={v}")]
    proc = subprocess.run(
        [sys.executable, str(REPO / "cluster" / "submit_train.py"), "configs/quickstart.yaml", *sets,
         "--workers", "2", "--out", str(tmp_path / "submitted")],
        capture_output=True, text=True, cwd=REPO, timeout=600, env=dict(two_nodes["env"], RAY_ADDRESS=two_nodes["gcs"]),
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads(proc.stdout.strip().splitlines()[-1])["theta_sha256"] == expected3

    t0 = time.monotonic()
    job = _submit(two_nodes, tmp_path / "lossy", 5, wait=False)
    metrics = tmp_path / "lossy" / "metrics.jsonl"
    deadline = time.monotonic() + 300
    while not (metrics.exists() and metrics.read_text().count("\n") >= 1):
        assert job.poll() is None and time.monotonic() < deadline
        time.sleep(0.2)
    time.sleep(1.0)  # inside iteration 2
    _stop(two_nodes["second"])
    log = job.communicate(timeout=600)[0]
    assert job.returncode == 0, log[-3000:]
    summary = json.loads([line for line in log.splitlines() if line.startswith('{"run_dir"')][-1])
    assert summary["theta_sha256"] == expected5
    rows = [json.loads(line) for line in metrics.read_text().splitlines()]
    assert sum(r["worker_restarts"] for r in rows) >= 1 and len(rows[-1]["node_ids"]) == 1
    print(f"two-node job (3 iterations) {first_job_s:.1f} s; with a node lost (5 iterations) "
          f"{time.monotonic() - t0:.1f} s")

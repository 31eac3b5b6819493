"""Hostile input (issue 17): every bad input is exit 2 with one line and nothing written; one writer
per folder; fail-fast addresses; a run folder's code is not imported unless trusted; SIGTERM is clean.

The runs here use the toy env (`ars_workers.examples.toy_env:make`) through the real CLI and a real local Ray: the
properties are the driver's, not the platoon scenario's, and a toy iteration takes milliseconds."""

from __future__ import annotations

import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist.store import checkpoints
from tests.helpers import CONFIGS, REPO, run_cli

QUICKSTART = str(CONFIGS / "quickstart.yaml")
TOY = {"name": "toy", "workers": {"env": "ars_workers.examples.toy_env:make", "count": 2},
       "ars": {"iterations": 4, "directions": 4, "top_directions": 2, "step_size": 0.02, "noise": 0.2},
       "eval": {"every": 0, "episodes": 1}, "logging": {"mcap": "none"}, "checkpoint": {"every": 1, "keep": 3}}


def _toy_config(tmp_path: Path, **ars) -> Path:
    data = json.loads(json.dumps(TOY))
    data["ars"].update(ars)
    path = tmp_path / "toy.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _cli(*args: str, cwd: Path, timeout: float = 300, **env: str) -> subprocess.CompletedProcess:
    environ = {**os.environ, "PYTHONPATH": str(REPO), **env}
    return subprocess.run([sys.executable, "-m", "ars_dist.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=timeout, env=environ)


def _one_error_line(proc: subprocess.CompletedProcess) -> str:
    """The single `error: …` line of a refused command (Ray's own INFO lines aside)."""
    lines = [ln for ln in proc.stderr.splitlines() if " INFO " not in ln]
    assert proc.returncode == 2, proc.stderr
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    return lines[0]


@pytest.fixture(scope="module")
def trained_run(tmp_path_factory) -> Path:
    """A finished 4-iteration toy run (checkpoints 2–4 kept), copied by the tests that damage it."""
    root = tmp_path_factory.mktemp("hardening")
    proc = _cli("train", str(_toy_config(root)), "--out", "run", cwd=root)
    assert proc.returncode == 0, proc.stderr
    return root / "run"


def _copy(run: Path, dest: Path) -> Path:
    import shutil

    shutil.copytree(run, dest)
    return dest


# --- bad values and files: exit 2, one line, nothing written -------------------------------------------

BIG_YAML = "a: [" + "1, " * 400_000 + "1]\n"
CASES = [
    (["train", QUICKSTART, "--set", "ars.step_size=inf"], "ars.step_size: Input should be a finite number"),
    (["train", QUICKSTART, "--set", "scenario.preload=[nan,nan]"], "scenario.preload.0: Input should be a finite"),
    (["train", QUICKSTART, "--set", "scenario.lane_length=1e308"], "scenario.lane_length: Input should be less"),
    (["train", QUICKSTART, "--set", "scenario.signal.yellow=1e-300"], "signal.yellow must be ≥ step_length"),
    (["train", QUICKSTART, "--set", "seed=true"], "seed: expected a number, got true"),
    (["train", QUICKSTART, "--set", "name=/abs/path"], "name: must be a plain name"),
    (["train", QUICKSTART, "--set", "name=../../x"], "name: must be a plain name"),
    (["train", "binary.yaml"], "config file binary.yaml is not UTF-8 text"),
    (["train", "deep.yaml"], "invalid YAML in deep.yaml: nested too deeply"),
    (["train", "big.yaml"], "config file big.yaml is larger than 1 MB"),
    (["eval", QUICKSTART, "--seeds", "0:99999999999"], "at most 100000 episodes"),
    (["eval", QUICKSTART, "--controllers", ","], "names no controller"),
    (["train", QUICKSTART, "--out", "a_file"], "--out a_file is a file, not a directory"),
    (["sweep", "parallel.yaml"], "sweep key 'parallel': Input should be a valid integer"),
    (["sweep", "set.yaml"], "sweep key 'set': Input should be a valid dictionary"),
    (["sweep", "controllers.yaml"], "sweep key 'controllers.0': Input should be 'ars'"),
    (["sweep", "sweepname.yaml"], "sweep key 'name': must be a plain name"),
    (["train", QUICKSTART, "--set", "scenario.platoon.pattern=C H H H H H H H H"],
     "scenario.platoon.pattern: must be 2–8 cars"),
    (["train", QUICKSTART, "--set", "workers.env=gymnasium:CartPole-v1"],
     "gymnasium:CartPole-v1 has an action space Discrete(2); ARS needs a 1-D Box"),
    (["train", QUICKSTART, "--set", "workers.env=gymnasium:Pendulum-v1", "--set", "workers.env_kwargs={nosuch: 1}"],
     "workers.env_kwargs: gymnasium:Pendulum-v1 does not take them"),
    (["train", QUICKSTART, "--set", "workers.env=gymnasium:NoSuchEnv-v0"], "workers.env: gymnasium:NoSuchEnv-v0"),
    (["train", "shortphase.yaml"], "corridor.signals[1].yellow must be ≥ step_length (0.1 s)"),
    (["sweep", "dupseed.yaml"], "sweep key 'grid.seed': two values give the same cell folder (seed=0)"),
    (["sweep", "pendulum.yaml"], "sweep key 'controllers': idm need(s) the platoon env, and cell base runs "
                                 "workers.env gymnasium:Pendulum-v1"),
    (["inspect", QUICKSTART], "is not an .npz file"),
    (["eval", QUICKSTART, "--address", "auto"], "--address auto (RAY_ADDRESS=127.0.0.1:1"),
]


@pytest.mark.parametrize(("args", "message"), CASES, ids=[" ".join(a[:1] + a[2:])[:60] for a, _m in CASES])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path: Path, args: list[str], message: str) -> None:
    (tmp_path / "binary.yaml").write_bytes(b"name: \xff\xfe\x00\x01")
    (tmp_path / "deep.yaml").write_text("a: " + "[" * 5000 + "]" * 5000)
    (tmp_path / "big.yaml").write_text(BIG_YAML)
    (tmp_path / "a_file").write_text("")
    corridor = yaml.safe_load((CONFIGS / "corridor_greenwave.yaml").read_text())
    corridor["scenario"]["corridor"]["signals"][1]["yellow"] = 0.01  # a phase shorter than one SUMO step
    (tmp_path / "shortphase.yaml").write_text(yaml.safe_dump(corridor))
    for name, body in {"parallel": "parallel: x", "set": "set: [1, 2]", "controllers": "controllers: [nope]",
                       "sweepname": "name: ../x", "dupseed": "grid: {seed: [0, 0]}",
                       "pendulum": "set: {workers.env: 'gymnasium:Pendulum-v1'}\ncontrollers: [ars, idm]"}.items():
        (tmp_path / f"{name}.yaml").write_text(f"base: {QUICKSTART}\n{body}\n")
    before = sorted(p.name for p in tmp_path.iterdir())
    started = time.monotonic()
    proc = _cli(*args, cwd=tmp_path, timeout=60, RAY_ADDRESS="127.0.0.1:1")
    assert message in _one_error_line(proc)
    assert time.monotonic() - started < 30  # the address probe fails in seconds, not minutes
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # no runs/, no half-written folder


NETWORK_PROBES = {  # name: (files to write beside the network, scenario keys, SUMO's or our words)
    "garbage": ({"garbage.rou.xml": "this is not xml <<<"}, {"route_files": ["garbage.rou.xml"]},
                "Error: invalid document structure In file"),
    "unknown": ({"unknown.rou.xml": '<routes><vehicle id="v0" depart="10" route="nosuch"/></routes>'},
                {"route_files": ["unknown.rou.xml"]}, "Error: The route 'nosuch' for vehicle 'v0' is not known"),
    "late": ({"late.rou.xml": '<routes><route id="r" edges="left1A1 A1B1"/>'
                              '<flow id="f" begin="25200" end="28800" vehsPerHour="100" route="r"/></routes>'},
             {"route_files": ["late.rou.xml"]}, "scenario.route_files: no vehicle or flow departs before 820 s"),
    "mismatch": ({"mismatch.add.xml": "STATE"}, {"additional_files": ["mismatch.add.xml"]},
                 "Error: Mismatching phase state length in tlLogic 'B1'"),
    "zero": ({"zero.add.xml": "ZERO"}, {"additional_files": ["zero.add.xml"]},
             "Error: Duration of phase 0 for tlLogic 'B1' program 'z' is zero"),
}


@pytest.mark.parametrize("probe", list(NETWORK_PROBES))
def test_a_bad_network_file_is_found_by_sumo_before_any_worker(tmp_path: Path, probe: str) -> None:
    import re
    import shutil

    files, keys, message = NETWORK_PROBES[probe]
    shutil.copy(CONFIGS / "network_example" / "grid.net.xml", tmp_path / "grid.net.xml")
    program = re.search(r'<tlLogic id="B1".*?</tlLogic>', (tmp_path / "grid.net.xml").read_text(), re.S).group(0)
    state = re.search(r'state="([^"]*)"', program).group(1)
    longer = program.replace(f'state="{state}"', f'state="{state}G"', 1)  # one phase with one link too many
    zero = re.sub(r'duration="[^"]*"', 'duration="0"', program, count=1)  # a 0 s first phase
    made = {"STATE": longer.replace('programID="0"', 'programID="x"'),
            "ZERO": zero.replace('programID="0"', 'programID="z"')}
    for name, body in files.items():
        (tmp_path / name).write_text(f"<additional>{made[body]}</additional>" if body in made else body)
    config = yaml.safe_load((CONFIGS / "network_example" / "grid.yaml").read_text())
    config["scenario"].update(keys)
    (tmp_path / "probe.yaml").write_text(yaml.safe_dump(config))
    before = sorted(p.name for p in tmp_path.iterdir())
    for command in (["train", "probe.yaml"], ["train", "probe.yaml", "--dry-run"]):
        line = _one_error_line(_cli(*command, cwd=tmp_path, timeout=120))
        assert message in line, line
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_a_run_pins_its_network_files_contents_and_refuses_an_edited_one(tmp_path: Path) -> None:
    shutil.copy(CONFIGS / "network_example" / "grid.net.xml", tmp_path / "grid.net.xml")
    config = yaml.safe_load((CONFIGS / "network_example" / "grid.yaml").read_text())
    config.update(ars={"iterations": 1, "directions": 1, "top_directions": 1, "step_size": 0.05, "noise": 0.2},
                  eval={"every": 0, "episodes": 1, "seeds_from": 100000}, logging={"mcap": "none"},
                  checkpoint={"every": 1, "keep": 1})
    config["scenario"].update(preload=[10, 10])
    config["mdp"]["horizon"] = 60
    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(config))
    proc = _cli("train", "tiny.yaml", "--out", "run", "--workers", "1", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    pinned = json.loads((tmp_path / "run" / "inputs.json").read_text())
    assert list(pinned) == [str(tmp_path / "grid.net.xml")]
    # the same bytes elsewhere (a published run whose config points into another checkout) are the same input
    (tmp_path / "moved").mkdir()
    shutil.copy(tmp_path / "grid.net.xml", tmp_path / "moved" / "grid.net.xml")
    moved = _cli("eval", "run", "--dry-run", "--set", f"scenario.network={tmp_path / 'moved' / 'grid.net.xml'}",
                 cwd=tmp_path, timeout=120)
    assert moved.returncode == 0, moved.stderr
    net = (tmp_path / "grid.net.xml").read_text()
    (tmp_path / "grid.net.xml").write_text(net.replace('duration="42"', 'duration="41"', 1))  # one phase, 1 s
    for command in (["eval", "run", "--dry-run"], ["train", "--resume", "run", "--dry-run"]):
        line = _one_error_line(_cli(*command, cwd=tmp_path, timeout=120))
        assert f"{tmp_path / 'grid.net.xml'} changed (sha256 " in line and "pass --force" in line, line
        assert _cli(*command, "--force", cwd=tmp_path, timeout=120).returncode == 0


def test_a_published_run_finds_its_network_in_the_repository_above_it_once_its_clone_is_gone(tmp_path: Path) -> None:
    """A sweep cell published in a repository's results/ names the clone that trained it. With that clone
    gone, `eval` finds each pinned file under the same configs/… path in a folder above the run, if its bytes
    are the ones pinned (inputs.json): the same config (hash) evaluates; other bytes there are refused."""
    from ars_dist.algo.running_stats import RunningStats
    from ars_dist.config import load
    from ars_dist.store.run_files import PolicySnapshot, RunDir

    for root in ("clone", "repo"):
        (tmp_path / root / "configs" / "network_example").mkdir(parents=True)
        shutil.copy(CONFIGS / "network_example" / "grid.net.xml", tmp_path / root / "configs" / "network_example")
    config = load(CONFIGS / "network_example" / "grid.yaml",
                  [f"scenario.network={tmp_path / 'clone/configs/network_example/grid.net.xml'}"])
    cell = tmp_path / "repo" / "results" / "s" / "cells" / "seed=0"
    cell.mkdir(parents=True)
    RunDir.create(cell, config).save_policy(PolicySnapshot(np.zeros(3), RunningStats.empty(3), 5, config, list("abc")))
    trained = config.sha256()  # by content, while the clone is there
    shutil.rmtree(tmp_path / "clone")
    proc = _cli("eval", str(cell), "--dry-run", cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["config_sha256"] == trained
    net = tmp_path / "repo" / "configs" / "network_example" / "grid.net.xml"
    net.write_text(net.read_text().replace('duration="42"', 'duration="41"', 1))
    line = _one_error_line(_cli("eval", str(cell), "--dry-run", cwd=tmp_path, timeout=120))
    assert "clone/configs/network_example/grid.net.xml is gone since" in line, line


def test_an_unwritable_out_is_refused_before_ray_starts(tmp_path: Path) -> None:
    proc = _cli("train", QUICKSTART, "--out", "/proc/ars-dist-test/run", cwd=tmp_path, timeout=60)
    assert "--out /proc/ars-dist-test/run" in _one_error_line(proc) and "Started a local Ray" not in proc.stderr


def test_damaged_policy_files_are_exit_2(trained_run: Path, tmp_path: Path) -> None:
    data = (trained_run / "policy.npz").read_bytes()
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(data[: len(data) // 2])
    assert "truncated.npz" in _one_error_line(run_cli("inspect", str(truncated), timeout=60))
    flipped = bytearray(data)
    flipped[len(data) // 3] ^= 0xFF  # a bit flip inside a member: the zip CRC no longer matches
    (tmp_path / "flipped.npz").write_bytes(bytes(flipped))
    assert "flipped.npz" in _one_error_line(run_cli("inspect", str(tmp_path / "flipped.npz"), timeout=60))
    with np.load(trained_run / "policy.npz") as npz:  # a θ of the wrong shape: refused when read
        arrays = {k: npz[k] for k in npz.files}
    arrays["theta"] = np.zeros(arrays["theta"].shape[0] + 1)
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (tmp_path / "shape.npz").write_bytes(buffer.getvalue())
    line = _one_error_line(run_cli("inspect", str(tmp_path / "shape.npz"), timeout=60))
    assert "theta must be 4 floats or m × 4 (one column per observation), got shape (5,) of float64" in line
    arrays["theta"] = np.zeros(4, dtype=np.int64)  # the right shape, not floats: the dtype is named, once
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (tmp_path / "int.npz").write_bytes(buffer.getvalue())
    line = _one_error_line(run_cli("inspect", str(tmp_path / "int.npz"), timeout=60))
    assert line.endswith("is damaged: theta must be 4 floats or m × 4 (one column per observation), got shape (4,) "
                         "of int64") and line.count("is damaged") == 1


def test_eval_json_never_overwrites_what_it_reads(trained_run: Path) -> None:
    before = (trained_run / "policy.npz").read_bytes()
    for target in (trained_run, trained_run / "policy.npz"):
        proc = run_cli("eval", str(target), "--json", str(trained_run / "policy.npz"), timeout=60)
        assert "would overwrite" in _one_error_line(proc) and "this command reads" in proc.stderr
    proc = run_cli("eval", str(trained_run), "--json", str(trained_run / "config.yaml"), timeout=60)
    assert "would overwrite config.yaml of the run" in _one_error_line(proc)
    assert (trained_run / "policy.npz").read_bytes() == before


def test_an_address_whose_listener_is_not_ray_fails_in_seconds(tmp_path: Path) -> None:
    import http.server
    import threading

    server = http.server.HTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        started = time.monotonic()
        proc = _cli("train", QUICKSTART, "--address", f"127.0.0.1:{server.server_port}", "--dry-run", cwd=tmp_path,
                    timeout=60)
        assert "something listens there but it is not a Ray cluster" in _one_error_line(proc)
        assert time.monotonic() - started < 20 and not list(tmp_path.iterdir())
    finally:
        server.shutdown()
        server.server_close()


def _reseal(ckpt: Path) -> None:
    """Rewrite a checkpoint's MANIFEST to match its (edited) files, as a careful forger would."""
    import hashlib

    manifest = {n: hashlib.sha256((ckpt / n).read_bytes()).hexdigest()
                for n in (checkpoints.STATE_FILE, checkpoints.META_FILE)}
    (ckpt / checkpoints.MANIFEST_FILE).write_text(json.dumps(manifest))


def test_resume_falls_back_past_any_damage_and_checks_shapes_before_writing(trained_run: Path,
                                                                           tmp_path: Path) -> None:
    run = _copy(trained_run, tmp_path / "run")
    ckpts = sorted((run / "checkpoints").iterdir())
    (ckpts[-1] / checkpoints.MANIFEST_FILE).write_text("[1, 2]")  # a manifest that is a JSON list
    with zipfile.ZipFile(ckpts[-2] / checkpoints.STATE_FILE) as z:  # a sealed object array
        arrays = {n[:-4]: np.load(io.BytesIO(z.read(n)), allow_pickle=False) for n in z.namelist()}
    arrays["theta"] = np.array([None] * arrays["theta"].shape[0], dtype=object)
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (ckpts[-2] / checkpoints.STATE_FILE).write_bytes(buffer.getvalue())
    _reseal(ckpts[-2])
    assert checkpoints.latest(run).iteration == 2  # both skipped: the intact one before them is used
    (run / "metrics.jsonl").write_text((run / "metrics.jsonl").read_text() + "[1]\n\x00garbage\n5\n")
    proc = _cli("train", "--resume", str(run), "--set", "ars.iterations=5", "--force", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2, 3, 4, 5]
    assert rows[2]["config_changed"] == {"ars.iterations": [4, 5]}


def test_resume_refuses_a_hand_edited_config_naming_the_key(trained_run: Path, tmp_path: Path) -> None:
    run = _copy(trained_run, tmp_path / "run")
    text = (run / "config.yaml").read_text()
    (run / "config.yaml").write_text(text.replace("step_size: 0.02", "step_size: 0.5"))
    line = _one_error_line(_cli("train", "--resume", str(run), cwd=tmp_path))
    assert "config.yaml differs from checkpoint ckpt-000004 at ars.step_size (0.02 → 0.5)" in line
    assert (run / "config.yaml").read_text() != text  # the user's edit is kept, not silently rewritten


def test_a_run_folders_env_is_not_imported_unless_trusted(trained_run: Path, tmp_path: Path) -> None:
    run = _copy(trained_run, tmp_path / "run")
    with np.load(run / "policy.npz") as npz:
        arrays = {k: npz[k] for k in npz.files}
    config = json.loads(str(arrays["config_json"]))
    config["workers"]["env"] = "this:s"  # importing `this` prints the Zen of Python: visible if it ran
    arrays["config_json"] = np.array(json.dumps(config))
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (run / "policy.npz").write_bytes(buffer.getvalue())
    proc = _cli("eval", str(run), cwd=tmp_path, timeout=60)
    assert "names workers.env 'this:s', which is not built into ars-dist" in _one_error_line(proc)
    assert "Zen of Python" not in proc.stdout + proc.stderr
    ckpt = sorted((run / "checkpoints").iterdir())[-1]  # the same, through a resealed checkpoint
    meta = json.loads((ckpt / checkpoints.META_FILE).read_text())
    meta["config"]["workers"]["env"] = "this:s"
    (ckpt / checkpoints.META_FILE).write_text(json.dumps(meta))
    _reseal(ckpt)
    proc = _cli("eval", str(ckpt), cwd=tmp_path, timeout=60)
    assert "names workers.env 'this:s'" in _one_error_line(proc) and "Zen of Python" not in proc.stdout
    proc = _cli("eval", str(run), "--trust", cwd=tmp_path, timeout=60)  # trusted: imported (and not callable)
    assert "'this:s' is not a callable" in _one_error_line(proc) and "Zen of Python" in proc.stdout


# --- one writer per folder ------------------------------------------------------------------------------

def _start_long_run(tmp_path: Path, out: str, **env: str) -> subprocess.Popen:
    config = _toy_config(tmp_path, iterations=100_000)
    proc = subprocess.Popen([sys.executable, "-m", "ars_dist.cli", "train", str(config), "--out", out],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                            env={**os.environ, "PYTHONPATH": str(REPO), **env})
    for line in proc.stderr:
        if line.startswith("iter 5/"):
            return proc
    raise AssertionError(f"the run did not start: {proc.wait()}")


def test_a_second_writer_is_refused_naming_the_holder(tmp_path: Path) -> None:
    proc = _start_long_run(tmp_path, "run")
    try:
        line = _one_error_line(_cli("train", "--resume", "run", cwd=tmp_path, timeout=60))
        assert f"run is being written by PID {proc.pid} on host " in line
        sweep = tmp_path / "s.yaml"
        sweep.write_text(f"base: {_toy_config(tmp_path)}\ngrid: {{seed: [0]}}\ncontrollers: [ars]\n")
        (tmp_path / "sweep_out").mkdir()
        holder = subprocess.Popen([sys.executable, "-c", "import fcntl, os, sys, time; "
                                   "fd = os.open('sweep_out/.lock', os.O_RDWR | os.O_CREAT); "
                                   "fcntl.flock(fd, fcntl.LOCK_EX); os.write(fd, b'PID 424242 on host h'); "
                                   "print('held', flush=True); time.sleep(60)"],
                                  cwd=tmp_path, stdout=subprocess.PIPE, text=True)
        assert holder.stdout.readline().strip() == "held"
        try:
            line = _one_error_line(_cli("sweep", str(sweep), "--out", "sweep_out", cwd=tmp_path, timeout=60))
            assert "sweep_out is being written by PID 424242 on host h" in line
            assert sorted(p.name for p in (tmp_path / "sweep_out").iterdir()) == [".lock"]
        finally:
            holder.kill()
            holder.wait()
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=60)


def test_sigterm_exits_143_and_the_run_resumes_to_the_same_theta(tmp_path: Path) -> None:
    ray_tmp = Path(tempfile.mkdtemp(prefix="r", dir="/tmp"))  # short: Ray's socket paths must fit 107 bytes
    proc = _start_long_run(tmp_path, "run", RAY_TMPDIR=str(ray_tmp))
    assert list(ray_tmp.glob("ray/session_2*"))  # the local Ray's session folder, while it runs
    proc.send_signal(signal.SIGTERM)
    rest = proc.stderr.read()
    assert proc.wait(timeout=60) == 143
    assert "terminated (SIGTERM)" in rest and "SIGTERM received" not in rest  # no C++ stack dump
    assert not list(ray_tmp.glob("ray/session_2*"))  # a clean stop removes it, as exit 0 does
    shutil.rmtree(ray_tmp, ignore_errors=True)
    assert not list((tmp_path / "run").glob(".*.tmp"))
    done = int(checkpoints.latest(tmp_path / "run").iteration)
    total = done + 3
    resumed = _cli("train", "--resume", "run", "--set", f"ars.iterations={total}", "--force", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    calm = _cli("train", str(_toy_config(tmp_path, iterations=total)), "--out", "calm_run", cwd=tmp_path)
    assert calm.returncode == 0, calm.stderr
    assert json.loads(resumed.stdout)["theta_sha256"] == json.loads(calm.stdout)["theta_sha256"]


SIGTERM_SEEN_BY_A_THREAD = """
import os, signal, sys, threading, time
from ars_dist.pool import ray_session
ray_session.handle_sigterm()
seen, blocked = [], threading.Event()
def rollouts():  # a sweep's thread: polls its actors, and must stop re-issuing the moment SIGTERM lands
    blocked.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and not ray_session.terminating():
        time.sleep(0.01)
    seen.append(ray_session.terminating())
worker = threading.Thread(target=rollouts)
worker.start()
signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM})  # the kernel hands it to another thread
blocked.set()
os.kill(os.getpid(), signal.SIGTERM)
try:
    worker.join()  # the main thread runs no Python meanwhile: its handler cannot have told anyone
except ray_session.Terminated:  # the handler, once the join is over
    pass
print("seen" if seen == [True] else "missed", flush=True)
"""


def test_every_thread_knows_of_a_sigterm_before_the_main_threads_handler_runs() -> None:
    """Python runs a signal's handler in the main thread, and only when that thread runs Python; a sweep's
    thread that learns of the SIGTERM only from the handler re-issues its dead actors' tasks to a dying Ray,
    whose core then ends the process with exit 1 (seen once in CI). Here the signal lands in another thread
    while the main thread waits in a join: `terminating()` must still report it, from the rollout thread."""
    proc = subprocess.run([sys.executable, "-c", SIGTERM_SEEN_BY_A_THREAD], capture_output=True, text=True,
                          timeout=60, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert (proc.returncode, proc.stdout.strip()) == (0, "seen"), proc.stderr


@pytest.mark.slow
def test_sigterm_to_the_whole_process_group_stops_a_sweep(tmp_path: Path) -> None:
    """`kill -TERM -- -PGID` (a batch scheduler's cancel, a shell's job control) reaches the driver, the Ray
    processes and the actors at once: the driver must stop with 143, not re-issue the dead actors' tasks to
    a Ray that is going away (a sweep used to hang there for a minute, then die of Ray's lost GCS), and the
    finished cell stays finished."""
    sweep = tmp_path / "s.yaml"  # real SUMO: the signal lands inside an iteration of seconds
    sweep.write_text(f"base: {CONFIGS / 'quickstart.yaml'}\nset: {{logging.mcap: none, eval.every: 0, "
                     "workers.count: 2}\ngrid: {ars.iterations: [1, 100000]}\n"
                     "controllers: [ars]\nparallel: 1\n")
    ray_tmp = Path(tempfile.mkdtemp(prefix="r", dir="/tmp"))  # short: Ray's socket paths must fit 107 bytes
    proc = subprocess.Popen([sys.executable, "-m", "ars_dist.cli", "sweep", str(sweep), "--out", "out"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                            start_new_session=True,
                            env={**os.environ, "PYTHONPATH": str(REPO), "RAY_TMPDIR": str(ray_tmp)})
    try:
        metrics = tmp_path / "out" / "cells" / "iterations=100000" / "run" / "metrics.jsonl"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None and (
                not metrics.exists() or len(metrics.read_text().splitlines()) < 2):
            time.sleep(0.2)
        assert proc.poll() is None and metrics.exists(), "the second cell did not start"
        os.killpg(proc.pid, signal.SIGTERM)
        code, err = proc.wait(timeout=120), proc.stderr.read()
        assert code == 143, err[-3000:]
        assert "terminated (SIGTERM)" in err
        assert (tmp_path / "out" / "cells" / "iterations=1" / "result.json").exists()
        again = _cli("sweep", str(sweep), "--out", "out", "--dry-run", cwd=tmp_path)
        assert json.loads(again.stdout)["finished"] == 1, again.stderr
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        shutil.rmtree(ray_tmp, ignore_errors=True)


def test_a_diverging_update_stops_the_run_keeping_the_last_finite_theta(tmp_path: Path) -> None:
    config = _toy_config(tmp_path, iterations=20, step_size=100)
    data = yaml.safe_load(config.read_text())
    data["workers"]["env"] = "tests.fault_envs:nan_when_far"
    config.write_text(yaml.safe_dump(data))
    proc = _cli("train", str(config), "--out", "run", cwd=tmp_path)
    assert proc.returncode == 1
    assert "θ became non-finite at iteration 2 (ars.step_size 100.0" in proc.stderr
    with np.load(tmp_path / "run" / "policy.npz") as npz:
        assert int(npz["iteration"]) == 1 and np.all(np.isfinite(npz["theta"]))
    for line in (tmp_path / "run" / "metrics.jsonl").read_text().splitlines():
        json.loads(line, parse_constant=lambda token: pytest.fail(f"non-JSON token {token}"))


def test_a_sigkilled_drivers_ray_processes_are_gone_within_seconds(tmp_path: Path) -> None:
    from ars_dist.pool import orphan_reaper

    proc = _start_long_run(tmp_path, "run")
    ours = {pid: orphan_reaper.start_ticks(pid) for pid in orphan_reaper.descendants(proc.pid)}
    assert len(ours) >= 4  # GCS, raylet, agents, the two rollout workers, the reaper
    proc.kill()
    proc.wait()
    deadline = time.monotonic() + 20  # Ray alone leaves its agents ≈ 60 s
    while time.monotonic() < deadline and any(orphan_reaper.start_ticks(p) == t for p, t in ours.items()):
        time.sleep(0.5)
    assert [p for p, t in ours.items() if orphan_reaper.start_ticks(p) == t] == []


def test_a_banked_run_resumes_to_the_theta_of_an_uncut_one(tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    """A training longer than a session is banked (`tools.publish --bank-run`: its files and newest
    checkpoint only) and resumed from the bank on another machine: the same θ as the run never cut."""
    from tools import publish

    cut = _cli("train", str(_toy_config(tmp_path, iterations=2)), "--out", "cut", cwd=tmp_path)
    assert cut.returncode == 0, cut.stderr
    assert publish.main(["--bank-run", str(tmp_path / "cut"), str(tmp_path / "bank" / "seed=0")]) == 0
    banked = tmp_path / "bank" / "seed=0"
    assert [p.name for p in (banked / "checkpoints").iterdir()] == ["ckpt-000002"]  # the newest only
    assert (banked / "metrics.jsonl").read_text() == (tmp_path / "cut" / "metrics.jsonl").read_text()
    shutil.rmtree(tmp_path / "cut")  # the machine that ran it is gone
    resumed = _cli("train", "--resume", str(banked), "--set", "ars.iterations=4", "--force", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    calm = _cli("train", str(_toy_config(tmp_path, iterations=4)), "--out", "calm", cwd=tmp_path)
    assert calm.returncode == 0, calm.stderr
    assert json.loads(resumed.stdout)["theta_sha256"] == json.loads(calm.stdout)["theta_sha256"]
    capsys.readouterr()
    assert publish.main(["--bank-run", str(tmp_path / "nothing"), str(tmp_path / "bank" / "x")]) == 2
    err = capsys.readouterr().err.splitlines()  # one line naming the folder, nothing written
    assert err == [f"error: nothing to bank: {tmp_path / 'nothing'} has no checkpoints to resume from"]
    assert sorted(p.name for p in (tmp_path / "bank").iterdir()) == ["seed=0"]

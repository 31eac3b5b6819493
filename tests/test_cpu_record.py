"""tools/cpu_record: the CPU time of a process tree per metrics row, across a resumed segment."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from tools import cpu_record

# A "training" whose CPU is burnt by a grandchild: each iteration spins ~0.8 s of CPU in a child process that
# then idles past a sample (as Ray's long-lived workers do), and appends its metrics row; a second segment
# drops row 2 (a resume from the checkpoint at 1) and re-does it.
FAKE = r"""
import json, subprocess, sys, time
metrics, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rows = open(metrics).read().splitlines() if first > 1 else []
open(metrics, "w").write("".join(r + "\n" for r in rows[:first - 1]))
for j in range(first, last + 1):
    spin = "import time\nt = time.process_time()\nwhile time.process_time() - t < 0.8: pass\ntime.sleep(0.5)"
    subprocess.run([sys.executable, "-c", spin])
    with open(metrics, "a") as f:
        f.write(json.dumps({"iteration": j, "eval_return": 10.0 * j}) + "\n")
    time.sleep(1.5)
"""


def test_cpu_per_iteration_counts_the_whole_tree_once_across_a_resume(tmp_path: Path) -> None:
    script, metrics, log = tmp_path / "fake.py", tmp_path / "metrics.jsonl", tmp_path / "cpu.jsonl"
    script.write_text(FAKE)
    assert cpu_record.record([sys.executable, str(script), str(metrics), "1", "2"], metrics, log, every_s=0.2) == 0
    assert cpu_record.record([sys.executable, str(script), str(metrics), "2", "3"], metrics, log, every_s=0.2) == 0
    records = [json.loads(line) for line in log.read_text().splitlines()]
    counted = [(r["segment"], r["iteration"]) for r in records if r["iteration"] is not None]
    assert counted == [(1, 1), (1, 2), (2, 2), (2, 3)]
    for r in records:
        if r["iteration"] is not None:  # 0.8 s of a grandchild's CPU, plus the interpreters' start-up
            assert 0.75 < r["cpu_s"] < 1.6, r
    out = cpu_record.summary(log, metrics, target=20.0, cpus=2)
    counts = (out["iterations"], out["iterations_without_record"], out["segments"], out["target_iteration"])
    assert counts == (3, 0, 2, 2)
    kept = {(1, 1), (2, 2), (2, 3)}
    cpu = sum(r["cpu_s"] for r in records if (r["segment"], r["iteration"]) in kept)
    assert out["cpu_s"] == round(cpu, 1)
    redone = next(r["cpu_s"] for r in records if (r["segment"], r["iteration"]) == (1, 2))
    shutdown = sum(r["cpu_s"] for r in records if r["iteration"] is None)
    assert abs(out["cpu_s_not_counted"] - (redone + shutdown)) < 0.11
    to_target = sum(r["cpu_s"] for r in records if (r["segment"], r["iteration"]) in {(1, 1), (2, 2)})
    assert out["cpu_minutes_to_target"] == round(to_target / 60, 1)


def test_bad_input_is_one_line_and_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    log, metrics = tmp_path / "cpu.jsonl", tmp_path / "metrics.jsonl"
    metrics.write_text('{"iteration": 1}\n')
    for argv, message in ((["--summary", str(log), "--metrics", str(metrics)], f"--summary {log}: no such file"),
                          (["--metrics", str(metrics)], "give --log FILE -- CMD … (or --summary FILE)")):
        with pytest.raises(SystemExit) as stop:
            cpu_record.main(argv)
        assert stop.value.code == 2 and message in capsys.readouterr().err
    log.write_text("{not json\n")
    with pytest.raises(SystemExit) as stop:
        cpu_record.main(["--summary", str(log), "--metrics", str(metrics)])
    err = capsys.readouterr().err.strip().splitlines()
    assert stop.value.code == 2 and f"{log} or {metrics}: not a CPU log and a metrics.jsonl" in err[-1]


def _hand_run(tmp_path: Path) -> tuple[Path, Path]:
    """Two iterations of 10 episodes each (20 and 30 steps long), 3 and 5 CPU-s, evaluated at the second."""
    run = tmp_path / "run"
    run.mkdir()
    rows = [{"iteration": 1, "rollouts": 10, "decision_steps": 200, "eval_return": None},
            {"iteration": 2, "rollouts": 10, "decision_steps": 300, "eval_return": 42.04}]
    (run / "metrics.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    log = tmp_path / "cpu.jsonl"
    log.write_text("".join(json.dumps({"segment": 1, "iteration": i, "cpu_s": c, "wall_s": 2 * c}) + "\n"
                           for i, c in ((1, 3.0), (2, 5.0))))
    return run / "metrics.jsonl", log


def test_the_projection_adds_the_remaining_episodes_at_the_measured_cpu_per_step(tmp_path: Path) -> None:
    metrics, log = _hand_run(tmp_path)
    out = cpu_record.summary(log, metrics, target=100.0, cpus=2, project_episodes=620, max_steps=50, tail=1)
    # 8 CPU-s over 500 steps: 16 ms a step; 600 episodes left, 30 steps (the last iteration's) or 50 each
    assert out["curve"] == [{"iteration": 2, "episodes": 20, "eval_return": 42.0}]
    proj = out["projection"]
    assert (proj["episodes_done"], proj["env_steps_done"], proj["cpu_ms_per_env_step"], proj["episode_steps_now"]) \
        == (20, 500, 16.0, 30.0)
    assert (proj["cpu_minutes_low"], proj["cpu_minutes_high"]) == (round((8 + 600 * 30 * 0.016) / 60),
                                                                   round((8 + 600 * 50 * 0.016) / 60))
    assert proj["wall_hours_high"] == round(2 * (8 + 600 * 50 * 0.016) / 3600, 1)  # wall ran at 2 s per CPU-s


def test_a_published_record_renders_its_row(tmp_path: Path) -> None:
    from ars_dist import config as config_file
    from tools import results_tables

    metrics, log = _hand_run(tmp_path)
    config = Path(__file__).resolve().parents[1] / "configs" / "mujoco" / "humanoid.yaml"
    (metrics.parent / "config.yaml").write_text(config.read_text())
    dest = tmp_path / "results" / "seed=3"
    assert cpu_record.main(["--summary", str(log), "--metrics", str(metrics), "--target", "100", "--cpus", "2",
                            "--project-episodes", "620", "--max-steps", "50", "--publish", str(dest)]) == 0
    assert sorted(p.name for p in dest.iterdir()) == ["config.yaml", "cpu.jsonl", "metrics.jsonl", "provenance.json",
                                                      "summary.json"]
    prov = json.loads((dest / "provenance.json").read_text())
    assert prov["config_sha256"] == {"humanoid": config_file.load(config).sha256()} and prov["wall_s"] == 16.0
    assert prov["command"][:4] == ["python", "-m", "tools.cpu_record", "--summary"]
    row = results_tables.cpu_record_table(dest.parent).splitlines()[-1]
    # tail 5 (the default) averages both iterations: 500 steps over 20 episodes; (8 + 600 × 25 or 50 × 0.016) / 60
    assert row == "| 3 | 2 (20) | 42 → 42 (42) | – | 0 (0.0, 1) | 16.0 | 25.0 | 4–8 at 620 episodes |"


def test_bad_projection_and_publish_flags_are_one_line_and_exit_2(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    metrics, log = _hand_run(tmp_path)
    base = ["--summary", str(log), "--metrics", str(metrics)]
    dest = tmp_path / "out"
    for argv, message in (
            ([*base, "--project-episodes", "0"], "--project-episodes 0: must be a positive number"),
            ([*base, "--project-episodes", "620", "--max-steps", "-1"], "--max-steps -1: must be a positive number"),
            ([*base, "--publish", str(dest)], f"--publish: {metrics.parent / 'config.yaml'}: no such file"),
            (["--metrics", str(metrics), "--log", str(log), "--publish", str(dest), "--", "true"],
             "--publish and --project-episodes go with --summary, not with --log")):
        with pytest.raises(SystemExit) as stop:
            cpu_record.main(argv)
        assert stop.value.code == 2 and message in capsys.readouterr().err
    assert not dest.exists()  # nothing half-written
    metrics.write_text('{"iteration": 1, "rollouts": 0, "decision_steps": 0, "eval_return": null}\n')
    with pytest.raises(SystemExit) as stop:
        cpu_record.main([*base, "--project-episodes", "620"])
    assert stop.value.code == 2 and "no counted training steps to project from" in capsys.readouterr().err

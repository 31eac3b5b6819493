"""The independent V2-t of tools/reference_ars: its update is the paper's formula (and the engine's), its
statistics those of numpy, and a run on a real Gymnasium env is a pure function of its seed."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from ars_dist.algo import ars
from tools import reference_ars


def test_the_update_is_algorithm_2_on_a_two_direction_example() -> None:
    theta = np.zeros((1, 2))
    deltas = np.array([[[1.0, 0.0]], [[0.0, 1.0]]])
    r_plus, r_minus = np.array([3.0, 1.0]), np.array([1.0, 0.0])
    # b = 1 keeps k = 0 (max 3 > 1): σ_R = std(3, 1) = 1, θ = 0.1 · (3 − 1) · δ_0
    np.testing.assert_array_equal(reference_ars.update(theta, deltas, r_plus, r_minus, 1, 0.1), [[0.2, 0.0]])
    # b = 2: σ_R = std(3, 1, 1, 0) = √1.1875, θ = 0.1 / (2 σ_R) · (2 δ_0 + 1 δ_1)
    expected = 0.1 / (2 * np.sqrt(1.1875)) * np.array([[2.0, 1.0]])
    got = reference_ars.update(theta, deltas, r_plus, r_minus, 2, 0.1)
    np.testing.assert_allclose(got, expected, rtol=1e-15)
    np.testing.assert_allclose(got, ars.ars_step(theta, deltas, r_plus, r_minus, 2, 0.1).theta, rtol=1e-15)


def test_the_state_sums_give_numpys_mean_and_a_zero_scale_for_a_constant_feature() -> None:
    sums = reference_ars.StateSums(3)
    np.testing.assert_array_equal(sums.mean_scale()[1], [1.0, 1.0, 1.0])  # Σ_0 = I
    rows = np.array([[1.0, 5.0, 2.0], [3.0, 5.0, 4.0], [8.0, 5.0, 0.0]])
    sums.add(rows[:2])
    sums.add(rows[2:])
    mean, scale = sums.mean_scale()
    np.testing.assert_allclose(mean, rows.mean(axis=0))
    np.testing.assert_allclose(scale[[0, 2]], 1 / rows.std(axis=0)[[0, 2]])
    assert scale[1] == 0.0


def test_a_real_run_is_a_pure_function_of_its_seed(tmp_path: Path) -> None:
    pytest.importorskip("gymnasium")
    common = ["--env", "Pendulum-v1", "--seeds", "3:3", "--episodes", "8", "--directions", "2", "--top", "1",
              "--eval-every", "1", "--eval-episodes", "2", "--test-episodes", "2"]
    docs = []
    for name in ("a", "b"):
        assert reference_ars.main([*common, "--out", str(tmp_path / name)]) == 0
        docs.append(json.loads((tmp_path / name / "seed=3.json").read_text()))
    a, b = docs
    assert [p["episodes"] for p in a["learning_curve"]] == [4, 8]
    assert a["env_steps"] == 8 * 200  # Pendulum's 200-step horizon
    assert a["test_return"] == b["test_return"] and a["test_return"] < 0
    assert [p["eval_return"] for p in a["learning_curve"]] == [p["eval_return"] for p in b["learning_curve"]]
    assert a["provenance"]["command"][:3] == ["python", "-m", "tools.reference_ars"]


def test_bad_arguments_are_one_line_and_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        reference_ars.main(["--env", "Pendulum-v1", "--seeds", "0:1", "--top", "3", "--out", "/tmp/x"])
    assert stop.value.code == 2
    assert "--top 3 must be ≤ --directions 1" in capsys.readouterr().err
    assert reference_ars.main(["--env", "NoSuchEnv-v9", "--seeds", "0:0", "--out", "/tmp/x"]) == 2
    assert "--env NoSuchEnv-v9" in capsys.readouterr().err

"""Time to a policy from metrics rows: the wall to the final θ and to 95 % of the way to the final return."""

from __future__ import annotations

import pytest

from ars_dist.experiments import time_to_policy


def _rows(returns: dict[int, float]) -> list[dict]:
    return [{"iteration": i, "iterations_this_session": i, "elapsed_s": 10.0 * i, "eval_return": returns.get(i)}
            for i in range(1, 11)]


def test_the_wall_to_95_percent_of_the_final_return() -> None:
    # first −1000 (it. 2), final −500 (it. 10): target −1000 + 0.95 × 500 = −525; it. 6 (−520) is the first past it
    doc = time_to_policy.summarise(_rows({2: -1000.0, 4: -600.0, 6: -520.0, 8: -530.0, 10: -500.0}))
    assert doc["target_return"] == pytest.approx(-525.0)
    assert doc["iteration_reaching_target"] == 6 and doc["wall_to_target_s"] == 60.0
    assert doc["wall_to_final_theta_s"] == 100.0 and doc["evaluations"] == 5


def test_a_resumed_run_or_too_few_evaluations_is_refused() -> None:
    rows = _rows({2: -1.0, 10: -0.5})
    rows[5]["iterations_this_session"] = 1
    with pytest.raises(ValueError, match="spans several sessions"):
        time_to_policy.summarise(rows)
    with pytest.raises(ValueError, match="fewer than 2 evaluations"):
        time_to_policy.summarise(_rows({10: -0.5}))


def test_a_missing_run_is_one_line_and_exit_2(tmp_path, capsys) -> None:
    assert time_to_policy.main([str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {tmp_path / 'nowhere' / 'metrics.jsonl'}: ") and "\n" not in err

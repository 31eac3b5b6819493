"""Statistics with the training seed as the unit of a claim about a learner (Agarwal et al. 2021, "Deep RL
at the Edge of the Statistical Precipice").

A learner's result at one setting is a set of runs, one per training seed, each summarised by its mean
over the test episodes. Episodes of one run move together (they share its θ), so they are never pooled
with another run's as if independent: a paired difference is formed per training seed first (the mean
over the test seeds both controllers ran on), and the CI is over those per-seed means (Student t). A fixed
controller (IDM, GLOSA) is one run. Pure numpy, no I/O.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

# Two-sided 95 % Student-t quantiles for 1…30 degrees of freedom; the normal 1.96 beyond.
_T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
        2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
        2.045, 2.042)
FIXED_CONTROLLERS = ("idm", "glosa", "sumo_idm")  # rule-based: no training seed, one run
PAIRED_KEYS = {"return": "return", "energy_wh": "energy_per_vehicle_wh", "delay_s": "delay_per_vehicle_s"}
CRAWL_MARGIN_S = 60.0  # a run "crawls" when its delay per vehicle exceeds IDM's by more than this
BOOTSTRAP_REPS = 4000  # resamples for the P(improvement) CI; a fixed RNG seed keeps the tables reproducible


def t95(df: float) -> float:
    """The two-sided 95 % t quantile at `df` degrees of freedom (rounded down: a conservative CI)."""
    k = int(np.floor(df))
    if k < 1:
        raise ValueError(f"t quantile needs at least 1 degree of freedom, got {df}")
    return _T95[k - 1] if k <= len(_T95) else 1.96


def mean_ci(values: Sequence[float | None]) -> dict[str, Any]:
    """Mean, sample std, n and the half-width of the 95 % t CI of the mean (None below two values)."""
    x = np.array([v for v in values if v is not None], dtype=np.float64)
    if len(x) == 0:
        return {"mean": None, "std": None, "ci95": None, "n": 0}
    if len(x) == 1:
        return {"mean": float(x[0]), "std": None, "ci95": None, "n": 1}
    std = float(x.std(ddof=1))
    return {"mean": float(x.mean()), "std": std, "ci95": t95(len(x) - 1) * std / np.sqrt(len(x)), "n": len(x)}


def crossed(episode: dict[str, Any]) -> bool:
    return episode.get("ended_by") in (None, "crossed")  # None: an eval.json from before ended_by


def seed_means(members: Sequence[dict[str, Any]], controller: str, key: str) -> list[float]:
    """Per run (one member each, a training seed's cell) the controller's mean `key` over its test episodes."""
    out = []
    for m in members:
        res = m["controllers"].get(controller)
        if res is not None and res.get(key) is not None:
            out.append(float(res[key]))
    return out


def paired_per_seed(member: dict[str, Any], a: str, b: str) -> dict[str, list[float]]:
    """a − b on each test seed both ran (common random numbers) within one run; energy where both got across."""
    diffs: dict[str, list[float]] = {key: [] for key in PAIRED_KEYS}
    if a not in member["controllers"] or b not in member["controllers"]:
        return diffs
    theirs = {e["seed"]: e for e in member["controllers"][b].get("episodes", [])}
    for e in member["controllers"][a].get("episodes", []):
        other = theirs.get(e["seed"])
        if other is None:
            continue
        for key, field in PAIRED_KEYS.items():
            if key == "energy_wh" and not (crossed(e) and crossed(other)):
                continue
            diffs[key].append(e[field] - other[field])
    return diffs


def paired_over_seeds(members: Sequence[dict[str, Any]], a: str, b: str) -> dict[str, Any]:
    """a − b: per training seed the mean paired difference over its test seeds, then the mean and 95 % t CI
    over the training seeds (`{a}_minus_{b}_{key}`, `…_ci95`, `{a}_minus_{b}_seeds`). With one training
    seed there is no CI over seeds: `…_ci95` is None and `…_ci95_one_policy` holds the CI over its test
    seeds, the variation of that one fixed policy."""
    per_seed = [paired_per_seed(m, a, b) for m in members]
    per_seed = [d for d in per_seed if d["return"]]
    out: dict[str, Any] = {f"{a}_minus_{b}_seeds": len(per_seed)}
    for key in PAIRED_KEYS:
        st = mean_ci([float(np.mean(d[key])) for d in per_seed if d[key]])
        out[f"{a}_minus_{b}_{key}"], out[f"{a}_minus_{b}_{key}_ci95"] = st["mean"], st["ci95"]
        if len(per_seed) == 1:
            out[f"{a}_minus_{b}_{key}_ci95_one_policy"] = mean_ci(per_seed[0][key])["ci95"]
    return out


def welch(x: Sequence[float], y: Sequence[float]) -> dict[str, Any]:
    """mean(x) − mean(y) of two learners' per-seed means, with the 95 % Welch t CI (None when either has fewer
    than two runs: one run of a learner says nothing about its seed-to-seed spread)."""
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if len(xa) == 0 or len(ya) == 0:
        return {"mean": None, "ci95": None, "df": None}
    diff = float(xa.mean() - ya.mean())
    if len(xa) < 2 or len(ya) < 2:
        return {"mean": diff, "ci95": None, "df": None}
    vx, vy = xa.var(ddof=1) / len(xa), ya.var(ddof=1) / len(ya)
    if vx + vy == 0:
        return {"mean": diff, "ci95": 0.0, "df": float(len(xa) + len(ya) - 2)}
    df = (vx + vy) ** 2 / (vx**2 / (len(xa) - 1) + vy**2 / (len(ya) - 1))
    return {"mean": diff, "ci95": float(t95(df) * np.sqrt(vx + vy)), "df": float(df)}


def _p_improvement(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """P(X > Y) (ties count one half), the Mann–Whitney statistic over all run pairs; batched over axis 0."""
    gt = (x[..., :, None] > y[..., None, :]).mean(axis=(-2, -1))
    eq = (x[..., :, None] == y[..., None, :]).mean(axis=(-2, -1))
    return np.asarray(gt + 0.5 * eq)


def probability_of_improvement(x: Sequence[float], y: Sequence[float], reps: int = BOOTSTRAP_REPS,
                               rng_seed: int = 0) -> dict[str, Any]:
    """P(a run of X scores above a run of Y), higher scores better (rliable's `probability_of_improvement`
    on one task), with a 95 % CI: against a fixed controller (Y one run) P is the share of X's runs above
    it, a binomial proportion, so the CI is Wilson's (a bootstrap of 3 runs all above would claim
    [1.00–1.00]); between two learners, the percentile CI of a stratified bootstrap (each learner's
    runs resampled on their own), as rliable computes it."""
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if len(xa) == 0 or len(ya) == 0:
        return {"p": None, "lo": None, "hi": None, "runs": (len(xa), len(ya))}
    p = float(_p_improvement(xa, ya))
    if len(ya) == 1:
        lo, hi = wilson(p * len(xa), len(xa))
        return {"p": p, "lo": lo, "hi": hi, "runs": (len(xa), 1)}
    rng = np.random.default_rng(rng_seed)
    xb = xa[rng.integers(0, len(xa), size=(reps, len(xa)))]
    yb = ya[rng.integers(0, len(ya), size=(reps, len(ya)))]
    boot = _p_improvement(xb, yb)
    return {"p": p, "lo": float(np.percentile(boot, 2.5)),
            "hi": float(np.percentile(boot, 97.5)), "runs": (len(xa), len(ya))}


def wilson(k: float, n: int) -> tuple[float | None, float | None]:
    """The 95 % Wilson score interval of a binomial proportion k/n (a tie counted one half may make k a half)."""
    if n == 0:
        return None, None
    z, p = 1.959964, k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def fisher_exact(k1: int, n1: int, k2: int, n2: int) -> float:
    """Two-sided p of Fisher's exact test that k1/n1 and k2/n2 share one rate (e.g. the share of training
    seeds reaching a threshold in two implementations): the total probability, with the margins fixed, of
    every table no more likely than the one seen."""
    from math import comb

    hits, total = k1 + k2, n1 + n2
    if not (0 <= k1 <= n1 and 0 <= k2 <= n2) or total == 0:
        raise ValueError(f"fisher_exact needs 0 ≤ k ≤ n, got {k1}/{n1} and {k2}/{n2}")

    def prob(a: int) -> float:  # hypergeometric: a of the hits in the first group
        return comb(n1, a) * comb(n2, hits - a) / comb(total, hits)

    seen = prob(k1)
    tables = range(max(0, hits - n2), min(n1, hits) + 1)
    return float(min(1.0, sum(q for q in map(prob, tables) if q <= seen * (1 + 1e-9))))


def crawl_fraction(delays: Sequence[float], idm_delay: float | None,
                   margin: float = CRAWL_MARGIN_S) -> dict[str, Any]:
    """How many runs crawl (delay per vehicle > IDM's + `margin`), out of how many, with the Wilson CI."""
    if idm_delay is None:
        return {"k": None, "n": len(delays), "lo": None, "hi": None}
    k = sum(1 for d in delays if d > idm_delay + margin)
    lo, hi = wilson(k, len(delays))
    return {"k": k, "n": len(delays), "lo": lo, "hi": hi}


def verdict(mean: float | None, ci: float | None, runs: int, better: str, worse: str) -> str:
    """The word a table prints for a − b (positive favours a): who is ahead beyond the 95 % CI over training
    seeds, "level" inside it, "not established" without a CI over seeds (one training seed)."""
    if mean is None:
        return "–"
    if runs < 2 or ci is None:
        return "not established (1 training seed)"
    if mean - ci > 0:
        return f"{better} ahead"
    if mean + ci < 0:
        return f"{worse} ahead"
    return "level"

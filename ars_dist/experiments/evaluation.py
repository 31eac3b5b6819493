"""Evaluation: run controllers on the same held-out seeds on the pool, summarise as the paper's Table II."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np

from ars_dist.algo.mlp_policy import MLPSpec
from ars_dist.config import BASELINES, CONTROLLERS, Config
from ars_dist.experiments.seed_stats import crossed, mean_ci
from ars_dist.pool.worker_pool import WorkerPool
from ars_dist.protocol import VEHICLE_KEYS, EpisodeTask


def eval_seeds(config: Config, episodes: int | None = None) -> list[int]:
    """The seeds of the evaluations during training: validation seeds from `eval.seeds_from`."""
    first = config.eval.seeds_from
    return list(range(first, first + (episodes or config.eval.episodes)))


def choose_controllers(config: Config, requested: str | None, external: Sequence[str],
                       has_policy: bool) -> list[str]:
    """`--controllers` resolved against what can run: by default ARS beside a policy, then the policy files
    (`external` labels), then IDM, the reference; IDM alone for a config. IDM and GLOSA drive the platoon
    env's ego: elsewhere only policies run. ValueError names a controller that cannot."""
    platoon = config.workers.runs_platoon
    if not platoon:
        baselines = [c.strip() for c in (requested or "").split(",") if c.strip() in BASELINES]
        if baselines:
            raise ValueError(f"--controllers {baselines[0]}: a baseline of the platoon env, but workers.env is "
                             f"'{config.workers.env}'")
    default = "ars,idm" if has_policy else "idm"
    controllers = [c.strip() for c in (requested or (default if platoon else "ars")).split(",") if c.strip()]
    if not controllers and not external:
        raise ValueError(f"--controllers '{requested}' names no controller")
    if "ars" in controllers and not has_policy:
        raise ValueError("--controllers ars needs a run directory or policy file, not a config")
    unknown = next((c for c in controllers if c not in CONTROLLERS and c not in external), None)
    if unknown is not None:
        raise ValueError(f"--controllers: unknown controller '{unknown}' (choose from {', '.join(CONTROLLERS)} or "
                         "a --policy label)")
    if requested is None:  # the policy files go before IDM, the reference, as ARS does
        return [c for c in controllers if c != "idm"] + list(external) + (["idm"] if platoon else [])
    return controllers + [label for label in external if label not in controllers]


def split_seeds(config: Config, split: str, episodes: int) -> list[int]:
    """The first `episodes` seeds of the validation or test range (what results are reported on)."""
    first, last = config.seeds.split(split)
    if episodes > last - first + 1:
        raise ValueError(f"{episodes} episodes do not fit the {split} seed range {first}–{last}")
    return list(range(first, first + episodes))


METRICS = ("energy_per_vehicle_wh", "delay_per_vehicle_s", "energy_total_wh", "stops_per_vehicle", "return",
           "fuel_per_vehicle_g", "co2_per_vehicle_g", "stopped_per_vehicle_s")
# The energy of a platoon that never got across is that of a platoon still short of the line, not a saving:
# these means are over the episodes that ended with the platoon across only.
CROSSED_ONLY = ("energy_per_vehicle_wh", "energy_total_wh", "fuel_per_vehicle_g", "co2_per_vehicle_g")
# What a combustion (or grid-charged) fleet adds to an episode: fuel and CO2 (absent from older files).
EMISSION_METRICS = ("fuel_per_vehicle_g", "co2_per_vehicle_g")


def _episode(info: dict[str, Any]) -> dict[str, Any]:
    return {
        "seed": info["seed"],
        "energy_per_vehicle_wh": info.get("energy_per_vehicle_wh"),
        "delay_per_vehicle_s": info.get("delay_per_vehicle_s"),
        "energy_total_wh": info.get("energy_total_wh"),
        "stops_per_vehicle": info.get("stops_per_vehicle"),
        "stopped_per_vehicle_s": info.get("stopped_per_vehicle_s"),
        "fuel_per_vehicle_g": info.get("fuel_per_vehicle_g"),
        "co2_per_vehicle_g": info.get("co2_per_vehicle_g"),
        "return": info["total_return"],
        "ended_by": info.get("ended_by"),
        "vehicles": [{k: v[k] for k in (*VEHICLE_KEYS, "stops", "stopped_s", "powertrain", "fuel_g", "co2_g") if k in v}
                     for v in info.get("vehicles", [])],
        **({"network": info["network"]} if "network" in info else {}),  # a network set's member
    }


def _mean(values: list[float | None]) -> float | None:
    present = [v for v in values if v is not None]
    return float(np.mean(present)) if present else None


def spread(values: Sequence[float | None]) -> dict[str, float | None]:
    """Mean, sample std and the half-width of the 95 % confidence interval of the mean (Student t)."""
    st = mean_ci(values)
    return {k: st[k] for k in ("mean", "std", "ci95")}


def summarise(episodes: list[dict[str, Any]]) -> dict[str, Any]:
    """Means and spreads per metric; energy over the episodes with the platoon across (CROSSED_ONLY),
    the rest over all; `cut_episodes` counts the others (horizon, collision, teleport)."""
    across = [e for e in episodes if crossed(e)]
    out: dict[str, Any] = {}
    stats: dict[str, Any] = {}
    for key in METRICS:
        members = across if key in CROSSED_ONLY else episodes
        out[key] = _mean([e.get(key) for e in members])  # .get: fuel and CO2 are absent from older files
        stats[key] = spread([e.get(key) for e in members])
    out["stats"] = stats
    out["cut_episodes"] = len(episodes) - len(across)
    out["episodes"] = episodes
    return out


def saved_pct(base: float | None, mine: float | None) -> float | None:
    """The paper's "Imp.": % less than the baseline's value (None when either is missing or the base is 0)."""
    return None if not base or mine is None else 100 * (base - mine) / base


def improvement(results: dict[str, dict[str, Any]], baseline: str = "idm") -> None:
    """Adds the paper's "Imp." column: % less energy and delay per vehicle than the baseline."""
    base = results.get(baseline)
    if base is None:
        return
    for res in results.values():
        res["improvement_vs_idm_pct"] = {key: saved_pct(base[key], res[key])
                                         for key in ("energy_per_vehicle_wh", "delay_per_vehicle_s")}


def run_episodes(
    pool: WorkerPool, controllers: list[str], seeds: list[int],
    params: tuple[np.ndarray, np.ndarray, np.ndarray] | None, record: bool = False,
    config: Config | None = None, external: dict[str, MLPSpec] | None = None,
) -> list[dict[str, Any]]:
    """All (controller, seed) episodes in one parallel map, controller-major; the raw episode infos.
    `config` (default: the pool's) is the scenario and MDP the episodes run in; `external` maps the
    labels of policy files from other libraries (also listed in `controllers`) to their specs."""
    handle = pool.register(config if config is not None else pool.config)
    arrays = {label: spec.to_arrays() for label, spec in (external or {}).items()}
    tasks = [EpisodeTask(c, s, handle, record, arrays.get(c)) for c in controllers for s in seeds]
    infos, _ = pool.map("run_episode", params, tasks)
    return infos


def summarise_by_controller(controllers: list[str], infos: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for controller in controllers:
        out[controller] = summarise([_episode(i) for i in infos if i["controller"] == controller])
    improvement(out)
    return out


def evaluate(
    pool: WorkerPool, controllers: list[str], seeds: list[int],
    params: tuple[np.ndarray, np.ndarray, np.ndarray] | None, config: Config | None = None,
    external: dict[str, MLPSpec] | None = None,
) -> dict[str, dict[str, Any]]:
    """Per controller the means and episodes, all controllers on the same seeds."""
    infos = run_episodes(pool, controllers, seeds, params, config=config, external=external)
    return summarise_by_controller(controllers, infos)


def by_network(results: dict[str, dict[str, Any]]) -> dict[str, dict[str, dict[str, Any]]]:
    """On a network set: per member (in the order first met), each controller's summary over the episodes
    that member ran (their seeds drew it); empty when the episodes name no member."""
    names = list(dict.fromkeys(e["network"] for res in results.values() for e in res["episodes"] if "network" in e))
    out = {}
    for name in names:
        out[name] = {c: summarise([e for e in res["episodes"] if e.get("network") == name])
                     for c, res in results.items()}
        improvement(out[name])
    return out


def report(config: Config, seeds: list[int], results: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """The `eval --json` document of DESIGN §6 (with `by_network` on a network set)."""
    doc = {"config_sha256": config.sha256(), "seeds": seeds, "controllers": results, "config": config.to_dict()}
    members = by_network(results)
    if members:
        doc["by_network"] = {name: {c: {k: v for k, v in res.items() if k != "episodes"} for c, res in per.items()}
                             for name, per in members.items()}
    return doc


def signed(mean: float | None, ci: float | None, digits: int = 2) -> str:
    """A difference as "+m ± ci" (the paired tables), "–" when there is none."""
    if mean is None:
        return "–"
    return f"{mean:+.{digits}f}" + ("" if ci is None else f" ± {ci:.{digits}f}")


def _fmt(x: float | None, digits: int = 2) -> str:
    return "–" if x is None else f"{x:.{digits}f}"


def _pm(res: dict[str, Any], key: str, digits: int = 2) -> str:
    st = res.get("stats", {}).get(key) or {"mean": res.get(key), "ci95": None}  # older eval.json: means only
    if st["mean"] is None:
        return "–"
    return f"{st['mean']:.{digits}f}" + ("" if st["ci95"] is None else f" ± {st['ci95']:.{digits}f}")


def _cut(episodes: list[dict[str, Any]]) -> str:
    """How many episodes did not end with the platoon across, by reason (excluded from the energy means)."""
    reasons = Counter(e.get("ended_by") for e in episodes if not crossed(e))
    return ", ".join(f"{n} {reason}" for reason, n in sorted(reasons.items())) or "0"


def has_emissions(results: dict[str, dict[str, Any]]) -> bool:
    """Whether any controller's episodes burnt fuel or emitted CO2 (a combustion or grid-charged fleet)."""
    return any(res.get(key) for res in results.values() for key in EMISSION_METRICS)


def markdown_table(results: dict[str, dict[str, Any]]) -> str:
    """Table II style: per controller delay and energy per vehicle (mean ± 95 % CI), stops, and the
    energy saving vs IDM (the paper's "Imp."); fuel and CO2 per vehicle when the fleet emits any."""
    if all(res.get("energy_per_vehicle_wh") is None and res.get("delay_per_vehicle_s") is None
           for res in results.values()):  # an env without vehicles (a gymnasium task, the toy env): returns only
        return "\n".join(["| controller | return | episodes |", "|---|---:|---:|",
                          *(f"| {name} | {_pm(res, 'return', 1)} | {len(res['episodes'])} |"
                            for name, res in results.items())])
    emissions = has_emissions(results)
    stopped = any(res.get("stopped_per_vehicle_s") is not None for res in results.values())  # newer files
    lines = [
        "| controller | delay per vehicle (s) | energy per vehicle (Wh) | energy saved vs IDM | stops per vehicle "
        + ("| time stopped per vehicle (s) " if stopped else "")
        + "| platoon energy (Wh) | return | episodes | cut (not across) |"
        + (" fuel per vehicle (g) | CO2 per vehicle (g) |" if emissions else ""),
        "|---|---:|---:|---:|---:|" + ("---:|" if stopped else "") + "---:|---:|---:|---:|"
        + ("---:|---:|" if emissions else ""),
    ]
    for name, res in results.items():
        imp = res.get("improvement_vs_idm_pct", {}).get("energy_per_vehicle_wh")
        base = results.get("idm", {}).get("energy_per_vehicle_wh")
        if imp is None and base and res.get("energy_per_vehicle_wh") is not None:
            imp = 100 * (base - res["energy_per_vehicle_wh"]) / base
        mark = " †" if any(not crossed(e) for e in res["episodes"]) else ""
        lines.append(
            f"| {name}{mark} | {_pm(res, 'delay_per_vehicle_s')} | {_pm(res, 'energy_per_vehicle_wh')} | "
            f"{'–' if imp is None else f'{imp:.1f}%'} | {_fmt(res.get('stops_per_vehicle'))} | "
            + (f"{_fmt(res.get('stopped_per_vehicle_s'), 1)} | " if stopped else "")
            + f"{_fmt(res.get('energy_total_wh'), 1)} | {_fmt(res['return'], 1)} | {len(res['episodes'])} | "
            f"{_cut(res['episodes'])} |"
            + (f" {_pm(res, 'fuel_per_vehicle_g')} | {_pm(res, 'co2_per_vehicle_g')} |" if emissions else "")
        )
    if any("†" in line for line in lines[2:]):
        lines.append("")
        lines.append("† some episodes did not end with the platoon across: energy is over the others only.")
    return "\n".join(lines)

"""How well the route state's signal prediction (`signal_plan`) foresees a program: SUMO runs a network with
its demand, and at every step each link of the signal that is not green has its predicted time to the next
green and the band's far end recorded, then held against when that green came.

    python -m ars_workers.route.signal_prediction --net grid.net.xml --additional actuated.add.xml \
        --routes background.rou.xml --tls B1,C1,D1 --cycles 100 --json prediction.json

Times are read times (after each `simulationStep`, as the env reads them): SUMO's next switch, read at t,
is first read as the new phase at next switch + one step, so a prediction made at t, with the program's
next switch, is one step short of the read time of the green; both are compared as read times.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ars_workers.route import signal_plan


def measure(net: Path, tls_ids: list[str], cycles: int, additional: Path | None = None, routes: Path | None = None,
            step_length: float = 0.5, seed: int = 0, max_time: float = 100_000.0) -> dict[str, Any]:
    """Per signal: predicted − actual seconds to green over every not-green step of every link, until each signal
    has completed `cycles` cycles (back to phase 0)."""
    import libsumo

    from ars_workers.platoon.sumo_home import ensure_sumo_home

    ensure_sumo_home()
    args = ["sumo", "-n", str(net), "--step-length", repr(step_length), "--seed", str(seed), "--no-step-log", "true",
            "--no-warnings", "true", "--time-to-teleport", "-1"]
    args += ["-a", str(additional)] if additional else []
    args += ["-r", str(routes)] if routes else []
    libsumo.start(args)
    tl = libsumo.trafficlight
    try:
        programs: dict[str, tuple[list[signal_plan.Phase], str, str]] = {}
        for tls in tls_ids:
            running = tl.getProgram(tls)
            logic = next(lg for lg in tl.getAllProgramLogics(tls) if lg.programID == running)
            phases = [(float(p.duration), float(p.minDur), float(p.maxDur), p.state) for p in logic.phases]
            length = signal_plan.prediction_length(logic.type)
            programs[tls] = (phases, length, running)
        pending: dict[tuple[str, int], list[tuple[float, float, float, float]]] = {}
        errors: dict[str, list[float]] = {t: [] for t in tls_ids}
        inside: dict[str, list[bool]] = {t: [] for t in tls_ids}
        widths: dict[str, list[float]] = {t: [] for t in tls_ids}
        done = dict.fromkeys(tls_ids, 0)
        last_phase = {t: tl.getPhase(t) for t in tls_ids}
        while min(done.values()) < cycles and libsumo.simulation.getTime() < max_time:
            libsumo.simulationStep()
            now = libsumo.simulation.getTime()
            for tls in tls_ids:
                phases, length, _ = programs[tls]
                phase, state = tl.getPhase(tls), tl.getRedYellowGreenState(tls)
                if phase == 0 and last_phase[tls] != 0:
                    done[tls] += 1
                last_phase[tls] = phase
                until, spent = tl.getNextSwitch(tls) - now, tl.getSpentDuration(tls)
                for link, letter in enumerate(state):
                    key = (tls, link)
                    if signal_plan.link_class(letter) == signal_plan.GREEN:
                        for t0, predicted, earliest, latest in pending.pop(key, []):
                            actual = now - t0
                            errors[tls].append(predicted - actual)
                            inside[tls].append(earliest - 1e-6 <= actual <= latest + 1e-6)
                            widths[tls].append(latest - earliest)
                        continue
                    band = signal_plan.to_green_band(phases, length, phase, until, spent, link)
                    predicted, earliest, latest = (x + step_length for x in band)
                    pending.setdefault(key, []).append((now, predicted, earliest, latest))
        return {tls: _summary(errors[tls], inside[tls], widths[tls], done[tls], programs[tls]) for tls in tls_ids}
    finally:
        libsumo.close()


def _summary(errors: list[float], inside: list[bool], widths: list[float], cycles: int,
             program: tuple[list[signal_plan.Phase], str, str]) -> dict[str, Any]:
    e = np.abs(np.asarray(errors, dtype=np.float64))
    phases, length, program_id = program
    return {"program": program_id, "adaptive": length != "duration", "predicted_at": length, "cycles": cycles,
            "samples": len(errors),
            "mean_error_s": float(np.mean(errors)) if errors else None,
            "mean_abs_error_s": float(e.mean()) if errors else None,
            "p95_abs_error_s": float(np.percentile(e, 95)) if errors else None,
            "max_abs_error_s": float(e.max()) if errors else None,
            "within_band": float(np.mean(inside)) if inside else None,
            "mean_band_width_s": float(np.mean(widths)) if widths else None,
            "phases": [{"duration": d, "min_dur": lo, "max_dur": hi, "state": s} for d, lo, hi, s in phases]}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m ars_workers.route.signal_prediction",
                                description=__doc__.split("\n")[0])
    p.add_argument("--net", type=Path, required=True)
    p.add_argument("--additional", type=Path, help="programs (and detectors) loaded after the network")
    p.add_argument("--routes", type=Path, help="the demand (a SUMO route/flow file); none: an empty network")
    p.add_argument("--tls", required=True, help="comma-separated signal ids")
    p.add_argument("--cycles", type=int, default=100, help="cycles each signal completes")
    p.add_argument("--step-length", type=float, default=0.5)
    p.add_argument("--seed", type=int, default=0, help="SUMO's --seed (random departures)")
    p.add_argument("--json", type=Path, help="write the document here")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    for name in ("net", "additional", "routes"):
        path = getattr(args, name)
        if path is not None and not path.is_file():
            p.error(f"--{name} {path}: no such file")
    if args.cycles < 1:
        p.error(f"--cycles must be ≥ 1, got {args.cycles}")
    tls_ids = [t.strip() for t in args.tls.split(",") if t.strip()]
    try:
        found = measure(args.net, tls_ids, args.cycles, args.additional, args.routes, args.step_length, args.seed)
    except Exception as err:  # libsumo's TraCIException names the signal or the file
        print(f"error: {err}", file=sys.stderr)
        return 2
    for tls, s in found.items():
        print(f"{tls} (phases at {s['predicted_at']}, {s['cycles']} cycles, {s['samples']} samples): "
              f"mean abs error {s['mean_abs_error_s']:.2f} s, bias {s['mean_error_s']:+.2f} s, "
              f"within band {100 * s['within_band']:.1f} %")
    if args.json:
        from ars_dist.store import provenance
        from ars_dist.store.run_files import atomic_write_bytes, json_text

        command = ["python", "-m", "ars_workers.route.signal_prediction", *(sys.argv[1:] if argv is None else argv)]
        doc = {"signals": found, "provenance": provenance.collect(command, 0.0, {})}
        atomic_write_bytes(args.json, json_text(doc, indent=1).encode())
    return 0


if __name__ == "__main__":
    sys.exit(main())

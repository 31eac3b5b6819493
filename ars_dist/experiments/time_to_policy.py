"""Time to a policy, from a training run's `metrics.jsonl`: the wall time to its final θ, and the wall time
until a validation evaluation first came within 5 % of the final one's distance from the first evaluation
(95 % of the way from the first evaluated return to the final). Resolution: the run's `eval.every`.

`python -m ars_dist.experiments.time_to_policy RUN_DIR [--label TEXT] [--json FILE]`
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

SHARE = 0.95


def summarise(rows: list[dict[str, Any]], share: float = SHARE) -> dict[str, Any]:
    """rows: metrics.jsonl's rows of one uninterrupted training session, in iteration order."""
    if not rows:
        raise ValueError("no iterations in metrics.jsonl")
    if any(r.get("iterations_this_session") != i + 1 for i, r in enumerate(rows)):
        raise ValueError("metrics.jsonl spans several sessions (a resumed run): its elapsed times restart")
    evals = [(r["iteration"], r["eval_return"], r["elapsed_s"]) for r in rows if r.get("eval_return") is not None]
    if len(evals) < 2:
        raise ValueError("metrics.jsonl has fewer than 2 evaluations: set eval.every below ars.iterations")
    first, final = evals[0][1], evals[-1][1]
    target = first + share * (final - first)
    better = final >= first
    reached = next(e for e in evals if (e[1] >= target if better else e[1] <= target))
    return {"iterations": rows[-1]["iteration"], "wall_to_final_theta_s": rows[-1]["elapsed_s"],
            "first_eval_return": first, "final_eval_return": final, "share": share, "target_return": target,
            "iteration_reaching_target": reached[0], "wall_to_target_s": reached[2],
            "evaluations": len(evals)}


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m ars_dist.experiments.time_to_policy",
                                     description="a training run's wall time to its final θ and to 95 % of the way")
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--label", help="the run's name in the table (default: the folder's name)")
    parser.add_argument("--json", type=Path, metavar="FILE")
    args = parser.parse_args(argv)  # a usage error exits 2
    command = ["python", "-m", "ars_dist.experiments.time_to_policy", *(sys.argv[1:] if argv is None else argv)]
    path = args.run_dir / "metrics.jsonl"
    try:
        doc = summarise([json.loads(line) for line in path.read_text().splitlines()])
        if (args.run_dir / "policy.npz").is_file():  # which θ this is the time to
            from ars_dist.store.snapshots import inspect

            doc["theta_sha256"] = inspect(args.run_dir)["theta_sha256"]
        doc["label"] = args.label or args.run_dir.name
        if args.json is not None:
            from ars_dist.store import provenance
            from ars_dist.store.run_files import atomic_write_bytes, json_text

            doc["run"] = str(args.run_dir)
            doc["provenance"] = provenance.collect(command, 0.0, {})
            atomic_write_bytes(args.json, json_text(doc, indent=1).encode())
    except (OSError, ValueError, KeyError) as err:
        print(f"error: {path}: {err}", file=sys.stderr)
        return 2
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The `ars-dist` command line (DESIGN §6). Owns the terminal; exit 0 ok, 2 bad input, 1 failure."""

from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import sys
import time
from pathlib import Path
from typing import Any, NoReturn

from ars_dist import config as config_mod
from ars_dist.algo.policy import theta_shape
from ars_dist.experiments import evaluation
from ars_dist.pool import ray_session
from ars_dist.store import provenance, run_files
from ars_dist.store.checkpoints import CheckpointError

EXIT_OK, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2
KNOWN_CONTROLLERS = config_mod.CONTROLLERS
# Env factories that ship with ars-dist: a run folder naming any other is someone's code (trust rule).
BUILTIN_ENVS = ("default", "ars_workers.examples.toy_env:make", "workers.toy_env:make",
                "ars_workers.examples.lqr_env:make")
TRUST_HELP = "import the workers.env a run folder names even if it is not built in (only for folders you trust)"
DRY_RUN_HELP = "check every input (config, paths, address) and print what would run; start and write nothing"
EXIT_INTERRUPTED, EXIT_TERMINATED = 130, 143


class BadInput(Exception):
    """Reported as one line on stderr with exit code 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, exit 2, like every other bad input
        raise BadInput(f"{self.prog}: {message}")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="ars-dist", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    t = sub.add_parser("train", help="train a policy with distributed ARS")
    t.add_argument("config", type=Path, nargs="?", help="experiment YAML (with --resume: default the run's own)")
    t.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    t.add_argument("--out", type=Path, help="run directory (default runs/<name>)")
    t.add_argument("--workers", type=int, help="rollout workers (default workers.count)")
    t.add_argument("--address", help="connect to this Ray cluster instead of starting a local one")
    t.add_argument("--resume", type=Path, metavar="RUN_DIR", help="continue a run from its latest intact checkpoint")
    t.add_argument("--force", action="store_true",
                   help="resume even if the config differs from the checkpoint's (the change is recorded in metrics)")
    t.add_argument("--trust", action="store_true", help=TRUST_HELP)
    t.add_argument("--dry-run", action="store_true", help=DRY_RUN_HELP)

    e = sub.add_parser("eval", help="evaluate controllers on held-out seeds")
    e.add_argument("target", type=Path, metavar="RUN_DIR|POLICY|CHECKPOINT|CONFIG")
    e.add_argument("--episodes", type=int)
    e.add_argument("--seeds", help="FIRST:LAST, inclusive; overrides --episodes and --split")
    e.add_argument("--split", choices=("test", "validation"), default="test",
                   help="seed range to evaluate on (config seeds.*): test (default, what results report) or "
                        "validation (for tuning)")
    e.add_argument("--allow-train-seeds", action="store_true",
                   help="accept --seeds inside the training range (results are then not held out)")
    e.add_argument("--controllers",
                   help="comma-separated: ars,idm,glosa,sumo_idm (default: ars,idm for a run, idm for a config)")
    e.add_argument("--policy", dest="policies", action="append", default=[], metavar="LABEL=FILE",
                   help="also evaluate an MLP policy file of another library (ars_dist.algo.mlp_policy) as LABEL")
    e.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    e.add_argument("--workers", type=int)
    e.add_argument("--address")
    e.add_argument("--json", type=Path, dest="json_out", metavar="FILE")
    e.add_argument("--trust", action="store_true", help=TRUST_HELP)
    e.add_argument("--force", action="store_true",
                   help="evaluate even though a network, additional or route file changed since the run was trained")
    e.add_argument("--dry-run", action="store_true", help=DRY_RUN_HELP)

    i = sub.add_parser("inspect", help="summary of a run or policy file")
    i.add_argument("target", type=Path, metavar="RUN_DIR|POLICY|CHECKPOINT")
    i.add_argument("--json", action="store_true", help="print JSON (the only format)")
    sw = sub.add_parser("sweep", help="train and evaluate a grid of configs on one pool; write the results table")
    sw.add_argument("sweep_file", type=Path)
    sw.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    sw.add_argument("--grid", action="append", default=[], metavar="KEY=[V1,V2]",
                    help="replace or add a grid axis, e.g. seed=[0,1]")
    sw.add_argument("--out", type=Path, help="sweep directory (default runs/sweeps/<name>)")
    sw.add_argument("--workers", type=int)
    sw.add_argument("--address")
    sw.add_argument("--dry-run", action="store_true", help=DRY_RUN_HELP)

    rp = sub.add_parser("report", help="figures and a markdown page for a run or a sweep, in DIR/report/")
    rp.add_argument("target", type=Path, metavar="RUN_DIR|SWEEP_DIR")
    rp.add_argument("--episodes", type=int, default=5, help="evaluation episodes when the run has no eval.json")
    rp.add_argument("--workers", type=int, default=2)
    rp.add_argument("--trust", action="store_true", help=TRUST_HELP)
    rp.add_argument("--compare", action="append", default=[], metavar="LABEL=DIR",
                    help="a deep-RL baseline run (ars_workers.examples.drl_baseline) to draw next to a run's "
                         "learning curve (paper Fig. 5); for a sweep over mdp.weights, a folder of DIR/*/eval.json "
                         "(`ars-dist eval --json`, controller LABEL, one per ω) to draw against the weights "
                         "(paper Fig. 10)")

    b = sub.add_parser("bench", help="performance ratios, measured side by side (a few minutes)")
    b.add_argument("--config", type=Path, default=Path("configs/quickstart.yaml"))
    b.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    b.add_argument("--episodes", type=int, default=6, help="episodes per side for the per-episode ratios")
    b.add_argument("--growth", action="store_true", help="also: rollout time vs n and demand, iteration time vs K")
    b.add_argument("--json", type=Path, dest="json_out", metavar="FILE")

    lg = sub.add_parser("logs", help="summarise a run's MCAP rollout logs; export one episode to CSV")
    lg.add_argument("run_dir", type=Path)
    lg.add_argument("--episode", metavar="ITERATION:EPISODE", help="the episode to export (see the summary)")
    lg.add_argument("--csv", type=Path, metavar="FILE", help="write the episode's steps as CSV")
    return p


def _positive(value: int | None, name: str) -> None:
    if value is not None and value < 1:
        raise BadInput(f"{name} must be ≥ 1, got {value}")


def _check_env_factory(config: config_mod.Config) -> None:
    from ars_workers.env_factory import EnvFactoryError, preflight

    try:
        preflight(config)
    except EnvFactoryError as err:
        raise BadInput(str(err)) from None
    if config.workers.runs_platoon and config.scenario.vehicles.has_combustion:
        from ars_workers.platoon.scenario import ScenarioError, check_emission_class

        try:
            check_emission_class(config.scenario)
        except ScenarioError as err:
            raise BadInput(str(err)) from None
    if config.workers.runs_platoon and config.scenario.kind == "network":
        # the user's network, route and signals checked here (pure XML), so a bad one is one line, exit 2
        from ars_workers.platoon.scenario import ScenarioError
        from ars_workers.route.scenario import check

        try:
            check(config.scenario, config.mdp)
        except ScenarioError as err:
            raise BadInput(str(err)) from None


def _check_trusted(config: config_mod.Config, source: Path, args: argparse.Namespace) -> None:
    """A workers.env read from a run folder, policy or checkpoint is imported (= its code runs) only if
    it ships with ars-dist, the user names it (`--set workers.env=…`) or passes --trust."""
    env = config.workers.env
    named = "workers.env" in config_mod.parse_overrides(getattr(args, "overrides", []))
    # a registered gymnasium id runs gymnasium's code; "gymnasium:pkg:Env-v0" would import pkg first
    registered = env.startswith("gymnasium:") and ":" not in env[len("gymnasium:"):]
    if env in BUILTIN_ENVS or registered or named or getattr(args, "trust", False):
        return
    raise BadInput(f"{source} names workers.env '{env}', which is not built into ars-dist and would run its code; "
                   "pass --trust if you trust that folder (or --set workers.env=…)")


_HELD_LOCKS: list[Any] = []


def _lock(folder: Path, what: str) -> None:
    """Become the only writer of `folder` until the command ends (see run_lock)."""
    from ars_dist.store.run_lock import FolderBusy, FolderLock

    try:
        _HELD_LOCKS.append(FolderLock(folder).acquire())
    except FolderBusy as err:
        raise BadInput(str(err)) from None
    except OSError as err:
        raise BadInput(f"{what} {folder}: cannot write there ({err.strerror or err})") from None


def _release_locks() -> None:
    while _HELD_LOCKS:
        _HELD_LOCKS.pop().release(discard_empty=True)


def _writable_folder(folder: Path, what: str) -> None:
    """Fail before anything starts when `folder` cannot become a directory we write."""
    if folder.exists() and not folder.is_dir():
        raise BadInput(f"{what} {folder} is a file, not a directory")
    existing = next((p for p in [folder, *folder.parents] if p.exists()), Path("."))
    if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
        raise BadInput(f"{what} {folder}: {existing} is not a writable directory")


def _writable_file(path: Path, what: str) -> None:
    if path.is_dir():
        raise BadInput(f"{what} {path} is a directory, not a file")
    if not path.parent.is_dir():
        raise BadInput(f"{what}: directory {path.parent} does not exist")
    if not os.access(path.parent, os.W_OK | os.X_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise BadInput(f"{what} {path}: not writable")


def _not_a_file_read(out: Path, sources: list[Path]) -> None:
    """`--json` may write beside a run (the main job's `runs/quickstart/eval.json`), never over a file the
    command reads or the run keeps: its policy, config, metrics or checkpoints."""
    out = out.resolve()
    for source in sources:
        source = source.resolve()
        kept = ({source / n for n in (run_files.POLICY_FILE, run_files.CONFIG_FILE, run_files.METRICS_FILE)}
                if source.is_dir() else {source})
        if out in kept or (source.is_dir() and (source / "checkpoints") in out.parents):
            what = f"{out.name} of the run {source}" if source.is_dir() else "the policy file"
            raise BadInput(f"--json {out} would overwrite {what} this command reads; write the evaluation elsewhere")


def _check_address(address: str | None) -> None:
    try:
        ray_session.check(address)
    except ray_session.ClusterUnreachable as err:
        raise BadInput(str(err)) from None


def _dry_run(what: dict[str, Any]) -> int:
    print(json.dumps({"dry_run": True, **what}))
    return EXIT_OK


def _start_pool(config: config_mod.Config, workers: int | None, address: str | None):
    from ars_dist.pool.worker_pool import WorkerPool

    count = workers or config.workers.count
    try:
        ray_session.start(address, count)
    except ray_session.ClusterUnreachable as err:
        raise BadInput(str(err)) from None
    return WorkerPool(config, count, spread=address is not None)


def _eta(row: dict[str, Any], total: int) -> str:
    left = (total - row["iteration"]) * row["elapsed_s"] / max(row["iterations_this_session"], 1)
    return time.strftime("%M:%S", time.gmtime(left)) if left < 3600 else f"{left / 3600:.1f} h"


def _resume_target(args: argparse.Namespace):
    """(config, checkpoint, changes) to continue from the latest intact checkpoint. The config is the run's
    own config.yaml (hand edits included) or --config; one that differs from the checkpoint's is refused
    naming the first differing key, unless --force."""
    from ars_dist.store import checkpoints

    run_files.RunDir.open(args.resume)
    try:
        ckpt = checkpoints.latest(args.resume)
    except checkpoints.CheckpointError as err:
        raise BadInput(str(err)) from None
    source = args.config if args.config is not None else args.resume / run_files.CONFIG_FILE
    try:
        config = config_mod.load(source, args.overrides)
    except config_mod.ConfigError as err:
        raise BadInput(f"{source}: {err}" if str(source) not in str(err) else str(err)) from None
    if args.config is None:
        _check_trusted(config, source, args)
    changes = config_mod.differences(ckpt.config, config)
    if changes and not args.force:
        key, old, new = changes[0]
        more = f" and {len(changes) - 1} more" if len(changes) > 1 else ""
        name = ckpt.path.name if ckpt.path is not None else "?"
        raise BadInput(f"{source} differs from checkpoint {name} at {key} ({old!r} → {new!r}){more}; "
                       "pass --force to resume with it (the change is recorded in metrics.jsonl)")
    _check_inputs_unchanged(args.resume, config, args.force, "resume")
    return config, ckpt, changes


def _check_inputs_unchanged(run_dir: Path, config: config_mod.Config, force: bool, what: str) -> None:
    """A run pins the contents of the files its config names (inputs.json): a network, additional or route
    file edited since is refused naming it, unless --force."""
    changed = run_files.changed_inputs(run_dir, config)
    if changed and not force:
        name, old, new = changed[0]
        now = "is gone" if new is None else f"changed (sha256 {str(old)[:12]}… → {new[:12]}…)"
        raise BadInput(f"{name} {now} since {run_dir} was trained; pass --force to {what} with it as it is now")


def cmd_train(args: argparse.Namespace) -> int:
    from ars_dist.store.run_lock import is_only_lock

    _positive(args.workers, "--workers")
    changes: list[tuple[str, Any, Any]] = []
    if args.resume is not None:
        if args.out is not None:
            raise BadInput("--out and --resume exclude each other (a resumed run stays in its directory)")
        out = args.resume
        run_files.RunDir.open(out)  # a run directory at all, before anything is created in it
        if not args.dry_run:
            _lock(out, "--resume")  # before reading: a second writer is refused, not interleaved
        config, ckpt, changes = _resume_target(args)
    else:
        if args.config is None:
            raise BadInput("train needs a CONFIG (or --resume RUN_DIR)")
        config = config_mod.load(args.config, args.overrides)
        out = args.out or run_files.default_run_dir(config)
        _writable_folder(out, "--out")
        if not is_only_lock(out):
            raise BadInput(f"run directory {out} already exists and is not empty (choose another --out)")
    _check_env_factory(config)
    _check_address(args.address)
    if args.dry_run:
        return _dry_run({"command": "train", "out": str(out), "config_sha256": config.sha256(),
                         "resume_from": ckpt.path.name if args.resume is not None else None})
    if args.resume is None:
        _lock(out, "--out")
        if not is_only_lock(out):  # another run got there between the check and the lock
            raise BadInput(f"run directory {out} already exists and is not empty (choose another --out)")
    pool = _start_pool(config, args.workers, args.address)
    from ars_dist.experiments.trainer import TrainState, train

    state = None
    if args.resume is None:
        run = run_files.RunDir.create(out, config)
    else:
        state = TrainState.from_checkpoint(ckpt)
        dim = len(pool.observation_names_for(config))
        if state.theta.shape[0] != dim:  # before anything in the run is rewritten
            raise BadInput(f"checkpoint {ckpt.path} has θ of {state.theta.shape[0]} values but this config's env "
                           f"observes {dim}")
        run = run_files.RunDir.open(out)
        run.remove_stale_temp_files()
        dropped = run.truncate_metrics(state.iteration)
        run.write_config(config)
        print(f"resuming {out} from {ckpt.path.name} (iteration {state.iteration}; "
              f"{dropped} later metrics rows dropped)", file=sys.stderr, flush=True)
    total = config.ars.iterations
    last_eval = ["–"]

    def progress(row: dict[str, Any]) -> None:
        if row["eval_energy_per_vehicle_wh"] is not None:
            last_eval[0] = f"{row['eval_energy_per_vehicle_wh']:.1f} Wh {row['eval_delay_per_vehicle_s']:.1f} s"
        elif row["eval_return"] is not None:
            last_eval[0] = f"return {row['eval_return']:.3f}"
        print(
            f"iter {row['iteration']}/{total}  reward {row['reward_mean']:.2f}  eval {last_eval[0]}  "
            f"{row['rollouts_per_s']:.1f} rollouts/s  ETA {_eta(row, total)}",
            file=sys.stderr, flush=True,
        )

    print(f"training {config.name}: {total} iterations × {2 * config.ars.directions} rollouts on "
          f"{len(pool.actors)} workers → {out}", file=sys.stderr, flush=True)
    note = {"config_changed": {k: [old, new] for k, old, new in changes}} if changes else None
    state = train(config, pool, run, progress, state, note=note)
    summary = {"run_dir": str(out), "iteration": state.iteration,
               "theta_sha256": run_files.theta_sha256(state.theta)}
    print(json.dumps(summary))
    return EXIT_OK


def _parse_seeds(text: str) -> list[int]:
    first, sep, last = text.partition(":")
    try:
        a, b = int(first), int(last)
    except ValueError:
        raise BadInput(f"--seeds expects FIRST:LAST (integers), got '{text}'") from None
    if not sep or b < a or a < 0:
        raise BadInput(f"--seeds expects FIRST:LAST with 0 ≤ FIRST ≤ LAST, got '{text}'")
    if b - a >= 100_000:
        raise BadInput(f"--seeds {text}: at most 100000 episodes per evaluation")
    return list(range(a, b + 1))


def _eval_seeds(args: argparse.Namespace, config: config_mod.Config) -> list[int]:
    """`--seeds`, else the first `--episodes` seeds of the `--split` range; training seeds refused."""
    if not args.seeds:
        try:
            return evaluation.split_seeds(config, args.split, args.episodes or config.eval.episodes)
        except ValueError as err:
            raise BadInput(f"--episodes: {err}") from None
    seeds = _parse_seeds(args.seeds)
    lo, hi = config.seeds.train
    if seeds[0] <= hi and lo <= seeds[-1] and not args.allow_train_seeds:
        v, t = config.seeds.validation, config.seeds.test
        raise BadInput(f"--seeds {args.seeds} overlaps the training range {lo}–{hi} (validation {v[0]}–{v[1]}, "
                       f"test {t[0]}–{t[1]}); pass --allow-train-seeds to evaluate on training seeds anyway")
    return seeds


def _load_external(policies: list[str], controllers: list[str]) -> dict[str, Any]:
    """`--policy LABEL=FILE` → {label: MLPSpec}, each file read and checked before any Ray start."""
    from ars_dist.algo import mlp_policy
    from ars_dist.store import mlp_files

    external: dict[str, Any] = {}
    for item in policies:
        label, sep, file = item.partition("=")
        if not sep or not file:
            raise BadInput(f"--policy expects LABEL=FILE, got '{item}'")
        if not mlp_policy.LABEL_PATTERN.match(label) or label in KNOWN_CONTROLLERS or label in external:
            raise BadInput(f"--policy: label '{label}' must be new (not {', '.join(KNOWN_CONTROLLERS)}) and match "
                           f"{mlp_policy.LABEL_PATTERN.pattern}")
        try:
            external[label] = mlp_files.load(Path(file))
        except mlp_policy.MLPFileError as err:
            raise BadInput(str(err)) from None
    for c in controllers:
        if c not in KNOWN_CONTROLLERS and c not in external:
            raise BadInput(f"--controllers: unknown controller '{c}' (choose from {', '.join(KNOWN_CONTROLLERS)}"
                           " or a --policy label)")
    return external


def cmd_eval(args: argparse.Namespace) -> int:
    _positive(args.workers, "--workers")
    _positive(args.episodes, "--episodes")
    target: Path = args.target
    snapshot = None
    if target.suffix in (".yaml", ".yml") and not target.is_dir():
        config = config_mod.load(target, args.overrides)
        default_controllers = "idm"
    else:
        snapshot = run_files.load_snapshot(target)
        config = snapshot.config
        if args.overrides:
            config = config.replace(**config_mod.parse_overrides(args.overrides))
        _check_trusted(config, target, args)
        run_dir = next((p for p in (target, target.parent, target.parent.parent)
                        if (p / run_files.INPUTS_FILE).is_file()), None)  # a run, its policy or a checkpoint
        if run_dir is not None:
            _check_inputs_unchanged(run_dir, config, args.force, "evaluate")
        default_controllers = "ars,idm"
    platoon = config.workers.runs_platoon
    if not platoon:  # IDM and GLOSA drive the platoon env's ego; elsewhere only policies run
        default_controllers = "ars"
        baselines = [c for c in (args.controllers or "").split(",") if c.strip() in config_mod.BASELINES]
        if baselines:
            raise BadInput(f"--controllers {baselines[0].strip()}: a baseline of the platoon env, but workers.env is "
                           f"'{config.workers.env}'")
    controllers = [c.strip() for c in (args.controllers or default_controllers).split(",") if c.strip()]
    if not controllers and not args.policies:
        raise BadInput(f"--controllers '{args.controllers}' names no controller")
    if "ars" in controllers and snapshot is None:
        raise BadInput("--controllers ars needs a run directory or policy file, not a config")
    external = _load_external(args.policies, controllers)
    if args.controllers is None:  # the policy files go before IDM, the reference, as ARS does
        controllers = [c for c in controllers if c != "idm"] + list(external) + (["idm"] if platoon else [])
    else:
        controllers += [label for label in external if label not in controllers]
    seeds = _eval_seeds(args, config)
    if args.json_out is not None:
        _writable_file(args.json_out, "--json")
        _not_a_file_read(args.json_out, [target] + [Path(p.split("=", 1)[1]) for p in args.policies])
    _check_env_factory(config)
    _check_address(args.address)
    if args.dry_run:
        return _dry_run({"command": "eval", "controllers": controllers + [c for c in external if c not in controllers],
                         "seeds": [seeds[0], seeds[-1]], "config_sha256": config.sha256()})
    pool = _start_pool(config, args.workers, args.address)
    expected = pool.observation_names_for(config)
    shape = theta_shape(pool.action_dim_for(config), len(expected))
    if snapshot is not None and snapshot.theta.shape != shape:
        scenario = f" (n = {config.scenario.platoon.hdvs} HDVs)" if platoon else ""
        raise BadInput(f"{target}: θ has shape {snapshot.theta.shape} but this config's env needs {shape}: "
                       f"{len(expected)} observations{scenario}, {pool.action_dim_for(config)} action(s)")
    for label, spec in external.items():
        if list(spec.observation_names) != expected:
            raise BadInput(f"--policy {label}: the file's observation layout ({len(spec.observation_names)} values) "
                           f"is not this scenario's ({len(expected)}: n = {config.scenario.platoon.hdvs} HDVs)")
    params = snapshot.params() if snapshot is not None else None
    started = time.perf_counter()
    results = evaluation.evaluate(pool, controllers, seeds, params, external=external)
    doc = evaluation.report(config, seeds, results)
    doc["provenance"] = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                           {"config": config.sha256()})
    if args.json_out is not None:
        run_files.atomic_write_bytes(args.json_out, run_files.json_text(doc, indent=1).encode())
    print(evaluation.markdown_table(results))
    return EXIT_OK


def cmd_logs(args: argparse.Namespace) -> int:
    from ars_dist.store import rollout_log

    if not rollout_log.log_files(args.run_dir):
        raise BadInput(f"{args.run_dir} holds no rollouts/*.mcap")
    if (args.episode is None) != (args.csv is None):
        raise BadInput("--episode and --csv go together")
    if args.csv is not None:
        _writable_file(args.csv, "--csv")
    if args.episode is None:
        for summary in rollout_log.summarise(args.run_dir):
            print(json.dumps(summary))
        return EXIT_OK
    iteration, sep, episode = args.episode.partition(":")
    if not sep or not iteration.isdigit() or not episode.isdigit():
        raise BadInput(f"--episode expects ITERATION:EPISODE (integers), got '{args.episode}'")
    steps = list(rollout_log.episode_steps(args.run_dir, int(iteration), int(episode)))
    if not steps:
        raise BadInput(f"no step records for episode {args.episode} in {args.run_dir}/rollouts")
    run_files.atomic_write_bytes(args.csv, rollout_log.steps_csv(steps).encode())
    print(f"{len(steps)} steps → {args.csv}", file=sys.stderr)
    return EXIT_OK


def cmd_sweep(args: argparse.Namespace) -> int:
    from ars_dist.experiments import sweep as sweep_mod

    _positive(args.workers, "--workers")
    sweep = sweep_mod.load_sweep(args.sweep_file, args.overrides, args.grid)
    for cell in sweep.cells:
        _check_env_factory(cell.config)
    out = args.out or Path("runs") / "sweeps" / sweep.name
    _writable_folder(out, "--out")
    if not sweep_mod.is_sweep_folder(out):
        raise BadInput(f"--out {out} holds files that are not a sweep's (no cells/): choose another folder")
    done = sweep_mod.finished_cells(sweep, out)
    _check_address(args.address)
    if args.dry_run:
        return _dry_run({"command": "sweep", "out": str(out), "cells": len(sweep.cells), "finished": done,
                         "config_sha256": {c.cell_id: c.config.sha256() for c in sweep.cells}})
    _lock(out, "--out")
    done = sweep_mod.finished_cells(sweep, out)  # again, now that no other sweep can write here
    pool = _start_pool(sweep.base, args.workers, args.address)
    print(f"sweep {sweep.name}: {len(sweep.cells)} cells ({done} already finished), {sweep.parallel} at a time on "
          f"{len(pool.actors)} workers → {out}", file=sys.stderr, flush=True)
    started = time.perf_counter()
    results = sweep_mod.run(sweep, pool, out)
    doc = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                             {cell.cell_id: cell.config.sha256() for cell in sweep.cells})
    doc["note"] = ("wall_s is this invocation's: finished cells read back from an earlier run cost nothing; "
                   "cells_wall_s sums every cell's own wall time, cells gives each cell's commit and wall time")
    doc.update(sweep_mod.cells_summary(results))
    doc["cells"] = sweep_mod.cell_provenance(results)
    run_files.atomic_write_bytes(out / provenance.FILE, run_files.json_text(doc, indent=1).encode())
    print((out / "results.md").read_text())
    return EXIT_OK


def _compare_folders(items: list[str], target: Path, is_sweep: bool) -> dict[str, Path]:
    """--compare LABEL=DIR: a drl_baseline run (DIR/curve.jsonl) beside a run; beside a sweep over mdp.weights,
    DIR/*/eval.json documents that evaluate controller LABEL (one per ω)."""
    compare: dict[str, Path] = {}
    for item in items:
        label, sep, folder = item.partition("=")
        if is_sweep:
            ok = bool(sep and label) and any(
                label in _json_or_none(p).get("controllers", {}) for p in Path(folder).glob("*/eval.json"))
            if not ok:
                raise BadInput(f"--compare beside a sweep expects LABEL=DIR with DIR/*/eval.json evaluating "
                               f"controller LABEL, got '{item}'")
        elif not sep or not label or not (Path(folder) / "curve.jsonl").is_file():
            raise BadInput(f"--compare expects LABEL=DIR with DIR/curve.jsonl (a drl_baseline run), got '{item}'")
        compare[label] = Path(folder)
    if compare and is_sweep:
        from ars_dist.experiments import report

        cells = json.loads((target / "results.json").read_text())["cells"]
        if not all("mdp.weights" in c.get("values", {}) for c in cells):
            raise BadInput(f"--compare beside a sweep draws against the weights: {target} is not a sweep over "
                           "mdp.weights")
        for label, evals in compare.items():
            try:  # a line beside the sweep's must be the same episodes: its MDP and seeds at each ω
                report.evaluated_at_weights(evals, label, target)
            except ValueError as err:
                raise BadInput(f"--compare {label}={evals}: {err}") from None
    return compare


def _json_or_none(path: Path) -> dict[str, Any]:
    """A JSON document, or {} when the file is not one (a --compare folder may hold other files)."""
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return doc if isinstance(doc, dict) else {}


def cmd_report(args: argparse.Namespace) -> int:
    from ars_dist.experiments import report
    from ars_dist.pool.worker_pool import WorkerPool

    _positive(args.workers, "--workers")
    _positive(args.episodes, "--episodes")
    target: Path = args.target
    is_sweep = (target / "results.json").exists() and (target / "cells").is_dir()
    if is_sweep:
        try:
            cells = [c["cell"] for c in json.loads((target / "results.json").read_text())["cells"]]
        except (OSError, ValueError, KeyError, TypeError):
            raise BadInput(f"{target / 'results.json'} is not a sweep's results file") from None
        if not cells:
            raise BadInput(f"{target / 'results.json'} lists no cells")
        configs = [run_files.load_snapshot(report.cell_policy(target, c)).config for c in cells]
    else:
        configs = [run_files.load_snapshot(target).config]  # a clear error for a path that is neither
    for c in configs:
        _check_trusted(c, target, args)
    compare = _compare_folders(args.compare, target, is_sweep)
    config = configs[0]
    _lock(target, "report")  # it writes target/report/
    ray_session.start(None, args.workers)
    pool = WorkerPool(config, args.workers)
    try:
        out = (report.report_sweep(target, pool, compare) if is_sweep
               else report.report_run(target, pool, args.episodes, compare))
    finally:
        pool.shutdown()
    print(f"report → {out / 'README.md'}", file=sys.stderr)
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    from ars_dist.experiments import bench

    _positive(args.episodes, "--episodes")
    config = config_mod.load(args.config, args.overrides)
    platoon = config.workers.runs_platoon
    if args.growth and not platoon:
        raise BadInput("--growth measures the platoon env (n, demand); workers.env is " + repr(config.workers.env))
    if args.json_out is not None:
        _writable_file(args.json_out, "--json")
    _check_env_factory(config)
    ray_session.start(None, 2)
    print("benchmarking (a few minutes)…", file=sys.stderr, flush=True)
    started = time.perf_counter()
    result = bench.run(config, episodes=args.episodes, growth=args.growth) if platoon else bench.run_env(config)
    result["provenance"] = provenance.collect(provenance.command_line(), time.perf_counter() - started,
                                              {"config": config.sha256()})
    text = run_files.json_text(result, indent=1)
    if args.json_out is not None:
        run_files.atomic_write_bytes(args.json_out, text.encode())
    print(text)
    return EXIT_OK


def cmd_inspect(args: argparse.Namespace) -> int:
    print(json.dumps(run_files.inspect(args.target)))
    return EXIT_OK


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    previous_sigterm = ray_session.handle_sigterm()
    provenance.code_commit()  # pinned now: results record the code this process loaded
    code = EXIT_FAILURE
    try:
        args = _parser().parse_args(argv)
        for name, value in vars(args).items():  # paths: the OS refuses a NUL in a name (a ValueError, later)
            if isinstance(value, (str, Path)) and "\x00" in str(value):
                raise BadInput(f"{name}: {str(value)!r} cannot contain a NUL character")
        handler = {"train": cmd_train, "eval": cmd_eval, "inspect": cmd_inspect, "logs": cmd_logs,
                   "bench": cmd_bench, "sweep": cmd_sweep,
                   "report": cmd_report}[args.command]
        code = handler(args)
        return code
    except (BadInput, config_mod.ConfigError, run_files.RunFileError, CheckpointError) as err:
        print(f"error: {err}", file=sys.stderr)
        code = EXIT_BAD_INPUT
        return code
    except ray_session.Terminated:  # a clean stop: like exit 0, the local session folder goes
        print("terminated (SIGTERM): checkpoints written so far are intact", file=sys.stderr)
        code = EXIT_TERMINATED
        return code
    except KeyboardInterrupt:
        print("interrupted: checkpoints written so far are intact", file=sys.stderr)
        code = EXIT_INTERRUPTED
        return code
    except ray_session.BusyMachine as err:  # not the user's input: exit 1, and what to do about it
        print(f"error: {err}", file=sys.stderr)
        return EXIT_FAILURE
    except Exception as err:  # noqa: BLE001 — the CLI turns any failure into one line and exit 1
        from ars_dist.pool.worker_pool import TaskFailed

        kind = "" if isinstance(err, TaskFailed) else f"{type(err).__name__}: "
        print(f"error: {kind}{err}", file=sys.stderr)
        logging.getLogger(__name__).debug("failure", exc_info=True)
        return EXIT_FAILURE
    finally:
        ray_session.stop(keep_logs=code not in (EXIT_OK, EXIT_BAD_INPUT, EXIT_TERMINATED, EXIT_INTERRUPTED))
        _release_locks()
        signal.signal(signal.SIGTERM, previous_sigterm)


if __name__ == "__main__":
    sys.exit(main())

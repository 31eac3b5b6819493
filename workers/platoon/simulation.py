"""One SUMO simulation of a process (libsumo, or TraCI to a sumo subprocess) and its pre-load cache.

The env owns one of these: loading the scenario's files seeded, and the saved pre-load states that let
the − rollout of a pair (and every episode of one warm slot) start from the + rollout's background traffic
without simulating it again."""

from __future__ import annotations

import itertools
import os
import shutil
import tempfile
import weakref
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, Protocol

from ars_dist.config import Config
from ars_workers.platoon import scenario as scenario_mod
from ars_workers.platoon.sumo_home import binary, ensure_sumo_home

# Which simulation's episode this process's one libsumo instance holds. Another env's load reloads it, and an
# episode stepped after that would run on the other env's state without any error from SUMO.
_libsumo_holder: list[int] = [0]
_tokens = itertools.count(1)


class SumoFiles(Protocol):
    """What SUMO loads: a track's network, routes and additional files."""

    @property
    def directory(self) -> Path: ...

    def sumo_args(self) -> list[str]: ...

    @property
    def replays_exactly(self) -> bool:
        """Whether a saved pre-load state restores the episode exactly: not with a user's route files,
        whose cars SUMO reads itself (after loadState a car the file departs later can be missing)."""
        ...


def _private_workdir() -> Path:
    """A scratch folder (saved pre-load states, SUMO's error log) for this simulation, under a shared parent
    that is swept of the folders of processes that no longer exist (actors killed without cleanup)."""
    parent = Path(tempfile.gettempdir()) / "ars-dist-sumo"
    parent.mkdir(exist_ok=True)
    for old in parent.iterdir():
        pid = old.name.split("-", 1)[0]
        if pid.isdigit() and int(pid) != os.getpid():
            try:
                os.kill(int(pid), 0)
            except ProcessLookupError:
                shutil.rmtree(old, ignore_errors=True)
            except PermissionError:
                pass
    return Path(tempfile.mkdtemp(prefix=f"{os.getpid()}-", dir=parent))


class Simulation:
    """The libsumo (or TraCI) module, started once and reloaded for each episode."""

    def __init__(self, config: Config):
        ensure_sumo_home()
        self.config = config
        self.backend = config.workers.backend
        if self.backend == "libsumo":
            import libsumo  # imported only in the process that owns the simulation

            self.sim: Any = libsumo
        else:
            import traci  # same API over a socket to a sumo (or sumo-gui) subprocess

            self.sim = traci
        self.dt = config.scenario.step_length
        self.begin = config.scenario.begin  # the clock an episode starts at (a network's own demand's)
        self.workdir = _private_workdir()
        self._cleanup = weakref.finalize(self, shutil.rmtree, self.workdir, True)
        self.error_log = self.workdir / "sumo-errors.log"
        self._started = False
        self._token = next(_tokens)
        self.share_preload = True
        self.extra_args: list[str] = []  # more SUMO options for every load (e.g. an emission output to compare)
        # (pre-load seed, t_p, the context's values) → saved state
        self._saved_states: dict[tuple[Any, ...], Path] = {}
        self.saved_preload: tuple[Any, ...] | None = None  # the last one saved

    def args(self, files: SumoFiles, seed: int) -> list[str]:
        return files.sumo_args() + [
            "--step-length", repr(self.dt),
            "--seed", str(seed % 2**31),
            "--time-to-teleport", "-1",  # jams behind a slow policy must not teleport cars away
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--xml-validation", "never",
            "--error-log", str(self.error_log),
            "--precision", "8",  # only affects printed values, e.g. the battery device's parameters
            "--save-state.precision", "17",  # saved pre-load states replay bit for bit
            "--save-state.rng", "true",
        ] + (["--begin", repr(self.begin)] if self.begin else []) + self.extra_args

    def holds_this(self) -> bool:
        """False when another simulation of this process reloaded libsumo since this one's last load."""
        return self.backend != "libsumo" or _libsumo_holder[0] == self._token

    def load(self, files: SumoFiles, seed: int) -> None:
        """(Re)load `files` seeded: the first step of every episode."""
        args = self.args(files, seed)
        sim = self.sim
        try:
            # libsumo holds one simulation per process: reuse it if another env in this process started it
            if self.backend == "libsumo":
                _libsumo_holder[0] = self._token
            if self._started or (self.backend == "libsumo" and sim.simulation.isLoaded()):
                sim.load(args)
            elif self.backend == "libsumo":
                sim.start(["sumo"] + args)
                self._started = True
            else:
                gui = self.config.workers.gui
                sim.start([str(binary("sumo-gui" if gui else "sumo"))] + args + (["--start"] if gui else []),
                          label=f"ars-dist-{os.getpid()}-{id(self)}")
                self._started = True
        except Exception as err:  # libsumo raises its own TraCIException / FatalTraCIError
            said = scenario_mod.first_error(self.error_log.read_text()) if self.error_log.exists() else ""
            raise scenario_mod.ScenarioError(f"SUMO failed to start on {files.directory}: {said or err}") from None

    def preload(self, files: SumoFiles, seed: int, key: tuple[Any, ...], seconds: float, arrivals: Iterable[Any],
                add: Callable[[Any], None]) -> None:
        """Background traffic (`add` each arrival) for `seconds` (t_p) from the begin time. A later episode with
        the same pre-load `key` restores the state saved by the first instead of simulating it again:
        bit-identical, because the state keeps 17 digits and it is loaded into a freshly loaded simulation
        (only where `files.replays_exactly`: with a route file's cars, every pre-load is simulated)."""
        sim = self.sim
        self.load(files, seed)
        share = self.share_preload and files.replays_exactly
        saved = self._saved_states.get(key)
        if share and saved is not None:
            sim.simulation.loadState(str(saved))
            return
        for a in arrivals:
            add(a)
        if seconds > 0:  # simulationStep(0) would still make one step
            sim.simulationStep(self.begin + seconds)
        if share:
            keep = max(1, self.config.workers.prewarmed_states)
            if len(self._saved_states) >= keep:  # the oldest state file is reused
                path = self._saved_states.pop(next(iter(self._saved_states)))
            else:
                path = self.workdir / f"preload-state-{len(self._saved_states)}.xml"
            sim.simulation.saveState(str(path))
            self._saved_states[key] = path
            self.saved_preload = key

    def close(self) -> None:
        if self._started:
            self.sim.close()
            self._started = False
        self._cleanup()

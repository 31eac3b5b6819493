"""Shared fixtures: one scenario cache and one local Ray (2 CPUs) per test session."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest


@pytest.fixture(scope="session", autouse=True)
def scenario_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A private scenario cache, inherited by Ray workers and CLI subprocesses through the env."""
    cache = tmp_path_factory.mktemp("scenario-cache")
    old = os.environ.get("ARS_DIST_CACHE")
    os.environ["ARS_DIST_CACHE"] = str(cache)
    yield cache
    if old is None:
        os.environ.pop("ARS_DIST_CACHE", None)
    else:
        os.environ["ARS_DIST_CACHE"] = old


@pytest.fixture(scope="session")
def ray_local(scenario_cache: Path, tmp_path_factory: pytest.TempPathFactory):
    """One local Ray for the session; tests build and kill their own actor pools on it."""
    import ray

    # Ray workers inherit the raylet's environment: let them import the fault-injection envs in tests/.
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(Path(__file__).resolve().parents[1]),
                                                             os.environ.get("PYTHONPATH")]))
    temp_dir = Path("/tmp") / f"ars-dist-test-ray-{os.getpid()}"
    ray.init(
        address="local", num_cpus=2, include_dashboard=False, object_store_memory=256 * 1024**2,
        _temp_dir=str(temp_dir), log_to_driver=False,
    )
    yield ray
    ray.shutdown()
    shutil.rmtree(temp_dir, ignore_errors=True)  # the session's logs and sockets: tests leave nothing behind

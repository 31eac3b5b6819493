"""MLP policy files on disk (format: `ars_dist.algo.mlp_policy`): written atomically, read without unpickling."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist.algo.mlp_policy import MLPFileError, MLPSpec
from ars_dist.store.run_files import atomic_write_bytes, read_npz


def save(path: Path, spec: MLPSpec) -> None:
    spec._check(str(path))
    buffer = io.BytesIO()
    arrays: dict[str, Any] = spec.to_arrays()
    np.savez(buffer, **arrays)
    atomic_write_bytes(path, buffer.getvalue())


def load(path: Path) -> MLPSpec:
    try:
        arrays = read_npz(path)
    except (OSError, ValueError) as err:
        raise MLPFileError(f"cannot read MLP policy file {path}: {err}") from None
    return MLPSpec.from_arrays(arrays, str(path))

"""Sums of products in one fixed order, so θ comes out the same bit for bit on every CPU.

numpy's `@` hands vectors and matrices to OpenBLAS, which picks a kernel for the CPU it runs on
(AVX-512 on one machine, AVX2 on another) and each kernel sums in its own order. The last bits of
an action then differ, an episode of SUMO amplifies them, and θ drifts apart between machines
(seen: an Intel Xeon and an AMD EPYC). An elementwise product reduced by numpy's own add loop is
the same arithmetic everywhere, and at the sizes of a policy it costs about what `@` does.
"""

from __future__ import annotations

import math

import numpy as np


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a · b over the last axis of both (b broadcast): a matrix by a vector, rows by a vector, or two
    vectors (a 0-d array)."""
    return (a * b).sum(axis=-1)


def weighted_rows(weights: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Σ_i weights[i] · rows[i], the rows added one after the other."""
    return (weights[:, None] * rows).sum(axis=0)


def norm(x: np.ndarray) -> float:
    """The Euclidean norm of all of x's values."""
    return math.sqrt(float((x * x).sum()))


def tanh(z: np.ndarray) -> np.ndarray:
    """tanh by the C library, value by value: numpy's vectorised tanh is chosen per CPU too."""
    return np.array([math.tanh(v) for v in z.tolist()], dtype=np.float64)

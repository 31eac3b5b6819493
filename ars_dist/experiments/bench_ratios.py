"""The bench's ratios from interleaved repeats (A/B/A/B…): one ratio per repeat, reported as their median
and range, so a drift in machine load shows as a wide range instead of moving one side only. Pure math."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np


def ratio_range(numerators: Sequence[float], denominators: Sequence[float]) -> dict[str, Any]:
    """Repeat i's ratio numerators[i] / denominators[i]; their median, min, max and the values."""
    if len(numerators) != len(denominators) or not numerators:
        raise ValueError(f"ratio_range needs as many numerators as denominators, and some: got "
                         f"{len(numerators)} and {len(denominators)}")
    values = [float(a) / float(b) for a, b in zip(numerators, denominators, strict=True)]
    return {"median": float(np.median(values)), "min": min(values), "max": max(values),
            "repeats": len(values), "values": values}


def shifted(summary: dict[str, Any], offset: float) -> dict[str, Any]:
    """The same summary of (ratio + offset), e.g. a cost `wall_all / wall_none − 1`."""
    values = [v + offset for v in summary["values"]]
    return {"median": float(np.median(values)), "min": min(values), "max": max(values),
            "repeats": len(values), "values": values}

"""What one link of a fixed-time program does next: pure math on the program's phases, for the route
observation ("the next signal on my route") and GLOSA on any program (not just the paper's split phasing)."""

from __future__ import annotations

from collections.abc import Sequence

GREEN, YELLOW, RED = "g", "y", "r"
LINK_CLASSES = (RED, YELLOW, GREEN)  # the observation's one-hot order


def link_class(state: str) -> str:
    """SUMO's link state letter as red, yellow or green (G/g: green; y/Y: yellow; r, u, s, …: red)."""
    if state in "Gg":
        return GREEN
    if state in "yY":
        return YELLOW
    return RED


def link_schedule(phases: Sequence[tuple[float, str]], phase: int, until_switch: float, link: int,
                  horizon: float) -> list[tuple[str, float, float]]:
    """(class, start, end) intervals of `link` from now (t = 0) to at least `horizon` s ahead, merging
    consecutive phases in which it has the same class. `phases` are (duration, state string)."""
    out: list[tuple[str, float, float]] = []
    start, end, p = 0.0, max(until_switch, 0.0), phase
    while True:
        cls = link_class(phases[p][1][link])
        if out and out[-1][0] == cls:
            out[-1] = (cls, out[-1][1], end)
        else:
            out.append((cls, start, end))
        if end >= horizon and len(out) > 1:
            return out
        p = (p + 1) % len(phases)
        start, end = end, end + phases[p][0]
        if len(out) == 1 and end > horizon + 2 * sum(d for d, _s in phases):
            return out  # the link never changes (always green, or always red)


def remaining_and_next_green(schedule: Sequence[tuple[str, float, float]]) -> tuple[float, float]:
    """(seconds the link's current class lasts, seconds until its next green starts; 0 when green now)."""
    remaining = schedule[0][2]
    to_green = next((start for cls, start, _end in schedule if cls == GREEN), schedule[-1][2])
    return remaining, to_green


def green_windows(schedule: Sequence[tuple[str, float, float]]) -> list[tuple[float, float]]:
    return [(start, end) for cls, start, end in schedule if cls == GREEN]


def advisory_speed(distance: float, windows: Sequence[tuple[float, float]], v_max: float, v_min: float) -> float:
    """GLOSA on any program: V_max if that reaches the line within a green window, else the speed that
    arrives as the first reachable green starts, never below v_min (the paper's rule, see platoon.glosa)."""
    if distance <= 0:
        return v_max
    fastest = distance / v_max
    for start, end in windows:
        if fastest <= end:
            return v_max if fastest >= start else max(v_min, min(v_max, distance / start))
    return v_min

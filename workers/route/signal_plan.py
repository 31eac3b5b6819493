"""What one link of a signal program does next: pure math on the program's phases, for the route
observation ("the next signal on my route") and GLOSA on any program (not just the paper's split phasing).

Fixed-time programs are known ahead. Actuated and delay-based ones (SUMO's `actuated`, `delay_based`) lengthen a
green phase while their detectors see demand, between its minDur and maxDur: the prediction takes SUMO's own
next switch for the current phase (the earliest it can end given what the detectors saw so far) and each later
phase at its minDur (what the controller runs when no car asks for more), and the band runs from that to
every phase at its maxDur."""

from __future__ import annotations

from collections.abc import Sequence

GREEN, YELLOW, RED = "g", "y", "r"
LINK_CLASSES = (RED, YELLOW, GREEN)  # the observation's one-hot order
ADAPTIVE_KINDS = ("actuated", "delay_based")  # SUMO programs whose phase lengths follow the traffic
SUPPORTED_KINDS = ("static", *ADAPTIVE_KINDS)


def predicted_phases(phases: Sequence[tuple[float, float, float, str]], adaptive: bool,
                     latest: bool = False) -> list[tuple[float, str]]:
    """(duration, state) per phase from SUMO's (duration, minDur, maxDur, state): a fixed-time program's own
    durations; an adaptive one's minDur (the prediction) or, with `latest`, maxDur (the band's far end)."""
    if not adaptive:
        return [(d, s) for d, _lo, _hi, s in phases]
    return [(hi if latest else lo, s) for _d, lo, hi, s in phases]


def to_green_band(phases: Sequence[tuple[float, float, float, str]], adaptive: bool, phase: int, until_switch: float,
                  spent: float, link: int) -> tuple[float, float]:
    """(predicted, latest) seconds until `link`'s next green (0, 0 when green now): the prediction as
    `predicted_phases`; the latest with the current phase running to its maxDur and every later one to its."""
    earliest = remaining_and_next_green(link_schedule(predicted_phases(phases, adaptive), phase, until_switch,
                                                      link, 0.0))[1]
    if not adaptive:
        return earliest, earliest
    longest = max(until_switch, phases[phase][2] - spent)
    latest = remaining_and_next_green(link_schedule(predicted_phases(phases, adaptive, latest=True), phase,
                                                    longest, link, 0.0))[1]
    return earliest, max(earliest, latest)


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
        elif len(out) > 1 and out[-1][2] >= horizon:
            # a new class begins: the last interval is whole (a red over several phases is one red, so the
            # time to green after a yellow counts all of it), and the horizon is covered
            return out
        else:
            out.append((cls, start, end))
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

"""What one link of a signal program does next: pure math on the program's phases, for the route
observation ("the next signal on my route") and GLOSA on any program (not just the paper's split phasing).

Fixed-time programs are known ahead. Adaptive ones (SUMO's `actuated`, `delay_based`) run each phase between
its minDur and maxDur as the traffic asks. The prediction takes the current phase to SUMO's next switch (for
an actuated phase the earliest end its detectors allow so far, moved later as cars arrive) and every later
phase at its minDur; the band runs from that to every phase at its maxDur. For `actuated` this is what the
program does when no car asks for more (measured: exact to the step in an empty network). A `delay_based`
program holds each phase to its maxDur when nothing waits anywhere, but with cross traffic it switches near
the minimum, so minDur is the better guess there too (measured in docs/scenarios.md)."""

from __future__ import annotations

from collections.abc import Sequence

GREEN, YELLOW, RED = "g", "y", "r"
LINK_CLASSES = (RED, YELLOW, GREEN)  # the observation's one-hot order
# How each supported program kind's phases are predicted: at their duration or their minDur.
PREDICTED_LENGTH = {"static": "duration", "actuated": "min", "delay_based": "min"}
SUPPORTED_KINDS = tuple(PREDICTED_LENGTH)
# TraCI's program types (TRAFFICLIGHT_TYPE_STATIC, _ACTUATED, _DELAYBASED) by their names in a .net.xml
PROGRAM_KINDS = {0: "static", 3: "actuated", 5: "delay_based"}


def prediction_length(traci_type: int) -> str:
    """PREDICTED_LENGTH of a running program, from TraCI's type number (an unknown one: as fixed-time)."""
    return PREDICTED_LENGTH[PROGRAM_KINDS.get(int(traci_type), "static")]
Phase = tuple[float, float, float, str]  # SUMO's (duration, minDur, maxDur, state)


def phase_lengths(phases: Sequence[Phase], length: str) -> list[tuple[float, str]]:
    """(seconds, state) per phase, each phase at its `length`: "duration", "min" or "max"."""
    pick = {"duration": 0, "min": 1, "max": 2}[length]
    return [(float(ph[pick]), ph[3]) for ph in phases]


def current_remaining(phases: Sequence[Phase], length: str, phase: int, until_switch: float, spent: float) -> float:
    """Seconds the current phase still runs, at `length`: SUMO's next switch, or for "max" (the band's far
    end) at least up to its maxDur."""
    return max(until_switch, phases[phase][2] - spent) if length == "max" else until_switch


def predicted_schedule(phases: Sequence[Phase], length: str, phase: int, until_switch: float, spent: float,
                       link: int, horizon: float) -> list[tuple[str, float, float]]:
    """`link_schedule` of the program with its phases at `length` (the prediction: PREDICTED_LENGTH of its kind)."""
    return link_schedule(phase_lengths(phases, length), phase,
                         current_remaining(phases, length, phase, until_switch, spent), link, horizon)


def to_green_band(phases: Sequence[Phase], length: str, phase: int, until_switch: float, spent: float,
                  link: int) -> tuple[float, float, float]:
    """(predicted, earliest, latest) seconds until `link`'s next green (all 0 when green now): the
    prediction at `length`; the band with every phase at its minDur and at its maxDur."""
    def to_green(at: str) -> float:
        return remaining_and_next_green(predicted_schedule(phases, at, phase, until_switch, spent, link, 0.0))[1]

    predicted = to_green(length)
    if length == "duration":
        return predicted, predicted, predicted
    return predicted, min(predicted, to_green("min")), max(predicted, to_green("max"))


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

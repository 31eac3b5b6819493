"""GLOSA, Green Light Optimal Speed Advisory: the rule-based baseline of the paper's comparison.

Each decision step the ego picks the speed that brings it to the stop line while its signal is
green: V_max if that arrives in the current or next green, else the slower speed that arrives as
the next green starts, never below a minimum speed. The advisory is the desired speed of the ego's
IDM (eq. 1–2), which also keeps it safe behind its leader and before a red line.
"""

from __future__ import annotations


def time_to_green(phase: int, until_switch: float, durations: list[float], green_phase: int) -> tuple[float, float]:
    """(seconds until the ego's green starts, seconds it lasts), 0 for the first if it is green now."""
    if phase == green_phase:
        return 0.0, until_switch
    n = len(durations)
    wait = until_switch
    p = (phase + 1) % n
    while p != green_phase:
        wait += durations[p]
        p = (p + 1) % n
    return wait, durations[green_phase]


def advisory_speed(distance: float, phase: int, until_switch: float, durations: list[float], green_phase: int,
                   v_max: float, v_min: float) -> float:
    """The speed to hold so that the ego reaches the stop line on green."""
    if distance <= 0:
        return v_max
    start, length = time_to_green(phase, until_switch, durations, green_phase)
    red_gap = sum(durations) - durations[green_phase]
    fastest = distance / v_max
    while True:
        if fastest <= start + length:  # at V_max it arrives before this green ends
            if fastest >= start:
                return v_max
            return max(v_min, min(v_max, distance / start))  # arrive as the green starts
        # this green is out of reach: aim at the next one, a full cycle minus its green later
        start, length = start + length + red_gap, durations[green_phase]

"""Locate the SUMO installation shipped by the eclipse-sumo wheel; users never set SUMO_HOME."""

from __future__ import annotations

import os
from pathlib import Path


def sumo_home() -> Path:
    """The eclipse-sumo wheel's SUMO_HOME (`import libsumo` alone points at a data-only folder)."""
    import sumo  # the eclipse-sumo wheel

    return Path(sumo.SUMO_HOME)


def ensure_sumo_home() -> Path:
    """Point SUMO_HOME at the wheel for this process (libsumo reads it for its data files)."""
    home = sumo_home()
    os.environ["SUMO_HOME"] = str(home)
    return home


def binary(name: str) -> Path:
    """Path of a SUMO tool (`netconvert`, `sumo`, `sumo-gui`) from the wheel."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise FileNotFoundError(f"SUMO binary {name} not found at {path}")
    return path

"""A config's scenario files named by their content, for its hash.

A resolved config holds absolute file paths (its network, additional and route files, a network set's
members): the hash that identifies a run must not change when the same files sit in another checkout, or
a sweep resumed from another clone refuses its own finished cells. So the hash sees each file's sha256
instead of its path (a path that names no file stays a path: there is no content to name).
"""

from __future__ import annotations

import copy
import hashlib
import os
from collections.abc import Callable
from typing import Any

PATH_KEYS = ("network", "additional_files", "route_files")  # the scenario keys (and a member's) that name files

_cache: dict[tuple[str, int, int], str] = {}  # (path, mtime_ns, size) → digest: hashing is per call, files are MBs


def file_digest(path: str) -> str | None:
    """sha256 (hex) of the file's bytes, or None if the path names no readable file."""
    try:
        stat = os.stat(path)
        key = (path, stat.st_mtime_ns, stat.st_size)
        if key not in _cache:
            digest = hashlib.sha256()
            with open(path, "rb") as fh:
                for block in iter(lambda: fh.read(1 << 20), b""):
                    digest.update(block)
            _cache[key] = digest.hexdigest()
        return _cache[key]
    except OSError:
        return None


def file_holders(data: dict[str, Any]) -> list[dict[str, Any]]:
    """A config dict's scenario and each member of its network set: the mappings whose PATH_KEYS name files."""
    scenario = data.get("scenario")
    if not isinstance(scenario, dict):
        return []
    return [scenario, *(m for m in scenario.get("networks") or [] if isinstance(m, dict))]


def stored_paths(data: dict[str, Any]) -> list[str]:
    """Every scenario file path a config dict names (its members' too), in order, each once."""
    paths: list[str] = []
    for holder in file_holders(data):
        for key in PATH_KEYS:
            value = holder.get(key)
            paths += [v for v in (value if isinstance(value, list) else [value]) if isinstance(v, str) and v]
    return list(dict.fromkeys(paths))


def by_content(data: dict[str, Any], locate: Callable[[str], str] = lambda path: path,
               recorded: dict[str, str] | None = None) -> dict[str, Any]:
    """A copy of a config dict whose scenario file paths (and its network members') are their digests.
    `locate` maps a stored path to where the file is now, `recorded` gives the digest of one that is not
    (a run's inputs.json): a test reading results made in another clone, with data not shipped here."""
    out = copy.deepcopy(data)

    def named(value: Any) -> Any:
        if isinstance(value, list):
            return [named(v) for v in value]
        if isinstance(value, str) and value:
            digest = file_digest(locate(value)) or (recorded or {}).get(value)
            return f"sha256:{digest}" if digest else value
        return value

    for holder in file_holders(out):
        for key in PATH_KEYS:
            if key in holder:
                holder[key] = named(holder[key])
    return out

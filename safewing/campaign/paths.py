"""Dotted paths into a scenario mapping: `plant.mass_kg`, `initial.pos_m[2]`, `obstacles[0].waypoints[0].xyz_m`.

The campaign layer never knows the scenario schema: it only reads and writes plain mappings and lists along a
path, and lets `validate_scenario` say whether the result is a scenario.
"""

from __future__ import annotations

import copy
import re
from typing import Any

_SEGMENT = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")
_INDEX = re.compile(r"\[(\d+)\]")

PathPart = str | int


class PathError(ValueError):
    """A path that is not well formed, or that cannot be followed through the mapping."""


def parse_path(path: str) -> tuple[PathPart, ...]:
    """`obstacles[0].radius_m` -> ('obstacles', 0, 'radius_m'); raises PathError on bad syntax."""
    if not isinstance(path, str) or not path:
        raise PathError("not a dotted path (e.g. plant.mass_kg or obstacles[0].radius_m)")
    parts: list[PathPart] = []
    for seg in path.split("."):
        m = _SEGMENT.match(seg)
        if m is None:
            raise PathError(f"not a dotted path: bad part {seg!r} (e.g. plant.mass_kg or obstacles[0].radius_m)")
        parts.append(m.group(1))
        parts.extend(int(i) for i in _INDEX.findall(m.group(2)))
    return tuple(parts)


def _where(parts: tuple[PathPart, ...], n: int) -> str:
    """The first n parts written back as a path, for messages."""
    out = ""
    for p in parts[:n]:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out or "(top level)"


def get_path(data: Any, path: str) -> Any:
    """The value at `path`; raises PathError naming the first part that does not exist."""
    parts = parse_path(path)
    cur = data
    for n, p in enumerate(parts):
        if isinstance(p, int):
            if not isinstance(cur, list) or p >= len(cur):
                raise PathError(f"{_where(parts, n)} has no item [{p}]")
        elif not isinstance(cur, dict) or p not in cur:
            raise PathError(f"{_where(parts, n + 1)} is not set in the base scenario")
        cur = cur[p]
    return cur


def _shallow(x: Any) -> Any:
    return dict(x) if isinstance(x, dict) else list(x) if isinstance(x, list) else x


def set_path(data: dict, path: str, value: Any, shared: bool = False) -> None:
    """Set `path` in place. Missing mappings on the way are created (so `sensors.pos_noise_m` works on a base
    without a `sensors` section: validation decides whether the key exists); list items must already exist.
    shared=True: each mapping or list on the way is replaced by a shallow copy first, so a `data` that shares
    its sections with another mapping (see with_values) changes alone."""
    parts = parse_path(path)
    cur: Any = data
    for n, p in enumerate(parts[:-1]):
        nxt = parts[n + 1]
        if isinstance(p, int):
            if not isinstance(cur, list) or p >= len(cur):
                raise PathError(f"{_where(parts, n)} has no item [{p}]")
        else:
            if not isinstance(cur, dict):
                raise PathError(f"{_where(parts, n)} is not a mapping")
            if p not in cur or cur[p] is None:
                if isinstance(nxt, int):
                    raise PathError(f"{_where(parts, n + 1)} is not a list in the base scenario")
                cur[p] = {}
        if shared:
            cur[p] = _shallow(cur[p])
        cur = cur[p]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(cur, list) or last >= len(cur):
            raise PathError(f"{_where(parts, len(parts) - 1)} has no item [{last}]")
        cur[last] = copy.deepcopy(value)
    else:
        if not isinstance(cur, dict):
            raise PathError(f"{_where(parts, len(parts) - 1)} is not a mapping")
        cur[last] = copy.deepcopy(value)


def with_values(base: dict, values: dict[str, Any], shared: bool = False) -> dict:
    """A deep copy of `base` with every (path, value) set, in order. shared=True copies only the mappings and
    lists along the paths and shares every other section with `base`: for a result that is read, never
    changed (validating one grid level: a deep copy of the base per level was half the time of a check)."""
    out = dict(base) if shared else copy.deepcopy(base)
    for path, value in values.items():
        set_path(out, path, value, shared)
    return out

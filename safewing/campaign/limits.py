"""How big a campaign may be: its runs, and the values validated one by one before any run.

Both are counted at load, on the campaign file as written (or on a stored campaign.json), before the base
scenario is read or any level is validated, with Python ints (a product of many axes overflows nothing).
"""

from __future__ import annotations

import math
from typing import Any

# the functions below take a safewing.campaign.spec.CampaignSpec; spec imports this module, so the type is
# named in the docstrings only (no import cycle, not even a type-checking one)

MAX_CAMPAIGN_RUNS = 1_000_000  # grid points x runs_per_point of any campaign, --yes or not (the store, the
# tables and the Dask scheduler's per-key state of a million runs are still workable; past that, split it)
MAX_CHECKED_VALUES = 5_000  # grid levels + distribution support values, all axes together: each is set
# alone on the base and validated (about 1 ms each), so a check stays within seconds


def level_count(axis: Any) -> int:
    """The number of levels of a grid entry (raw or frozen); 0 for an entry that is not well formed (the
    entry's own check says what is wrong with it)."""
    if isinstance(axis, list):
        return len(axis)
    if isinstance(axis, dict):
        for key in ("values", "scale"):
            if isinstance(axis.get(key), list):
                return len(axis[key])
    return 0


def big(n: int) -> str:
    """A count for a message: exact up to a trillion, then rounded (a product of many axes can have more
    digits than a float or Python's printing of ints holds)."""
    if n < 10**12:
        return f"{n:,}"
    return f"{float(n):.2g}" if n < 10**300 else f"about 10^{int(math.log10(n))}"


def runs_problem(spec: Any) -> str | None:
    """'KEY: problem' when grid points x runs per point exceeds MAX_CAMPAIGN_RUNS, else None."""
    limit = f"allowed: at most {MAX_CAMPAIGN_RUNS:,} runs per campaign, --yes or not; split it into campaigns"
    if spec.replicates > MAX_CAMPAIGN_RUNS:
        key = "runs_per_point" if spec.runs_per_point is not None else "samples"
        return f"{key}: {big(spec.replicates)} runs per point: too many ({limit})"
    points = math.prod(level_count(a) for a in spec.grid.values())
    runs = points * spec.replicates
    if runs <= MAX_CAMPAIGN_RUNS:
        return None
    axes = f"{len(spec.grid)} ax{'is' if len(spec.grid) == 1 else 'es'}"
    each = ", one run each" if spec.replicates == 1 else f" x {spec.replicates:,} runs per point = {big(runs)} runs"
    return f"grid: {big(points)} grid points ({axes}){each}: too many ({limit})"


def checked_values_problem(spec: Any) -> str | None:
    """'KEY: problem' naming the axis (or distribution) where the values validated before any run pass
    MAX_CHECKED_VALUES, else None."""
    counts = [(f"grid.{p}", level_count(a), "levels") for p, a in spec.grid.items()]
    counts += [(f"random.{p}", len(d.support()), "values to check") for p, d in spec.random.items()]
    total = 0
    for key, n, what in counts:
        total += n
        if total > MAX_CHECKED_VALUES:
            before = f", {total:,} with the axes before it" if total > n else ""
            return (f"{key}: {n:,} {what}{before}: too many (allowed: at most {MAX_CHECKED_VALUES:,} grid levels "
                    "and distribution values per campaign, all axes together: each is validated alone before "
                    "any run)")
    return None


def size_problem(spec: Any) -> str | None:
    """The first of runs_problem and checked_values_problem."""
    return runs_problem(spec) or checked_values_problem(spec)

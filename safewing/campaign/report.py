"""The campaign report: success rate per factor level, min-margin histograms and plots against each factor
(turbulence and model mismatch get their own figure when varied), RMS error per controller, the worst runs
with the command that replays each, all summarised in DIR/report.md.

Success = status ok and every obstacle's min margin >= 0 (no collision, no crash, stall or other fault).
"""

from __future__ import annotations

import math
import re
import shlex
from pathlib import Path
from typing import Any

import pandas as pd

from safewing.campaign import report_figures as rf
from safewing.campaign.report_figures import (
    complete,
    plot_against,
    plot_heatmap,
    plot_histograms,
    plot_rms_by_controller,
)

MISMATCH_HINTS = ("model_mass_kg", "drag_scale", "mass_kg", "drag.", "k_Ns2pm2", "CD0")
CONTINUOUS_BINS = 4


def _vector_dist(d) -> bool:
    return any(isinstance(getattr(d, k, None), list) for k in ("low", "high", "mean", "std"))


def _slug(path: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", path).strip("_")


def factor_levels(df: pd.DataFrame, path: str) -> pd.Series:
    """The level of each run for `path`: the value itself, or a quantile bin for a continuous factor."""
    s = df[path]
    if rf.is_continuous(s):
        bins = min(CONTINUOUS_BINS, s.nunique(dropna=True))
        return pd.qcut(s, bins, duplicates="drop").astype(str) if bins > 1 else s.astype(str)
    return s.map(lambda v: v if isinstance(v, (int, float, str)) else str(v))


def success_by_factor(df: pd.DataFrame, factors: list[str]) -> pd.DataFrame:
    """One row per (factor, level): runs, successes, success rate, collisions, faults (runs that ended early),
    and the margin and RMS statistics of the complete runs. A continuous factor (a per-run draw) is cut into
    quantile bins."""
    out = []
    for path in factors:
        levels = factor_levels(df, path)
        for level in sorted(levels.dropna().unique(), key=rf.level_key):
            g = df[levels == level]
            ok = complete(g)
            mm = pd.to_numeric(g["min_margin_m"], errors="coerce")
            # margin and RMS statistics of complete runs only: a run that ended early flew part of the path
            out.append({"factor": path, "level": level, "runs": len(g), "successes": int(g["success"].sum()),
                        "success_rate": float(g["success"].mean()) if len(g) else math.nan,
                        "collisions": int((ok & (mm < 0)).sum()), "faults": int((~ok).sum()),
                        "min_margin_min_m": mm[ok].min(), "min_margin_median_m": mm[ok].median(),
                        "rms_error_median_m": pd.to_numeric(g.loc[ok, "rms_error_m"], errors="coerce").median()})
    return pd.DataFrame(out, columns=["factor", "level", "runs", "successes", "success_rate", "collisions",
                                      "faults", "min_margin_min_m", "min_margin_median_m", "rms_error_median_m"])


def rms_by_controller(df: pd.DataFrame) -> pd.DataFrame:
    """RMS error statistics per controller over the complete runs, and how many ended early."""
    if "controller" not in df:
        return pd.DataFrame()
    ok = df[complete(df)]
    rms = pd.to_numeric(ok["rms_error_m"], errors="coerce").groupby(ok["controller"]) \
        .agg(["count", "median", "mean", "max"]).rename(columns={"count": "runs", "median": "rms_median_m",
                                                                 "mean": "rms_mean_m", "max": "rms_max_m"})
    early = (~complete(df)).groupby(df["controller"]).sum().rename("ended_early")
    return rms.join(early, how="outer").fillna({"runs": 0, "ended_early": 0}).astype(
        {"runs": int, "ended_early": int}).rename_axis("controller").reset_index()


def worst_runs(df: pd.DataFrame, n: int) -> pd.DataFrame:
    """Unsuccessful runs first (faults before collisions), then by smallest min margin."""
    if df.empty or n == 0:
        return df.head(0)
    key = pd.DataFrame({"fault": df["status"] != "ok", "success": df["success"],
                        "mm": pd.to_numeric(df["min_margin_m"], errors="coerce").fillna(-math.inf)})
    order = key.sort_values(["success", "fault", "mm"], ascending=[True, False, True]).index
    return df.loc[order].head(n)


def _md_table(df: pd.DataFrame) -> str:
    """A pandas frame as a Markdown table (no optional dependency on tabulate)."""
    if df.empty:
        return "(none)\n"

    def cell(v: Any) -> str:
        if v is None:
            return ""
        if isinstance(v, float):
            return "" if math.isnan(v) else f"{v:.4g}"
        return str(v).replace("|", "\\|")

    head = "| " + " | ".join(str(c) for c in df.columns) + " |\n"
    sep = "|" + "---|" * len(df.columns) + "\n"
    body = "".join("| " + " | ".join(cell(v) for v in row) + " |\n" for row in df.itertuples(index=False))
    return head + sep + body


def write_report(df: pd.DataFrame, out: Path, spec, campaign) -> str:
    """Write DIR/report.md, DIR/success_by_factor.csv, DIR/worst_runs.csv and DIR/figures/*.png; returns a
    few lines for the terminal."""
    out = Path(out)
    figs = out / "figures"
    from safewing.campaign.spec import Choice

    # a vector draw (e.g. initial.pos_m) has no levels to compare: it stays in the table, not in the analysis
    vector = [p for p, d in spec.random.items() if not isinstance(d, Choice) and _vector_dist(d)]
    factors = [p for p in campaign.varied_paths if p in df.columns and p not in vector]
    rf.set_continuous(p for p, d in spec.random.items() if not isinstance(d, Choice))
    lines = [f"# Campaign {spec.name}", ""]
    if spec.description:
        lines += [spec.description, ""]
    n = len(df)
    n_ok = int(df["success"].sum()) if n else 0
    statuses = df["status"].value_counts().to_dict() if n else {}
    lines += [f"{n} of {campaign.n_runs} runs stored ({campaign.n_points} grid points x {campaign.replicates} per "
              f"point, campaign seed {spec.seed}{', common seeds across points' if spec.common_seeds else ''}).",
              "", f"**Success rate: {n_ok}/{n} = {100 * n_ok / n:.1f} %**" if n else "**No runs stored.**", "",
              "Success = status `ok` (no crash, stall, divergence, error or timeout) and every obstacle's min "
              "margin >= 0 (no collision).", "",
              "Statuses: " + (", ".join(f"`{k}` {v}" for k, v in statuses.items()) or "none"), ""]
    if n == 0:
        (out / "report.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
        return f"report: {out / 'report.md'} (no runs)"
    by_controller = not any(p.endswith("controller") for p in factors) and df["controller"].nunique() > 1
    table = success_by_factor(df, factors + (["controller"] if by_controller else []))
    table.to_csv(out / "success_by_factor.csv", index=False, float_format="%.6g")
    lines += ["## Success per factor level", "", "`faults`: runs that ended early (any status but `ok`); the "
              "margin and RMS columns are over the complete runs only, since an early end cuts both short.", "",
              _md_table(table), ""]
    if vector:
        lines += [f"Vector draws ({', '.join(vector)}) are in runs.parquet / runs.csv (JSON text), not binned here.",
                  ""]
    made: list[tuple[str, Path]] = []

    def add(title: str, p: Path | None) -> None:
        if p is not None:
            made.append((title, p))

    add("Min margin histogram", plot_histograms(df, figs / "hist_min_margin.png"))
    turb = [p for p in factors if "turbulence" in p]
    add("Min margin against turbulence", plot_against(df, turb, figs / "margin_vs_turbulence.png",
                                                      "Min margin against turbulence"))
    mism = [p for p in factors if any(h in p for h in MISMATCH_HINTS)]
    add("Min margin against model mismatch", plot_against(df, mism, figs / "margin_vs_mismatch.png",
                                                          "Min margin against plant/model mismatch"))
    for p in factors:
        if p not in turb and p not in mism:
            add(f"Min margin against {p}", plot_against(df, [p], figs / f"margin_vs_{_slug(p)}.png",
                                                        f"Min margin against {p}"))
    add("RMS error per controller", plot_rms_by_controller(df, figs / "rms_by_controller.png"))
    grid_paths = [p for p, _ in campaign.axes if p in df.columns]
    if len(grid_paths) == 2:
        add("Success rate over the grid", plot_heatmap(df, grid_paths[0], grid_paths[1], figs / "success_heatmap.png"))
    rms = rms_by_controller(df)
    lines += ["## RMS error per controller", "", "Over the complete runs (status `ok`); a run that ended early "
              "has an RMS over a cut window and is only counted (`ended_early`).", "", _md_table(rms), ""]
    worst = worst_runs(df, spec.worst)
    cols = ["run_index"] + factors + ["status", "safety", "success", "min_margin_m", "rms_error_m", "seed"]
    wt = worst[[c for c in cols if c in worst.columns]].copy()
    wt["replay"] = [f"safewing replay {shlex.quote(str(out))} {int(i)}" for i in worst["run_index"]]
    wt.to_csv(out / "worst_runs.csv", index=False, float_format="%.6g")
    lines += [f"## Worst {len(wt)} runs", "", "Each replays alone, exactly, with full outputs "
              "(timeseries.csv, summary.json, figures, flight.acmi) with the command in the last column "
              "(add `--out OUT` to choose where).", "", _md_table(wt), ""]
    errs = df[df["status"].isin(["error", "timeout", "worker_lost", "internal_error"])]
    if len(errs):
        lines += ["## Runs that raised, timed out or lost their worker", "",
                  _md_table(errs[["run_index", "status", "error"]].head(20)), ""]
    lines += ["## Figures", ""] + [f"![{t}]({p.relative_to(out).as_posix()})" for t, p in made] + [""]
    lines += ["Tables: `runs.parquet`, `runs.csv` (one row per run), `success_by_factor.csv`, `worst_runs.csv`. "
              "Campaign as run: `campaign.yaml` (verbatim) and `campaign.json` (frozen, base scenario inlined).", ""]
    (out / "report.md").write_text("\n".join(lines), encoding="utf-8")
    worst_line = ""
    if len(wt) and not bool(worst.iloc[0]["success"]):
        w = worst.iloc[0]
        worst_line = f"\nworst run: {int(w['run_index'])} ({w['status']}); replay: {wt.iloc[0]['replay']}"
    return (f"success {n_ok}/{n} ({100 * n_ok / n:.1f} %); statuses: "
            + ", ".join(f"{k} {v}" for k, v in statuses.items())
            + f"{worst_line}\nreport: {out / 'report.md'}; table: {out / 'runs.parquet'}")


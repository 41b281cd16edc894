"""Tests of the reporting layer on synthetic run directories (no simulation involved)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from safewing.report import acmi, compare, comparison, figures

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
R_OBS, R_SAFE = 10.0, 10.0
OMEGA, RADIUS, CLIMB = 0.2, 100.0, 2.0


def helix(t: np.ndarray) -> np.ndarray:
    """The paper's desired trajectory p_d(t) = [100 cos 0.2t, 100 sin 0.2t, 2t]."""
    return np.column_stack([RADIUS * np.cos(OMEGA * t), RADIUS * np.sin(OMEGA * t), CLIMB * t])


def make_frame(n: int = 300, dt: float = 0.1, offset=(0.0, 0.0, 0.0),
               compare_observers: tuple[str, ...] = ()) -> pd.DataFrame:
    """A run that flies exactly p_d + offset, with two obstacles of known minimum margin.

    With zero offset: obstacle 1 sits on the helix axis at z = 2 t_mid, so its margin is
    sqrt(100^2 + (2t - 2t_mid)^2) - 20, minimal (80 m) at t_mid; obstacle 2 rides above p_d at
    height 25 + 0.01 (t - t_mid)^2, so its margin is minimal (5 m) at t_mid as well.
    Rows 100-149 are 'solved' and 150-159 'soft' (6 s of avoidance at dt = 0.1).
    """
    t = np.arange(n) * dt
    t_mid = t[n // 2]
    ref = helix(t)
    p = ref + np.asarray(offset, dtype=float)
    v = np.column_stack([-RADIUS * OMEGA * np.sin(OMEGA * t), RADIUS * OMEGA * np.cos(OMEGA * t),
                         np.full(n, CLIMB)])
    cols: dict[str, np.ndarray] = {"t": t}
    for k, a in enumerate("xyz"):
        cols[a] = p[:, k]
        cols[f"{a}_d"] = ref[:, k]
        cols[f"e_{a}"] = p[:, k] - ref[:, k]
        cols[f"v{a}"] = v[:, k]
        rho = 2.0 * np.exp(-0.3 * t) + 0.1
        lam = np.where((t > 10) & (t < 16), 0.5 * np.sin(np.pi * (t - 10) / 6) ** 2, 0.0)
        cols[f"rho_u_{a}"], cols[f"rho_l_{a}"] = rho, -rho
        cols[f"lambda1_u_{a}"], cols[f"lambda1_l_{a}"] = lam, 0.5 * lam
        cols[f"lambda2_u_{a}"], cols[f"lambda2_l_{a}"] = 0.3 * lam, 0.2 * lam
        d = (k + 1) * np.sin(0.1 * t)
        cols[f"d_{a}"] = d
        cols[f"dhat_{a}"] = d + np.exp(-3.0 * t)
        for name in compare_observers:
            cols[f"dhat_{name}_{a}"] = d + np.exp(-0.5 * t)
    cols["V"] = np.linalg.norm(v, axis=1)
    cols["theta"] = np.arctan2(v[:, 2], np.hypot(v[:, 0], v[:, 1]))
    cols["psi"] = np.arctan2(v[:, 1], v[:, 0])
    cols["phi"] = np.full(n, 0.2)
    for k in (1, 2, 3):
        cols[f"u_d_{k}"] = 50.0 + 10 * k * np.sin(0.3 * t)
        cols[f"u_s_{k}"] = cols[f"u_d_{k}"] + np.where((t > 10) & (t < 16), 5.0, 0.0)
        cols[f"u_lo_{k}"] = np.full(n, (20.0, -150.0, -100.0)[k - 1])
        cols[f"u_hi_{k}"] = np.full(n, (200.0, 150.0, 100.0)[k - 1])
    obs = {1: np.tile([0.0, 0.0, CLIMB * t_mid], (n, 1)),
           2: ref + np.column_stack([np.zeros(n), np.zeros(n), 25.0 + 0.01 * (t - t_mid) ** 2])}
    for j, pj in obs.items():
        margin = np.linalg.norm(p - pj, axis=1) - (R_OBS + R_SAFE)
        cols[f"obs{j}_x"], cols[f"obs{j}_y"], cols[f"obs{j}_z"] = pj.T
        cols[f"margin_{j}"] = margin
        cols[f"h_{j}"] = margin + 1.0
        cols[f"hd_{j}"] = margin + 1.0 - 0.1 * np.exp(-t)
    df = pd.DataFrame(cols)
    status = np.array(["skip"] * n, dtype=object)
    status[100:150] = "solved"
    status[150:160] = "soft"
    status[5] = "clip"
    df["qp_status"] = status
    return df


def make_summary(df: pd.DataFrame, controller: str = "ptdo_cbf", plant: str = "pointmass",
                 compare_observers: tuple[str, ...] = ()) -> dict:
    """A summary.json consistent with ``make_frame``."""
    mins = [float(df[f"margin_{j}"].min()) for j in (1, 2)]
    mins_t = [float(df["t"][df[f"margin_{j}"].idxmin()]) for j in (1, 2)]
    return {
        "status": "ok", "plant": plant, "controller": controller, "observer": "ptdo",
        "compare_observers": list(compare_observers), "sim_time_s": float(df["t"].iloc[-1]),
        "wall_time_s": 1.0, "min_margin": mins, "min_margin_t": mins_t, "rms_error_m": 0.05,
        "max_abs_error_m": 0.2, "ptdo_settle_time_s": 1.5, "qp_fallbacks": 0, "boundary_clips": 1,
        "envelope_events": 2, "seed": 0,
        "meta": {"scenario": "synthetic", "safe_distance_m": R_SAFE, "eta_f_m": [0.1, 0.1, 0.1],
                 "t_f_s": [10.0, 10.0, 10.0], "Tc_s": 2.0,
                 "obstacles": [{"radius_m": R_OBS, "kind": "static"},
                               {"radius_m": R_OBS, "kind": "moving"}]},
    }


def write_run(run_dir: Path, df: pd.DataFrame, summary: dict | None) -> Path:
    """Write the output contract files into ``run_dir``."""
    run_dir.mkdir(parents=True, exist_ok=True)
    df.to_csv(run_dir / "timeseries.csv", index=False)
    if summary is not None:
        (run_dir / "summary.json").write_text(json.dumps(summary))
    return run_dir


def is_png(path: Path) -> bool:
    return path.exists() and path.stat().st_size > 1000 and path.read_bytes()[:8] == PNG_MAGIC


def parse_acmi(path: Path) -> tuple[list[str], list[float], dict[str, list[list[str]]]]:
    """(lines, frame times, per-object list of T components) of an ACMI text file."""
    lines = path.read_text(encoding="utf-8").splitlines()
    frames = [float(ln[1:]) for ln in lines if ln.startswith("#")]
    objects: dict[str, list[list[str]]] = {}
    for ln in lines:
        if ln.startswith(("#", "0,")) or "," not in ln:
            continue  # frame markers, global object, header lines
        oid, rest = ln.split(",", 1)
        t_field = next((p for p in rest.split(",") if p.startswith("T=")), None)
        if t_field:
            objects.setdefault(oid, []).append(t_field[2:].split("|"))
    return lines, frames, objects


# ----------------------------------------------------------------------------- figures


def test_every_figure_written_and_png(tmp_path):
    obs = ("ftdo_a", "ftdo_b")
    df = make_frame(compare_observers=obs)
    run = write_run(tmp_path / "run", df, make_summary(df, compare_observers=obs))
    paths = figures.write_run_figures(run)
    assert sorted(p.name for p in paths) == sorted(figures.FIGURE_FILES)
    for name in figures.FIGURE_FILES:
        assert is_png(run / name), name


def test_figures_from_given_frame_and_summary(tmp_path):
    df = make_frame()
    paths = figures.write_run_figures(tmp_path, df=df, summary=make_summary(df))
    assert all(is_png(p) for p in paths)
    assert "fig11_observers.png" not in {p.name for p in paths}


def test_missing_optional_columns_and_summary_do_not_crash(tmp_path):
    df = make_frame().drop(columns=[c for c in make_frame().columns
                                    if c.startswith(("lambda1_", "u_lo_", "u_hi_", "hd_", "rho_", "obs2"))
                                    or c in ("V", "qp_status", "x_d")])
    run = write_run(tmp_path / "bare", df, None)  # no summary.json at all
    names = {p.name for p in figures.write_run_figures(run)}
    assert "fig11_observers.png" not in names
    assert {"fig05_trajectory_3d.png", "fig06_tracking_error.png", "fig09_safety.png",
            "airspeed.png"} <= names
    assert all(is_png(run / n) for n in names)


def test_airspeed_column_alias(tmp_path):
    df = make_frame().rename(columns={"V": "airspeed"})
    paths = figures.write_run_figures(tmp_path, df=df, summary={})
    assert "airspeed.png" in {p.name for p in paths}


def test_observer_errors_match_construction():
    df = make_frame(compare_observers=("ftdo",))
    err = figures.estimation_errors(df, {"observer": "ptdo", "compare_observers": ["ftdo"]})
    t = df["t"].to_numpy()
    np.testing.assert_allclose(err["ptdo"], math.sqrt(3) * np.exp(-3 * t), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(err["ftdo"], math.sqrt(3) * np.exp(-0.5 * t), rtol=1e-9, atol=1e-12)


def test_figures_on_a_full_length_run(tmp_path):
    """A 60 s run at 100 Hz (6000 rows) with comparison observers writes every figure (speed is measured
    by hand, not asserted: ~2 s here)."""
    obs = ("ftdo_a", "ftdo_b")
    df = make_frame(n=6000, dt=0.01, compare_observers=obs)
    paths = figures.write_run_figures(tmp_path, df=df, summary=make_summary(df, compare_observers=obs))
    assert len(paths) == len(figures.FIGURE_FILES)


# ----------------------------------------------------------------------------- ACMI


def test_acmi_header_frames_and_objects(tmp_path):
    df = make_frame(n=300, dt=0.01)  # 100 Hz over 3 s -> 60 frames at 20 Hz
    summary = make_summary(df)
    path = acmi.write_acmi(tmp_path / "run.acmi", df, summary, ref_lat_deg=45.0, ref_lon_deg=-30.0)
    lines, frames, objects = parse_acmi(path)
    assert lines[0] == "FileType=text/acmi/tacview"
    assert lines[1] == "FileVersion=2.1"
    for key in ("ReferenceTime=", "ReferenceLongitude=", "ReferenceLatitude=", "Title="):
        assert any(ln.startswith(f"0,{key}") for ln in lines), key
    expected = acmi.decimate_indices(df["t"].to_numpy(), 20.0)
    assert len(frames) == len(expected) == 60
    np.testing.assert_allclose(frames, df["t"].to_numpy()[expected], atol=1e-3)
    assert np.all(np.diff(frames) >= 0.05 - 1e-9)
    uav, o1, o2 = acmi.hex_id(acmi.UAV_ID), acmi.hex_id(0x201), acmi.hex_id(0x202)
    assert (uav, o1, o2) == ("100", "201", "202")
    assert len(objects[uav]) == len(frames)  # one UAV state per frame
    assert len(objects[o1]) == 1  # static obstacle written once
    assert len(objects[o2]) == len(frames)  # moving obstacle every frame
    assert any(ln.startswith("100,") and "Type=Air+FixedWing" in ln for ln in lines)
    assert any(ln.startswith("201,") and "Radius=10" in ln and "EngagementRange=20" in ln for ln in lines)
    # T lon/lat are offsets from the reference; 100 m helix is ~1e-3 deg
    for comps in objects[uav]:
        dlon, dlat, alt = (float(c) for c in comps[:3])
        assert abs(dlon) < 0.01 and abs(dlat) < 0.01
        assert 400.0 < alt < 700.0
        assert len(comps) == 6


def test_flat_earth_conversion():
    dlon, dlat = acmi.enu_to_lonlat_offset(np.array([1000.0]), np.array([2000.0]), 60.0)
    metres_per_deg = math.pi * acmi.EARTH_RADIUS_M / 180.0
    assert dlat[0] == pytest.approx(2000.0 / metres_per_deg)
    assert dlon[0] == pytest.approx(1000.0 / (metres_per_deg * 0.5))


def _straight_run(heading: str, n: int = 50) -> pd.DataFrame:
    t = np.arange(n) * 0.1
    vx, vy = (0.0, 20.0) if heading == "north" else (20.0, 0.0)
    return pd.DataFrame({"t": t, "x": vx * t, "y": vy * t, "z": np.full(n, 50.0),
                         "psi": np.full(n, math.atan2(vy, vx)), "theta": np.zeros(n),
                         "phi": np.full(n, 0.1), "V": np.full(n, 20.0)})


@pytest.mark.parametrize(("heading", "yaw"), [("north", 0.0), ("east", 90.0)])
def test_acmi_yaw_convention(tmp_path, heading, yaw):
    path = acmi.write_acmi(tmp_path / f"{heading}.acmi", _straight_run(heading), {})
    _, _, objects = parse_acmi(path)
    for comps in objects["100"]:
        assert float(comps[5]) % 360.0 == pytest.approx(yaw, abs=1e-6)
        assert float(comps[4]) == pytest.approx(0.0)
        assert float(comps[3]) == pytest.approx(-math.degrees(0.1), abs=0.01)


def test_yaw_roll_helpers():
    np.testing.assert_allclose(acmi.tacview_yaw_deg(np.array([0.0, math.pi / 2, math.pi, -math.pi / 2])),
                               [90.0, 0.0, 270.0, 180.0], atol=1e-9)
    assert acmi.tacview_roll_deg(np.array([math.radians(30)]))[0] == pytest.approx(-30.0)


def test_decimation_non_uniform():
    t = np.concatenate([np.arange(0, 1, 0.001), np.arange(1, 3, 0.2)])
    idx = acmi.decimate_indices(t, 20.0)
    assert np.all(np.diff(t[idx]) > 0.049)
    assert len(idx) == 20 + 10


# ----------------------------------------------------------------------------- comparison


def test_compare_runs_table_and_figures(tmp_path):
    df_a = make_frame(n=300, dt=0.1)
    df_b = make_frame(n=500, dt=0.05, offset=(3.0, 4.0, 0.0))  # shorter time span, finer step
    df_c = make_frame(n=300, dt=0.1)
    a = write_run(tmp_path / "a", df_a, make_summary(df_a, controller="ptdo_cbf"))
    b = write_run(tmp_path / "b", df_b, make_summary(df_b, controller="rcbf"))
    c = write_run(tmp_path / "c", df_c, make_summary(df_c, controller="cbf"))
    out = tmp_path / "cmp"
    table = comparison.compare_runs([a, b, c], out)
    assert len(table) == 3
    assert list(table["label"]) == ["ptdo_cbf + pointmass", "rcbf + pointmass", "cbf + pointmass"]
    on_disk = pd.read_csv(out / "comparison.csv")
    assert len(on_disk) == 3 and list(on_disk["label"]) == list(table["label"])
    row = table.iloc[0]
    assert row["min_margin_1_m"] == pytest.approx(80.0, abs=1e-9)
    assert row["min_margin_t_1_s"] == pytest.approx(15.0)
    assert row["min_margin_2_m"] == pytest.approx(5.0, abs=1e-9)
    assert row["min_margin_t_2_s"] == pytest.approx(15.0)
    assert table.iloc[1]["min_margin_1_m"] == pytest.approx(df_b["margin_1"].min())
    assert row["time_in_avoidance_s"] == pytest.approx(6.0)
    assert table.iloc[1]["time_in_avoidance_s"] == pytest.approx(3.0)
    assert row["max_gap_to_ref_m"] == pytest.approx(0.0, abs=1e-12)
    # helix chord error of linear interpolation at dt=0.05 is ~1e-3 m
    assert table.iloc[1]["max_gap_to_ref_m"] == pytest.approx(5.0, abs=1e-2)
    assert table.iloc[2]["max_gap_to_ref_m"] == pytest.approx(0.0, abs=1e-12)
    assert row["envelope_events"] == 2 and row["qp_fallbacks"] == 0
    assert row["status"] == "ok" and row["plant"] == "pointmass"
    for name in compare.COMPARE_FILES:
        assert is_png(out / name), name


def test_compare_labels_fall_back_to_dir_names(tmp_path):
    df = make_frame(n=100)
    runs = [write_run(tmp_path / name, df, make_summary(df)) for name in ("r1", "r2")]
    table = comparison.compare_runs(runs, tmp_path / "out")
    assert list(table["label"]) == ["r1", "r2"]
    table = comparison.compare_runs(runs, tmp_path / "out2", labels=["A", "B"])
    assert list(table["label"]) == ["A", "B"]
    with pytest.raises(ValueError):
        comparison.compare_runs(runs, tmp_path / "out3", labels=["A"])


def test_compare_without_summary_or_margins(tmp_path):
    df = make_frame(n=100).drop(columns=["margin_1", "margin_2", "qp_status"])
    a = write_run(tmp_path / "a", df, None)
    b = write_run(tmp_path / "b", df, None)
    table = comparison.compare_runs([a, b], tmp_path / "out")
    assert list(table["label"]) == ["a", "b"]
    assert np.isnan(table.iloc[0]["min_margin_1_m"])
    assert np.isnan(table.iloc[0]["time_in_avoidance_s"])
    assert table.iloc[0]["rms_error_m"] == pytest.approx(0.0)
    assert (tmp_path / "out" / "fig12_trajectory_3d.png").exists()


# ----------------------------------------------------------------------------- what the figures show
# Figures are checked through their artists (limits, labels, legend boxes), not their pixels: ``drawn``
# keeps every figure the report layer saves instead of letting it be cleared.


@pytest.fixture
def drawn(monkeypatch):
    """name -> Figure of every PNG written while the test runs (the PNGs are still written)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from safewing.report import _style

    figs = {}

    def keep(fig, path):
        FigureCanvasAgg(fig)  # a canvas that can render, so window extents are real after the save
        fig.savefig(path, dpi=_style.DPI, format="png")
        figs[Path(path).name] = fig
        return Path(path)

    monkeypatch.setattr(_style, "save", keep)
    return figs


def legend_labels(fig) -> list[str]:
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return [t.get_text() for leg in legends for t in leg.get_texts()]


def legend_handles(fig) -> dict:
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return {t.get_text(): h for leg in legends for t, h in zip(leg.get_texts(), leg.legend_handles)}


def covered_axes(fig) -> list[str]:
    """Titles/labels of the axes whose data area a legend box overlaps."""
    renderer = fig.canvas.get_renderer()
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    hits = []
    for leg in legends:
        box = leg.get_window_extent(renderer)
        hits += [ax.get_ylabel() or ax.get_title() or "axes" for ax in fig.axes
                 if box.overlaps(ax.get_window_extent(renderer))]
    return hits


def with_margin(df: pd.DataFrame, j: int, m_min: float, t_min: float = 15.0) -> pd.DataFrame:
    """Set margin_j to a 200 m excursion that dips to m_min at t_min (as Case 3's approach to obstacle 1)."""
    t = df["t"].to_numpy()
    df = df.copy()
    df[f"margin_{j}"] = m_min + 200.0 * (1.0 - np.exp(-(((t - t_min) / 3.0) ** 2)))
    return df


def test_no_legend_covers_data(tmp_path, drawn):
    obs = ("ftdo_a",)
    df = make_frame(compare_observers=obs)
    summary = make_summary(df, compare_observers=obs)
    summary["meta"]["envelope"] = {"V_stall_mps": 10.15, "V_min_mps": 13.0, "V_max_mps": 28.0}
    figures.write_run_figures(write_run(tmp_path / "a", df, summary))
    b = write_run(tmp_path / "b", df, make_summary(df, controller="cbf"))
    comparison.compare_runs([tmp_path / "a", b], tmp_path / "cmp")
    assert set(figures.FIGURE_FILES) | set(compare.COMPARE_FILES) <= set(drawn)
    for name, fig in drawn.items():
        assert legend_labels(fig), f"{name}: no legend"
        assert not covered_axes(fig), f"{name}: a legend covers the axes {covered_axes(fig)}"


def test_margin_zoom_tells_apart_close_minima(tmp_path, drawn):
    """Case 3: proposed 1.4 m against CBF 0.16 m on a 200 m axis; the zoom must show both, apart."""
    base = make_frame()
    a = write_run(tmp_path / "a", with_margin(base, 1, 1.4), make_summary(base, controller="proposed"))
    b = write_run(tmp_path / "b", with_margin(base, 1, 0.16, t_min=15.2), make_summary(base, controller="cbf"))
    comparison.compare_runs([a, b], tmp_path / "cmp")
    figures.write_run_figures(a)
    for name, lows in (("fig14_margins.png", (1.4, 0.16)), ("fig09_safety.png", (1.4,))):
        zooms = [ax for ax in drawn[name].axes
                 if all(ax.get_ylim()[0] < m < ax.get_ylim()[1] for m in lows)
                 and np.ptp(ax.get_ylim()) < 4 * max(lows)]
        assert zooms, f"{name}: no axis zooms on {lows}: {[ax.get_ylim() for ax in drawn[name].axes]}"
    full_labels = [ax.get_ylabel() for ax in drawn["fig14_margins.png"].axes] + \
        legend_labels(drawn["fig09_safety.png"])
    assert not any("rho" in lab for lab in full_labels), full_labels  # rho is the PPF's, not the margin's
    assert any("margin" in lab for lab in full_labels)


def test_airspeed_shows_stall_and_v_min(tmp_path, drawn):
    df = make_frame()
    summary = make_summary(df)
    summary["meta"]["envelope"] = {"V_stall_mps": 10.15, "V_min_mps": 13.0, "V_max_mps": None}
    figures.write_run_figures(tmp_path, df=df, summary=summary)
    ax = drawn["airspeed.png"].axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    stall = [lab for lab in lines if "stall" in lab]
    vmin = [lab for lab in lines if "V_{min}" in lab]
    assert stall and vmin, list(lines)
    assert lines[stall[0]].get_ydata()[0] == pytest.approx(10.15)
    assert lines[vmin[0]].get_ydata()[0] == pytest.approx(13.0)
    assert ax.get_ylim()[0] < 10.15  # the stall line is on the axis, not beyond it


def test_fig7_shows_lambda2(tmp_path, drawn):
    figures.write_run_figures(tmp_path, df=make_frame(), summary={})
    labels = [ln.get_label() for ax in drawn["fig07_lambda.png"].axes for ln in ax.get_lines()]
    assert r"$\lambda_{2,u}$" in labels and r"$\lambda_{2,l}$" in labels and r"$\lambda_{1,u}$" in labels


def test_fig8_states_the_measured_estimation_error(tmp_path, drawn):
    """Fig. 8's title carries the summary's RMS and max ||d - dhat|| after Tc; without them, no such line."""
    df = make_frame()
    summary = make_summary(df)
    summary.update(rms_d_error_after_Tc_mps2=1.17, max_d_error_after_Tc_mps2=3.71)
    figures.write_run_figures(tmp_path, df=df, summary=summary)
    title = drawn["fig08_disturbance.png"]._suptitle.get_text()
    assert "RMS 1.2" in title and "max 3.7" in title, title
    summary.pop("rms_d_error_after_Tc_mps2")
    figures.write_run_figures(tmp_path, df=df, summary=summary)
    assert "RMS" not in drawn["fig08_disturbance.png"]._suptitle.get_text()


def test_keep_out_swatch_visible_and_t_f_labelled(tmp_path, drawn):
    df = make_frame()
    figures.write_run_figures(tmp_path, df=df, summary=make_summary(df))
    handles = legend_handles(drawn["fig05_trajectory_3d.png"])
    keep_out = [h for lab, h in handles.items() if "keep-out" in lab]
    assert keep_out, list(handles)
    assert keep_out[0].get_linewidth() >= 1.0 and (keep_out[0].get_alpha() or 1.0) >= 0.5
    assert any("t_f" in lab for lab in legend_labels(drawn["fig06_tracking_error.png"]))


def test_input_axis_is_the_box_and_marks_u_d_beyond_it(tmp_path, drawn):
    df = make_frame()
    t = df["t"].to_numpy()
    df["u_d_1"] = df["u_d_1"] + 350.0 * np.exp(-(((t - 20.0) / 1.0) ** 2))  # u_d peaks near 400 N
    figures.write_run_figures(tmp_path, df=df, summary={})
    thrust = drawn["fig10_inputs.png"].axes[0]
    lo, hi = thrust.get_ylim()
    assert 20.0 > lo > 20.0 - 0.3 * 180.0 and 200.0 < hi < 200.0 + 0.3 * 180.0, (lo, hi)
    beyond = [ln for ln in thrust.get_lines() if "beyond" in ln.get_label()]
    assert len(beyond) == 1 and beyond[0].get_xdata()[0] == pytest.approx(20.0, abs=0.1)
    assert any(txt.get_text() == f"{df['u_d_1'].max():.0f}" for txt in thrust.texts)


# ----------------------------------------------------------------------------- compare: scenarios and bad input


def test_compare_of_two_scenarios_warns_and_draws_both(tmp_path, drawn):
    df_a = make_frame()
    df_b = make_frame()
    for a in "xyz"[2:]:  # the whole scenario 150 m higher: p_d, p and the obstacles
        for c in (a, f"{a}_d", f"obs1_{a}", f"obs2_{a}"):
            df_b[c] = df_b[c] + 150.0
    s_a, s_b = make_summary(df_a), make_summary(df_b)
    s_a["error_window_s"], s_b["error_window_s"] = [10.0, 29.9], [20.0, 29.9]
    a, b = write_run(tmp_path / "a", df_a, s_a), write_run(tmp_path / "b", df_b, s_b)
    said = []
    table = comparison.compare_runs([a, b], tmp_path / "cmp", labels=["low", "high"], warn=said.append)
    assert len(said) == 1 and "\n" not in said[0]
    assert "150 m" in said[0] and "[10, 29.9]" in said[0] and "[20, 29.9]" in said[0]
    assert list(table["rms_window_start_s"]) == [10.0, 20.0]
    assert list(table["rms_window_end_s"]) == [29.9, 29.9]
    labels = legend_labels(drawn["fig12_trajectory_3d.png"])
    assert any("obstacle 1" in lab and "low" in lab for lab in labels), labels
    assert any("obstacle 1" in lab and "high" in lab for lab in labels), labels
    errors = legend_labels(drawn["fig13_tracking_error.png"])
    assert any("[10, 29.9]" in lab for lab in errors) and any("[20, 29.9]" in lab for lab in errors)

    said.clear()  # one scenario, one window: nothing to say
    comparison.compare_runs([a, a], tmp_path / "same", warn=said.append)
    assert said == []


def test_compare_cli_warns_on_stderr(tmp_path, capsys):
    from safewing.cli import main

    df = make_frame()
    s_a, s_b = make_summary(df), make_summary(df)
    s_a["error_window_s"], s_b["error_window_s"] = [10.0, 29.9], [20.0, 29.9]
    a, b = write_run(tmp_path / "a", df, s_a), write_run(tmp_path / "b", df, s_b)
    assert main(["compare", str(a), str(b), "--out", str(tmp_path / "cmp")]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("safewing: warning:") and "RMS windows" in err[0]


def _damage(run: Path, how: str) -> Path:
    """Break one file of a run directory the way a cut copy or a hand edit does; returns that file."""
    csv, js = run / "timeseries.csv", run / "summary.json"
    if how == "truncated summary":
        js.write_text(js.read_text()[: len(js.read_text()) // 2])
        return js
    if how == "summary not an object":
        js.write_text("[1, 2, 3]")
        return js
    if how == "summary wrong type":
        data = json.loads(js.read_text())
        data["min_margin"] = "close"
        js.write_text(json.dumps(data))
        return js
    if how == "summary not utf-8":
        js.write_bytes(b"\xff\xfe{")
        return js
    if how == "empty csv":
        csv.write_text("")
        return csv
    if how == "header-only csv":
        csv.write_text(csv.read_text().splitlines()[0] + "\n")
        return csv
    if how == "text in a number column":
        lines = csv.read_text().splitlines()
        head = lines[0].split(",")
        row = lines[3].split(",")
        row[head.index("x")] = "abc"
        lines[3] = ",".join(row)
        csv.write_text("\n".join(lines) + "\n")
        return csv
    raise ValueError(how)


@pytest.mark.parametrize("how", ["truncated summary", "summary not an object", "summary wrong type",
                                 "summary not utf-8", "empty csv", "header-only csv", "text in a number column"])
def test_compare_damaged_run_is_one_line_naming_the_file(tmp_path, capsys, how):
    from safewing.cli import main

    df = make_frame(n=50)
    good = write_run(tmp_path / "good", df, make_summary(df))
    bad = write_run(tmp_path / "bad", df, make_summary(df))
    broken = _damage(bad, how)
    out = tmp_path / "cmp"
    assert main(["compare", str(good), str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert str(broken) in err and "Traceback" not in err
    assert not out.exists()  # nothing written for a comparison that cannot be made


def test_compare_replaces_an_earlier_comparison(tmp_path):
    df = make_frame(n=100).drop(columns=["V", "vx", "vy", "vz"])  # no airspeed: no compare_airspeed.png
    runs = [write_run(tmp_path / name, df, make_summary(df)) for name in ("r1", "r2")]
    out = tmp_path / "cmp"
    out.mkdir()
    (out / "compare_airspeed.png").write_bytes(b"an earlier comparison's figure")
    (out / "notes.md").write_text("mine")
    comparison.compare_runs(runs, out)
    assert not (out / "compare_airspeed.png").exists()
    assert (out / "notes.md").read_text() == "mine" and (out / "comparison.csv").is_file()

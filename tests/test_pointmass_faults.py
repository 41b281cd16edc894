"""Faults of the point-mass plant: each ends the run with a named status and a detail saying what happened.

The paper's model (no envelope) has no stall; a point-mass run that flies an airframe's envelope
(scenarios/jsbsim/case3_pointmass.yaml) stalls below that airframe's stall speed, as its JSBSim twin does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from safewing.runner import run_scenario
from safewing.scenario import Scenario, _resolve_extends, deep_merge
from tests.conftest import make_scenario

ROOT = Path(__file__).resolve().parents[1]


def _pointmass_airframe(**overrides) -> Scenario:
    path = ROOT / "scenarios" / "jsbsim" / "case3_pointmass.yaml"
    data = _resolve_extends(str(path), yaml.safe_load(path.read_text()), seen=(str(path),))
    return Scenario.model_validate(deep_merge(data, overrides))


def _slow_start(V_mps: float) -> dict:
    return {"duration_s": 4.0, "obstacles": [],
            "initial": {"pos_m": [0.0, 0.0, 150.0], "airspeed_mps": V_mps, "flight_path_deg": 0.0,
                        "heading_deg": 0.0},
            "trajectory": {"kind": "line", "start_m": [0.0, 0.0, 150.0], "velocity_mps": [V_mps, 0.0, 0.0]}}


def test_below_the_airframes_stall_speed_for_half_a_second_is_a_stall():
    res, s = run_scenario(_pointmass_airframe(guidance={"envelope": {"V_min_mps": 2.0}}, **_slow_start(5.0)))
    v_stall = s["meta"]["envelope"]["V_stall_mps"]
    V, t = res.column("V"), res.column("t")
    assert s["status"] == "stall" and "below the stall speed" in s["detail"] and f"{v_stall:.2f} m/s" in s["detail"]
    below = t[V < v_stall]
    # every row up to the fault is logged, and the fault came once the airspeed had stayed below for > 0.5 s
    assert len(below) and 0.5 < t[-1] - below[0] <= 0.5 + 2 * (t[1] - t[0])
    assert np.all(V[t >= below[0]] < v_stall)


def test_the_same_start_above_the_stall_speed_flies_on():
    _, s = run_scenario(_pointmass_airframe(**_slow_start(20.0)))
    assert s["status"] == "ok"


def test_the_papers_point_mass_has_no_stall():
    """Without an envelope the plant is the paper's model: 5 m/s is an airspeed like any other."""
    res, s = run_scenario(make_scenario(**_slow_start(5.0)))
    assert s["status"] != "stall" and res.column("t")[-1] == pytest.approx(4.0)


def test_a_singular_point_mass_state_names_its_cause():
    """Thrust capped at 0.5 N: the point mass noses down to theta = -90 deg, where eq. (2) is singular."""
    res, s = run_scenario(make_scenario(duration_s=12.0, guidance={"u_min": [0.0, -1.0, -1.0],
                                                                    "u_max": [0.5, 1.0, 1.0]}))
    assert s["status"] == "diverged"
    assert "flight-path angle" in s["detail"] and "singular" in s["detail"]
    t = res.column("t")
    assert s["detail"].endswith(f"at t={t[-1] + (t[1] - t[0]):.3f} s")  # the step after the last logged one

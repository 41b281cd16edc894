"""The sensor suite between plant and guidance (`sensors.grade`): the guidance reads a navigation estimate,
so the observer's error d - d_hat is a measurement; bad sensor input is one line and exit 2."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from safewing.cli import main
from safewing.runner import run_scenario
from safewing.sensors.bodyframe import euler_to_dcm
from safewing.sensors.suite import air_path_angles, body_rates_from_dcm
from tests.conftest import make_scenario


def _dtilde(res) -> np.ndarray:
    return np.sqrt(sum((res.column(f"d_{a}") - res.column(f"dhat_{a}")) ** 2 for a in "xyz"))


def _pm(grade: str, **kw):
    return make_scenario(duration_s=12.0, obstacles=[], sensors={"grade": grade, **kw},
                         guidance={"ppf": {"eta_f_m": 3.0}})


def test_ideal_grade_reads_the_truth_and_the_observer_is_exact():
    res, s = run_scenario(_pm("ideal"))
    assert s["status"] == "ok"
    assert np.max(_dtilde(res)[res.column("t") > 2.5]) < 1e-9


def test_typical_grade_makes_the_observer_error_a_measurement():
    res, s = run_scenario(_pm("typical"))
    t, err = res.column("t"), _dtilde(res)
    assert s["status"] == "ok"
    rms = float(np.sqrt(np.mean(err[t > 2.5] ** 2)))
    assert 0.05 < rms < 5.0  # neither exact by construction nor lost


def test_poor_grade_is_worse_than_typical():
    def rms(grade):
        res, _ = run_scenario(_pm(grade))
        t, err = res.column("t"), _dtilde(res)
        return float(np.sqrt(np.mean(err[t > 2.5] ** 2)))

    assert rms("poor") > rms("typical")


def test_same_seed_same_flight_other_seed_other_flight():
    a, _ = run_scenario(_pm("typical"))
    b, _ = run_scenario(_pm("typical"))
    c, _ = run_scenario(make_scenario(duration_s=12.0, obstacles=[], seed=5, sensors={"grade": "typical"},
                                      guidance={"ppf": {"eta_f_m": 3.0}}))
    assert np.array_equal(a.log, b.log)
    assert not np.array_equal(a.log, c.log)


def test_gnss_outage_is_survived():
    res, s = run_scenario(_pm("typical", gnss_outages_s=[[3.0, 6.0]]))
    assert s["status"] == "ok"
    e = np.sqrt(sum(res.column(f"e_{a}") ** 2 for a in "xyz"))
    assert np.all(np.isfinite(e)) and e[-1] < 20.0


def test_air_path_angles_of_a_banked_climbing_body():
    c = euler_to_dcm(0.4, 0.2, 1.0)
    theta, psi = air_path_angles(c, 0.0)
    assert theta == pytest.approx(0.2) and psi == pytest.approx(1.0)
    theta_a, _ = air_path_angles(euler_to_dcm(0.0, 0.2, 1.0), 0.05)
    assert theta_a == pytest.approx(0.15)  # wings level: the path is alpha below the body axis


def test_body_rates_from_successive_attitudes():
    dt = 0.01
    c0, c1 = euler_to_dcm(0.0, 0.0, 0.3), euler_to_dcm(0.0, 0.0, 0.3 + 0.5 * dt)
    w = body_rates_from_dcm(c0, c1, dt)
    assert w[2] == pytest.approx(0.5, rel=1e-3) and abs(w[0]) < 1e-9 and abs(w[1]) < 1e-9


@pytest.mark.parametrize("sensors, needle", [
    ({"grade": "excellent"}, "grade"),
    ({"grade": "typical", "gnss": {"rate_hz": 500.0}}, "rate_hz"),
    ({"grade": "typical", "gnss": {"latency_s": 100.0}}, "latency_s"),
    ({"grade": "typical", "gnss": {"vel_h_mps": -1.0}}, "vel_h_mps"),
    ({"grade": "typical", "gnss_outages_s": [[5.0, 2.0]]}, "outages"),
])
def test_bad_sensor_input_is_one_line_exit_2(tmp_path, capsys, sensors, needle):
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump({"extends": str(make_scenario.__globals__["PAPER"] / "case3.yaml"),
                                 "duration_s": 10.0, "sensors": sensors}))
    assert main(["validate", str(p)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and str(p) in err[0]




def test_the_estimate_carries_its_position_sigma_and_an_outage_grows_it():
    """The guidance is told how uncertain the position is: the navigation estimate's 1-sigma per axis, at least
    the receiver's reported accuracy, vertical worse than horizontal, growing through a GNSS outage."""
    from safewing.build import build_links, build_run
    from safewing.sensors.gnss import GNSS_GRADES

    sc = make_scenario(duration_s=12.0, obstacles=[], sensors={"grade": "typical", "gnss_outages_s": [[4.0, 8.0]]})
    plant, g, _, _ = build_run(sc)
    reads, _ = build_links(sc, plant, g)
    truth, dt = plant.observe(), 1.0 / sc.guidance.rate_hz
    assert truth.pos_sigma_m == (0.0, 0.0, 0.0)  # the plant's own state is exact
    sigma = {}
    for k in range(int(10.0 / dt)):
        t = k * dt
        moved = truth._replace(t=t, pos_m=tuple(p + v * t for p, v in zip(truth.pos_m, truth.vel_mps)))
        sigma[k] = reads(moved).pos_sigma_m
    rx = GNSS_GRADES["typical"]
    before, late_in_outage, after = sigma[int(3.9 / dt)], sigma[int(7.9 / dt)], sigma[int(9.9 / dt)]
    assert before[0] >= rx.sigma_pos_h_m and before[2] >= rx.sigma_pos_v_m and before[2] > before[0]
    assert late_in_outage[0] > before[0] and late_in_outage[2] > before[2]
    assert after[0] < late_in_outage[0]


def test_the_log_shows_the_navigation_error_and_the_sigma_the_guidance_was_told():
    """nav_err_* is the guidance's position minus the truth, pos_sigma_* what it was told; the summary states the
    error. Without sensors (the paper's runs) neither the columns nor the keys exist."""
    from safewing.sensors.gnss import GNSS_GRADES

    res, s = run_scenario(_pm("typical"))
    e = np.c_[[res.column(f"nav_err_{a}") for a in "xyz"]].T
    sig = np.c_[[res.column(f"pos_sigma_{a}") for a in "xyz"]].T
    assert np.all(np.abs(e).max(axis=0) > 0.01)  # a navigation estimate, not the truth
    assert np.all(sig[:, 2] >= GNSS_GRADES["typical"].sigma_pos_v_m - 1e-9)
    assert s["rms_nav_error_m"] == pytest.approx(np.sqrt(np.mean(e ** 2, axis=0)).tolist())
    assert 0.0 <= s["nav_error_beyond_2sigma_frac"] <= 0.5  # the told sigma is not a wild underestimate
    plain, p = run_scenario(make_scenario(duration_s=3.0, obstacles=[]))
    assert "nav_err_x" not in plain.columns and "rms_nav_error_m" not in p

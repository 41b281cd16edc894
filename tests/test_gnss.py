"""The GNSS receiver and IMU error models of safewing/sensors: rate, latency, noise statistics, outages,
determinism and the one-line errors on bad parameters."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from safewing.sensors import GNSS_GRADES, IMU_GRADES, GnssParams, GnssReceiver, ImuErrorModel, ImuParams, gnss_params

V_ENU = (20.0, 5.0, 1.0)  # constant-velocity truth: the fix error is fix - truth(t_valid) in closed form


def truth(t: float) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    return (V_ENU[0] * t, 100.0 + V_ENU[1] * t, 50.0 + V_ENU[2] * t), V_ENU


def collect(params: GnssParams, seed: int, duration_s: float, rate_hz: float = 50.0) -> list:
    rx = GnssReceiver(params, np.random.default_rng(seed), rate_hz, duration_s)
    n = int(round(duration_s * rate_hz))
    fixes = []
    for k in range(n + 1):
        t = k / rate_hz
        fix = rx.sample(t, *truth(t))
        if fix is not None:
            fixes.append(fix)
    return fixes


def errors(fixes: list) -> tuple[np.ndarray, np.ndarray]:
    dp = np.array([np.subtract(f.pos_enu_m, truth(f.t_valid_s)[0]) for f in fixes])
    dv = np.array([np.subtract(f.vel_enu_mps, V_ENU) for f in fixes])
    return dp, dv


def test_ideal_fix_every_step_is_truth() -> None:
    fixes = collect(GNSS_GRADES["ideal"], seed=1, duration_s=2.0)
    assert len(fixes) == 101
    for f in fixes:
        assert f.t_valid_s == f.t_rx_s
        assert f.pos_enu_m == truth(f.t_valid_s)[0] and f.vel_enu_mps == V_ENU


def test_typical_rate_and_latency() -> None:
    p = GNSS_GRADES["typical"]
    fixes = collect(p, seed=1, duration_s=10.0)
    # epochs at 0, 0.2, ..., each delivered latency later: the last one that arrives by t = 10 s is 9.8 s
    assert len(fixes) == 50
    assert np.allclose(np.diff([f.t_valid_s for f in fixes]), 1.0 / p.rate_hz)
    assert np.allclose([f.t_rx_s - f.t_valid_s for f in fixes], p.latency_s)
    assert (p.sigma_pos_h_m, p.vel_h_mps) == (fixes[0].sigma_pos_h_m, fixes[0].sigma_vel_h_mps)


def test_latency_fix_describes_the_past() -> None:
    p = replace(GNSS_GRADES["ideal"], rate_hz=10.0, latency_s=0.3)
    fixes = collect(p, seed=1, duration_s=3.0)
    for f in fixes:
        assert f.t_rx_s - f.t_valid_s == pytest.approx(0.3, abs=1e-9)
        assert np.allclose(f.pos_enu_m, truth(f.t_valid_s)[0], atol=1e-9)
        assert not np.allclose(f.pos_enu_m, truth(f.t_rx_s)[0], atol=1.0)  # 6 m along-track at 20 m/s


def test_noise_statistics_match_parameters() -> None:
    p = GNSS_GRADES["typical"]
    dp, dv = errors(collect(p, seed=3, duration_s=1200.0, rate_hz=5.0))
    # the Gauss-Markov part barely moves between fixes (0.2 s << 60 s), so the fix-to-fix difference of the
    # error measures the white part: var(diff) = 2 sigma_w^2 + 2 sigma_gm^2 (1 - exp(-T / tau))
    phi = np.exp(-0.2 / p.pos_gm_tau_s)
    expected = np.sqrt([p.pos_white_h_m**2 + p.pos_gm_h_m**2 * (1 - phi)] * 2
                       + [p.pos_white_v_m**2 + p.pos_gm_v_m**2 * (1 - phi)])
    assert np.allclose(np.diff(dp, axis=0).std(axis=0) / np.sqrt(2.0), expected, rtol=0.05)
    assert np.allclose(dv.std(axis=0), [p.vel_h_mps, p.vel_h_mps, p.vel_v_mps], rtol=0.05)
    # ...and makes the total error slowly varying: strongly correlated from one fix to the next
    lag1 = [np.corrcoef(dp[:-1, i], dp[1:, i])[0, 1] for i in range(3)]
    assert min(lag1) > 0.8


def test_stationary_error_over_many_receivers() -> None:
    """The first fix of 400 receivers: total error std = sqrt(white^2 + gm^2) per axis (GM starts stationary)."""
    p = GNSS_GRADES["typical"]
    first = np.array([errors(collect(p, seed=s, duration_s=0.2, rate_hz=5.0)[:1])[0][0] for s in range(400)])
    assert np.allclose(first.std(axis=0), [p.sigma_pos_h_m, p.sigma_pos_h_m, p.sigma_pos_v_m], rtol=0.12)


def test_outage_drops_fixes_and_changes_no_other() -> None:
    p = GNSS_GRADES["typical"]
    full = collect(p, seed=5, duration_s=20.0)
    cut = collect(replace(p, outages_s=((5.0, 8.0),)), seed=5, duration_s=20.0)
    assert not any(5.0 <= f.t_valid_s < 8.0 for f in cut)
    assert any(f.t_valid_s >= 8.0 for f in cut)  # recovers
    assert cut == [f for f in full if not 5.0 <= f.t_valid_s < 8.0]


def test_deterministic_per_seed() -> None:
    p = GNSS_GRADES["poor"]
    assert collect(p, seed=7, duration_s=5.0) == collect(p, seed=7, duration_s=5.0)
    assert collect(p, seed=7, duration_s=5.0) != collect(p, seed=8, duration_s=5.0)


@pytest.mark.parametrize("override, key", [
    (dict(pos_white_h_m=-1.0), "sensors.gnss.pos_white_h_m"),
    (dict(vel_v_mps=float("nan")), "sensors.gnss.vel_v_mps"),
    (dict(latency_s=-0.1), "sensors.gnss.latency_s"),
    (dict(rate_hz=0.0), "sensors.gnss.rate_hz"),
    (dict(pos_gm_tau_s=0.0), "sensors.gnss.pos_gm_tau_s"),
    (dict(outages_s=((5.0, 2.0),)), "sensors.gnss.outages_s[0]"),
])
def test_bad_parameters_raise_one_line(override: dict, key: str) -> None:
    with pytest.raises(ValueError) as err:
        GnssReceiver(gnss_params("typical", **override), np.random.default_rng(0), 50.0, 60.0)
    msg = str(err.value)
    assert msg.startswith(key + ":") and "allowed" in msg and "\n" not in msg


def test_rate_above_guidance_rate_and_latency_beyond_run() -> None:
    with pytest.raises(ValueError, match=r"sensors\.gnss\.rate_hz: 20 Hz is above the guidance rate 10 Hz"):
        GnssReceiver(gnss_params("typical", rate_hz=20.0), np.random.default_rng(0), 10.0, 60.0)
    with pytest.raises(ValueError, match=r"sensors\.gnss\.latency_s: 2 s is not shorter than the run \(1\.5 s\)"):
        GnssReceiver(gnss_params("typical", latency_s=2.0), np.random.default_rng(0), 50.0, 1.5)


def test_unknown_grade_and_key() -> None:
    with pytest.raises(ValueError, match=r"sensors\.grade: unknown grade 'perfect'; allowed: ideal, typical, poor"):
        gnss_params("perfect")
    with pytest.raises(ValueError, match=r"unknown key\(s\) noise_m"):
        gnss_params("typical", noise_m=1.0)


def test_imu_model_ideal_passthrough_and_typical_noise() -> None:
    f, w = (0.5, -0.2, 9.9), (0.01, 0.02, 0.3)
    ideal = ImuErrorModel(IMU_GRADES["ideal"], np.random.default_rng(0), 0.02)
    s = ideal.sample(f, w)
    assert s.specific_force_b_mps2 == f and s.angular_rate_b_rps == w

    def samples(p: ImuParams, n: int = 20000, dt: float = 0.02) -> np.ndarray:
        model = ImuErrorModel(p, np.random.default_rng(1), dt)
        return np.array([(s := model.sample(f, w)).specific_force_b_mps2 + s.angular_rate_b_rps for _ in range(n)])

    # the typical grade without its driver filter: white noise of the datasheet density, sigma = ND sqrt(fs / 2)
    # per sample (differences of consecutive samples remove the constant bias: their std is sqrt(2) sigma)
    p = replace(IMU_GRADES["typical"], accel_filter_hz=0.0, gyro_filter_hz=0.0)
    d = np.diff(samples(p)[:, [0, 3]], axis=0).std(axis=0) / np.sqrt(2.0)
    assert np.allclose(d, [p.accel_noise_mps2_rthz * np.sqrt(25.0), p.gyro_noise_rps_rthz * np.sqrt(25.0)],
                       rtol=0.05)
    # with it (20 Hz at 50 Hz samples): JSBSim's Tustin lag keeps the fraction ca = w dt / (2 + w dt) of the
    # white-noise variance (sum of its squared impulse response); the mean is the fixed bias (FLU)
    y = samples(IMU_GRADES["typical"])
    wdt = 2.0 * np.pi * 20.0 * 0.02
    assert np.allclose(y[:, [0, 3]].std(axis=0), np.sqrt(wdt / (2.0 + wdt)) * d, rtol=0.05)
    assert np.allclose(y.mean(axis=0) - np.array(f + w),
                       IMU_GRADES["typical"].accel_bias_flu_mps2 + IMU_GRADES["typical"].gyro_bias_flu_rps, atol=1e-3)
    # the poor gyro drifts: a ramp of drift x time on top of its bias
    poor = samples(replace(IMU_GRADES["poor"], accel_filter_hz=0.0, gyro_filter_hz=0.0), n=3000)
    ramp = (poor[-500:, 3:].mean(axis=0) - poor[:500, 3:].mean(axis=0)) / (2500 * 0.02)
    assert np.allclose(ramp, IMU_GRADES["poor"].gyro_drift_flu_rps_per_s, rtol=0.1)
    with pytest.raises(ValueError, match=r"sensors\.imu\.gyro_noise_rps_rthz: -1\.0 is not allowed"):
        ImuErrorModel(ImuParams(gyro_noise_rps_rthz=-1.0), np.random.default_rng(0), 0.02)

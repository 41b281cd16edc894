"""Sensor figures: per-run overrides of the JSBSim sensors (a sensors file of the run's own, loaded from a
temporary root that is gone after the load)."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest

import fdm_bridge.loader as loader
from fdm_bridge.loader import PROJECT_ROOT, AirframeLoadError, make_fdm
from fdm_bridge.measurements import Measurements
from fdm_bridge.plant_core import JSBSimConfig, PlantCore
from fdm_bridge.sensor_grades import GRADE_BY_NAME, SAMPLE_RATE_HZ, TYPICAL
from fdm_bridge.sensor_overrides import apply_overrides
from fdm_bridge.sensor_xml import SENSORS_XML, run_sensors_xml

FDM_DT_S = 1.0 / SAMPLE_RATE_HZ


def frozen_samples(core: PlantCore, steps: int = 400) -> list[Measurements]:
    """The sensor outputs over ``steps`` FDM steps with the flight state frozen (as SensorNodes.settle does): the
    gyros' and the pitot's inputs are then constant, so what varies is the sensors' own error."""
    core.fdm["simulation/models/FGPropagate/enabled"] = 0
    out = []
    for _ in range(steps):
        core.fdm.run()
        out.append(core.measurement_nodes.read(0.0))
    return out


def _rates(samples: list[Measurements]) -> np.ndarray:
    return np.array([m.body_rates_flu_radps for m in samples])


# --------------------------------------------------------------------------- keys and the committed file


def test_without_overrides_the_run_loads_the_committed_file(monkeypatch) -> None:
    for grade in GRADE_BY_NAME.values():
        assert run_sensors_xml(grade) is None
    # an override equal to the grade's own figure changes no rendered figure
    same = apply_overrides(TYPICAL, {"imu.accel_noise_sd_mps2": TYPICAL.accel.error.noise_sd})
    assert run_sensors_xml(same) is None
    changed = run_sensors_xml(apply_overrides(TYPICAL, {"imu.accel_noise_sd_mps2": 0.5}))
    assert changed is not None and changed != SENSORS_XML.read_text()

    def no_temporary_root(*args, **kwargs):
        raise AssertionError("a run without overrides made a temporary root")

    monkeypatch.setattr(loader.tempfile, "mkdtemp", no_temporary_root)
    core = PlantCore(JSBSimConfig(sensor_grade="typical"))
    assert Path(core.fdm.get_full_aircraft_path()).resolve() == (PROJECT_ROOT / "aircraft" / "sw110").resolve()


def test_the_run_s_own_sensors_file_is_gone_after_the_load(monkeypatch, tmp_path) -> None:
    made: list[str] = []

    def spy(*args, **kwargs):
        made.append(tempfile_mkdtemp(*args, **kwargs))
        return made[-1]

    tempfile_mkdtemp = tempfile.mkdtemp
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    monkeypatch.setattr(loader.tempfile, "mkdtemp", spy)
    fdm = make_fdm(FDM_DT_S, run_sensors_xml(apply_overrides(TYPICAL, {"air_data.pitot_noise_sd_Pa": 40.0})))
    assert len(made) == 1 and Path(made[0]).parent == tmp_path  # it was made, outside the repository
    assert list(tmp_path.iterdir()) == []
    for _ in range(10):  # JSBSim read everything at load
        fdm.run()
    with pytest.raises(AirframeLoadError):  # a file JSBSim refuses: the root goes too
        make_fdm(FDM_DT_S, "<system name='broken'")
    assert len(made) == 2 and list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- what an override does


def test_a_noise_override_raises_the_sample_sd_and_a_bias_override_offsets_the_mean() -> None:
    def gyros(grade: str, **overrides) -> np.ndarray:
        return _rates(frozen_samples(PlantCore(JSBSimConfig(sensor_grade=grade, seed=3,
                                                            sensor_overrides=tuple(overrides.items())))))

    typical = gyros("typical")
    noisy = gyros("typical", **{"imu.gyro_noise_sd_radps": 20.0 * TYPICAL.gyro.error.noise_sd})
    ratio = noisy.std(axis=0) / typical.std(axis=0)
    assert np.all((ratio > 10.0) & (ratio < 30.0)), ratio  # 20x the noise; typical also carries quantization
    ideal = gyros("ideal")
    bias_frd = (0.01, 0.02, 0.03)
    biased = gyros("ideal", **{"imu.gyro_bias_frd_radps": bias_frd})
    flu = (bias_frd[0], -bias_frd[1], -bias_frd[2])  # the Measurements are FLU: y and z turn sign
    assert np.allclose(biased - ideal, flu, atol=1e-12)


def test_an_override_on_the_ideal_grade_is_seeded_from_the_scenario_seed() -> None:
    def pitot(seed: int) -> list[float]:
        core = PlantCore(JSBSimConfig(seed=seed, sensor_overrides=(("air_data.pitot_noise_sd_Pa", 5.0),)))
        return [m.dynamic_pressure_Pa for m in frozen_samples(core, 40)]

    a, b, c = pitot(2), pitot(2), pitot(3)
    assert a == b and a != c and np.std(a) > 1.0



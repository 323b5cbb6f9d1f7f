"""The scenario's ``waves`` block (dvpp.config.waves_schema) and the sea it builds
(dvpp.environment.waves.build_sea): SI values, one-line key-path errors, seeds, directions."""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import check_files
from dvpp.config.scenario_schema import ScenarioConfig
from dvpp.core.waves import WC_A, WC_CX, WC_CY, WC_OMEGA, WP_AMAX, WP_N
from dvpp.environment.waves import build_sea

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"


def _scenario(waves, heading="0 deg"):
    return ScenarioConfig.model_validate({"name": "w", "wind": {"tws": "20 kn", "twa": "120 deg"},
                                          "heading": heading, "waves": waves})


def test_regular_in_si_and_height_alias():
    sc = _scenario({"kind": "regular", "height": "2 m", "period": "10 s", "direction": "180 deg"})
    w = sc.waves
    assert (w.amplitude, w.period, w.direction, w.depth) == (1.0, 10.0, math.pi, None)
    wave, par = build_sea(w, heading=math.radians(30.0))
    assert par[WP_N] == 1 and par[WP_AMAX] == 1.0
    assert wave[WC_OMEGA, 0] == pytest.approx(2 * math.pi / 10.0)
    # propagation towards psi + mu = 210 deg
    assert math.atan2(wave[WC_CY, 0], wave[WC_CX, 0]) == pytest.approx(math.radians(-150.0))


def test_jonswap_seed_and_count():
    spec = {"kind": "jonswap", "height": "2 m", "tp": "8 s", "spreading": 10, "components": 80,
            "seed": 4}
    a, pa = build_sea(_scenario(spec).waves, 0.0)
    b, _ = build_sea(_scenario(spec).waves, 0.0)
    c, _ = build_sea(_scenario(dict(spec, seed=5)).waves, 0.0)
    assert a.shape[1] == 80 and pa[WP_N] == 80
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert 4.0 * math.sqrt(0.5 * np.sum(a[WC_A] ** 2)) == pytest.approx(2.0, rel=0.01)


def test_table_spectrum():
    spec = {"kind": "table", "components": 40,
            "table": {"omega": ["0.3 rad/s", "0.6 rad/s", "0.9 rad/s", "1.5 rad/s"],
                      "density": ["0 m^2 s", "1.2 m^2 s", "0.4 m^2 s", "0 m^2 s"]}}
    wave, _ = build_sea(_scenario(spec).waves, 0.0)
    m0 = 0.5 * 0.3 * 1.2 + 0.5 * 0.3 * (1.2 + 0.4) + 0.5 * 0.6 * 0.4  # trapezoids
    assert 0.5 * np.sum(wave[WC_A] ** 2) == pytest.approx(m0, rel=1e-3)  # energy kept
    assert wave[WC_OMEGA].min() > 0.3 and wave[WC_OMEGA].max() < 1.5


@pytest.mark.parametrize("waves, line", [
    ({"kind": "regular", "amplitude": "1 m"}, "waves: a regular wave needs its period"),
    ({"kind": "regular", "amplitude": "1 m", "height": "2 m", "period": "5 s"},
     "waves: a regular wave needs exactly one of amplitude or height"),
    ({"kind": "jonswap", "height": "2 m", "tp": "8 s", "gamma": 9},
     "waves.gamma: 9 is out of range (allowed 1 to 7)"),
    ({"kind": "pm", "height": "2 m"}, "waves: a pm sea needs height (Hs) and period or tp (Tp)"),
    ({"kind": "regular", "amplitude": "1", "period": "5 s"}, "waves.amplitude: a length needs a unit"),
    ({"kind": "jonswap", "height": "2 m", "tp": "8 s", "colour": 1}, "waves.colour: unknown key"),
    ({"kind": "table", "table": {"omega": ["0.3 Hz", "0.5 rad/s"], "density": ["1 m^2 s", "0 m^2 s"]}},
     "waves.table.omega: expected a circular frequency"),
    ({"kind": "swell", "height": "2 m"}, "waves.kind:"),
])
def test_bad_waves_one_line_with_key_path(tmp_path, waves, line):
    import yaml

    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"name": "x", "wind": {"tws": "20 kn", "twa": "120 deg"},
                                    "waves": waves}))
    errors = check_files(BOAT, path)
    assert len(errors) == 1, errors
    assert errors[0].startswith(f"{path}: {line}") or f": {line}" in errors[0], errors


def test_repository_wave_scenarios_validate():
    for name in ("head_seas.yaml", "jonswap.yaml"):
        assert check_files(BOAT, REPO / "scenarios" / name) == []

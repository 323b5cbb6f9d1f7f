"""``dvpp simulate`` in waves (dvpp.run): both repository wave scenarios run, start from the
calm-water trim, and the outputs carry the surface elevation at the CG, each appendage's
immersion and waves.png."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.run import run_simulation, write_outputs

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"


@pytest.mark.parametrize("name", ["head_seas.yaml", "jonswap.yaml"])
def test_simulate_in_waves(tmp_path, name):
    data = yaml.safe_load((REPO / "scenarios" / name).read_text())
    data["simulation"]["duration"] = "6 s"
    data["waves"]["ramp"] = "2 s"
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    built, result = run_simulation(BOAT, path)
    assert result.completed
    ds = result.dataset
    eta = ds["wave_elevation_cg"].values
    assert eta[0] == 0.0  # ramp-in from calm water
    assert np.abs(eta[ds["time"].values > 3.0]).max() > 0.1
    imm = ds["appendage_immersion"].values
    assert imm.shape[1] == built.n_app and np.nanmax(imm) > 0.0
    assert "hull_wave_elevation" in ds
    # the start is the calm-water trim: same equilibrium as the same scenario without waves
    calm = dict(data)
    calm.pop("waves")
    cpath = tmp_path / ("calm_" + name)
    cpath.write_text(yaml.safe_dump(calm, sort_keys=False))
    _, calm_result = run_simulation(BOAT, cpath)
    np.testing.assert_array_equal(result.equilibrium.state, calm_result.equilibrium.state)
    paths = write_outputs(result, tmp_path / "out")
    assert (tmp_path / "out" / "waves.png") in paths

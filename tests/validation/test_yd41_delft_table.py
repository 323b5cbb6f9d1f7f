"""boats/yd41_delft.yaml: the YD-41 with its canoe body on a response surface fitted by
``dvpp surfaces fit`` to towing-tank data (the Delft series model nearest its form,
Gerritsma, Onnink & Versluis 1981, tests/data/dsyhs/; boats/tools/yd41_delft.py), against the
same boat on dvpp's physical hull (boats/yd41.yaml: ITTC-57 friction and the Keuning &
Sonnenberg 1998 regression at its own particulars, Jones side force, Munk moment).

Checks: the committed table is what its command rebuilds; the table passes through the runs
(an interpolating RBF); the trims agree within 0.3 kn. Measured (2026-12-22) at 12 kn TWS:
TWA 60 deg 8.976 kn physical, 8.997 kn on the table; TWA 120 deg 6.736 and 6.582 kn. The
differences are the model's: the nearest series model (Cp 0.562, B/T 4.95) is fuller and
deeper than the YD-41's canoe (Cp 0.484, B/T 7.95), and the upright tank data give no hull
side force, so the keel and rudder carry it all: 1.1 deg more leeway upwind, 0.13 deg
reaching. 0.3 kn is twice the largest difference measured, a bound on the data path, not a
claim that the two hulls are the same.
"""

import csv
import importlib.util
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.config.table_file import read_table
from dvpp.equilibrium.search import solve_depowered
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "boats" / "tools" / "yd41_delft.py"


def _tool():
    spec = importlib.util.spec_from_file_location("yd41_delft", TOOL)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_committed_table_is_what_its_command_rebuilds(tmp_path):
    from dvpp.surfaces.fit import fit_table

    tool = _tool()
    runs = tool.runs(tmp_path / "runs.csv")
    assert runs.read_text() == (ROOT / "boats" / "data" / "yd41_delft_runs.csv").read_text()
    fit_table(runs, "hull", ["speed"], ["fx"], tmp_path / "t.csv", method="rbf", nodes=25)
    mine = read_table(tmp_path / "t.csv", "hull")
    committed = read_table(ROOT / "boats" / "data" / "yd41_canoe_delft.csv", "hull")
    np.testing.assert_allclose(mine.values, committed.values, rtol=1e-9, atol=1e-9)
    with open(runs) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))][1:]
    speed, fx = np.array([[float(r[0]), float(r[1])] for r in rows]).T
    from dvpp.surfaces.fit import fit_points

    res = fit_points(speed[:, None], {"fx": fx}, ["speed"], method="rbf")
    np.testing.assert_allclose(res.surfaces["fx"].predict(speed[:, None]), fx, atol=1e-6)


@pytest.mark.parametrize("twa", ["60 deg", "120 deg"])
def test_trim_on_tank_data_against_the_physical_hull(twa):
    sc = scenario_from_dict({"name": "t", "wind": {"tws": "12 kn", "twa": twa, "tack": "port"},
                             "dofs": {"locked": ["yaw"]},
                             "simulation": {"duration": "2 s", "dt": "0.01 s"}})
    phys = solve_depowered(build_model(load_boat(ROOT / "boats" / "yd41.yaml"), sc)).summary()
    built = build_model(load_boat(ROOT / "boats" / "yd41_delft.yaml"), sc)
    assert built.elements.models[0] == ("hull.hydrostatic", "hull.table")
    tab = solve_depowered(built).summary()
    assert abs(tab["boat_speed_kn"] - phys["boat_speed_kn"]) < 0.3, (phys, tab)
    assert tab["leeway_deg"] > phys["leeway_deg"]  # no hull side force in the tank data

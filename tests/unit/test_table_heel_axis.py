"""The heel axis of an appendage table (docs/surfaces.md §2, §6; docs/models.md §14).

An appendage's ``heel`` is phi, the roll of Rb relative to the calm surface (> 0 starboard
side down, docs/conventions.md): the appendage is fixed in Rb, so it is the boat's heel as
the element sees it, whatever the trim. dvpp.core.table reads it as for a hull's or a sail's
heel; a table without it is evaluated as before (its inputs do not include phi).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.config.table_file import ResponseTable, TableFileError, read_table, write_table
from dvpp.core import layout as L
from dvpp.core.loads import loads
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.surfaces.sample import appendage_state, boat_with_tables, sample_appendage_table

ROOT = Path(__file__).resolve().parents[2]
YD41 = ROOT / "boats" / "yd41.yaml"
SCENARIO = {"name": "yd41 upwind", "wind": {"tws": "12 kn", "twa": "60 deg", "tack": "port"},
            "dofs": {"locked": ["yaw"]}, "simulation": {"duration": "2 s", "dt": "0.01 s"}}


@pytest.fixture(scope="module")
def yd41():
    return build_model(load_boat(YD41), scenario_from_dict(SCENARIO))


def _tabled(built, tmp_path, tables, name="boat.yaml"):
    return build_model(load_boat(boat_with_tables(YD41, tables, tmp_path / name)),
                       built.scenario)


def test_heel_input_is_phi_at_any_trim(yd41, tmp_path):
    """A table linear in heel gives its value at phi (multilinear is exact on it), the trim
    and the immersion notwithstanding; the input logged is phi itself."""
    heel = np.radians([-20.0, 0.0, 30.0])
    axes = [("speed", np.array([0.0, 10.0])), ("immersion", np.array([0.0, 3.0])),
            ("heel", heel)]
    values = np.zeros((2, 2, 3, 6))
    values[..., 1] = 1000.0 + 5000.0 * heel  # fy [N] at the root, Rb
    write_table(ResponseTable("appendage", axes, values, "body", (0.5, 0.0, -0.1)),
                tmp_path / "rudder.nc")
    built = _tabled(yd41, tmp_path, {"rudder": tmp_path / "rudder.nc"})
    e = built.element_names.index("rudder")
    scr = built.scratch()
    for phi, theta in ((0.1, 0.0), (-0.25, 0.05), (0.3, -0.04)):
        x = appendage_state(yd41, 1, 5.0, 0.02, 0.01, 0.8)
        x[L.PHI], x[L.THETA] = phi, theta
        loads(0.0, x, built.control_base, built.model, scr, True, np.zeros(6))
        assert scr.tab_qlog[0, 2] == phi
        assert scr.elem[e, 1] == pytest.approx(1000.0 + 5000.0 * phi, rel=1e-12)


def test_heeled_samples_are_the_lifting_line_at_the_nodes(yd41, tmp_path):
    """A table sampled over heel holds, at each node, the physical appendage's loads at that
    heeled state (the kernel's immersion is the node's: the state puts the deepest probe
    point there); its upright slice is the upright sampling, bit for bit."""
    name, app = "rudder", 1
    assert yd41.boat.appendages[app].name == name
    axes = {"speed": np.array([3.0, 4.0]), "aoa": np.radians([-2.0, 3.0]),
            "sideslip": np.radians([-4.0, 1.0]), "immersion": np.array([0.3, 0.9]),
            "heel": np.radians([0.0, 12.0, 25.0])}
    tab = sample_appendage_table(yd41, name, axes)
    upright = sample_appendage_table(yd41, name, {k: v for k, v in axes.items() if k != "heel"})
    assert np.array_equal(tab.values[..., 0, :], upright.values)
    assert not np.allclose(tab.values[..., 2, :], upright.values, rtol=1e-3)  # heel matters
    write_table(tab, tmp_path / "rudder.nc")
    built = _tabled(yd41, tmp_path, {"rudder": tmp_path / "rudder.nc"})
    e = built.element_names.index(name)
    scr_t, scr_p = built.scratch(), yd41.scratch()
    for node in ((4.0, axes["aoa"][1], axes["sideslip"][0], 0.9, axes["heel"][1]),
                 (3.0, axes["aoa"][0], axes["sideslip"][1], 0.3, axes["heel"][2])):
        x = appendage_state(yd41, app, *node)
        assert x[L.PHI] == node[4]
        loads(0.0, x, built.control_base, built.model, scr_t, True, np.zeros(6))
        loads(0.0, x, yd41.control_base, yd41.model, scr_p, False, np.zeros(6))
        assert scr_t.diag[e, L.DG_APP_IMMERSION] == pytest.approx(node[3], abs=1e-12)
        np.testing.assert_allclose(scr_t.tab_qlog[0, :5], node, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(scr_t.elem[e], scr_p.elem[e], rtol=1e-9,
                                   atol=1e-9 * np.abs(scr_p.elem[e]).max())


def _heel_csv(tmp_path, nodes, unit="deg"):
    rows = [f"{h},{s},0,1,0,0,0,0" for h in nodes for s in (0, 10)]
    path = tmp_path / "t.csv"
    path.write_text("# element_kind: appendage\n# frame: body\n# reference_point: 0 m, 0 m, 0 m\n"
                    f"heel [{unit}],speed [m/s],fx [N],fy [N],fz [N],mx [N m],my [N m],"
                    "mz [N m]\n" + "\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("nodes, unit, message", [
    ((0, 5, 10), "m", "axis 'heel': unit 'm'"),
    ((0, 45, 95), "deg", "axis 'heel' has a node beyond +-90 deg"),
])
def test_bad_heel_axes_give_one_line(tmp_path, nodes, unit, message):
    with pytest.raises(TableFileError) as err:
        read_table(_heel_csv(tmp_path, nodes, unit), "appendage")
    text = str(err.value)
    assert "\n" not in text and text.startswith("t.csv: ") and message in text, text


def test_decreasing_heel_axis_in_netcdf_is_one_line(tmp_path):
    tab = ResponseTable("appendage", [("heel", np.radians([10.0, 5.0, 0.0]))], np.ones((3, 6)),
                        "body", (0.0, 0.0, 0.0))
    write_table(tab, tmp_path / "back.nc")
    with pytest.raises(TableFileError, match="axis 'heel' is not strictly increasing") as err:
        read_table(tmp_path / "back.nc", "appendage")
    assert str(err.value).startswith("back.nc: ") and "\n" not in str(err.value)


def test_heel_is_an_appendage_input(tmp_path):
    tab = read_table(_heel_csv(tmp_path, (-5, 0, 5)), "appendage")
    assert tab.axis_names == ["heel", "speed"]
    np.testing.assert_allclose(tab.axes[0][1], np.radians([-5.0, 0.0, 5.0]))
    assert math.isclose(tab.domain()["heel"][1], math.radians(5.0))

"""Elements on response-surface tables (model: table; dvpp.config.table_file,
dvpp.elements.table, dvpp.core.table): the file formats and their one-line errors, the loads
of a sail, a hull and an appendage on a table, the emerged appendage, the mirror of a
symmetric table, a trim outside a table's domain and the out-of-domain counters."""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import ConfigError, load_boat
from dvpp.config.table_file import ResponseTable, TableFileError, read_table, write_table
from dvpp.core import layout as L
from dvpp.core.frames import rotation_zyx
from dvpp.core.loads import loads
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.table_domain import (TableDomainError, check_trim_in_domain,
                                          out_of_domain_report)
from dvpp.surfaces.sample import boat_with_tables, steady_state

ROOT = Path(__file__).resolve().parents[2]
YD41 = ROOT / "boats" / "yd41.yaml"
SCENARIO = {"name": "yd41 upwind", "wind": {"tws": "12 kn", "twa": "60 deg", "tack": "port"},
            "dofs": {"locked": ["yaw"]}, "simulation": {"duration": "2 s", "dt": "0.01 s"}}

def _csv(path, text):
    path.write_text(text)
    return path


def _good_csv(tmp_path, name="t.csv", extra="", header="awa [deg],aws [kn]",
              rows=None, outputs="fx [N],fy [N],fz [N],mx [N m],my [N m],mz [N m]"):
    rows = rows if rows is not None else [
        f"{a},{w},{100 + a + w},{-2 * a},0,0,0,0" for a in (0, 30, 60) for w in (5, 15)]
    text = ("# element_kind: sail\n# frame: body\n# reference_point: 5 m, 0 m, 8 m\n" + extra
            + header + "," + outputs + "\n" + "\n".join(rows) + "\n")
    return _csv(tmp_path / name, text)


def test_csv_table_is_read_in_si(tmp_path):
    tab = read_table(_good_csv(tmp_path), "sail")
    assert tab.axis_names == ["awa", "aws"]
    np.testing.assert_allclose(tab.axes[0][1], np.radians([0, 30, 60]))
    np.testing.assert_allclose(tab.axes[1][1], np.array([5, 15]) * 1852 / 3600)
    assert tab.values.shape == (3, 2, 6)
    assert tab.values[2, 1, 0] == pytest.approx(100 + 60 + 15)
    assert tab.reference_point == (5.0, 0.0, 8.0) and tab.frame == "body"


@pytest.mark.parametrize("edit, message", [
    (dict(header="awa [deg],height [m]"), "axis 'height' is not an input of a sail"),
    (dict(header="awa [kg],aws [kn]"), "axis 'awa': unit 'kg'"),
    (dict(rows=[f"{a},5,1,1,0,0,0,0" for a in (0, 30, 60)] + ["0,15,1,1,0,0,0,0"]),
     "not the regular grid"),
    (dict(rows=[f"{a},{w},nan,1,0,0,0,0" for a in (0, 30) for w in (5, 15)]),
     "output 'fx' has a NaN"),
    (dict(outputs="fx [N],fy [N],fz [N],mx [N m],my [N m]",
          rows=[f"{a},{w},1,1,0,0,0" for a in (0, 30) for w in (5, 15)]),
     "output 'mz' missing"),
    (dict(outputs="fx [N],fy [kg],fz [N],mx [N m],my [N m],mz [N m]"), "output 'fy': unit 'kg'"),
])
def test_bad_csv_tables_give_one_line(tmp_path, edit, message):
    path = _good_csv(tmp_path, **edit)
    with pytest.raises(TableFileError) as err:
        read_table(path, "sail")
    text = str(err.value)
    assert "\n" not in text and text.startswith("t.csv: ") and message in text, text


def test_bad_netcdf_tables_give_one_line(tmp_path):
    good = ResponseTable("hull", [("speed", np.array([1.0, 2.0, 3.0]))], np.ones((3, 6)),
                         "body", (0.0, 0.0, 0.0))
    write_table(good, tmp_path / "good.nc")
    assert read_table(tmp_path / "good.nc", "hull").axis_names == ["speed"]
    import xarray as xr

    with xr.open_dataset(tmp_path / "good.nc") as ds:
        ds = ds.load()
    no_frame = ds.copy()
    del no_frame.attrs["frame"]
    no_frame.to_netcdf(tmp_path / "noframe.nc")
    backwards = ds.assign_coords(speed=("speed", [3.0, 2.0, 1.0], {"units": "m/s"}))
    backwards.to_netcdf(tmp_path / "back.nc")
    sail = ds.copy()
    sail.attrs["element_kind"] = "sail"
    sail.to_netcdf(tmp_path / "sail.nc")
    for name, message in [("noframe.nc", "no output frame given"),
                          ("back.nc", "axis 'speed' is not strictly increasing"),
                          ("sail.nc", "a table of a sail, used for a hull")]:
        with pytest.raises(TableFileError, match=message) as err:
            read_table(tmp_path / name, "hull")
        assert str(err.value).startswith(name + ": ")


def _table_boat(tmp_path, tables, options=None, name="boat.yaml"):
    return load_boat(boat_with_tables(YD41, tables, tmp_path / name, options))


def test_boat_file_error_names_the_key_and_the_file(tmp_path):
    bad = _good_csv(tmp_path, header="awa [deg],height [m]")
    path = boat_with_tables(YD41, {"main": bad}, tmp_path / "boat.yaml")
    with pytest.raises(ConfigError) as err:
        load_boat(path)
    lines = [m for m in err.value.lines if "table" in m]
    assert len(lines) == 1 and "sails[0].table: t.csv: axis 'height'" in lines[0], lines


def _constant_table(kind, axes, load, point, frame="body", **kw):
    shape = tuple(n.size for _, n in axes)
    return ResponseTable(kind, axes, np.broadcast_to(np.asarray(load, float), shape + (6,)).copy(),
                         frame, point, **kw)


def _state():
    """An upright-ish state of the YD-41 (port tack, 8 kn, 10 deg heel, 4 deg leeway)."""
    return steady_state(8 * 1852 / 3600, math.radians(-4.0), math.radians(10.0), 0.0, 0.2,
                        np.zeros(3))


def test_sail_table_loads_at_its_reference_point(tmp_path):
    load = [1000.0, -3000.0, 0.0, 200.0, 50.0, -10.0]
    point = (6.0, 0.0, 9.0)
    tab = _constant_table("sail", [("awa", np.radians([0.0, 90.0, 180.0])),
                                   ("aws", np.array([0.0, 20.0]))], load, point)
    write_table(tab, tmp_path / "main.nc")
    boat = _table_boat(tmp_path, {"main": tmp_path / "main.nc"})
    built = build_model(boat, scenario_from_dict(SCENARIO))
    assert "sail.table" in built.elements.models[built.element_names.index("main")]
    scr = built.scratch()
    loads(0.0, _state(), built.control_base, built.model, scr, True, np.zeros(6))
    e = built.element_names.index("main")
    r = np.asarray(point) - built.mass.cg_design
    f = np.array(load[:3])
    want = np.concatenate([f, np.array(load[3:]) + np.cross(r, f)])
    np.testing.assert_allclose(scr.elem[e], want, rtol=1e-12, atol=1e-9)
    assert scr.diag[e, L.DG_SAIL_AWS] > 0.0  # the physical kernel's AWA/AWS, no area


def _table_part(built, x, scr=None):
    """The table elements' share of ``scr.elem`` at ``x``: the loads minus those of the same
    build with the tables off (a hull then keeps its hydrostatics alone)."""
    scr_t, scr_s = built.scratch(), built.scratch()
    loads(0.0, x, built.control_base, built.model, scr_t, True, np.zeros(6))
    loads(0.0, x, built.control_base, built.model._replace(table_model=None), scr_s, True,
          np.zeros(6))
    return scr_t.elem - scr_s.elem, scr_t, scr_s


def test_hull_table_keeps_hydrostatics_and_mirrors(tmp_path):
    """A symmetric hull table given for leeway >= 0: at a negative leeway dvpp mirrors it
    (y -> -y: fy, mx, mz change sign); the hydrostatics are the physical hull's."""
    lee = np.radians([0.0, 5.0, 10.0])
    values = np.zeros((2, 3, 6))
    values[..., 0] = -500.0
    values[..., 1] = 1e4 * lee[None, :] / lee[-1]  # fy grows with leeway
    values[..., 5] = 3e3 * lee[None, :] / lee[-1]
    tab = ResponseTable("hull", [("speed", np.array([0.0, 10.0])), ("leeway", lee)], values,
                        "body", (0.0, 0.0, 0.0), symmetric=True)
    write_table(tab, tmp_path / "canoe.nc")
    phys = build_model(load_boat(YD41), scenario_from_dict(SCENARIO))
    built = build_model(_table_boat(tmp_path, {"canoe": tmp_path / "canoe.nc"}),
                        scenario_from_dict(SCENARIO))
    assert built.elements.models[0] == ("hull.hydrostatic", "hull.table")
    r = -np.asarray(built.mass.cg_design)  # the table's reference point in Rb
    x = steady_state(3.0, math.radians(-5.0), math.radians(8.0), 0.0, 0.1, r)
    part, scr_t, scr_s = _table_part(built, x)
    assert scr_t.tab_qlog[0, 1] == pytest.approx(math.radians(5.0))  # the mirrored input
    f = np.array([-500.0, -0.5e4, 0.0])
    m = np.array([0.0, 0.0, -1.5e3]) + np.cross(r, f)
    np.testing.assert_allclose(part[0], np.concatenate([f, m]), rtol=1e-10, atol=1e-6)
    x[L.U:L.U + 3] = 0.0  # at rest the physical hull has its hydrostatics alone
    scr_p = phys.scratch()
    loads(0.0, x, phys.control_base, phys.model, scr_p, True, np.zeros(6))
    _, _, scr_s = _table_part(built, x)
    np.testing.assert_allclose(scr_s.elem[0], scr_p.elem[0], rtol=1e-12, atol=1e-9)


def _rudder_table(tmp_path, name="rudder.nc", immersion=None):
    axes = [("aoa", np.radians([-10.0, 0.0, 10.0])), ("speed", np.array([0.0, 10.0]))]
    if immersion is not None:
        axes.append(("immersion", immersion))
    shape = tuple(n.size for _, n in axes)
    values = np.zeros(shape + (6,))
    values[..., 1] = 2000.0  # a constant side force at the root
    tab = ResponseTable("appendage", axes, values, "body", (0.5, 0.0, -0.10))
    write_table(tab, tmp_path / name)
    return tmp_path / name


def test_emerged_appendage_carries_no_load_and_no_nan(tmp_path):
    built = build_model(_table_boat(tmp_path, {"rudder": _rudder_table(tmp_path)}),
                        scenario_from_dict(SCENARIO))
    e = built.element_names.index("rudder")
    scr = built.scratch()
    x = _state()
    loads(0.0, x, built.control_base, built.model, scr, True, np.zeros(6))
    wet = scr.elem[e].copy()
    assert wet[1] == pytest.approx(2000.0 * scr.diag[e, L.DG_APP_WETTED_AREA]
                                   / _probe_area(built, e), rel=1e-12)
    assert 0.0 < scr.diag[e, L.DG_APP_IMMERSION] < 2.0
    x[L.Z0] += 5.0  # the whole boat 5 m up: the rudder is clear of the water
    tau = np.zeros(6)
    loads(0.0, x, built.control_base, built.model, scr, True, tau)
    assert np.all(scr.elem[e] == 0.0) and np.all(np.isfinite(tau))
    assert scr.diag[e, L.DG_APP_IMMERSION] == 0.0


def test_retracted_appendage_on_a_table_carries_no_load(tmp_path):
    """An appendage raised clear of the water (retract_when_windward, on the windward side of
    this port tack) carries no load on a table, as its physical kernel (dvpp.core.appendage
    skips an inactive row), even at a state where its table would say otherwise."""
    table = _rudder_table(tmp_path)
    options = {"rudder": {"side": "port", "retract_when_windward": True}}
    built = build_model(_table_boat(tmp_path, {"rudder": table}, options),
                        scenario_from_dict(SCENARIO))
    e = built.element_names.index("rudder")
    assert e not in [int(r[L.TP_ELEM]) for r in built.model.tab_par]
    scr = built.scratch()
    loads(0.0, _state(), built.control_base, built.model, scr, True, np.zeros(6))
    assert np.all(scr.elem[e] == 0.0)
    deployed = build_model(_table_boat(tmp_path, {"rudder": table}, name="deployed.yaml"),
                           scenario_from_dict(SCENARIO))
    scr = deployed.scratch()
    loads(0.0, _state(), deployed.control_base, deployed.model, scr, True, np.zeros(6))
    assert scr.elem[e, 1] != 0.0  # the same table deployed: its side force


def _probe_area(built, e):
    t = [int(r[L.TP_ELEM]) for r in built.model.tab_par].index(e)
    row = built.model.tab_par[t]
    p0, n = int(row[L.TP_PT0]), int(row[L.TP_NPT])
    return built.model.tab_pts[p0:p0 + n, 3].sum()


def test_trim_outside_a_table_domain_is_one_line_and_counted(tmp_path):
    imm = np.array([0.2, 0.4])  # the rudder is about 1.2 m deep at the trim: outside
    built = build_model(_table_boat(tmp_path, {"rudder": _rudder_table(tmp_path, "r.nc", imm)},
                                    {"rudder": {"out_of_domain": "clamp"}}),
                        scenario_from_dict(SCENARIO))
    x = _state()
    with pytest.raises(TableDomainError) as err:
        check_trim_in_domain(built, x, built.control_base)
    text = str(err.value)
    assert "\n" not in text and text.startswith("r.nc: ") and "axis 'immersion'" in text
    scr = built.scratch()
    for _ in range(8):
        loads(0.0, x, built.control_base, built.model, scr, False, np.zeros(6))
    report, warnings = out_of_domain_report(built, scr.tab_oob)
    assert report == {"rudder": {"immersion": {"evaluations": 8, "time_steps": 2}}}
    assert len(warnings) == 1 and "'immersion' domain" in warnings[0]


def test_error_policy_gives_nan_loads_outside(tmp_path):
    imm = np.array([0.2, 0.4])
    built = build_model(_table_boat(tmp_path, {"rudder": _rudder_table(tmp_path, "r.nc", imm)},
                                    {"rudder": {"out_of_domain": "error"}}),
                        scenario_from_dict(SCENARIO))
    tau = np.zeros(6)
    loads(0.0, _state(), built.control_base, built.model, built.scratch(), False, tau)
    assert np.all(np.isnan(tau))


def test_flow_frame_drag_is_along_the_flow(tmp_path):
    """A hull table in the flow frame: fx = R is a drag along the water's velocity past the
    hull, whatever the leeway."""
    tab = _constant_table("hull", [("speed", np.array([0.0, 10.0]))],
                          [1000.0, 0, 0, 0, 0, 0], (0.0, 0.0, 0.0), frame="flow")
    write_table(tab, tmp_path / "c.nc")
    built = build_model(_table_boat(tmp_path, {"canoe": tmp_path / "c.nc"}),
                        scenario_from_dict(SCENARIO))
    r = -np.asarray(built.mass.cg_design)
    x = steady_state(3.0, math.radians(-6.0), math.radians(15.0), 0.0, 0.0, r)
    f = _table_part(built, x)[0][0, :3]
    rot = np.zeros((3, 3))
    rotation_zyx(x[L.PHI], x[L.THETA], x[L.PSI], rot)
    v_water_0 = -np.array([3.0 * math.cos(math.radians(-6.0)), 3.0 * math.sin(math.radians(-6.0)),
                           0.0])
    np.testing.assert_allclose(rot @ f, 1000.0 * v_water_0 / 3.0, atol=1e-8)


def test_simulation_reports_steps_outside_a_table_in_summary(tmp_path):
    """A hull table whose height axis spans only 4 cm about the trim: a 10 cm heave Dirac
    takes the hull out of it, the run goes on (clamp) and summary.json counts the steps and
    warns; a table over the whole domain reports none."""
    from dvpp.equilibrium.search import solve_depowered
    from dvpp.run import summary
    from dvpp.simulation.simulate import simulate
    from dvpp.surfaces.sample import sample_hull_table

    data = dict(SCENARIO, perturbations=[{"type": "dirac", "at": "0.5 s", "dof": "heave",
                                          "amount": "0.1 m"}])
    sc = scenario_from_dict(data)
    phys = build_model(load_boat(YD41), sc)
    eq = solve_depowered(phys)
    z = eq.state[L.Z0]  # the design CG's height at the trim (the table's reference point)
    axes = {"speed": np.arange(3.0, 6.01, 0.5), "leeway": np.radians(np.arange(-8, 0.1, 2)),
            "heel": np.radians(np.arange(15, 30.1, 5)), "trim": np.radians([0.0, 1.0, 2.0]),
            "height": np.array([z - 0.02, z + 0.02])}
    write_table(sample_hull_table(phys, "canoe", axes), tmp_path / "narrow.nc")
    built = build_model(_table_boat(tmp_path, {"canoe": tmp_path / "narrow.nc"}), sc)
    result = simulate(built)
    s = summary(result)
    assert result.status == "completed"
    counts = s["table_out_of_domain"]["canoe"]["height"]
    assert counts["time_steps"] > 10 and counts["evaluations"] >= 4 * (counts["time_steps"] - 1)
    assert any("'height' domain" in w for w in s["warnings"])
    assert "table_out_of_domain" not in summary(simulate(phys, equilibrium=eq))


def test_simulate_refuses_a_trim_outside_a_table_with_one_config_line(tmp_path):
    from dvpp.run import simulate_case

    imm = np.array([0.2, 0.4])  # the rudder is about 1.2 m deep at the trim
    path = boat_with_tables(YD41, {"rudder": _rudder_table(tmp_path, "r.nc", imm)},
                            tmp_path / "boat.yaml")
    with pytest.raises(ConfigError) as err:
        simulate_case(load_boat(path), scenario_from_dict(SCENARIO))
    assert len(err.value.lines) == 1
    line = err.value.lines[0]
    assert line.startswith(str(path)) and "r.nc: " in line and "axis 'immersion'" in line


def test_a_table_element_in_waves_is_warned_of(tmp_path):
    """A table does not see the sea (docs/surfaces.md §11): a run in waves with a hull on a
    table says so in the summary's warnings (the calm run does not)."""
    from dvpp.run import summary
    from dvpp.simulation.simulate import simulate
    from dvpp.surfaces.sample import sample_hull_table

    phys = build_model(load_boat(YD41), scenario_from_dict(SCENARIO))
    axes = {"speed": np.arange(0.0, 6.01, 1.0), "leeway": np.radians(np.arange(-8, 8.1, 4)),
            "heel": np.radians(np.arange(-30, 30.1, 10)), "trim": np.radians([-2.0, 0.0, 2.0]),
            "height": np.linspace(-1.0, 1.0, 5)}
    write_table(sample_hull_table(phys, "canoe", axes), tmp_path / "hull.nc")
    boat = _table_boat(tmp_path, {"canoe": tmp_path / "hull.nc"})
    short = {"duration": "1 s", "dt": "0.01 s", "record_every": "0.1 s"}
    sea = {"kind": "regular", "height": "0.5 m", "period": "5 s", "direction": "180 deg"}
    in_waves = simulate(build_model(boat, scenario_from_dict(dict(SCENARIO, waves=sea,
                                                                   simulation=short))))
    calm = simulate(build_model(boat, scenario_from_dict(dict(SCENARIO, simulation=short))))
    assert any("'canoe' is on a table, which does not see the waves" in w
               for w in summary(in_waves)["warnings"])
    assert not any("does not see the waves" in w for w in summary(calm)["warnings"])

"""Round trip of the response surfaces (issue 21, docs/surfaces.md): a table sampled from
dvpp's own physical hull model, or from its lifting-line appendages (dvpp.surfaces.sample),
flown on ``model: table``, gives back that model's loads and trim: the YD-41's hull upwind,
and the demo (ultime32, heave_dirac) with its four wet appendages on heeled tables.

Reference: the physical model itself (docs/models.md §3: ITTC-57 friction with form factor,
the DSYHS residuary table, Jones side force and Munk moment; §12.3 2D+t lift), the table
holding its hydrodynamic part at the grid nodes exactly. Tolerance: the issue's 0.1 kn of
boat speed and 1 cm of ride height. The table's interpolation error is what the test bounds:
on the grid below (0.5 m/s, 2 deg of leeway, 5 deg of heel, 1 deg of trim, 0.1 m of height)
the multilinear table was measured at 0.02 kn and 1 mm from the physical trim of the YD-41
upwind, the monotone cubic at 0.001 kn and 0.1 mm; at the nodes the loads agree to round-off.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.config.table_file import write_table
from dvpp.core.loads import loads
from dvpp.equilibrium.search import solve_depowered
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.surfaces.sample import (boat_with_tables, hull_hydrodynamic_loads,
                                  sample_hull_table, steady_state)

ROOT = Path(__file__).resolve().parents[2]
YD41 = ROOT / "boats" / "yd41.yaml"
KN = 1852.0 / 3600.0
SCENARIO = {"name": "yd41 upwind", "wind": {"tws": "12 kn", "twa": "60 deg", "tack": "port"},
            "dofs": {"locked": ["yaw"]}, "simulation": {"duration": "2 s", "dt": "0.01 s"}}
AXES = {"speed": np.arange(0.5, 6.01, 0.5), "leeway": np.radians(np.arange(-10, 2.1, 2)),
        "heel": np.radians(np.arange(-5, 35.1, 5)), "trim": np.radians(np.arange(-3, 3.1, 1)),
        "height": np.arange(-0.1, 0.51, 0.1)}


@pytest.fixture(scope="module")
def yd41(tmp_path_factory):
    """(physical build, its trim, the table file) of the YD-41 upwind."""
    tmp = tmp_path_factory.mktemp("round_trip")
    built = build_model(load_boat(YD41), scenario_from_dict(SCENARIO))
    eq = solve_depowered(built)
    tab = sample_hull_table(built, "canoe", AXES)
    write_table(tab, tmp / "canoe.nc")
    return built, eq, tmp


def test_table_nodes_hold_the_physical_loads(yd41):
    built, _, tmp = yd41
    boat = load_boat(boat_with_tables(YD41, {"canoe": tmp / "canoe.nc"}, tmp / "nodes.yaml"))
    tabled = build_model(boat, built.scenario)
    rng = np.random.default_rng(3)
    states = [steady_state(*(AXES[n][rng.integers(AXES[n].size)] for n in AXES), np.zeros(3))
              for _ in range(20)]
    want = hull_hydrodynamic_loads(built, 0, states)
    scr_t, scr_s = tabled.scratch(), tabled.scratch()
    for x, w in zip(states, want):
        loads(0.0, x, tabled.control_base, tabled.model, scr_t, False, np.zeros(6))
        loads(0.0, x, tabled.control_base, tabled.model._replace(table_model=None), scr_s,
              False, np.zeros(6))
        np.testing.assert_allclose(scr_t.elem[0] - scr_s.elem[0], w, rtol=1e-9,
                                   atol=1e-6 * max(1.0, np.abs(w).max()))


@pytest.mark.parametrize("interpolation", ["multilinear", "monotone_cubic"])
def test_table_hull_reproduces_the_physical_trim(yd41, interpolation):
    built, eq, tmp = yd41
    boat = load_boat(boat_with_tables(YD41, {"canoe": tmp / "canoe.nc"},
                                      tmp / f"{interpolation}.yaml",
                                      {"canoe": {"interpolation": interpolation}}))
    tabled = build_model(boat, built.scenario)
    eq_t = solve_depowered(tabled)
    a, b = eq.summary(), eq_t.summary()
    assert abs(a["boat_speed_kn"] - b["boat_speed_kn"]) < 0.1, (a, b)
    assert abs(a["ride_height_m"] - b["ride_height_m"]) < 0.01, (a, b)
    assert abs(a["heel_deg"] - b["heel_deg"]) < 0.5 and abs(a["leeway_deg"] - b["leeway_deg"]) < 0.5
    assert a["boat_speed_kn"] > 5.0 and math.isfinite(b["boat_speed_kn"])  # a real trim


ULTIME32 = ROOT / "boats" / "ultime32.yaml"
DEMO = ROOT / "scenarios" / "heave_dirac.yaml"
_SPEED = np.arange(20.0, 24.01, 1.0)
_RUDDER = {"speed": _SPEED, "aoa": np.radians(np.arange(-1.0, 4.01, 0.5)),
           "sideslip": np.radians(np.arange(-8.0, 0.1, 2.0)),
           "immersion": np.r_[0.0, 0.02, 0.04, np.arange(0.05, 0.08, 0.005),
                              np.arange(0.08, 0.2, 0.0025), np.arange(0.2, 0.25, 0.005),
                              0.25, 0.3, 0.4, 0.6, 1.0],
           "heel": np.radians(np.r_[0.0, 1.0, np.arange(2.0, 5.01, 0.25), 6.0, 8.0])}
#: the tables of the demo's four wet appendages (module doc of the demo's test: why these nodes)
DEMO_AXES = {
    "foil_starboard": {"speed": np.arange(20.0, 24.01, 0.5),
                       "aoa": np.radians(np.arange(-2.0, 2.01, 0.25)),
                       "sideslip": np.radians(np.arange(-8.0, 0.1, 1.0)),
                       "immersion": np.r_[np.arange(0.0, 1.5, 0.05), 1.5, 2.0, 2.5, 3.0],
                       "heel": np.radians(np.arange(0.0, 8.1, 2.0))},
    "rudder_central": _RUDDER,
    "rudder_starboard": _RUDDER,
    "board": {"speed": _SPEED, "aoa": np.radians(np.arange(2.0, 8.01, 1.0)),
              "sideslip": np.radians(np.arange(-4.0, 4.1, 2.0)),
              "immersion": np.arange(0.8, 1.81, 0.1), "heel": np.radians(np.arange(0.0, 8.1, 2.0))},
}
WET = tuple(DEMO_AXES)


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """The physical demo trim (ultime32, scenarios/heave_dirac.yaml as it is: 20 kn TWA 140,
    the flat for 3.0 m of ride height, heeled 3.5 deg) and the tables of its four wet
    appendages sampled from their lifting lines, heeled, at its controls."""
    from dvpp.equilibrium.search import solve_equilibrium
    from dvpp.run import load_case
    from dvpp.simulation.model import calm_copy
    from dvpp.surfaces.sample import sample_appendage_table

    tmp = tmp_path_factory.mktemp("demo_tables")
    boat, sc = load_case(ULTIME32, DEMO)
    built = build_model(boat, sc)
    eq = solve_equilibrium(calm_copy(built), branch=sc.equilibrium.branch,
                           allow_windward=sc.equilibrium.allow_windward)
    files = {}
    for name, axes in DEMO_AXES.items():
        files[name] = tmp / f"{name}.nc"
        write_table(sample_appendage_table(built, name, axes, eq.controls), files[name])
    return boat, sc, eq, files, tmp


@pytest.mark.parametrize("interpolation", ["multilinear", "monotone_cubic"])
def test_appendage_tables_reproduce_the_demo_trim(demo, interpolation):
    """The demo (20 kn TWA 140, port tack) on heeled lifting-line tables of its four wet
    appendages (speed, aoa, sideslip, immersion, heel), against the lifting line itself.

    Tolerance: the issue's (21, "Tests"): "a table sampled from the lifting-line appendage
    [...] reproduce[s] the demo trim within 0.1 kn and 1 cm of ride height". The demo adjusts
    its flat to hold the ride height at its 3.0 m target, equal on both boats by construction,
    so the 1 cm is checked where it can fail: at the physical trim's flat held fixed, the
    table boat's free ride height must be within 1 cm of 3.0 m (and its speed within 0.1 kn).
    Heel and trim: within the angle over which 1 cm is made at the leeward foil's root (10.3 m
    off the centreline: 0.056 deg of heel) and between the foil and the rudders' roots
    (16.1 m: 0.036 deg of trim).

    The nodes: the lifting line's loads bend where the tables must follow them. The trim's
    central elevator flies 12 cm deep, heeled, with its upper tip at the surface: the corner
    of the lifting line's wetted-strip interpolation (the elevator's lift slope in immersion
    drops about eightfold there, and in heel as sharply), on which the trim sits (an
    equilibrium settles on a corner of its restoring force): the rudders' immersion nodes are
    2.5 mm apart from 8 to 20 cm, their heel nodes 0.25 deg from 2 to 5 deg. The foil's
    induced drag is quadratic in aoa (0.25 deg) and its lift in speed (0.5 m/s). Measured
    (2026-12-22, the lifting line's partial-immersion table): 41.101 kn physical; +0.026 kn
    multilinear, -0.002 kn cubic with the flat adjusted (flat 0.5878 against 0.5867 / 0.5879,
    heel -0.019 / +0.001 deg); at the physical flat held, ride height +1.6 / -0.2 mm, +0.007 /
    0.000 kn (on the strip-edge table: 42.082 kn; +0.075 / +0.051 kn, +5.7 / +3.7 mm). Before,
    with the strip-edge table, on a uniform grid (1 m/s, 1 deg, 2 deg,
    10 cm, 1 deg of heel) +0.22 / +0.10 kn, and upright tables (no heel axis) +0.46 / +0.13 kn
    (docs/surfaces.md §6). What remains is mostly the foil's trim (-0.07 deg, not an axis:
    0.04 kN of its 127 kN lift) and the elevator's corner between nodes."""
    from dvpp.equilibrium.search import find_equilibria, select, solve_equilibrium
    from dvpp.simulation.model import calm_copy

    boat, sc, eq, files, tmp = demo
    path = boat_with_tables(ULTIME32, files, tmp / f"{interpolation}.yaml",
                            {n: {"interpolation": interpolation} for n in files})
    tabled = load_boat(path)
    built = build_model(tabled, sc)
    assert all("appendage.table" in built.elements.models[built.element_names.index(n)]
               for n in WET)
    assert all("heel" in a.response_table.axis_names for a in tabled.appendages if a.name in WET)
    eq_t = solve_equilibrium(calm_copy(built), branch=sc.equilibrium.branch,
                             allow_windward=sc.equilibrium.allow_windward)
    a, b = eq.summary(), eq_t.summary()
    assert a["ride_height_m"] == pytest.approx(sc.equilibrium.target_ride_height, abs=1e-6)
    assert abs(a["boat_speed_kn"] - b["boat_speed_kn"]) < 0.1, (a, b)
    assert abs(a["ride_height_m"] - b["ride_height_m"]) < 0.01, (a, b)
    foil_y = abs(boat.appendages[[p.name for p in boat.appendages].index(WET[0])].root[1])
    rudder_x = boat.appendages[[p.name for p in boat.appendages].index(WET[1])].root[0]
    foil_x = boat.appendages[[p.name for p in boat.appendages].index(WET[0])].root[0]
    assert abs(a["heel_deg"] - b["heel_deg"]) < math.degrees(math.atan(0.01 / foil_y)), (a, b)
    assert abs(a["trim_deg"] - b["trim_deg"]) < math.degrees(
        math.atan(0.01 / (foil_x - rudder_x))), (a, b)
    # the physical trim's controls held (flat included), the ride height free
    fixed = sc.model_copy(update={"equilibrium": sc.equilibrium.model_copy(
        update={"adjust": "none"})})
    held = calm_copy(build_model(tabled, fixed))
    states, _, _ = find_equilibria(held, control_base=eq.controls)
    eq_f = select(states, "flying")
    assert eq_f is not None, [s.summary() for s in states]
    c = eq_f.summary()
    assert abs(c["ride_height_m"] - a["ride_height_m"]) < 0.01, (a, c)
    assert abs(c["boat_speed_kn"] - a["boat_speed_kn"]) < 0.1, (a, c)

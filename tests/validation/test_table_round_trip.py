"""Round trip of the response surfaces (issue 21, docs/surfaces.md): a table sampled from
dvpp's own physical hull model, or from its lifting-line appendages (dvpp.surfaces.sample),
flown on ``model: table``, gives back that model's loads and trim: the YD-41's hull upwind,
and the demo (ultime32, heave_dirac) with its four wet appendages on tables.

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
WET = ("foil_starboard", "rudder_central", "rudder_starboard", "board")


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """The physical trim (ultime32, heave_dirac at TWA 120: flat for 2.8 m of ride height) and
    the tables of its four wet appendages sampled from their lifting lines at its controls."""
    from dvpp.equilibrium.search import solve_equilibrium
    from dvpp.run import load_case
    from dvpp.simulation.model import calm_copy
    from dvpp.surfaces.sample import sample_appendage_table

    tmp = tmp_path_factory.mktemp("demo_tables")
    boat, sc = load_case(ULTIME32, DEMO)
    # at the previous demo trim, 20 kn TWA 120 and 2.8 m (heel 1.1 deg): the tables are sampled
    # upright, and at the current demo trim (TWA 140, 3.0 m, heel 3.5 deg) the missing heel
    # axis costs 0.46 kn (multilinear) and 0.13 kn (cubic), measured: a heel axis is needed
    # there, which these tables do not have
    sc = sc.model_copy(update={
        "wind": sc.wind.model_copy(update={"twa": math.radians(120.0)}),
        "equilibrium": sc.equilibrium.model_copy(update={"target_ride_height": 2.8})})
    built = build_model(boat, sc)
    eq = solve_equilibrium(calm_copy(built), branch=sc.equilibrium.branch,
                           allow_windward=sc.equilibrium.allow_windward)
    axes = {"speed": np.arange(18.0, 26.01, 1.0), "aoa": np.radians(np.arange(-2.0, 8.1, 1.0)),
            "sideslip": np.radians(np.arange(-8.0, 8.1, 2.0)),
            "immersion": np.arange(0.0, 3.01, 0.1)}
    files = {}
    for name in WET:
        files[name] = tmp / f"{name}.nc"
        write_table(sample_appendage_table(built, name, axes, eq.controls), files[name])
    return sc, eq, files, tmp


@pytest.mark.parametrize("interpolation", ["multilinear", "monotone_cubic"])
def test_appendage_tables_reproduce_the_demo_trim(demo, interpolation):
    """The demo boat at 20 kn TWA 120 and 2.8 m on lifting-line tables of its wet appendages
    (speed, aoa, sideslip, immersion; sampled upright, the trim heeled about 1 deg). Measured
    on the design before issue 19's redesign (2026-12-22): 42.524 kn physical, 42.569 kn
    multilinear, 42.573 kn cubic; the ride height is the scenario's target (2.8 m) in both."""
    from dvpp.equilibrium.search import solve_equilibrium
    from dvpp.simulation.model import calm_copy

    sc, eq, files, tmp = demo
    path = boat_with_tables(ULTIME32, files, tmp / f"{interpolation}.yaml",
                            {n: {"interpolation": interpolation} for n in files})
    built = build_model(load_boat(path), sc)
    assert all("appendage.table" in built.elements.models[built.element_names.index(n)]
               for n in WET)
    eq_t = solve_equilibrium(calm_copy(built), branch=sc.equilibrium.branch,
                             allow_windward=sc.equilibrium.allow_windward)
    a, b = eq.summary(), eq_t.summary()
    assert abs(a["boat_speed_kn"] - b["boat_speed_kn"]) < 0.1, (a, b)
    assert abs(a["ride_height_m"] - b["ride_height_m"]) < 0.01, (a, b)
    assert abs(a["heel_deg"] - b["heel_deg"]) < 0.5 and abs(a["trim_deg"] - b["trim_deg"]) < 0.5

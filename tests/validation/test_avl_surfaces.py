"""AVL response surfaces (``dvpp surfaces avl``, dvpp.surfaces.avl) against direct AVL runs.

References
----------
[AVL]    M. Drela, H. Youngren, *AVL 3.x User Primer* (MIT): the vortex lattice is linear in the
         freestream (the circulations solve a linear system whose right-hand side is the
         freestream's normal velocity; the forces are Kutta-Joukowski products), Z-symmetry
         image planes (iZsym = -1: the antisymmetric image, the free surface at high Froude
         number), CFTOT/CMTOT the total force and moment in the geometry axes about XYZref.
[optvl]  optvl 2.5.0 (MDO Lab), ``OVLSolver``: the reference runs below are plain optvl runs
         at the query's angles on the lattice of the query's immersion, built by
         dvpp.surfaces.avl_geometry (the geometry builder that tests/validation/
         test_avl_appendages.py checks against dvpp's strip table).

The table is evaluated as a boat flies on it: through dvpp's loads function (dvpp.core.table,
``model: table``) at states of dvpp.surfaces.sample.appendage_state (upright, the root's
water velocity at the given aoa and sideslip, the deepest probe point at the given
immersion), off every grid node, at a speed (20 m/s) other than any AVL used (AVL is
dimensionless: the table holds coefficients).
"""

import copy
import math

import numpy as np
import pytest
import yaml

pytest.importorskip("optvl")

from dvpp.config import load_boat  # noqa: E402
from dvpp.config.table_file import read_table  # noqa: E402
from dvpp.core.loads import loads  # noqa: E402
from dvpp.simulation.model import build_model  # noqa: E402
from dvpp.surfaces import avl  # noqa: E402
from dvpp.surfaces.avl_build import build_avl_tables  # noqa: E402
from dvpp.surfaces.avl_geometry import avl_angles, avl_to_b, new_solver  # noqa: E402
from dvpp.surfaces.sample import appendage_state, boat_with_tables  # noqa: E402

from avl_appendages import REPO, SCENARIO  # noqa: E402

pytestmark = pytest.mark.slow

BOAT = REPO / "boats" / "ultime32.yaml"
#: small sweep of the starboard L-foil: the tip 0.3-0.5 m deep (the demo flies it at about
#: 0.4 m, where the loads change fastest with immersion) and the shaft's middle (1.5-1.8 m)
AXES = {"aoa": np.radians(np.arange(-1.0, 6.01, 1.0)),
        "sideslip": np.radians(np.arange(-3.0, 3.01, 1.0)),
        "immersion": np.array([0.3, 0.35, 0.4, 0.45, 0.5, 1.5, 1.6, 1.7, 1.8])}
#: off-grid queries: (aoa [deg], sideslip [deg], immersion [m])
QUERIES = [(2.5, 0.5, 0.42), (4.3, -1.7, 0.33), (0.6, 2.4, 0.47), (3.7, 1.2, 1.63),
           (5.5, -2.5, 1.74)]
SPEED = 20.0  # [m/s]
TOL = 0.01  # the 1 %


def _inviscid_boat(tmp_path):
    """ultime32 with the L-foil's profile and spray drag off: its table is AVL alone."""
    data = yaml.safe_load(boat_with_tables(BOAT, {}, tmp_path / "copy.yaml").read_text())
    for a in data["appendages"]:
        if a["name"] == "foil_starboard":
            a["section"].update({"cd0": 0.0, "cd2": 0.0})
            a["spray_drag_coefficient"] = 0.0
    path = tmp_path / "inviscid.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _direct_avl(geom, aoa, sideslip, immersion, rho, speed):
    """(force [N], moment about the root [N m]) in Rb from plain optvl runs: one run on the
    lattice of that immersion, or where the surface cuts a section interval at a fractional
    vortex count, the two runs at the counts below and above blended as
    dvpp.surfaces.avl.count_blend says."""
    task = avl.GeometryTask(geom.name, (0, 0), geom, immersion, dict(geom.controls),
                            np.array([aoa]), np.array([sideslip]))
    d, wet, _ = avl.lattice_of(task)
    blend = avl.count_blend(wet)
    lattices = [(d, 1.0)] if blend is None else [(avl.lattice_of(task, blend[0])[0], 1 - blend[2]),
                                                 (avl.lattice_of(task, blend[1])[0], blend[2])]
    a, b = avl_angles(avl.node_water_dirs(geom, [aoa], [sideslip])[0, 0])
    f, m = np.zeros(3), np.zeros(3)
    for lat, weight in lattices:
        solver = new_solver(lat)
        solver.set_variable("alpha", a)
        solver.set_variable("beta", b)
        solver.execute_run()
        q_s = 0.5 * rho * speed ** 2 * lat["Sref"]
        cf = np.array(solver.get_avl_fort_arr("CASE_R", "CFTOT"))
        cm = np.array(solver.get_avl_fort_arr("CASE_R", "CMTOT")) * np.array(
            [lat["Bref"], lat["Cref"], lat["Bref"]])
        f += weight * q_s * avl_to_b(cf)
        m += weight * q_s * avl_to_b(cm)
    return f, m


def _table_loads(built, name, aoa, sideslip, immersion, speed):
    """(force, moment about the root) [N, N m] of element ``name`` from dvpp's loads."""
    app = [a.name for a in built.boat.appendages].index(name)
    e = built.elements.span("appendage")[0] + app
    x = appendage_state(built, app, speed, aoa, sideslip, immersion)
    scr = built.scratch()
    loads(0.0, x, built.control_base, built.model, scr, False, np.zeros(6))
    f, m = scr.elem[e, :3].copy(), scr.elem[e, 3:].copy()
    r = np.asarray(built.boat.appendages[app].root, float) - built.mass.cg_design
    return f, m - np.cross(r, f)


@pytest.fixture(scope="module")
def inviscid(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("avl_inviscid")
    boat_path = _inviscid_boat(tmp)
    jobs = build_avl_tables(boat_path, ["foil_starboard"], tmp / "tables",
                            cache_dir=tmp / "cache", axes=AXES)
    flying = boat_with_tables(boat_path, {"foil_starboard": jobs[0]["path"]}, tmp / "flying.yaml")
    boat = load_boat(flying)
    built = build_model(boat, SCENARIO)
    geom = avl.appendage_geometry(next(a for a in load_boat(boat_path).appendages
                                       if a.name == "foil_starboard"))
    return built, geom, jobs[0]["path"]


def test_table_nodes_are_avl_runs(inviscid):
    """At grid nodes the table holds AVL's numbers: the quadratic forms fitted from 7 runs
    per lattice ([AVL]: linear in the freestream) against one direct run per node, to 1e-6
    of the load (the table is written in float64; round-off only)."""
    built, geom, path = inviscid
    tab = read_table(path, "appendage")
    rho = built.boat.environment.water_density
    q = 0.5 * rho * SPEED ** 2
    for i, j, k in ((0, 0, 0), (4, 6, 2), (6, 1, 7)):
        aoa, ss, imm = AXES["aoa"][i], AXES["sideslip"][j], AXES["immersion"][k]
        f, m = _direct_avl(geom, aoa, ss, imm, rho, SPEED)
        c = tab.values[i, j, k]
        f_tab = q * tab.reference_area * c[:3]
        m_tab = q * tab.reference_area * tab.reference_length * c[3:]
        assert np.linalg.norm(f_tab - f) <= 1e-6 * np.linalg.norm(f)
        assert np.linalg.norm(m_tab - m) <= 1e-6 * np.linalg.norm(m)


@pytest.mark.parametrize("query", QUERIES, ids=[f"{a}deg-{b}deg-{c}m" for a, b, c in QUERIES])
def test_table_against_direct_optvl_off_grid(inviscid, query):
    """Off the grid, dvpp's multilinear interpolation of the table (through its loads
    function, at 20 m/s) against a direct optvl run: force and moment vectors within 1 % of
    their magnitude. What can fail: the axes (aoa, sideslip) in the element frame, the
    immersion's surface plane, the frames (AVL -> Rb), the coefficients' scaling, the
    reference point, and the grid (1 deg, 5 and 10 cm) being too coarse for the loads'
    curvature near the surface."""
    built, geom, _ = inviscid
    aoa, ss, imm = math.radians(query[0]), math.radians(query[1]), query[2]
    rho = built.boat.environment.water_density
    f_ref, m_ref = _direct_avl(geom, aoa, ss, imm, rho, SPEED)
    f, m = _table_loads(built, "foil_starboard", aoa, ss, imm, SPEED)
    ef = np.linalg.norm(f - f_ref) / np.linalg.norm(f_ref)
    em = np.linalg.norm(m - m_ref) / np.linalg.norm(m_ref)
    print(f"{query}: |F| {np.linalg.norm(f_ref) / 1e3:.2f} kN, error {100 * ef:.3f} %; "
          f"|M| {np.linalg.norm(m_ref) / 1e3:.2f} kN m, error {100 * em:.3f} %")
    assert ef < TOL and em < TOL


def test_profile_drag_is_the_section_polar(tmp_path):
    """The profile drag added to AVL's loads is the boat file's cd0 on the wetted area: with
    cd2 = 0 and no spray drag, the table minus the inviscid table at zero aoa and sideslip is
    cd0 q A q_p v_p summed over the wet panels (A the planform area of a panel's wet part,
    from its sections: the tip, 2.34 m^2, and the shaft's wet length; v_p the flow with its
    spanwise component removed, q_p its speed, as dvpp's lifting line applies the section
    drag), within 0.5 % (AVL's strip areas against the sections' trapezoids)."""
    data = yaml.safe_load(boat_with_tables(BOAT, {}, tmp_path / "copy.yaml").read_text())
    boat_a, boat_b = copy.deepcopy(data), copy.deepcopy(data)
    for d, cd0 in ((boat_a, 0.0), (boat_b, 0.01)):
        e = next(a for a in d["appendages"] if a["name"] == "foil_starboard")
        e["section"].update({"cd0": cd0, "cd2": 0.0})
        e["spray_drag_coefficient"] = 0.0
    axes = {"aoa": np.radians([0.0, 1.0]), "sideslip": np.radians([0.0, 1.0]),
            "immersion": np.array([1.0, 1.2])}
    tabs = []
    for name, d in (("a", boat_a), ("b", boat_b)):
        p = tmp_path / f"{name}.yaml"
        p.write_text(yaml.safe_dump(d, sort_keys=False))
        job = build_avl_tables(p, ["foil_starboard"], tmp_path / name, cache_dir=tmp_path / "c",
                               axes=axes)[0]
        tabs.append(read_table(job["path"], "appendage"))
    geom = avl.appendage_geometry(next(a for a in load_boat(tmp_path / "b.yaml").appendages
                                       if a.name == "foil_starboard"))
    task = avl.GeometryTask(geom.name, (0, 0), geom, 1.0, dict(geom.controls), axes["aoa"][:1],
                            axes["sideslip"][:1])
    _, wet, _ = avl.lattice_of(task)
    flow = avl.node_water_dirs(geom, [0.0], [0.0])[0, 0]
    expected = np.zeros(3)
    for p in wet:
        area = np.trapezoid([c for _, c in p.sections], [t for t, _ in p.sections])
        v_ip = flow - (flow @ p.span_dir) * p.span_dir  # the cross-flow principle
        expected += 0.01 * area * np.linalg.norm(v_ip) * v_ip
    drag = (tabs[1].values[0, 0, 0, :3] - tabs[0].values[0, 0, 0, :3]) * tabs[0].reference_area
    assert np.linalg.norm(drag - expected) < 0.005 * np.linalg.norm(expected)
    assert drag @ flow > 0.99 * np.linalg.norm(drag)  # a drag: along the flow


@pytest.mark.parametrize("name,lo,hi,aoa,tol", [("foil_starboard", 0.30, 0.65, 0.0, 0.05),
                                                ("rudder_central", 0.05, 0.20, 2.0, 0.10)])
def test_loads_follow_the_immersion_smoothly(name, lo, hi, aoa, tol):
    """A shaft or blade piercing the surface (ultime32's raked L-foil, rake 3.5 deg; the
    central T-rudder with its elevator 5-20 cm deep): the lift grows smoothly as it sinks,
    1 cm at a time, each step's increment within ``tol`` of the previous one (5 %; 10 % for
    the elevator near the surface, where the increments fall by 8 % per cm). Each of these
    failed before it was fixed: a lattice whose top section crosses the image plane (the
    shaft cut at its quarter chord, the leading edge 1.4 cm above the surface) jumped by
    +5 kN then -16 kN over two centimetres; two cosine-spaced vortices on the blade's 4 cm
    stub doubled the elevator's lift over 2 mm; the spanwise count stepping with the wet
    length moved a 1 cm increment by 11 %. The heave stiffness of a table is these
    increments."""
    geom = avl.appendage_geometry(next(a for a in load_boat(BOAT).appendages if a.name == name))
    fz = []
    for imm in np.arange(lo, hi + 0.005, 0.01):
        task = avl.GeometryTask(geom.name, (0, 0), geom, imm, dict(geom.controls),
                                np.radians([aoa]), np.radians([-5.0]))
        fz.append(avl.solve_geometry(task)[0][0, 0, 2])
    step = np.diff(fz)
    assert np.all(step > 0)
    assert np.all(np.abs(np.diff(step)) < tol * step[:-1])


def test_t_rudder_blade_deep_follows_the_immersion_smoothly():
    """The T-rudder's blade from 0.7 to 2.0 m wet (ultime32's starboard rudder; sideslip
    -5 deg is the blade's incidence): its side force grows smoothly, 5 cm at a time, each
    step's increment of the same sign and within 10 % of the previous (measured: within 4 %;
    the increments grow as the wet span's aspect ratio does). This failed before the junction
    fix (dvpp.surfaces.avl_geometry.snap_junctions): the blade, its quarter chord on the
    elevator's, ended 2-3 mm below the elevator's vortex sheet (AVL 3.x User Primer: the
    vortex sheet is the plane of the leading-edge line and x; the incidence tilts only the
    normals), and the table's side force changed sign at 1.0 m, with a thrust."""
    geom = avl.appendage_geometry(next(a for a in load_boat(BOAT).appendages
                                       if a.name == "rudder_starboard"))
    fy = []
    for imm in np.arange(0.7, 2.001, 0.05):
        task = avl.GeometryTask(geom.name, (0, 0), geom, imm, dict(geom.controls),
                                np.radians([0.0]), np.radians([-5.0]))
        fy.append(avl.solve_geometry(task)[0][0, 0, 1])
    step = np.diff(fy)
    assert np.all(step * step[0] > 0), np.round(fy, 4)
    assert np.all(np.abs(np.diff(step)) < 0.10 * np.abs(step[:-1])), np.round(step, 5)

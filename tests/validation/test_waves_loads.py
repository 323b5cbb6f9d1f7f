"""Waves on hulls and appendages: the calm-water identity, the hydrostatic (long-wave) limit and
the added-volume Froude-Krylov load against its closed form.

* No waves => the loads of the code before the waves, bit for bit, on 300 random states and
  controls of the demo boat (tests/data/calm_loads: a regression reference written by
  make_reference.py from the commit before the waves), and a sea at the start of its ramp-in
  gives the calm loads.
* Hydrostatic limit (thesis §II.5.3; any seakeeping text, e.g. Faltinsen 1990 §3.1: for
  wavelengths long against the hull the Froude-Krylov heave force tends to the change of
  hydrostatic buoyancy under the raised surface): a box under the crest of a 5 km wave has the
  buoyancy of the same box lowered by the amplitude in calm water (the added-volume method of
  a wall-sided box is exact there; tolerance 1e-3 for the hydrostatic table's interpolation).
* Closed form: the added-volume heave force on a wall-sided box of breadth B is
  rho g B int eta dx (thesis §II.5.3 with S_i = B dx), and its pitch moment
  rho g B int (x - x_G) eta dx; trapezoid over 21 stations (Delta x = L/20), error
  (k Delta x)^2 / 12 < 0.5 % for lambda = 2 L.
* Appendages in a very long wave (lambda = 20 km, so that the orbital flow is uniform over the
  boat to 1e-3): their loads and immersions equal the calm-water ones of the boat lowered by
  the crest height and moving through the water at its speed relative to the orbital velocity
  (eq. 60-62: immersion below the local surface, velocity relative to the local water).
"""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.config import load_boat
from dvpp.config.scenario_schema import ScenarioConfig
from dvpp.core import layout as L
from dvpp.core.loads import total_loads
from dvpp.simulation.model import build_model, calm_copy

REPO = Path(__file__).resolve().parents[2]
REF = REPO / "tests" / "data" / "calm_loads" / "calm_loads.npz"
G = 9.81
RHO = 1025.0


def _scenario(waves=None):
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text())
    if waves is not None:
        data["waves"] = waves
    return ScenarioConfig.model_validate(data)


def _loads(built, t, x, ctrl):
    scr = built.scratch()
    tau = np.zeros(6)
    total_loads(t, x, ctrl, built.model, scr, True, tau)
    n = len(built.element_names)
    return tau, scr.elem[:n].copy(), scr.diag[:n].copy()


@pytest.fixture(scope="module")
def demo():
    return load_boat(REPO / "boats" / "ultime32.yaml")


def _reference_design(demo):
    """The demo boat as the reference was written for (tests/data/calm_loads): issue 19's
    redesign faired the windage and set the elevators at 2 deg, deliberate design changes
    checked elsewhere (tests/validation/test_foiler_polars.py), and the lifting line's table
    over the wetted start was refined inside each strip (``immersion_nodes_per_strip``: 1 node a
    strip is the reference's table, bit for bit, as this test shows); the identity
    checked here is the code's, on the boat and wind of the reference."""
    windage = {"platform": (30.0, 0.7), "rig": (16.0, 0.9)}
    apps = []
    for a in demo.appendages:
        a = a.model_copy(update={"immersion_nodes_per_strip": 1})
        if a.kind == "t_rudder":
            a = a.model_copy(update={"elevator": a.elevator.model_copy(
                update={"incidence": math.radians(1.0)})})
        apps.append(a)
    return demo.model_copy(update={
        "appendages": apps,
        "windage": [w.model_copy(update=dict(zip(("area", "cd"), windage[w.name])))
                    for w in demo.windage]})


def test_calm_loads_bit_for_bit_as_before_the_waves(demo):
    ref = np.load(REF)
    # the reference predates the 2D+t hull lift (a deliberate model change, tested in
    # tests/unit/test_planing_hull.py): it is off here so that the comparison isolates the sea
    demo = _reference_design(demo)
    boat = demo.model_copy(update={"hulls": [h.model_copy(update={"dynamic_lift": "none"})
                                             for h in demo.hulls]})
    scenario = _scenario()
    # the reference's wind: the demo's TWA before the redesign moved it to 140 deg
    scenario = scenario.model_copy(update={"wind": scenario.wind.model_copy(
        update={"twa": math.radians(120.0)})})
    built = build_model(boat, scenario)
    assert built.model.wave_par[3] == 0.0
    for i in range(ref["x"].shape[0]):
        tau, elem, _ = _loads(built, ref["t"][i], ref["x"][i], ref["ctrl"][i])
        np.testing.assert_array_equal(tau, ref["tau"][i])
        np.testing.assert_array_equal(elem, ref["elem"][i])


def test_sea_at_start_of_ramp_gives_calm_loads(demo):
    ref = np.load(REF)
    waves = {"kind": "jonswap", "height": "2 m", "tp": "8 s", "direction": "150 deg",
             "spreading": 5, "components": 50, "seed": 3, "ramp": "10 s"}
    built = build_model(demo, _scenario(waves))
    calm = calm_copy(built)
    assert calm.model.wave_par[2] == 0 and built.model.wave_par[2] == 50
    for i in range(40):
        tau_w, elem_w, _ = _loads(built, 0.0, ref["x"][i], ref["ctrl"][i])
        tau_c, elem_c, _ = _loads(calm, 0.0, ref["x"][i], ref["ctrl"][i])
        np.testing.assert_allclose(tau_w, tau_c, rtol=1e-13, atol=1e-9)
        np.testing.assert_allclose(elem_w, elem_c, rtol=1e-13, atol=1e-9)


def _regular(amplitude, wavelength, direction_deg=180.0, depth=None):
    k = 2 * math.pi / wavelength
    period = 2 * math.pi / math.sqrt(G * k)
    w = {"kind": "regular", "amplitude": f"{amplitude} m", "period": f"{period!r} s",
         "direction": f"{direction_deg} deg", "ramp": "0 s"}
    if depth is not None:
        w["depth"] = f"{depth} m"
    return w


def _box_boat(tmp_path, n_stations=21, length=10.0, beam=2.0, depth=1.5):
    from tests.conftest import BOX_BOAT, ZERO_SAIL_CSV, box_offsets_csv

    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "box.csv").write_text(box_offsets_csv(length, beam, depth, n_stations))
    (tmp_path / "data" / "zero_sail.csv").write_text(ZERO_SAIL_CSV)
    (tmp_path / "boat.yaml").write_text(yaml.safe_dump(BOX_BOAT, sort_keys=False))
    return load_boat(tmp_path / "boat.yaml")


def _box_scenario(waves):
    return ScenarioConfig.model_validate({
        "name": "box", "wind": {"tws": "0 kn", "twa": "90 deg"}, "waves": waves,
        "dofs": {"locked": ["yaw"]}, "simulation": {"start": "state"}})


def test_box_long_wave_hydrostatic_limit(tmp_path):
    boat = _box_boat(tmp_path)
    amp = 0.25
    built = build_model(boat, _box_scenario(_regular(amp, 5000.0, 0.0)))
    calm = calm_copy(built)
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3 + 0.0  # box keel 0.6 m below the surface (CG 0.3 m above the keel)
    x[L.X0] = 0.0  # crest at x0 = 0, t = 0
    ctrl = built.control_base
    _, elem_w, _ = _loads(built, 0.0, x, ctrl)
    x_low = x.copy()
    x_low[L.Z0] -= amp
    _, elem_c, _ = _loads(calm, 0.0, x_low, ctrl)
    assert elem_w[0, 2] == pytest.approx(elem_c[0, 2], rel=1e-3)
    # and the layer itself is rho g L B A
    _, elem_0, _ = _loads(calm, 0.0, x, ctrl)
    assert elem_w[0, 2] - elem_0[0, 2] == pytest.approx(RHO * G * 10.0 * 2.0 * amp, rel=1e-3)


@pytest.mark.parametrize("phase_x", [0.0, 3.0, 7.5])
def test_box_added_volume_closed_form(tmp_path, phase_x):
    boat = _box_boat(tmp_path)
    amp, lam = 0.2, 20.0
    k = 2 * math.pi / lam
    built = build_model(boat, _box_scenario(_regular(amp, lam, 0.0)))
    calm = calm_copy(built)
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3
    x[L.X0] = phase_x
    ctrl = built.control_base
    _, elem_w, _ = _loads(built, 0.0, x, ctrl)
    _, elem_c, _ = _loads(calm, 0.0, x, ctrl)
    fk = elem_w[0] - elem_c[0]
    # box from x_b = -5 .. 5 m about the CG (CG at 5 m from the aft end), earth x = x0 + x_b
    xb = np.linspace(-5.0, 5.0, 200001)
    eta = amp * np.cos(k * (phase_x + xb))
    fz = RHO * G * 2.0 * np.trapezoid(eta, xb)
    my = -RHO * G * 2.0 * np.trapezoid(xb * eta, xb)  # M_y = z F_x - x F_z
    scale = RHO * G * 2.0 * 10.0 * amp
    assert fk[2] == pytest.approx(fz, abs=5e-3 * scale)
    assert fk[4] == pytest.approx(my, abs=5e-3 * scale * 5.0)
    assert abs(fk[0]) < 1e-9 * scale and abs(fk[1]) < 1e-9 * scale


def test_appendages_in_a_very_long_wave(demo):
    amp, lam = 0.3, 20000.0
    k = 2 * math.pi / lam
    omega = math.sqrt(G * k)
    built = build_model(demo, _scenario(_regular(amp, lam, 0.0)))  # waves along x0
    calm = calm_copy(built)
    n_hull = built.n_hull
    ctrl = built.control_base
    x = np.zeros(L.N_STATE)
    x[L.Z0] = 2.0  # flying: the hulls clear even of the crest
    x[L.U] = 15.0
    x[L.V] = 0.3
    x[L.PHI] = 0.05
    _, elem_w, diag_w = _loads(built, 0.0, x, ctrl)  # crest over the CG at t = 0
    # calm equivalent: lowered by the crest, moving at (v - u_wave) relative to the water
    r = np.eye(3)
    c, s = math.cos(x[L.PHI]), math.sin(x[L.PHI])
    r[1:, 1:] = [[c, -s], [s, c]]  # R_0b = Rx(phi)
    u_wave_b = r.T @ np.array([amp * omega, 0.0, 0.0])
    xc = x.copy()
    xc[L.Z0] -= amp
    xc[L.U:L.U + 3] -= u_wave_b
    _, elem_c, diag_c = _loads(calm, 0.0, xc, ctrl)
    app = slice(n_hull, n_hull + built.n_app)
    scale = np.abs(elem_c[app, :3]).max()
    np.testing.assert_allclose(elem_w[app], elem_c[app], atol=2e-3 * scale * 10.0)
    np.testing.assert_allclose(elem_w[app, :3], elem_c[app, :3], atol=1e-3 * scale)
    np.testing.assert_allclose(diag_w[app, 4], diag_c[app, 4], atol=2e-3)
    assert diag_c[app, 4].max() > 0.5  # the foils are in the water
    # the surface elevation diagnostic of the hulls is the crest
    np.testing.assert_allclose(diag_w[:n_hull, 4], amp, rtol=1e-3)


def _pressure_fk(boat, built, x, t):
    from dvpp.elements.hull_waves import hull_panels, pressure_loads
    from dvpp.elements.mass import mass_properties
    from dvpp.environment.waves import calm_sea

    cg = mass_properties(boat).cg_design
    c, a = hull_panels(boat.hulls[0], cg, n_x=60, n_z=150)
    fw, mw = pressure_loads(c, a, x, t, built.model.wave, built.model.wave_par)
    fc, mc = pressure_loads(c, a, x, t, *calm_sea())
    return fw - fc, mw - mc, fc


def test_pressure_integration_calm_buoyancy(tmp_path):
    """The panel integration of the hydrostatic pressure is the box's buoyancy rho g L B T
    (Archimedes; 0.5 % for the waterline cut of the panels)."""
    boat = _box_boat(tmp_path)
    built = build_model(boat, _box_scenario(_regular(0.1, 100.0, 0.0)))
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3  # draught 0.6 m
    _, _, fc = _pressure_fk(boat, built, x, 0.0)
    assert fc[2] == pytest.approx(RHO * G * 10.0 * 2.0 * 0.6, rel=5e-3)
    assert abs(fc[0]) < 1e-6 * fc[2] and abs(fc[1]) < 1e-6 * fc[2]


@pytest.mark.parametrize("lam, phase_x", [(2000.0, 0.0), (60.0, 0.0), (60.0, 12.0)])
def test_two_hull_fk_methods(tmp_path, lam, phase_x):
    """Added volumes (kernel) against pressure integration (elements.hull_waves) on a box of
    draught T = 0.6 m. Long waves: the same heave force and pitch moment (1 %, the panels'
    waterline cut). Shorter waves (lambda = 6 L): the pressure integration carries the decay of
    the dynamic pressure with depth that the added volumes leave out (Smith effect). On a
    wall-sided box only the bottom carries vertical pressure, rho g (T + eta e^{-k(T + eta)})
    with Wheeler stretching, so the heave-force ratio to the added-volume rho g B int eta dx
    lies between e^{-k(T + A)} and 1 (linear theory: e^{-kT}; Newman 1977 §6.17)."""
    boat = _box_boat(tmp_path)
    amp = 0.2
    k = 2 * math.pi / lam
    built = build_model(boat, _box_scenario(_regular(amp, lam, 0.0)))
    calm = calm_copy(built)
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3
    x[L.X0] = phase_x
    ctrl = built.control_base
    _, elem_w, _ = _loads(built, 0.0, x, ctrl)
    _, elem_c, _ = _loads(calm, 0.0, x, ctrl)
    fk_av = elem_w[0] - elem_c[0]
    f_p, m_p, _ = _pressure_fk(boat, built, x, 0.0)
    if lam > 1000.0:
        assert f_p[2] == pytest.approx(fk_av[2], rel=1e-2)
    else:
        ratio = f_p[2] / fk_av[2]
        assert math.exp(-k * (0.6 + amp)) * 0.99 < ratio < 1.0
        if phase_x != 0.0:  # (with the crest over the CG the pitch moment vanishes)
            assert 0.5 < m_p[1] / fk_av[4] < 1.0  # the same sign, reduced by the decay


@pytest.mark.parametrize("lam, direction, heel_deg", [(2000.0, 0.0, 0.0), (60.0, 0.0, 0.0),
                                                      (25.0, 150.0, 0.0), (25.0, 90.0, 8.0)])
def test_pressure_method_in_the_loads_loop(tmp_path, lam, direction, heel_deg):
    """``waves.froude_krylov: pressure`` in the time loop (dvpp.core.hull_waves.
    hull_pressure_loads, 40 x 30 panels per side) against the pressure integration of the
    Python reference tool on 60 x 150 panels (elements.hull_waves.pressure_loads, itself checked
    above against Archimedes, the long-wave hydrostatic limit and the Smith-effect bounds), in
    all 6 DOF, on the box at 0.6 m draught in head, oblique and beam seas, upright and heeled
    8 deg. Tolerance: 3 % of the largest force or moment component (the coarser panels' cut of
    the local waterline, half a 5 cm panel height along the waterline; measured: 0.4 % at most
    upright, 1.6 % on the heeled box's roll moment); both sum the same pressure, so a wrong
    sign, frame or lever in the kernel shows at 100 %."""
    boat = _box_boat(tmp_path)
    waves = dict(_regular(0.2, lam, direction), froude_krylov="pressure")
    built = build_model(boat, _box_scenario(waves))
    assert built.model.hull_par[0, L.H_FKM] == L.FKM_PRESSURE
    calm = calm_copy(built)
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3
    x[L.X0] = 3.0
    x[L.PHI] = math.radians(heel_deg)
    ctrl = built.control_base
    _, elem_w, _ = _loads(built, 0.7, x, ctrl)
    _, elem_c, _ = _loads(calm, 0.7, x, ctrl)
    fk_loop = elem_w[0] - elem_c[0]
    f_p, m_p, _ = _pressure_fk(boat, built, x, 0.7)
    ref = np.concatenate([f_p, m_p])
    f_scale = np.abs(ref[:3]).max()
    m_scale = np.abs(ref[3:]).max()
    print(f"lambda {lam} m, mu {direction} deg, heel {heel_deg}: loop {np.round(fk_loop, 1)}, "
          f"reference {np.round(ref, 1)}")
    np.testing.assert_allclose(fk_loop[:3], ref[:3], atol=0.03 * f_scale)
    np.testing.assert_allclose(fk_loop[3:], ref[3:], atol=0.03 * m_scale)
    assert f_scale > 1e3  # a wave load of some kN, so the comparison can fail


def test_pressure_method_is_not_the_added_volume_method(tmp_path):
    """In a 25 m wave on the 0.6 m-draught box the two methods differ by the decay of the
    dynamic pressure (e^{-kT} = 0.86) and the pressure method has a surge force the added
    volumes do not (the end caps): the scenario key really switches the method."""
    boat = _box_boat(tmp_path)
    x = np.zeros(L.N_STATE)
    x[L.Z0] = -0.3
    x[L.X0] = 3.0
    out = {}
    for method in ("added_volume", "pressure"):
        built = build_model(boat, _box_scenario(dict(_regular(0.2, 25.0, 0.0),
                                                     froude_krylov=method)))
        _, elem_w, _ = _loads(built, 0.0, x, built.control_base)
        _, elem_c, _ = _loads(calm_copy(built), 0.0, x, built.control_base)
        out[method] = elem_w[0] - elem_c[0]
    assert out["added_volume"][0] == 0.0 and abs(out["pressure"][0]) > 100.0
    assert abs(out["pressure"][2]) < 0.95 * abs(out["added_volume"][2])

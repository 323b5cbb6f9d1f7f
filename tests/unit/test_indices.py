"""dvpp.studies.indices: the interface, the iso-F_y solve, the lever arms, None rather than
NaN, the CLI, and Istab / the heel and leeway indices against finite differences of the full
loads at iso-F_y (the implicit-function derivative, an independent route to the same number).

Two finite-difference references on ultime32 at the demo trim:

* the implicit-function derivative: with F_y(z, heel, leeway) and F_z(...) the heading-frame
  total force of dvpp.core.loads.total_loads, holding F_y while z moves gives
  d(leeway)/dz = -F_y,z / F_y,lw and dF_z/dz |F_y = F_z,z + F_z,lw d(leeway)/dz, all partial
  derivatives by central differences (1e-5 m, 1e-6 rad), without any root solve; the indices
  computed with steps inside the loads' local smooth piece must give it;
* at the default (finite, documented) steps, the same differences written out with an
  independent secant solve of iso-F_y.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import newton
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.config import load_boat
from dvpp.core import layout as L
from dvpp.equilibrium.problem import SteadyProblem
from dvpp.run import indices_case, scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.state import z0_for_ride_height
from dvpp.studies.indices import (HEAVE_STEP, HEEL_STEP, INDEX_UNITS, PITCH_STEP, TrimProbe,
                                  heading_frame, static_indices)

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
TOY = REPO / "tests" / "data" / "toy_foiler" / "toy_foiler.yaml"
REQUIRED = ("vstab", "dmy_deta5", "istab_heave", "istab_heel_pos", "istab_heel_neg",
            "leeway_index_heave", "leeway_index_heel_pos", "leeway_index_heel_neg")
TRIM = dict(adjust="flat_for_ride_height", target="2.8 m", branch="flying")
runner = CliRunner()


@pytest.fixture(scope="module")
def ultime():
    """ultime32 at the demo trim: 20 kn TWA 120, flat for 2.8 m ride height, flying."""
    built, eq, ind = indices_case(BOAT, "20 kn", "120 deg", **TRIM)
    return built, eq, ind


def _strict_json(text):
    def refuse(name):
        raise ValueError(f"non-finite number {name} in JSON")
    return json.loads(text, parse_constant=refuse)


def test_keys_units_and_values(ultime):
    """Every required key, one unit per key, finite floats (None only where absent)."""
    _, _, ind = ultime
    assert set(REQUIRED) <= set(ind)
    assert set(ind) == set(INDEX_UNITS)
    for key, value in ind.items():
        assert value is None or (isinstance(value, float) and math.isfinite(value)), key
    for key in REQUIRED:
        assert ind[key] is not None, key


def test_probe_reproduces_the_trim(ultime):
    """The unperturbed probe state is the equilibrium's state, and its heading-frame force is
    balanced (F_y, F_z within the solver's residual of a 15 t boat)."""
    built, eq, _ = ultime
    probe = TrimProbe(built, eq)
    np.testing.assert_allclose(probe.state(), eq.state, rtol=0, atol=1e-12)
    fy, fz = probe.heading_force(probe.state())
    assert abs(fy) < 1e-6 and abs(fz) < 1e-6


def test_ultime32_signs(ultime):
    """The example boat is statically stable in pitch and heave (docs/models.md: stable flying
    state at this trim), and heeling to leeward buries the leeward foil: less leeway."""
    _, _, ind = ultime
    assert ind["vstab"] > 1.0
    assert ind["dmy_deta5"] < 0.0
    assert ind["istab_heave"] > 0.0
    assert ind["istab_heel_pos"] > 0.0 and ind["istab_heel_neg"] > 0.0
    assert ind["leeway_index_heave"] > 0.0  # rising loses shaft area: more leeway
    assert ind["leeway_index_heel_pos"] < 0.0 < ind["leeway_index_heel_neg"]


def test_lever_arms_eq76(ultime):
    """l_i = x_i + z_CE F_sx / (M g) with x_i aft of the CG; Vstab = l_r S_r / (l_f S_f)."""
    built, _, ind = ultime
    mg = built.model.body[L.B_MASS] * built.model.body[L.B_G]
    assert ind["cg_shift"] == pytest.approx(ind["z_ce"] * ind["sail_drive"] / mg, rel=1e-12)
    assert ind["sail_drive"] > 0.0 and ind["cg_shift"] > 0.0
    assert ind["lever_front"] == pytest.approx(ind["x_front"] - ind["cg_shift"], rel=1e-12)
    assert ind["lever_rear"] == pytest.approx(-ind["x_rear"] + ind["cg_shift"], rel=1e-12)
    assert ind["vstab"] == pytest.approx(ind["lever_rear"] * ind["area_rear"]
                                         / (ind["lever_front"] * ind["area_front"]), rel=1e-12)
    # the CE height of the drive lies between the sails' CE heights above the CG (main at
    # 15.5 m, gennaker at 14 m above the DWL, scaled down by the flat; CG 1.5 m up) and above 0
    assert 0.0 < ind["z_ce"] < 15.5


def test_front_surfaces_are_the_tip_rear_the_elevators(ultime):
    """ultime32 on port tack: the leeward (starboard) foil's tip forward, the central and the
    leeward rudders' elevators aft (the windward ones are raised)."""
    built, eq, ind = ultime
    par, strips = built.model.app_par, built.model.strip
    names = [a.name for a in built.boat.appendages]
    tip = names.index("foil_starboard")
    s0, n = int(par[tip, L.A_STRIP0]), int(par[tip, L.A_NSTRIP])
    tip_area = sum(strips[i, L.S_AREA] for i in range(s0, s0 + n)
                   if strips[i, L.S_ALONG] >= par[tip, L.A_L1])
    assert ind["area_front"] == pytest.approx(tip_area, rel=1e-9)  # fully wet tip
    assert 0.0 < ind["area_rear"] <= 2.0 * 0.35 + 1.6 * 0.315 + 1e-9


def _partials(probe, h_z=1e-5, h_a=1e-6):
    """Central differences of the heading-frame (F_y, F_z) in z, heel and leeway."""
    def f(dz=0.0, dheel=0.0, dlw=0.0):
        return np.array(probe.heading_force(probe.state(dz=dz, dheel=dheel,
                                                        leeway=probe.leeway0 + dlw)))
    d_z = (f(dz=h_z) - f(dz=-h_z)) / (2 * h_z)
    d_heel = (f(dheel=h_a) - f(dheel=-h_a)) / (2 * h_a)
    d_lw = (f(dlw=h_a) - f(dlw=-h_a)) / (2 * h_a)
    return d_z, d_heel, d_lw


def _implicit(d_p, d_lw):
    """(dF_z/dP at iso-F_y, d(leeway)/dP at iso-F_y) from the partials."""
    dlw = -d_p[0] / d_lw[0]
    return d_p[1] + d_lw[1] * dlw, dlw


def test_small_steps_give_the_implicit_derivative(ultime):
    """With steps inside the loads' local smooth piece (heave 1 mm, heel 1e-4 rad: the trim's
    F_z(z) slope is constant to 1e-6 within +-1 mm, docs/stability.md) the indices are the
    derivatives at iso-F_y of the implicit-function route; the heel index's mean of the
    positive and negative sides is the central difference. Tolerance 1e-4: the O(h^2)
    truncation of the central differences on these scales."""
    built, eq, _ = ultime
    probe = TrimProbe(built, eq)
    d_z, d_heel, d_lw = _partials(probe)
    ind = static_indices(built, eq, heave_step=1e-3, heel_step=1e-4)
    dfz, dlw = _implicit(d_z, d_lw)
    assert ind["istab_heave"] == pytest.approx(-dfz, rel=1e-4)
    assert ind["leeway_index_heave"] == pytest.approx(dlw, rel=1e-4)
    assert ind["istab_heave_fixed_leeway"] == pytest.approx(-d_z[1], rel=1e-4)
    dfz, dlw = _implicit(d_heel, d_lw)
    assert 0.5 * (ind["istab_heel_pos"] + ind["istab_heel_neg"]) == pytest.approx(dfz, rel=1e-4)
    assert 0.5 * (ind["leeway_index_heel_pos"] - ind["leeway_index_heel_neg"]) == \
        pytest.approx(dlw, rel=1e-4)


def _direct(probe, fy0, dz=0.0, dheel=0.0):
    """(leeway, F_z) at iso-F_y by a secant iteration from the trim's leeway (scipy newton,
    no bracket): a second, independent solve of the same condition."""
    def resid(lw):
        return probe.heading_force(probe.state(dz=dz, dheel=dheel, leeway=lw))[0] - fy0
    lw = newton(resid, probe.leeway0, x1=probe.leeway0 + 1e-3, tol=1e-14, maxiter=100)
    return lw, probe.heading_force(probe.state(dz=dz, dheel=dheel, leeway=lw))[1]


def test_default_steps_against_direct_differences(ultime):
    """The indices at their default steps (5 cm, 1 deg, 0.25 deg) against the same finite
    differences of the full loads written out here with a secant solve of iso-F_y: equal to
    1e-7 relative (the two solves' tolerances), and eq. 82's sigma applied as documented."""
    built, eq, ind = ultime
    probe = TrimProbe(built, eq)
    fy0, fz0 = probe.heading_force(probe.state())
    h, a = HEAVE_STEP, HEEL_STEP
    lw_up, fz_up = _direct(probe, fy0, dz=h)
    lw_dn, fz_dn = _direct(probe, fy0, dz=-h)
    assert ind["istab_heave"] == pytest.approx(-(fz_up - fz_dn) / (2 * h), rel=1e-7)
    assert ind["leeway_index_heave"] == pytest.approx((lw_up - lw_dn) / (2 * h), rel=1e-7)
    lw_p, fz_p = _direct(probe, fy0, dheel=a)
    lw_n, fz_n = _direct(probe, fy0, dheel=-a)
    assert ind["istab_heel_pos"] == pytest.approx((fz_p - fz0) / a, rel=1e-7)
    assert ind["istab_heel_neg"] == pytest.approx(-(fz_n - fz0) / a, rel=1e-7)
    assert ind["leeway_index_heel_pos"] == pytest.approx((lw_p - probe.leeway0) / a, rel=1e-7)
    assert ind["leeway_index_heel_neg"] == pytest.approx((lw_n - probe.leeway0) / a, rel=1e-7)
    m = [probe.loads(probe.state(dtrim=s))[4] for s in (PITCH_STEP, -PITCH_STEP)]
    assert ind["dmy_deta5"] == pytest.approx((m[0] - m[1]) / (2 * PITCH_STEP), rel=1e-12)
    assert (ind["heave_step"], ind["heel_step"], ind["pitch_step"]) == (h, a, PITCH_STEP)


def test_iso_side_force_restores_fy(ultime):
    """After a heave or heel displacement the solved leeway gives back the trim's F_y."""
    built, eq, _ = ultime
    probe = TrimProbe(built, eq)
    fy0, _ = probe.heading_force(probe.state())
    scale = built.model.body[L.B_MASS] * built.model.body[L.B_G]
    for kw in (dict(dz=0.05), dict(dz=-0.05), dict(dheel=0.02), dict(dheel=-0.02)):
        lw, _ = probe.iso_side_force(fy0, **kw)
        fy, _ = probe.heading_force(probe.state(leeway=lw, **kw))
        assert abs(fy - fy0) < 1e-9 * scale
        assert lw != probe.leeway0


def test_iso_side_force_none_when_impossible(ultime):
    """No leeway within the search gives a side force of 100 times the weight: (None, None)."""
    built, eq, _ = ultime
    probe = TrimProbe(built, eq)
    mg = built.model.body[L.B_MASS] * built.model.body[L.B_G]
    assert probe.iso_side_force(100.0 * mg, dz=0.01) == (None, None)


def test_heading_frame_makes_gravity_constant(ultime):
    """Ry(theta) Rx(phi) is a rotation, and takes the body-frame weight to (0, 0, -m g)."""
    built, _, _ = ultime
    rot = heading_frame(0.1, -0.05)
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-15)
    from dvpp.core.frames import rotation_matrix
    r_0b = rotation_matrix(0.1, -0.05, 0.3)
    gravity_b = -np.array([r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]])
    np.testing.assert_allclose(rot @ gravity_b, [0.0, 0.0, -1.0], atol=1e-15)


def test_mirror_tack_gives_the_same_indices(ultime):
    """ultime32 is symmetric: on starboard tack every index is the same (the heel and leeway
    signs follow the tack, docs/conventions.md); loose tolerance for the two solves."""
    _, _, port = ultime
    _, _, stbd = indices_case(BOAT, "20 kn", "120 deg", tack="starboard", **TRIM)
    for key in REQUIRED:
        assert stbd[key] == pytest.approx(port[key], rel=1e-5, abs=1e-9), key


def test_no_rear_surface_gives_none(tmp_path):
    """The toy foiler without its rear T-foil: Vstab does not exist (None, never NaN); the
    other indices are still numbers."""
    import yaml

    data = yaml.safe_load(TOY.read_text())
    data["appendages"] = [a for a in data["appendages"] if a["name"] != "rear"]
    (tmp_path / "data").mkdir()
    for f in (TOY.parent / "data").iterdir():
        (tmp_path / "data" / f.name).write_bytes(f.read_bytes())
    path = tmp_path / "front_only.yaml"
    path.write_text(yaml.safe_dump(data))
    boat = load_boat(path)
    scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                   "dofs": {"locked": ["surge", "sway", "roll", "yaw"]}})
    built = build_model(boat, scenario)
    problem = SteadyProblem(built)
    z0 = float(z0_for_ride_height(1.0, 0.0, 0.0, built.tack_sign, built.main_hull_points_b))
    eq = problem.finish(np.array([z0, 0.0]), dict(boat_speed=11.7, leeway=0.0, heel=0.0,
                                                 trim=0.0, z0=z0), 0)
    ind = static_indices(built, eq)
    assert ind["vstab"] is None and ind["lever_rear"] is None and ind["x_rear"] is None
    assert ind["area_rear"] == 0.0
    assert ind["area_front"] == pytest.approx(0.5, rel=1e-12)
    for key in ("dmy_deta5", "istab_heave", "istab_heel_pos", "istab_heel_neg"):
        assert isinstance(ind[key], float), key


@pytest.mark.parametrize("kw", [dict(heave_step=0.0), dict(heel_step=-0.01),
                                dict(pitch_step=float("nan")), dict(heave_step="5 cm")])
def test_bad_steps_raise_value_error(ultime, kw):
    built, eq, _ = ultime
    with pytest.raises(ValueError, match=next(iter(kw))):
        static_indices(built, eq, **kw)


def test_cli_json():
    """``dvpp indices ... --json``: strict JSON with the required keys, a units map and the
    equilibrium it was computed at."""
    res = runner.invoke(app, ["indices", str(BOAT), "--tws", "20kn", "--twa", "120deg",
                              "--adjust", "flat_for_ride_height", "--target", "2.8m",
                              "--branch", "flying", "--json"])
    assert res.exit_code == 0, res.output
    out = _strict_json(res.stdout)
    for key in REQUIRED:
        assert key in out and key in out["units"]
    assert out["units"]["istab_heave"] == "N/m"
    assert out["equilibrium"]["ride_height_m"] == pytest.approx(2.8, abs=1e-6)


def test_cli_table():
    res = runner.invoke(app, ["indices", str(BOAT), "--tws", "20kn", "--twa", "120deg",
                              "--adjust", "flat_for_ride_height", "--target", "2.8m",
                              "--branch", "flying", "--heel-step", "2deg"])
    assert res.exit_code == 0, res.output
    assert "Vstab" in res.stdout and "Istab heave" in res.stdout


@pytest.mark.parametrize("args, fragment", [
    (["--heel-step", "1m"], "--heel-step"),
    (["--heave-step", "-1cm"], "--heave-step: must be > 0"),
    (["--tws", "20"], "tws"),
])
def test_cli_bad_options_exit_2(args, fragment):
    base = {"--tws": "20kn", "--twa": "120deg"}
    for k, v in zip(args[::2], args[1::2]):
        base[k] = v
    flat = [x for kv in base.items() for x in kv]
    res = runner.invoke(app, ["indices", str(BOAT), *flat])
    assert res.exit_code == 2
    assert "Traceback" not in res.output
    assert fragment in res.stderr

"""Sail loads of dvpp.core.sail against the ORC VPP 2013 aero model and its coefficient tables.

References
----------
[ORC]     ORC VPP 2013 aero model as transcribed in ydeos/ydeos_aerodynamics (model.py,
          ImsAeroModelCoefficients), quoted in tests/data/orc_sail_coefficients/SOURCE.md (a
          verbatim subset of /work/shared/reference/06_sail_coefficients):
          C_L = flat Cl_max(AWA), C_D = Cd_p(AWA) + flat^2 Cl_max^2 A / (pi h_eff^2),
          CE-height twist (eq. 44) 1 - 0.203 (1 - flat) - 0.451 (1 - flat)(1 - fractionality),
          and the force resolution F_drive = L sin(AWA) - D cos(AWA),
          F_heel = L cos(AWA) + D sin(AWA) (lift normal to the apparent wind, drag along it).
[Models]  docs/models.md §5, the documented parts that are not in [ORC]:
          * heel: only the apparent-wind component in the plane normal to the mast drives the
            sail, AWA = atan2(-W_y, -W_x) and AWS = |(W_x, W_y)| in Rb (ORC's PHI_UP heel
            correction, eq. 43, is documented as left out). For a horizontal apparent wind of
            angle b and speed W on a boat heeled by phi (no trim), W_b = Rx(phi)^T W_0 gives
            the classical heeled-wind relations tan(AWA) = tan(b) cos(phi),
            AWS = W sqrt(cos^2 b + sin^2 b cos^2 phi);
          * reef: A = reef A_0, h_eff = sqrt(reef) h_eff0, CE height above the DWL times
            sqrt(reef);
          * apparent wind at the CE including the boat's rotation, W = R_0b^T w_0 - (v +
            omega ^ r_CE) (thesis eq. 1).

``sail_loads`` is called directly on one packed sail row with the [ORC] main (high) table. The
expected coefficients are the reference table interpolated here with numpy (in degrees; the
kernel interpolates the same nodes in radians), and the forces are the [ORC] resolution
evaluated here. Tolerance 1e-12 relative unless stated: the same arithmetic in another order.
The ORC tables are a rating VPP's model, not measurements: this checks that dvpp implements
that model, not the physics of sails.
"""

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.core.layout import (KIND_SAIL, LAW_NONE, N_SAIL_PAR, N_STATE, N_WIND_PAR, P, Q, R,
                              SL_AREA, SL_CFLAT, SL_CREEF, SL_FRAC, SL_HEFF, SL_KIND, SL_NTAB,
                              SL_X, SL_Z, SL_ZFOOT, U, V, W, W_LAW, W_ZREF, Z0)
from dvpp.core.model import SailData
from dvpp.core.sail import sail_loads

TESTS = Path(__file__).resolve().parents[1]
REPO = TESTS.parent
RHO_A = 1.225  # [kg/m^3]
AREA, HEFF = 40.0, 12.0  # [m^2], [m]
CE = np.array([0.5, 0.0, 7.0])  # full-hoist CE in Rb [m]
Z_DWL = -0.8  # design waterline in Rb [m]
FRACTIONALITY = 0.85


def reference_tables():
    """{sail: (awa_deg, Cl_max, Cd_p)} from the [ORC] subset."""
    rows = {}
    with open(TESTS / "data" / "orc_sail_coefficients" / "orc2013_ydeos_subset.csv") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["sail"], {}).setdefault(r["quantity"], []).append(
                (float(r["AWA_deg"]), float(r["value"])))
    out = {}
    for sail, q in rows.items():
        awa = [a for a, _ in q["Cl_max"]]
        assert awa == [a for a, _ in q["Cd_p"]]
        out[sail] = (np.array(awa), np.array([v for _, v in q["Cl_max"]]),
                     np.array([v for _, v in q["Cd_p"]]))
    return out


REF = reference_tables()
MAIN = REF["ORC2013_main_high"]


@pytest.mark.parametrize("boat_file,ref_name", [
    ("orc2013_main_high.csv", "ORC2013_main_high"),
    ("orc2013_jib_high.csv", "ORC2013_jib_high"),
    ("orc2013_asym_spinnaker_centreline.csv", "ORC2013_asym_spinnaker_centreline"),
    ("orc2013_code_zero.csv", "ORC2013_code_zero"),
])
def test_boat_sail_tables_are_the_orc2013_tables(boat_file, ref_name):
    """The example boats' coefficient files (boats/data) hold the [ORC] tables node for node
    (same AWA nodes, Cl = Cl_max, Cd = Cd_p, as printed to 3 decimals in the source)."""
    data = np.genfromtxt(REPO / "boats" / "data" / boat_file, delimiter=",", names=True)
    awa, cl, cd = REF[ref_name]
    np.testing.assert_array_equal(data["awa_deg"], awa)
    np.testing.assert_array_equal(data["cl"], cl)
    np.testing.assert_array_equal(data["cd"], cd)


def sail_row(fractionality=FRACTIONALITY):
    par = np.zeros((1, N_SAIL_PAR))
    par[0, SL_X:SL_Z + 1] = CE
    par[0, SL_AREA] = AREA
    par[0, SL_HEFF] = HEFF
    par[0, SL_FRAC] = fractionality
    par[0, SL_CFLAT], par[0, SL_CREEF] = 0, 1  # control channels 0 (flat) and 1 (reef)
    par[0, SL_NTAB] = len(MAIN[0])
    par[0, SL_KIND] = KIND_SAIL
    par[0, SL_ZFOOT] = Z_DWL
    awa, cl, cd = MAIN
    return par, np.radians(awa)[None, :], cl[None, :].copy(), cd[None, :].copy()


def run_sail(wind0, x=None, r_0b=None, flat=1.0, reef=1.0, fractionality=FRACTIONALITY):
    """Loads (6, Rb about the CG) and diagnostics (AWA, AWS, cl, cd) of the sail in the true
    wind ``wind0`` = (w_x0, w_y0) [m/s] (no gradient)."""
    par, awa, cl, cd = sail_row(fractionality)
    wind_par = np.zeros(N_WIND_PAR)
    wind_par[W_LAW] = LAW_NONE
    wind_par[W_ZREF] = 10.0
    x = np.zeros(N_STATE) if x is None else x
    r_0b = np.eye(3) if r_0b is None else r_0b
    tau, elem, diag = np.zeros(6), np.zeros((1, 6)), np.zeros((1, 4))
    sail_loads(0, x, r_0b, SailData(par, awa, cl, cd), wind_par, np.array([flat, reef]), RHO_A,
               wind0[0], wind0[1], True, tau, elem, diag, 0)
    np.testing.assert_array_equal(tau, elem[0])
    return elem[0], diag[0]


def wind_from_port(awa_deg, speed):
    """True wind in R0 (boat at rest, heading North) coming from ``awa_deg`` off the port bow."""
    b = math.radians(awa_deg)
    return (-speed * math.cos(b), -speed * math.sin(b))


def orc_forces(awa_deg, aws, cl, cd, area):
    """[ORC] resolution for wind from port: drive +xb, heel to leeward (-yb)."""
    b = math.radians(awa_deg)
    q = 0.5 * RHO_A * aws ** 2 * area
    return q * (cl * math.sin(b) - cd * math.cos(b)), -q * (cl * math.cos(b) + cd * math.sin(b))


def orc_coefficients(awa_deg, flat=1.0, area=AREA, heff=HEFF):
    awa, cl_max, cd_p = MAIN
    cl = flat * np.interp(awa_deg, awa, cl_max)
    return cl, np.interp(awa_deg, awa, cd_p) + cl ** 2 * area / (math.pi * heff ** 2)


# nodes of the main (high) table, points between nodes, and the clamped end
AWAS = [7.0, 12.0, 28.0, 60.0, 90.0, 120.0, 150.0, 10.0, 20.0, 45.0, 75.0, 105.0, 135.0, 170.0]


@pytest.mark.parametrize("awa_deg", AWAS)
def test_upright_coefficients_and_forces_are_the_orc_model(awa_deg):
    """Full sail (flat = reef = 1), upright: cl, cd = Cl_max, Cd_p + Cl_max^2 A / (pi h_eff^2)
    at the AWA (table nodes and linear between them), and the force is [ORC]'s drive / heel
    resolution at the CE (F_z = 0, moments r_CE ^ F). An induced-drag term with h_eff^2 and A
    swapped or missing, a lift on the wrong side of the wind or a table read in the wrong unit
    would each be off by more than 1 %."""
    aws = 9.0
    f, diag = run_sail(wind_from_port(awa_deg, aws))
    cl, cd = orc_coefficients(awa_deg)
    assert diag[0] == pytest.approx(math.radians(awa_deg), rel=1e-12)
    assert diag[1] == pytest.approx(aws, rel=1e-12)
    assert diag[2] == pytest.approx(cl, rel=1e-12)
    assert diag[3] == pytest.approx(cd, rel=1e-12)
    drive, side = orc_forces(awa_deg, aws, cl, cd, AREA)
    force = np.array([drive, side, 0.0])
    np.testing.assert_allclose(f[:3], force, rtol=1e-12, atol=1e-12 * np.abs(force).max())
    np.testing.assert_allclose(f[3:], np.cross(CE, force), rtol=1e-12,
                               atol=1e-12 * np.abs(np.cross(CE, force)).max())


def test_wind_from_starboard_mirrors_wind_from_port():
    """The table is read at |AWA|: the same wind from starboard gives the mirror force
    (drive unchanged, side force reversed) and a negative signed AWA."""
    fp, dp = run_sail(wind_from_port(40.0, 8.0))
    w = wind_from_port(40.0, 8.0)
    fs, ds = run_sail((w[0], -w[1]))
    assert fs[0] == pytest.approx(fp[0], rel=1e-14)
    assert fs[1] == pytest.approx(-fp[1], rel=1e-14)
    assert ds[0] == pytest.approx(-dp[0], rel=1e-14)
    assert ds[2:] == pytest.approx(dp[2:], rel=1e-14)


def ce_height_from_roll_moment(f):
    """z_CE in Rb: the sail force is horizontal and applied at (x_CE, 0, z_CE), M_x = -z F_y."""
    return -f[3] / f[1]


@pytest.mark.parametrize("flat", [1.0, 0.8, 0.5, 0.2])
@pytest.mark.parametrize("fractionality", [1.0, 0.85])
def test_flat_scales_lift_induced_drag_and_ce_height_as_orc(flat, fractionality):
    """[ORC]: C_L = flat Cl_max, C_D = Cd_p + flat^2 Cl_max^2 A / (pi h_eff^2) (the parasitic
    drag is not scaled: the fcdmult multiplier of flat is documented as left out), and the CE
    height above the DWL is multiplied by eq. 44's 1 - 0.203 (1 - flat) - 0.451 (1 - flat)
    (1 - fractionality) (e.g. 0.7665 at flat 0.5 with a 0.85 rig)."""
    awa_deg, aws = 35.0, 10.0
    f, diag = run_sail(wind_from_port(awa_deg, aws), flat=flat, fractionality=fractionality)
    cl, cd = orc_coefficients(awa_deg, flat=flat)
    assert diag[2] == pytest.approx(cl, rel=1e-12)
    assert diag[3] == pytest.approx(cd, rel=1e-12)
    drive, side = orc_forces(awa_deg, aws, cl, cd, AREA)
    np.testing.assert_allclose(f[:2], [drive, side], rtol=1e-12)
    twist = 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - fractionality)
    z_ce = Z_DWL + (CE[2] - Z_DWL) * twist
    assert ce_height_from_roll_moment(f) == pytest.approx(z_ce, rel=1e-12)


@pytest.mark.parametrize("reef", [1.0, 0.8, 0.5])
def test_reef_scales_area_effective_height_and_ce_height(reef):
    """[Models] §5: reef scales the area by reef, the effective height and the CE height above
    the DWL by sqrt(reef); A / h_eff^2, hence the coefficients, are unchanged and the force
    scales with reef. Combined with flat 0.7 (eq. 44 and sqrt(reef) multiply)."""
    awa_deg, aws, flat = 50.0, 7.0, 0.7
    f, diag = run_sail(wind_from_port(awa_deg, aws), flat=flat, reef=reef)
    cl, cd = orc_coefficients(awa_deg, flat=flat, area=reef * AREA, heff=math.sqrt(reef) * HEFF)
    cl_full, cd_full = orc_coefficients(awa_deg, flat=flat)
    assert (cl, cd) == pytest.approx((cl_full, cd_full), rel=1e-14)
    assert diag[2:4] == pytest.approx([cl, cd], rel=1e-12)  # columns 2-3 (layout: sail diag)
    drive, side = orc_forces(awa_deg, aws, cl, cd, reef * AREA)
    np.testing.assert_allclose(f[:2], [drive, side], rtol=1e-12)
    twist = 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - FRACTIONALITY)
    z_ce = Z_DWL + (CE[2] - Z_DWL) * twist * math.sqrt(reef)
    assert ce_height_from_roll_moment(f) == pytest.approx(z_ce, rel=1e-12)


def rx(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


@pytest.mark.parametrize("awa_deg", [30.0, 60.0, 110.0])
@pytest.mark.parametrize("heel_deg", [10.0, 25.0, 40.0])
def test_heel_gives_the_effective_wind_in_the_plane_normal_to_the_mast(awa_deg, heel_deg):
    """[Models] heel effect: a horizontal apparent wind of angle b on a boat heeled by phi
    (starboard down, to leeward) is seen at tan(AWA_eff) = tan(b) cos(phi) with speed
    W sqrt(cos^2 b + sin^2 b cos^2 phi); the coefficients are the table at AWA_eff (no PHI_UP
    correction) and the force lies in the (xb, yb) plane. At 25 deg heel and b = 30 deg the
    effective angle is 27.6 deg: an upright lookup would be 2.4 deg off (the main's Cl slope
    there is small, but cd and the resolution change by > 1 %)."""
    aws, phi = 9.0, math.radians(heel_deg)
    b = math.radians(awa_deg)
    f, diag = run_sail(wind_from_port(awa_deg, aws), r_0b=rx(phi))
    awa_eff = math.degrees(math.atan2(math.sin(b) * math.cos(phi), math.cos(b)))
    aws_eff = aws * math.sqrt(math.cos(b) ** 2 + (math.sin(b) * math.cos(phi)) ** 2)
    assert math.degrees(diag[0]) == pytest.approx(awa_eff, rel=1e-12)
    assert diag[1] == pytest.approx(aws_eff, rel=1e-12)
    cl, cd = orc_coefficients(awa_eff)
    assert diag[2:4] == pytest.approx([cl, cd], rel=1e-12)  # columns 2-3 (layout: sail diag)
    drive, side = orc_forces(awa_eff, aws_eff, cl, cd, AREA)
    np.testing.assert_allclose(f[:3], [drive, side, 0.0], rtol=1e-12, atol=1e-9)
    assert abs(awa_eff - awa_deg) > 0.25  # the heel matters in every case (least: 0.28 deg)


def test_apparent_wind_includes_the_boat_velocity_and_rotation_at_the_ce():
    """Thesis eq. 1 as in [Models]: W = w_0 - (v + omega ^ r_CE) at the (flat-scaled) CE. The
    sail loads with boat velocity and rates equal those of a boat at rest in the true wind
    w_0 - (v + omega ^ r_CE), which is evaluated here; the roll rate alone changes W_y by
    p z_CE (0.7 m/s for 0.1 rad/s at 7 m)."""
    x = np.zeros(N_STATE)
    x[U], x[V], x[W], x[P], x[Q], x[R] = 5.0, -0.3, 0.1, 0.1, -0.05, 0.02
    w0 = np.array([-3.0, -6.0, 0.0])
    flat = 0.8
    twist = 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - FRACTIONALITY)
    r_ce = np.array([CE[0], CE[1], Z_DWL + (CE[2] - Z_DWL) * twist])
    apparent = w0 - (x[U:W + 1] + np.cross(x[P:R + 1], r_ce))
    x[Z0] = 0.0
    moving, dm = run_sail(w0[:2], x=x, flat=flat)
    at_rest, dr = run_sail(apparent[:2], flat=flat)
    np.testing.assert_allclose(moving, at_rest, rtol=1e-12, atol=1e-12 * np.abs(at_rest).max())
    np.testing.assert_allclose(dm, dr, rtol=1e-12)


def test_sail_of_a_boat_file_through_the_packers(box_boat):
    """End to end through dvpp.config and dvpp.elements.sail: a box boat carrying the example
    boats' ORC main (high) table, 40 m^2, CE 8 m above the DWL, h_eff 12 m, fractionality 0.85,
    set at flat 0.6 and reef 0.8, in a 10 m/s true wind at rest. At the AWA and AWS the kernel
    reports, the coefficients are [ORC]'s with A = 0.8 x 40 m^2, h_eff = sqrt(0.8) x 12 m, the
    force is [ORC]'s resolution, and the CE (from the roll moment) is at
    z_DWL + 8 m x eq. 44 x sqrt(reef) in Rb, the DWL being the design frame's z = 0."""
    from dvpp.config.schema import ScenarioConfig
    from dvpp.core.loads import total_loads
    from dvpp.simulation.model import build_model

    flat, reef, frac = 0.6, 0.8, 0.85
    boat = box_boat(sails=[{
        "name": "main", "kind": "main", "area": "40 m^2", "ce": ["5 m", "0 m", "8 m"],
        "coefficients": str(REPO / "boats" / "data" / "orc2013_main_high.csv"),
        "effective_height": "12 m", "fractionality": frac, "flat": flat, "reef": reef}])
    scenario = ScenarioConfig.model_validate({"name": "beat", "dofs": {"locked": []},
                                              "wind": {"tws": "10 m/s", "twa": "50 deg"}})
    built = build_model(boat, scenario)
    x = np.zeros(N_STATE)
    x[Z0] = 3.0  # hull clear of the water; only the sail matters here
    scr = built.scratch()
    total_loads(-1.0, x, built.control_base, built.model, scr, True, np.zeros(6))
    e = built.element_names.index("main")
    f, diag = scr.elem[e], scr.diag[e]
    awa_deg, aws = math.degrees(abs(diag[0])), diag[1]
    assert awa_deg == pytest.approx(50.0, rel=1e-12)  # at rest the AWA is the TWA
    assert aws == pytest.approx(10.0, rel=1e-12)
    area, heff = reef * 40.0, math.sqrt(reef) * 12.0
    cl, cd = orc_coefficients(awa_deg, flat=flat, area=area, heff=heff)
    assert diag[2:4] == pytest.approx([cl, cd], rel=1e-12)  # columns 2-3 (layout: sail diag)
    drive, side = orc_forces(awa_deg, aws, cl, cd, area)
    if diag[0] < 0.0:  # wind from starboard: the side force is mirrored
        side = -side
    np.testing.assert_allclose(f[:3], [drive, side, 0.0], rtol=1e-12, atol=1e-9)
    twist = 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - frac)
    z_dwl = -built.mass.cg_design[2]
    assert ce_height_from_roll_moment(f) == pytest.approx(
        z_dwl + 8.0 * twist * math.sqrt(reef), rel=1e-12)

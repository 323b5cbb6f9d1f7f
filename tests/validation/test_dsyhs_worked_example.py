"""DSYHS regressions (dvpp.preprocess.dsyhs) against their sources.

Sources (tests/data/dsyhs/SOURCE.md):
* Keuning & Sonnenberg (1998), Delft report 1177: the upright Rr regression; the YD-40 worked
  example of Larsson & Eliasson (*Principles of Yacht Design*, p. 33 particulars) at Fn 0.35,
  Rr/(rho g Vc) = 0.006464, Rr = 495.96 N (rho 1025, g 9.81), recomputed by LBSailSim and the
  shared reference; heeled wetted area 24.7 m^2 at 13.6 deg (LBSailSim, K&S 1998 / Fossati
  Table 2.6).
* Gerritsma, Onnink & Versluis (1981): the DSYHS towing-tank data (UCI "Yacht Hydrodynamics").
"""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.preprocess import dsyhs

DATA = Path(__file__).resolve().parents[1] / "data" / "dsyhs"


def _yd40():
    ex = json.loads((DATA / "worked_example_YD40.json").read_text())
    lwl = ex["LWL_m"]
    return ex, dsyhs.HullParticulars(
        lwl=lwl, bwl=ex["BWL_m"], tc=ex["Tc_m"], vc=ex["Vc_m3"], cp=ex["Cp"], cm=ex["Cm"],
        lcb_fpp=0.535 * lwl, lcf_fpp=0.565 * lwl,  # the example's "0.535*LWL", "0.565*LWL"
        aw=ex["Aw_m2"], sc=ex["Sc_m2"])


def _csv_table(name, scale=1.0):
    with open(DATA / name) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    body = np.array([[float(v) for v in r] for r in rows[1:]])
    return body[:, 0], scale * body[:, 1:]


@pytest.mark.parametrize("name,fn,table,scale", [
    ("dsyhs_ks1998_upright_Rr_coeffs.csv", dsyhs._KS98_FN, dsyhs._KS98_A, 1.0),
    ("dsyhs_kk2008_upright_Rr_coeffs.csv", dsyhs._KK08_FN, dsyhs._KK08_A, 1.0),
    ("dsyhs_ks1998_heel20_deltaRr_coeffs_x1e3.csv", dsyhs._HEEL_FN, dsyhs._HEEL_U, 1e-3),
    ("dsyhs_ks1998_keel_Rr_coeffs.csv", dsyhs._KEEL_FN, dsyhs._KEEL_A, 1.0),
])
def test_coefficients_are_the_transcribed_tables(name, fn, table, scale):
    fn_ref, coeffs = _csv_table(name, scale)
    np.testing.assert_array_equal(fn, fn_ref)
    np.testing.assert_allclose(table, coeffs, rtol=0, atol=1e-15)


def test_other_coefficients_are_the_transcribed_ones():
    other = json.loads((DATA / "dsyhs_ks1998_other_coeffs.json").read_text())
    assert list(dsyhs._KEEL_CH) == other["keel_heel_delta"]["c"]
    ws = other["wetted_surface_heel"]
    np.testing.assert_array_equal(dsyhs._WS_PHI_DEG[1:], ws["phi_deg"])
    for j, key in enumerate(("s0", "s1", "s2", "s3")):
        np.testing.assert_array_equal(dsyhs._WS_S[j, 1:], ws[key])


def test_worked_example_upright_within_1_percent():
    # 1 %: the regression is an exact formula; the reference is its recomputation (0.006464)
    # so only rounding of the published inputs separates the two (the flagged a7 cell alone
    # would move it 0.9 %, see SOURCE.md).
    ex, h = _yd40()
    rr = dsyhs.rr_upright_ks1998(h, ex["Fn"])
    assert rr == pytest.approx(ex["Rr_over_rhogV_KS1998_recomputed"], rel=0.01)
    force = rr * 1025.0 * 9.81 * h.vc
    assert force == pytest.approx(ex["Rr_N_rho1025_g9.81"], rel=0.01)
    # the book's own 0.00692 (p. 78) is 7 % away for reasons the source does not explain
    assert abs(rr / ex["Larsson_book_value_quoted_by_LBSailSim"] - 1.0) < 0.08


def test_worked_example_wetted_areas_within_1_percent():
    ex, h = _yd40()
    ws = ex["wetted_surface"]
    est = dsyhs.wetted_area_estimate(h.lwl, h.bwl, h.tc, h.vc, h.cm)
    assert est == pytest.approx(ws["LBSailSim_formula (1.97+0.171 BWL/Tc)*sqrt(Vc LWL)*(0.65/Cm)^(1/3)"],
                                rel=1e-3)
    assert est == pytest.approx(ws["Larsson_pg33"], rel=0.01)
    # heeled canoe body at 13.6 deg: Sc(phi) = Sc0 (1 + 0.01 (s0 + s1 B/T + s2 (B/T)^2 + s3 Cm)),
    # linear in heel between the 10 and 15 deg columns as LBSailSim does.
    assert dsyhs.wetted_area_heel(h, 13.6) == pytest.approx(ws["heeled_13.6deg_LBSailSim"], rel=0.01)
    assert dsyhs.wetted_area_heel(h, 0.0) == h.sc


def test_worked_example_heeled_residuary():
    """Heeled Rr of the worked example: the 20 deg regression evaluated by hand from the table
    row at Fn 0.35 (u0..u5 of K&S 1998 Table, Fossati Table 2.7) and the 6 phi^1.7 scaling."""
    ex, h = _yd40()
    u = np.array([1.6433, -0.2144, -0.164, 0.0199, -0.054, -0.0268]) * 1e-3
    lcb = 100.0 * (0.5 - 0.535)  # -3.5 % LWL: aft of midship
    bt = h.bwl / h.tc
    d20 = u @ [1.0, h.lwl / h.bwl, bt, bt * bt, lcb, lcb * lcb]
    got20 = dsyhs.delta_rr_heel_ks1998(h, ex["Fn"], math.radians(20.0))
    assert got20 == pytest.approx(d20 * 6.0 * math.radians(20.0) ** 1.7, rel=1e-9)
    # 6 (20 deg)^1.7 = 1.0025 (the scaling is normalised at 20 deg) and 10 deg gives 0.31 of it
    assert got20 == pytest.approx(d20, rel=3e-3)
    got10 = dsyhs.delta_rr_heel_ks1998(h, ex["Fn"], math.radians(10.0))
    assert got10 / got20 == pytest.approx(0.5 ** 1.7, rel=1e-9)
    # physically: heeling a beamy yacht at Fn 0.35 adds resistance, a few % of the upright Rr
    rr0 = dsyhs.rr_upright_ks1998(h, ex["Fn"])
    assert 0.02 < got20 / rr0 < 0.2


def test_residuary_table_for_a_dvpp_hull():
    ex, h = _yd40()
    fn, rr = dsyhs.residuary_table(h, heel_deg=(0.0, 20.0))
    assert fn[0] == 0.0 and rr[0, 0] == 0.0
    i = int(np.argmin(abs(fn - 0.35)))
    assert rr[0, i] == pytest.approx(ex["Rr_over_rhogV_KS1998_recomputed"], rel=0.01)
    assert rr[1, i] > rr[0, i]
    assert np.all(rr >= 0.0)
    assert np.all(np.diff(rr[0][fn >= 0.2]) > 0)  # the hump rises monotonically to Fn 0.6
    with pytest.raises(ValueError):
        dsyhs.residuary_table(h, froude=[0.0, 0.7])


def test_ittc57_line():
    # ITTC 1957: Cf = 0.075 / (log10 Re - 2)^2; at Re = 1e7 exactly 0.075/25 = 0.003
    assert dsyhs.ittc57_cf(10.0, 1.19, nu=1.19e-6) == pytest.approx(0.003, rel=1e-12)
    r = dsyhs.friction_resistance(3.0, 25.0, 7.0, form_factor=0.1)
    cf = 0.075 / (math.log10(3.0 * 7.0 / dsyhs.NU_SEA) - 2.0) ** 2
    assert r == pytest.approx(0.5 * 1025.0 * 9.0 * 25.0 * cf * 1.1, rel=1e-12)


def _tank_errors(model):
    """Relative errors of a regression against the DSYHS tank data, by Fn.

    The UCI data give LCB, Cp, L/Vc^(1/3), B/T, L/B; the other inputs of the regressions are
    assumptions stated here (not fitted to the data): Cm 0.65 (DSYHS series 1, Gerritsma et al.
    1981), waterplane coefficient 0.70, LCF 1 % LWL aft of LCB (typical yacht forms, Larsson &
    Eliasson ch. 3), Sc from the DSYHS estimate (Larsson & Eliasson eq. 5.1).
    """
    with open(DATA / "yacht_hydrodynamics.csv") as f:
        rows = [[float(v) for v in r.values()] for r in csv.DictReader(f)]
    rows = rows[:4 * 14] + rows[5 * 14:]  # drop hull #5 (a copy of hull #4's Rr column)
    fn_lo = {"ks1998": 0.10, "kk2008": 0.15}[model]
    f = {"ks1998": dsyhs.rr_upright_ks1998, "kk2008": dsyhs.rr_upright_kk2008}[model]
    out = {}
    for lcb, cp, lvr, bt, lb, fn, rr in rows:
        if fn < fn_lo:
            continue
        lwl = 10.0
        bwl, vc = lwl / lb, (lwl / lvr) ** 3
        tc = bwl / bt
        lcb_fpp = (0.5 - lcb / 100.0) * lwl
        h = dsyhs.HullParticulars(lwl=lwl, bwl=bwl, tc=tc, vc=vc, cp=cp, cm=0.65,
                                  lcb_fpp=lcb_fpp, lcf_fpp=lcb_fpp + 0.01 * lwl,
                                  aw=0.70 * lwl * bwl,
                                  sc=dsyhs.wetted_area_estimate(lwl, bwl, tc, vc, 0.65))
        out.setdefault(fn, []).append((1000.0 * f(h, fn), rr))
    return {fn: np.array(v) for fn, v in out.items()}


@pytest.mark.parametrize("model", ["ks1998", "kk2008"])
def test_regression_against_dsyhs_tank_data(model):
    """Stated accuracy (shared reference 04/05 SOURCE.md): the regressions reproduce the tank
    data to roughly 10-20 % at Fn >= 0.25, where the residuary resistance matters. Measured here
    (21 hulls, KS1998 / KK2008 alike): mean |error| 7-18 % per Fn over 0.325-0.45, 21-35 % at
    0.25-0.30, the regressions under-predicting (mean error -1 to -35 %), worse below where Rr/(rho g Vc) is under 1e-3 and its relative error is
    meaningless for a VPP. Limits: 20 % mean per Fn above 0.325, 40 % at 0.25-0.30, and the
    predicted curve must follow the measured one (correlation over all hulls and Fn >= 0.25)."""
    errs = _tank_errors(model)
    pred_all, meas_all = [], []
    for fn, pm in sorted(errs.items()):
        rel = (pm[:, 0] - pm[:, 1]) / pm[:, 1]
        if fn >= 0.325 - 1e-9:
            assert np.mean(np.abs(rel)) < 0.20, (fn, np.mean(np.abs(rel)))
        elif fn >= 0.25 - 1e-9:
            assert np.mean(np.abs(rel)) < 0.40, (fn, np.mean(np.abs(rel)))
        if fn >= 0.25 - 1e-9:
            pred_all.append(pm[:, 0])
            meas_all.append(pm[:, 1])
    r = np.corrcoef(np.concatenate(pred_all), np.concatenate(meas_all))[0, 1]
    assert r > 0.97

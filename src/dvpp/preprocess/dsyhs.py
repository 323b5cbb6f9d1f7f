"""Delft Systematic Yacht Hull Series (DSYHS) resistance regressions and the ITTC-57 friction line.

Pure numpy, SI units (m, m^2, m^3, kg, N, m/s); angles in radians unless a name ends in ``_deg``.

Models (coefficient tables below, transcribed in shared/reference/05_dsyhs_regression, copied in
tests/data/dsyhs/ with their SOURCE note):

* **KS1998 upright** bare-hull residuary resistance, Keuning & Sonnenberg (1998) "Approximation
  of the hydrodynamic forces on a sailing yacht based on the DSYHS", Delft report 1177, §3.1.1
  (Larsson & Eliasson, *Principles of Yacht Design*, eq. 5.10):

      Rrh/(rho g Vc) = a0 + (Vc^(1/3)/LWL) (a1 LCBfpp/LWL + a2 Cp + a3 Vc^(2/3)/Aw
                       + a4 BWL/LWL + a5 Vc^(2/3)/Sc + a6 LCBfpp/LCFfpp
                       + a7 (LCBfpp/LWL)^2 + a8 Cp^2),              Fn 0.10-0.60

* **KK2008 upright**, Keuning & Katgert (2008) "A bare hull resistance prediction method
  derived from the results of the DSYHS extended to higher speeds" (Fossati, *Aero-hydrodynamics
  and the performance of sailing yachts*, Table 2.5; python-vpp ``dat/wr.dat``):

      Rrh/(rho g Vc) = a0 + (Vc^(1/3)/LWL) (a1 LCBfpp/LWL + a2 Cp + a3 Vc^(2/3)/Aw
                       + a4 BWL/LWL + a5 LCBfpp/LCFfpp + a6 BWL/Tc + a7 Cm),   Fn 0.15-0.75

* **KS1998 heel**: the change of the hull's residuary resistance at 20 deg of heel (Fossati
  Table 2.7, python-vpp ``dat/ut.dat``), scaled with heel as in K&S 1998 / the ORC VPP:

      dRrh20/(rho g Vc) = 1e-3 (u0 + u1 LWL/BWL + u2 BWL/Tc + u3 (BWL/Tc)^2 + u4 LCB + u5 LCB^2)
      dRrh(phi) = dRrh20 * 6 phi^1.7   (phi [rad]; 6 (20 deg)^1.7 = 1.00),  Fn 0.25-0.55

  LCB here is the centre of buoyancy in % of LWL from midship (positive forward), the convention
  of the DSYHS tables (Gerritsma et al. 1981, the UCI data); the C++ transcription's XFB/LWL
  reading is flagged there as doubtful. Both give a ~0.6e-3 dRrh20/(rho g Vc) for the YD-40.

* **KS1998 keel** residuary resistance and its heel increment:

      Rrk/(rho g Vk) = A0 + A1 T/BWL + A2 (T - Zcbk)/Vk^(1/3) + A3 Vc/Vk,      Fn 0-0.60
      dRrk(phi) = rho g Vk Ch Fn^2 phi,  Ch = c0 Tc/T + c1 BWL/Tc + c2 BWL/T + c3 LWL/Vc^(1/3)

* **Heeled wetted surface** Sc(phi) = Sc0 (1 + 0.01 (s0 + s1 BWL/Tc + s2 (BWL/Tc)^2 + s3 Cm))
  (Fossati Table 2.6), phi 0-35 deg, linear in phi between the tabulated columns.

* **ITTC-57** friction line Cf = 0.075/(log10 Re - 2)^2, DSYHS practice Re = V 0.7 LWL / nu for
  the canoe body, Re on the mean chord for an appendage; R_f = 1/2 rho V^2 S Cf (1 + k).

Between the tabulated Froude numbers each coefficient is interpolated linearly (the regression
is exact at the tabulated Fn, where the papers give it); outside a model's range the functions
raise unless ``extrapolate`` asks for the end value (clamped coefficients).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "HullParticulars",
    "KeelParticulars",
    "RHO_SEA",
    "G",
    "NU_SEA",
    "rr_upright_ks1998",
    "rr_upright_kk2008",
    "delta_rr_heel_ks1998",
    "rr_keel_ks1998",
    "delta_rr_keel_heel_ks1998",
    "wetted_area_heel",
    "wetted_area_estimate",
    "ittc57_cf",
    "friction_resistance",
    "residuary_table",
]

RHO_SEA = 1025.0  # [kg/m^3] sea water (the worked example's density)
G = 9.81  # [m/s^2] (the worked example's gravity)
NU_SEA = 1.19e-6  # [m^2/s] sea water at 15 C (ITTC 2011 fresh/sea-water tables: 1.1892e-6)

# --- Keuning & Sonnenberg 1998 upright, a0..a8 (Fn 0.10-0.60). a7 at Fn 0.35 is 0.0223 (the C++
# VPP and LBSailSim; the Python copies print 0.0233, see SOURCE.md).
_KS98_FN = np.array([0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60])
_KS98_A = np.array([
    [-0.0014, 0.0403, 0.047, -0.0227, -0.0119, 0.0061, -0.0086, -0.0307, -0.0553],
    [0.0004, -0.1808, 0.1793, -0.0004, 0.0097, 0.0118, -0.0055, 0.1721, -0.1728],
    [0.0014, -0.1071, 0.0637, 0.009, 0.0153, 0.0011, 0.0012, 0.1021, -0.0648],
    [0.0027, 0.0463, -0.1263, 0.015, 0.0274, -0.0299, 0.011, -0.0595, 0.122],
    [0.0056, -0.8005, 0.4891, 0.0269, 0.0519, -0.0313, 0.0292, 0.7314, -0.3619],
    [0.0032, -0.1011, -0.0813, -0.0382, 0.032, -0.1481, 0.0837, 0.0223, 0.1587],
    [-0.0064, 2.3095, -1.5152, 0.0751, -0.0858, -0.5349, 0.1715, -2.455, 1.1865],
    [-0.0171, 3.4017, -1.9862, 0.3242, -0.145, -0.8043, 0.2952, -3.5284, 1.3575],
    [-0.0201, 7.1576, -6.3304, 0.5829, 0.163, -0.3966, 0.5023, -7.1579, 5.2534],
    [0.0495, 1.5618, -6.0661, 0.8641, 1.1702, 1.761, 0.9176, -2.1191, 5.4281],
    [0.0808, -5.3233, -1.1513, 0.9663, 1.6084, 2.7459, 0.8491, 4.7129, 1.1089],
])

# --- Keuning & Katgert 2008 upright, a0..a7 (Fn 0.15-0.75)
_KK08_FN = np.array([0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75])
_KK08_A = np.array([
    [-0.0005, 0.0023, -0.0086, -0.0015, 0.0061, 0.001, 0.0001, 0.0052],
    [-0.0003, 0.0059, -0.0064, 0.007, 0.0014, 0.0013, 0.0005, -0.002],
    [-0.0002, -0.0156, 0.0031, -0.0021, -0.007, 0.0148, 0.001, -0.0043],
    [-0.0009, 0.0016, 0.0337, -0.0285, -0.0367, 0.0218, 0.0015, -0.0172],
    [-0.0026, -0.0567, 0.0446, -0.1091, -0.0707, 0.0914, 0.0021, -0.0078],
    [-0.0064, -0.4034, -0.125, 0.0273, -0.1341, 0.3578, 0.0045, 0.1115],
    [-0.0218, -0.5261, -0.2945, 0.2485, -0.2428, 0.6293, 0.0081, 0.2086],
    [-0.0388, -0.5986, -0.3038, 0.6033, -0.043, 0.8332, 0.0106, 0.1336],
    [-0.0347, -0.4764, -0.2361, 0.8726, 0.4219, 0.899, 0.0096, -0.2272],
    [-0.0361, 0.0037, -0.296, 0.9661, 0.6123, 0.7534, 0.01, -0.3352],
    [0.0008, 0.3728, -0.3667, 1.3957, 1.0343, 0.323, 0.0072, -0.4632],
    [0.0108, -0.1238, -0.2026, 1.1282, 1.1836, 0.4973, 0.0038, -0.4477],
    [0.1023, 0.7726, 0.504, 1.7867, 2.1934, -1.5479, -0.0115, -0.0977],
])

# --- K&S 1998 change of Rr at 20 deg heel, u0..u5 (x 1e-3), Fn 0.25-0.55
_HEEL_FN = np.array([0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55])
_HEEL_U = 1e-3 * np.array([
    [-0.0268, -0.0014, -0.0057, 0.0016, -0.007, -0.0017],
    [0.6628, -0.0632, -0.0699, 0.0069, 0.0459, -0.0004],
    [1.6433, -0.2144, -0.164, 0.0199, -0.054, -0.0268],
    [-0.8659, -0.0354, 0.2226, 0.0188, -0.58, -0.1133],
    [-3.2715, 0.1372, 0.5547, 0.0268, -1.0064, -0.2026],
    [-0.1976, -0.148, -0.6593, 0.1862, -0.7489, -0.1648],
    [1.5873, -0.3749, -0.7105, 0.2146, -0.4818, -0.1174],
])

# --- K&S 1998 keel residuary, A0..A3 (Fn 0-0.60)
_KEEL_FN = np.array([0.0, 0.10, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60])
_KEEL_A = np.array([
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [-0.00104, 0.00172, 0.00117, -8e-05],
    [-0.0055, 0.00597, 0.0039, -9e-05],
    [-0.0111, 0.01421, 0.00069, 0.00021],
    [-0.00713, 0.02632, -0.00232, 0.00039],
    [-0.03581, 0.08649, 0.00999, 0.00017],
    [-0.0047, 0.11592, -0.00064, 0.00035],
    [0.00553, 0.07371, 0.05991, -0.00114],
    [0.04822, 0.0066, 0.07048, -0.00035],
    [0.01021, 0.14173, 0.06409, -0.00192],
])
_KEEL_CH = (-3.5837, -0.0518, 0.5958, 0.2055)

# --- heeled wetted surface s0..s3 vs heel [deg] (0 deg column: no change)
_WS_PHI_DEG = np.array([0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0])
_WS_S = np.array([
    [0.0, -4.112, -4.522, -3.291, 1.85, 6.51, 12.334, 14.648],
    [0.0, 0.054, -0.132, -0.389, -1.2, -2.305, -3.911, -5.182],
    [0.0, -0.027, -0.077, -0.118, -0.109, -0.066, 0.024, 0.102],
    [0.0, 6.329, 8.738, 8.949, 5.364, 3.443, 1.767, 3.497],
])


@dataclass(frozen=True)
class HullParticulars:
    """Canoe-body particulars (upright, at rest).

    lwl, bwl, tc [m]: waterline length, waterline beam, canoe-body draught; vc [m^3] canoe-body
    displaced volume; cp, cm [-] prismatic and midship-section coefficients; lcb_fpp, lcf_fpp [m]
    centres of buoyancy and flotation aft of the forward perpendicular (the bow's waterline
    ending); aw [m^2] waterplane area; sc [m^2] canoe-body wetted area.
    """

    lwl: float
    bwl: float
    tc: float
    vc: float
    cp: float
    cm: float
    lcb_fpp: float
    lcf_fpp: float
    aw: float
    sc: float

    @property
    def lcb_pct_midship(self) -> float:
        """LCB in % of LWL from midship, positive forward (DSYHS / UCI convention) [-]."""
        return 100.0 * (0.5 - self.lcb_fpp / self.lwl)


@dataclass(frozen=True)
class KeelParticulars:
    """Keel (fin) particulars: t_total [m] total draught of the yacht (canoe body + keel),
    vk [m^3] keel volume, zcbk [m] depth of the keel's centre of buoyancy below the waterline
    (positive down)."""

    t_total: float
    vk: float
    zcbk: float


def _coeffs(fn_table, table, fn, extrapolate, model):
    fn = np.asarray(fn, dtype=np.float64)
    lo, hi = fn_table[0], fn_table[-1]
    if not extrapolate and (np.any(fn < lo - 1e-12) or np.any(fn > hi + 1e-12)):
        raise ValueError(f"{model}: Froude number outside its range {lo:g}-{hi:g} (got {fn})")
    f = np.clip(fn, lo, hi)
    cols = [np.interp(f, fn_table, table[:, j]) for j in range(table.shape[1])]
    return cols


def rr_upright_ks1998(h: HullParticulars, fn, extrapolate=False):
    """Keuning & Sonnenberg 1998 upright bare-hull residuary resistance Rrh/(rho g Vc) [-] at
    Froude number(s) ``fn`` = V/sqrt(g LWL) [-] (range 0.10-0.60)."""
    a = _coeffs(_KS98_FN, _KS98_A, fn, extrapolate, "KS1998 upright")
    lcb = h.lcb_fpp / h.lwl
    v13, v23 = h.vc ** (1.0 / 3.0), h.vc ** (2.0 / 3.0)
    s = (a[1] * lcb + a[2] * h.cp + a[3] * v23 / h.aw + a[4] * h.bwl / h.lwl
         + a[5] * v23 / h.sc + a[6] * h.lcb_fpp / h.lcf_fpp + a[7] * lcb * lcb
         + a[8] * h.cp * h.cp)
    return a[0] + v13 / h.lwl * s


def rr_upright_kk2008(h: HullParticulars, fn, extrapolate=False):
    """Keuning & Katgert 2008 upright bare-hull residuary resistance Rrh/(rho g Vc) [-] at
    Froude number(s) ``fn`` [-] (range 0.15-0.75)."""
    a = _coeffs(_KK08_FN, _KK08_A, fn, extrapolate, "KK2008 upright")
    lcb = h.lcb_fpp / h.lwl
    v13, v23 = h.vc ** (1.0 / 3.0), h.vc ** (2.0 / 3.0)
    s = (a[1] * lcb + a[2] * h.cp + a[3] * v23 / h.aw + a[4] * h.bwl / h.lwl
         + a[5] * h.lcb_fpp / h.lcf_fpp + a[6] * h.bwl / h.tc + a[7] * h.cm)
    return a[0] + v13 / h.lwl * s


def delta_rr_heel_ks1998(h: HullParticulars, fn, phi, extrapolate=False):
    """Change of the bare hull's residuary resistance with heel, dRrh(phi)/(rho g Vc) [-]
    (K&S 1998): the 20 deg regression scaled by 6 phi^1.7, ``phi`` [rad] (|phi| is used).
    Range Fn 0.25-0.55; below Fn 0.25 ``extrapolate`` holds the Fn 0.25 coefficients, where the
    increment is ~1e-5 (negligible)."""
    u = _coeffs(_HEEL_FN, _HEEL_U, fn, extrapolate, "KS1998 heel")
    lb, bt, lcb = h.lwl / h.bwl, h.bwl / h.tc, h.lcb_pct_midship
    d20 = u[0] + u[1] * lb + u[2] * bt + u[3] * bt * bt + u[4] * lcb + u[5] * lcb * lcb
    return d20 * 6.0 * np.abs(np.asarray(phi, dtype=np.float64)) ** 1.7


def rr_keel_ks1998(h: HullParticulars, k: KeelParticulars, fn, extrapolate=False):
    """Keel residuary resistance Rrk/(rho g Vk) [-] (K&S 1998), Froude number on LWL [-]
    (range 0-0.60)."""
    a = _coeffs(_KEEL_FN, _KEEL_A, fn, extrapolate, "KS1998 keel")
    return (a[0] + a[1] * k.t_total / h.bwl + a[2] * (k.t_total - k.zcbk) / k.vk ** (1.0 / 3.0)
            + a[3] * h.vc / k.vk)


def delta_rr_keel_heel_ks1998(h: HullParticulars, k: KeelParticulars, fn, phi):
    """Heel increment of the keel's residuary resistance dRrk(phi)/(rho g Vk) [-] (K&S 1998):
    Ch Fn^2 phi, ``phi`` [rad] (|phi| is used)."""
    c0, c1, c2, c3 = _KEEL_CH
    t = k.t_total
    ch = c0 * h.tc / t + c1 * h.bwl / h.tc + c2 * h.bwl / t + c3 * h.lwl / h.vc ** (1.0 / 3.0)
    fn = np.asarray(fn, dtype=np.float64)
    return ch * fn * fn * np.abs(np.asarray(phi, dtype=np.float64))


def wetted_area_heel(h: HullParticulars, phi_deg):
    """Canoe-body wetted area at heel ``phi_deg`` [deg] (0-35), [m^2] (K&S 1998 / Fossati
    Table 2.6); the coefficients are interpolated linearly in heel."""
    phi = np.abs(np.asarray(phi_deg, dtype=np.float64))
    if np.any(phi > _WS_PHI_DEG[-1] + 1e-9):
        raise ValueError("wetted_area_heel: heel beyond 35 deg")
    s = [np.interp(phi, _WS_PHI_DEG, _WS_S[j]) for j in range(4)]
    bt = h.bwl / h.tc
    return h.sc * (1.0 + 0.01 * (s[0] + s[1] * bt + s[2] * bt * bt + s[3] * h.cm))


def wetted_area_estimate(lwl, bwl, tc, vc, cm):
    """DSYHS estimate of the upright canoe-body wetted area [m^2] (Gerritsma et al. 1992,
    Larsson & Eliasson eq. 5.1): (1.97 + 0.171 BWL/Tc) (0.65/Cm)^(1/3) sqrt(Vc LWL)."""
    return (1.97 + 0.171 * bwl / tc) * (0.65 / cm) ** (1.0 / 3.0) * math.sqrt(vc * lwl)


def ittc57_cf(speed, length, nu=NU_SEA):
    """ITTC-1957 model-ship correlation line Cf = 0.075/(log10 Re - 2)^2 [-], Re = V L / nu with
    speed [m/s], length [m], nu [m^2/s]. Re below 1e5 is held at 1e5 (the line is not meant
    for laminar flow; this keeps Cf finite at rest)."""
    re = np.maximum(np.asarray(speed, dtype=np.float64) * length / nu, 1e5)
    lg = np.log10(re) - 2.0
    return 0.075 / (lg * lg)


def friction_resistance(speed, area, length, form_factor=0.0, rho=RHO_SEA, nu=NU_SEA):
    """Viscous resistance 1/2 rho V^2 S Cf(Re) (1 + k) [N]: speed [m/s], wetted area [m^2],
    reference length [m] (0.7 LWL for a DSYHS canoe body, the mean chord for a fin), k [-]."""
    v = np.asarray(speed, dtype=np.float64)
    return 0.5 * rho * v * v * area * ittc57_cf(v, length, nu) * (1.0 + form_factor)


def residuary_table(h: HullParticulars, froude=None, heel_deg=(0.0,), model="ks1998",
                    keel: KeelParticulars | None = None):
    """Residuary resistance per unit canoe-body weight Rr/(rho g Vc) [-] tabulated for a dvpp
    hull (HullConfig.residuary: ``froude``, ``rr_over_weight``).

    froude : Froude numbers [-]; default 0, 0.10, ..., the model's upper limit in steps of 0.025.
        At Fn = 0 the value is 0, and between 0 and the model's lowest Fn the regression's
        value at its lowest Fn is scaled by (Fn/Fn_min)^4 (wave resistance of a displacement hull
        vanishes faster than Fn^2; the DSYHS values there are a few 1e-5).
    heel_deg : heel angles [deg]; the heel increment (K&S 1998, held at its Fn 0.25/0.55 ends
        outside 0.25-0.55) is added for each.
    model : ``ks1998`` (Fn <= 0.60) or ``kk2008`` (Fn <= 0.75) for the upright part.
    keel : if given, the keel's residuary resistance (K&S 1998, with its heel increment) is added,
        converted to the canoe body's weight: Rrk/(rho g Vc) = (Rrk/(rho g Vk)) Vk/Vc.

    Returns (froude float64[n], rr float64[len(heel_deg), n]), negative regression values
    clipped to zero (HullConfig takes non-negative values; the regressions dip a few 1e-4
    below zero at low Fn).
    """
    if model == "ks1998":
        fn_tab, upright = _KS98_FN, rr_upright_ks1998
    elif model == "kk2008":
        fn_tab, upright = _KK08_FN, rr_upright_kk2008
    else:
        raise ValueError("model must be 'ks1998' or 'kk2008'")
    fmin, fmax = float(fn_tab[0]), float(fn_tab[-1])
    if froude is None:
        froude = np.concatenate(([0.0], np.arange(0.10, fmax + 1e-9, 0.025)))
    fn = np.asarray(froude, dtype=np.float64)
    if np.any(fn < 0.0) or np.any(fn > fmax + 1e-12):
        raise ValueError(f"froude must lie in 0-{fmax:g} for model {model}")
    low = fn < fmin
    f_eval = np.where(low, fmin, fn)
    scale = np.where(low, (fn / fmin) ** 4, 1.0)
    out = []
    for phi_deg in heel_deg:
        phi = math.radians(float(phi_deg))
        rr = upright(h, f_eval) + delta_rr_heel_ks1998(h, f_eval, phi, extrapolate=True)
        if keel is not None:
            rk = rr_keel_ks1998(h, keel, f_eval, extrapolate=True) + delta_rr_keel_heel_ks1998(h, keel, f_eval, phi)
            rr = rr + rk * keel.vk / h.vc
        out.append(np.maximum(rr * scale, 0.0))
    return fn, np.array(out)

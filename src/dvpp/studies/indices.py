"""Static stability indices of a trimmed foiler (thesis Part III §1.4-1.5, eq. 74-82).

Every index is computed from the one loads function (``dvpp.core.loads.total_loads``) at the
trimmed equilibrium, with the equilibrium's controls; docs/stability.md gives the equations,
signs, units and methods. In short, with the state built by
``dvpp.simulation.state.state_from_attitude`` from the trim's boat speed, leeway, heel, trim,
CG height z0 and heading (so that a perturbation keeps the CG's horizontal velocity and moves
only what it names):

* **pitch** (§1.4): ``vstab`` = l_r S_r / (l_f S_f) (eq. 79) over the immersed horizontal
  lifting panels (wet strips whose earth-frame section normal is within ``HORIZONTAL_NORMAL``
  of the vertical: L-foil tips, elevators) fore (S_f) and aft (S_r) of the CG, with the
  effective lever arms of eq. 76, l_i = x_i + z_CE F_sx / (M g), x_i measured **aft** of the CG
  (thesis; dvpp's x_b points forward, so x_i = -x_b) and z_CE F_sx the sails' pitching moment
  of their drive; ``lever_front`` = -l_f > 0 and ``lever_rear`` = l_r > 0 are reported as
  distances. ``dmy_deta5`` = dM_y/d(theta) (eq. 74, M_y in Rb about the CG, theta > 0 bow down,
  so stable when < 0) by a central difference (+-``pitch_step``, 0.25 deg) of the full loads at
  fixed z0, heel, leeway and horizontal velocity.
* **heave** (§1.5): ``istab_heave`` = -dF_z/dz at constant F_y (eq. 80): z0 moved by
  +-``heave_step`` (5 cm), the leeway re-solved (a 1-D root solve) so that the side force F_y
  equals its trim value, central difference. F_z, F_y are the total force of the one loads function
  (hydrodynamic + aerodynamic + gravity) in the heading frame (R0 turned by the heading: z up,
  y to port), where gravity is constant; > 0 is stabilising.
* **heel** (eq. 82): ``istab_heel_pos`` = sigma dF_z/dP with sigma = +1 for a heel
  perturbation P = +``heel_step`` (1 deg, to leeward, about the CG) and ``istab_heel_neg`` with sigma = -1 for
  P = -``heel_step``: one-sided finite differences at iso-F_y over a finite step (the two
  differ by the non-linearity the thesis looks for: a foil leaving the water, a hull touching);
  > 0 is stabilising for both.
* **leeway indices**: the leeway change at iso-F_y per unit perturbation,
  d(leeway)/dz [rad/m] for heave (central) and (leeway(P) - leeway_0) / heel_step [rad/rad]
  for each heel perturbation; leeway is positive to leeward (docs/conventions.md).

The steps are finite on purpose (see ``HEAVE_STEP``); every index carries its step in the
output. An index that does not exist for a boat (no front or no rear horizontal surface, no leeway
restoring the side force within ``LEEWAY_SEARCH``) is None, never NaN.
"""

import math

import numpy as np
from scipy.optimize import brentq

from dvpp.core import layout as L
from dvpp.core import loads as core_loads
from dvpp.equilibrium.problem import T_STEADY
from dvpp.simulation.state import state_from_attitude

#: A wet strip is part of a horizontal lifting surface when |n_0 . z_0| of its section normal
#: exceeds this (45.6 deg from the vertical; the same threshold as the equilibrium search's
#: "horizontal lifting strip").
HORIZONTAL_NORMAL = 0.7
#: The indices are finite differences over a perturbation of a designer's size, not limits:
#: the strip-wise wetting of the appendage models makes the loads piecewise smooth in the
#: attitude, with slope changes wherever a strip's end crosses the surface, and a horizontal
#: panel near the surface (an elevator at the trim's ride height) wets over the few cm that its
#: span line spans vertically (docs/stability.md shows ultime32's F_z(z)). A step much smaller
#: than those scales gives the index of one strip crossing the surface.
#: Central-difference step of the CG height for Istab [m]: a quarter of the thesis's 20 cm heave
#: Dirac (Part III §2.3).
HEAVE_STEP = 0.05
#: Heel perturbation of the positive and negative heel indices [rad] (one-sided, eq. 82).
HEEL_STEP = math.radians(1.0)
#: Central-difference step of the trim for dM_y/d eta5 [rad]: moves a rudder 13 m aft of the CG
#: by about the heave step.
PITCH_STEP = math.radians(0.25)
#: The iso-F_y leeway is searched within leeway_0 -+ this [rad], bracket widened from 1/8 of it.
LEEWAY_SEARCH = math.radians(12.0)
#: Absolute tolerance of the leeway solve [rad].
LEEWAY_XTOL = 1e-13

INDEX_UNITS = {
    "vstab": "-",
    "dmy_deta5": "N m/rad",
    "istab_heave": "N/m",
    "istab_heel_pos": "N/rad",
    "istab_heel_neg": "N/rad",
    "leeway_index_heave": "rad/m",
    "leeway_index_heel_pos": "rad/rad",
    "leeway_index_heel_neg": "rad/rad",
    "istab_heave_fixed_leeway": "N/m",
    "area_front": "m^2",
    "area_rear": "m^2",
    "x_front": "m",
    "x_rear": "m",
    "lever_front": "m",
    "lever_rear": "m",
    "sail_drive": "N",
    "z_ce": "m",
    "cg_shift": "m",
    "heave_step": "m",
    "heel_step": "rad",
    "pitch_step": "rad",
}


def _finite(v):
    """``v`` as a float, or None when it is missing or not finite."""
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def heading_frame(phi, theta):
    """Rotation Ry(theta) Rx(phi) (3x3) from Rb components to the heading frame."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    return np.array([[ct, st * sf, st * cf], [0.0, cf, -sf], [-st, ct * sf, ct * cf]])


class TrimProbe:
    """The full loads of a trimmed boat under displacements of its attitude and leeway.

    ``built`` is a dvpp.simulation.model.BuiltModel, ``eq`` a solved
    dvpp.equilibrium.Equilibrium; the controls stay at the equilibrium's.
    """

    def __init__(self, built, eq):
        self.built = built
        self.model = built.model
        self.scr = built.scratch()
        self.ctrl = np.asarray(eq.controls, dtype=float).copy()
        q = eq.quantities
        self.speed = float(q["boat_speed"])
        self.leeway0 = float(q["leeway"])
        self.heel0 = float(q["heel"])
        self.trim0 = float(q["trim"])
        self.heading = float(q["heading"])
        self.z0 = float(eq.state[L.Z0])
        self.tack = float(built.tack_sign)
        self.tau = np.zeros(6)

    def state(self, dz=0.0, dheel=0.0, dtrim=0.0, leeway=None):
        """Full state (12): the trim with z0 + dz [m], heel + dheel, trim + dtrim [rad] and
        the given leeway [rad] (the trim's by default), same horizontal velocity."""
        lw = self.leeway0 if leeway is None else leeway
        return state_from_attitude(self.speed, lw, self.heel0 + dheel, self.trim0 + dtrim,
                                   self.z0 + dz, self.heading, self.tack)

    def loads(self, x, want_diag=False):
        """Total generalised force (6) [N, N m] in Rb about the CG at state ``x``."""
        core_loads.loads(T_STEADY, x, self.ctrl, self.model, self.scr, want_diag, self.tau)
        return self.tau.copy()

    def heading_force(self, x):
        """(F_y, F_z) [N] of the total force in the heading frame (y port, z up)."""
        f = heading_frame(x[L.PHI], x[L.THETA]) @ self.loads(x)[:3]
        return float(f[1]), float(f[2])

    def iso_side_force(self, fy_target, dz=0.0, dheel=0.0):
        """(leeway [rad], F_z [N]) at which F_y equals ``fy_target`` after the displacement,
        or (None, None) when no leeway within ``LEEWAY_SEARCH`` of the trim's does."""

        def resid(lw):
            return self.heading_force(self.state(dz=dz, dheel=dheel, leeway=lw))[0] - fy_target

        lw0 = self.leeway0
        r0 = resid(lw0)
        if r0 == 0.0:
            return lw0, self.heading_force(self.state(dz=dz, dheel=dheel))[1]
        width = LEEWAY_SEARCH / 8.0
        while width <= LEEWAY_SEARCH * (1.0 + 1e-12):
            lo, hi = lw0 - width, lw0 + width
            r_lo, r_hi = resid(lo), resid(hi)
            roots = [brentq(resid, a, b, xtol=LEEWAY_XTOL, rtol=4 * np.finfo(float).eps,
                            maxiter=200)
                     for a, ra, b, rb in ((lo, r_lo, lw0, r0), (lw0, r0, hi, r_hi))
                     if math.isfinite(ra) and math.isfinite(rb) and ra * rb <= 0.0]
            if roots:
                lw = min(roots, key=lambda v: abs(v - lw0))  # the nearest to the trim's
                return lw, self.heading_force(self.state(dz=dz, dheel=dheel, leeway=lw))[1]
            width *= 2.0
        return None, None


def horizontal_surfaces(probe, x):
    """Front and rear immersed horizontal lifting surfaces at state ``x``.

    Returns {'front': (area [m^2], x_b [m]), 'rear': (...)} with x_b the area-weighted
    centroid in Rb (forward positive); a side without any surface is (0.0, None). Each panel
    (first panel, or the tip / elevator) of each appendage counts as a whole on the side of its
    wet centroid; its area is the wet planform area of its strips whose earth-frame section
    normal has |n_z| > HORIZONTAL_NORMAL.
    """
    probe.loads(x, want_diag=True)
    model, scr = probe.model, probe.scr
    strips, par = model.strip, model.app_par
    r_0b = scr.r_0b
    sides = {"front": [0.0, 0.0], "rear": [0.0, 0.0]}
    for a in range(par.shape[0]):
        if par[a, L.A_ACTIVE] == 0.0:
            continue
        s0, n = int(par[a, L.A_STRIP0]), int(par[a, L.A_NSTRIP])
        panel_sum = {}
        for i in range(s0, s0 + n):
            wet = scr.strip_load[i, L.LD_WET]
            if wet <= 0.0:
                continue
            normal_0 = r_0b @ scr.strip_geo[i, 6:9]
            if abs(normal_0[2]) <= HORIZONTAL_NORMAL:
                continue
            panel = 0 if strips[i, L.S_ALONG] < par[a, L.A_L1] else 1
            area = wet * strips[i, L.S_AREA]
            acc = panel_sum.setdefault(panel, [0.0, 0.0])
            acc[0] += area
            acc[1] += area * scr.strip_geo[i, 0]
        for area, moment in panel_sum.values():
            side = sides["front" if moment / area > 0.0 else "rear"]
            side[0] += area
            side[1] += moment
    return {k: (v[0], v[1] / v[0] if v[0] > 0.0 else None) for k, v in sides.items()}


def sail_pitch_term(probe, x):
    """(sum of z_CE F_sx [N m], drive F_sx [N]) of the sails at state ``x`` (Rb).

    z_CE F_x of a sail is its moment M_y + x_CE F_z about the CG (r ^ F at its CE), i.e. its
    drive's pitching moment at the (flat- and reef-scaled) CE height, whatever the CE's height
    law.
    """
    probe.loads(x)
    built, elem = probe.built, probe.scr.elem
    n_before = built.n_hull + built.n_app
    moment = drive = 0.0
    for s in range(probe.model.sail_par.shape[0]):
        if int(probe.model.sail_par[s, L.SL_KIND]) != L.KIND_SAIL:
            continue
        e = n_before + s
        moment += elem[e, 4] + probe.model.sail_par[s, L.SL_X] * elem[e, 2]
        drive += elem[e, 0]
    return moment, drive


def pitch_indices(probe, pitch_step=PITCH_STEP):
    """Vstab (eq. 76-79), its areas and lever arms, and dM_y/d eta5 (eq. 74)."""
    x0 = probe.state()
    surf = horizontal_surfaces(probe, x0)
    m_sail, drive = sail_pitch_term(probe, x0)
    mg = probe.model.body[L.B_MASS] * probe.model.body[L.B_G]
    shift = m_sail / mg  # the effective CG lies this far forward of the CG [m]
    (s_f, x_f), (s_r, x_r) = surf["front"], surf["rear"]
    lever_f = (x_f - shift) if x_f is not None else None  # = -l_f (x aft of the CG in eq. 76)
    lever_r = (-x_r + shift) if x_r is not None else None  # = l_r
    vstab = None
    if lever_f is not None and lever_r is not None and lever_f > 0.0 and s_f > 0.0:
        vstab = lever_r * s_r / (lever_f * s_f)
    m_plus = probe.loads(probe.state(dtrim=pitch_step))[4]
    m_minus = probe.loads(probe.state(dtrim=-pitch_step))[4]
    return {
        "vstab": vstab,
        "dmy_deta5": (m_plus - m_minus) / (2.0 * pitch_step),
        "area_front": s_f, "area_rear": s_r, "x_front": x_f, "x_rear": x_r,
        "lever_front": lever_f, "lever_rear": lever_r, "sail_drive": drive,
        "z_ce": (m_sail / drive) if drive != 0.0 else None, "cg_shift": shift,
    }


def heave_heel_indices(probe, heave_step=HEAVE_STEP, heel_step=HEEL_STEP):
    """Istab (eq. 80), the heel indices (eq. 82) and the leeway indices, at iso-F_y."""
    fy0, fz0 = probe.heading_force(probe.state())
    lw_up, fz_up = probe.iso_side_force(fy0, dz=heave_step)
    lw_dn, fz_dn = probe.iso_side_force(fy0, dz=-heave_step)
    out = {"istab_heave": None, "leeway_index_heave": None}
    if lw_up is not None and lw_dn is not None:
        out["istab_heave"] = -(fz_up - fz_dn) / (2.0 * heave_step)
        out["leeway_index_heave"] = (lw_up - lw_dn) / (2.0 * heave_step)
    fz_up_fixed = probe.heading_force(probe.state(dz=heave_step))[1]
    fz_dn_fixed = probe.heading_force(probe.state(dz=-heave_step))[1]
    out["istab_heave_fixed_leeway"] = -(fz_up_fixed - fz_dn_fixed) / (2.0 * heave_step)
    for name, sigma in (("pos", 1.0), ("neg", -1.0)):
        lw, fz = probe.iso_side_force(fy0, dheel=sigma * heel_step)
        ok = lw is not None
        out[f"istab_heel_{name}"] = sigma * (fz - fz0) / heel_step if ok else None
        out[f"leeway_index_heel_{name}"] = (lw - probe.leeway0) / heel_step if ok else None
    return out


def static_indices(built, eq, heave_step=HEAVE_STEP, heel_step=HEEL_STEP,
                   pitch_step=PITCH_STEP):
    """Every static index of ``built`` at its trimmed equilibrium ``eq`` (module docstring).

    Returns a dict of floats (SI, units in ``INDEX_UNITS``) or None where an index does not
    exist for the boat; the keys include vstab, dmy_deta5, istab_heave, istab_heel_pos,
    istab_heel_neg, leeway_index_heave, leeway_index_heel_pos, leeway_index_heel_neg.
    A step that is not a finite number > 0 raises ValueError naming it.
    """
    for name, value in (("heave_step", heave_step), ("heel_step", heel_step),
                        ("pitch_step", pitch_step)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
            raise ValueError(f"static_indices: {name} must be a finite number > 0 (SI), "
                             f"got {value!r}")
    probe = TrimProbe(built, eq)
    out = pitch_indices(probe, pitch_step)
    out.update(heave_heel_indices(probe, heave_step, heel_step))
    out["heave_step"] = heave_step
    out["heel_step"] = heel_step
    out["pitch_step"] = pitch_step
    return {k: _finite(out[k]) for k in INDEX_UNITS}

"""Added mass of the appendages (thesis §II.4.3, eq. 58) and of the sails (§II.7, eq. 73).

Each wetted strip of span ds and chord c is a 2-D flat plate accelerating along its section
normal n: its added mass is m_a = pi/4 rho c^2 ds (eq. 58, A_app = pi rho s c^2 / 4, summed
strip by strip, so that a tapered panel gets sum(c^2 ds) rather than s c_mean^2), acting only
along n (the plate's added mass along its chord and span is zero in strip theory). A body
acceleration (a, alpha) (Rb, about the CG) accelerates the strip centre at a + alpha x r, whose
normal component is g . (a, alpha) with g = [n; r x n]; the strip's reaction is
-m_a (g . nu_dot) n and its moment about the CG -m_a (g . nu_dot) (r x n), so that

    A = sum over wetted strips of m_a g g^T      (6 x 6, Rb, about the CG; symmetric, >= 0)

in [kg] (translations), [kg m] (couplings) and [kg m^2] (rotations), in dvpp's DOF order
(surge, sway, heave, roll, pitch, yaw).

Design condition (documented in docs/models.md): the boat upright at rest, its design waterline
(DWL) on the calm surface (z = 0 of the design frame), the appendages at their boat-file or
scenario extension, zero rake and rudder angle (their effect on A is of the order of the rake,
a few per cent of the couplings, and the matrix is constant during a run). A strip cut by the
DWL counts its immersed fraction, centred on the immersed part (as the load kernel does).
Appendages retracted on the windward side on the model's tack (``active`` false) are out of the
water and add nothing: A is that of the sailing boat on that tack, and the port- and
starboard-tack models are mirror images. In flight the shafts' upper parts are out of the water;
their normals are nearly horizontal, so that the sway, roll and yaw terms are overestimated
while heave and pitch (from the tips and elevators, deep below the surface) are not.

Sails (eq. 73, :func:`sail_added_mass`): each sail is a flat plate in the centre plane, of mean
chord c = A / h (h its effective height), lumped at its centre of effort, accelerating air of
density rho_air sideways: m_a = pi/4 rho_air c A, and A = m_a g g^T with g = [yb; r_CE x yb].
Strip theory (2-D plate per horizontal strip) overestimates a finite plate's added mass (a
rectangular plate of side ratio 3 has about 0.8 of its strip value, DNV-RP-C205, Table A-2), while lumping the plate at its CE underestimates the roll inertia of a
plate spread over its height (by the ratio h^2/12 / z_CE^2, ~ 5 % for a main); the rig's
flexibility and the sails' camber are left out. docs/models.md gives the ultime32 figures.
"""

import math

import numpy as np

from dvpp.core.layout import (A_ACTIVE, A_CEXT, A_DSX, A_L1, A_NSTRIP, A_STRIP0, S_ALONG,
                              S_CHORD, S_DS, S_NX, S_SX, S_X)


def plate_added_mass(rho, chord, span):
    """Added mass [kg] of a flat plate of ``chord`` and ``span`` [m] along its normal, eq. 58."""
    return 0.25 * math.pi * rho * chord * chord * span


def strip_generalised_added_mass(rho, r, n, chord, ds):
    """6x6 added mass [SI] at the CG of one strip at ``r`` [m, Rb] with unit normal ``n``."""
    g = np.concatenate([n, np.cross(r, n)])
    return plate_added_mass(rho, chord, ds) * np.outer(g, g)


def _immersion(z_mid, dz_half, ds):
    """(wetted fraction, shift of the wet part's centre along the span [m]) of a strip whose
    centre is ``z_mid`` above the surface and whose tip end is ``dz_half`` above its centre."""
    half = abs(dz_half)
    if z_mid - half >= 0.0:
        return 0.0, 0.0
    if z_mid + half <= 0.0:
        return 1.0, 0.0
    frac = (half - z_mid) / (2.0 * half)
    return frac, 0.5 * ds * (1.0 - frac) * (-1.0 if dz_half > 0.0 else 1.0)


def appendage_added_mass(app_par, strips, ctrl_base, rho, z_surface_b):
    """Generalised added mass (6x6, Rb about the CG) of every active appendage's wetted strips.

    ``app_par``/``strips``: the packed appendage rows and strip table (dvpp.elements.appendage,
    zero controls); ``ctrl_base``: the baseline control values (the extension channel is
    read); ``z_surface_b``: the height of the calm surface in Rb at the design condition [m]
    (minus the CG's height above the DWL).
    """
    total = np.zeros((6, 6))
    for a in range(app_par.shape[0]):
        par = app_par[a]
        if par[A_ACTIVE] == 0.0:
            continue
        i_ext = int(par[A_CEXT])
        extension = ctrl_base[i_ext] if i_ext >= 0 else 1.0
        retracted = (1.0 - extension) * par[A_L1]
        slide = -retracted * par[A_DSX:A_DSX + 3]  # the appendage slides up its first panel
        s0 = int(par[A_STRIP0])
        for i in range(s0, s0 + int(par[A_NSTRIP])):
            row = strips[i]
            ds, along = row[S_DS], row[S_ALONG]
            if along + 0.5 * ds <= retracted:
                continue  # inside the hull
            r = row[S_X:S_X + 3] + slide
            s = row[S_SX:S_SX + 3]
            if along < par[A_L1] and along - 0.5 * ds < retracted:
                ds_out = along + 0.5 * ds - retracted  # only the part outside the hull
                r = r + 0.5 * (ds - ds_out) * s
                ds = ds_out
            frac, shift = _immersion(r[2] - z_surface_b, 0.5 * ds * s[2], ds)
            if frac == 0.0:
                continue
            total += strip_generalised_added_mass(rho, r + shift * s, row[S_NX:S_NX + 3],
                                                  row[S_CHORD], frac * ds)
    return total


# --------------------------------------------------------------------------- sails (eq. 73)

def sail_mean_chord(area, height):
    """Mean chord c = A / h [m] of a sail of ``area`` [m^2] and ``height`` [m]."""
    return area / height


def sail_generalised_added_mass(rho_air, area, height, ce_b):
    """6x6 added mass [SI] at the CG of one sail, thesis eq. 73 generalised to 6 DOF.

    The sail is a flat plate in the boat's centre plane (normal yb) of mean chord c = A / h
    (``area`` [m^2], ``height`` [m], its effective height), lumped at its centre of effort ``ce_b``
    [m, Rb]: the air it accelerates sideways is m_a = pi/4 rho_air c^2 h = pi/4 rho_air c A [kg]
    (eq. 58's plate added mass with the air's density). With g = [yb; r_CE x yb] =
    (0, 1, 0, -z_CE, 0, x_CE), A = m_a g g^T, so that

        A_sway,roll = -pi/4 rho_air c A z_CE           (eq. 73 as printed, [kg m])
        A_roll      =  pi/4 rho_air c A z_CE^2          ([kg m^2], the roll added inertia)

    and the sway and yaw terms m_a, m_a x_CE^2 with their couplings.
    """
    m_a = 0.25 * math.pi * rho_air * sail_mean_chord(area, height) * area
    r = np.asarray(ce_b, dtype=float)
    n = np.array([0.0, 1.0, 0.0])
    g = np.concatenate([n, np.cross(r, n)])
    return m_a * np.outer(g, g)


def sail_added_mass(sails, cg_design, rho_air):
    """Generalised added mass (6x6, Rb about the CG) of the sails set (eq. 73, each lumped at its CE).

    ``sails``: the validated sail configs of the scenario's sail set (BoatConfig.sails_in_set);
    ``cg_design``: the CG [m] in the design frame; ``rho_air`` [kg/m^3]. The sails' added masses
    are summed (no interference between main and headsail), at full hoist and upright.
    """
    total = np.zeros((6, 6))
    cg = np.asarray(cg_design, dtype=float)
    for sail in sails:
        total += sail_generalised_added_mass(rho_air, sail.area, sail.effective_height,
                                             np.asarray(sail.ce, dtype=float) - cg)
    return total

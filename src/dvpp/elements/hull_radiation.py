"""Hull radiation for the loads loop: BEM coefficients packed per radiating hull.

For every hull a scenario's ``hydrodynamics.radiation`` block applies to
(RadiationConfig.hull_names), at rest on the design waterline with the boat's CG as the
rotation centre:

* the BEM solve (dvpp.preprocess.bem.hull_radiation_of: capytaine on a mesh from the offsets,
  cached on disk by geometry);
* model ``memory``: A_inf and the state-space fits of the retardation functions of every pair
  of the radiating DOFs (dvpp.preprocess.retardation.fit_retardation, ``order`` states each);
  model ``constant``: A(omega_e) and B(omega_e) at the given encounter frequency;
* the matrices restricted to the radiating DOFs (the other rows and columns are zero: surge and
  sway keep the calm-water hull model, docs/models.md §12.2);
* the fade volume: half the hull's immersed volume at rest on the DWL, from its offsets.

:func:`pack_radiation` returns the kernel's arrays (dvpp.core.radiation) and a description of
each hull's fit for the run's log.
"""

from dataclasses import dataclass, field

import numpy as np

from dvpp.core import layout as L

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: fraction of the rest volume below which the radiation fades out (dvpp.core.radiation)
FADE_FRACTION = 0.5


@dataclass
class PackedRadiation:
    """The arrays of dvpp.core.radiation and what they were built from."""

    rad_hull: np.ndarray
    rad_pair: np.ndarray
    rad_a: np.ndarray
    rad_b: np.ndarray
    rad_c: np.ndarray
    rad_mass: np.ndarray
    rad_damp: np.ndarray
    hull_rows: dict = field(default_factory=dict)  # hull index -> row in rad_hull
    state_names: list = field(default_factory=list)  # 'hull.i_j.k' per memory state


def no_radiation():
    """The arrays of a model without hull radiation."""
    return PackedRadiation(np.zeros((0, L.N_RAD_HULL)), np.zeros((0, L.N_RAD_PAIR)),
                           np.zeros((0, 1)), np.zeros(0), np.zeros(0), np.zeros((1, 6, 6)),
                           np.zeros((1, 6, 6)))


def immersed_volume(stations, z_waterline):
    """Volume [m^3] of a hull's offsets below the height ``z_waterline`` [m, hull frame]:
    each station's area 2 int b dz below it (trapezoidal, the profile cut at the waterline),
    then the trapezoidal rule along x."""
    xs, areas = [], []
    for x, z, hb in stations:  # Station (x, z, half_breadth) or a plain triple
        z = np.asarray(z, dtype=float)
        hb = np.asarray(hb, dtype=float)
        below = z < z_waterline
        zz, bb = z[below], hb[below]
        if zz.size and z_waterline < z[-1]:
            zz = np.append(zz, z_waterline)
            bb = np.append(bb, np.interp(z_waterline, z, hb))
        areas.append(2.0 * np.trapezoid(bb, zz) if zz.size > 1 else 0.0)
        xs.append(float(x))
    return float(np.trapezoid(areas, xs))


def _restricted(matrix, dofs):
    """A 6x6 matrix with only the rows and columns of ``dofs`` kept."""
    keep = np.zeros(6, dtype=bool)
    keep[[DOF_NAMES.index(d) for d in dofs]] = True
    return np.where(np.outer(keep, keep), np.asarray(matrix, dtype=float), 0.0)


def hull_bem(hull, cg_design, settings, rho, g):
    """The BEM radiation Dataset of ``hull`` at rest on the DWL (cached by geometry)."""
    from dvpp.preprocess.bem import hull_radiation_of

    omegas = None
    if settings.frequencies is not None:
        fr = settings.frequencies
        omegas = np.linspace(fr.min, fr.max, int(fr.count))
    return hull_radiation_of(hull, cg_design, omegas=omegas, rho=rho, g=g,
                             n_girth=int(settings.girth_panels), dx_max=settings.panel_size)


def pack_radiation(boat, settings, cg_design, first_state, rho, g):
    """:class:`PackedRadiation` for the scenario's radiation ``settings`` (RadiationConfig);
    the memory states are numbered from ``first_state`` (their block's index in the state)."""
    if settings.model == "none":
        return no_radiation()
    from dvpp.preprocess.retardation import constant_coefficients, fit_retardation

    names = settings.hull_names(boat)
    if not names:  # dvpp.config.checks reports it with its key path when a file is loaded
        raise ValueError("hydrodynamics.radiation: no hull to radiate (name the hulls, with "
                         "dynamic_lift: none)")
    index = {h.name: k for k, h in enumerate(boat.hulls)}
    pairs = tuple((i, j) for i in settings.dofs for j in settings.dofs)
    rad_hull, pair_rows, a_rows, b_rows, c_rows = [], [], [], [], []
    masses, damps, state_names, hull_rows = [], [], [], {}
    state, row = first_state, 0
    for r, name in enumerate(names):
        hull = boat.hulls[index[name]]
        pos = np.asarray(hull.position, dtype=float)
        volume = immersed_volume(hull.stations, -pos[2])
        ds = hull_bem(hull, cg_design, settings, rho, g)
        hull_rows[index[name]] = r
        rad_hull.append([index[name], FADE_FRACTION * volume])
        if settings.model == "memory":
            fit = fit_retardation(ds, pairs=pairs, order=int(settings.order))
            masses.append(_restricted(fit.a_inf, settings.dofs))
            damps.append(np.zeros((6, 6)))
            p_r, a_r, b_r, c_r = fit.packed(state, row, r)
            pair_rows.append(p_r)
            a_rows.append(a_r)
            b_rows.append(b_r)
            c_rows.append(c_r)
            for (i, j), a_n in zip(fit.pairs, fit.a):
                state_names += [f"{name}.{DOF_NAMES[i]}_{DOF_NAMES[j]}.{m}"
                                for m in range(a_n.shape[0])]
            state += fit.n_states
            row += fit.n_states
        else:
            a_e, b_e = constant_coefficients(ds, settings.encounter_frequency)
            masses.append(_restricted(a_e, settings.dofs))
            damps.append(_restricted(b_e, settings.dofs))
    n_max = max((a.shape[1] for a in a_rows), default=1)
    rad_a = np.zeros((row, n_max))
    for p_r, a_r in zip(pair_rows, a_rows):
        r0 = int(p_r[0, L.RP_ROW])
        rad_a[r0:r0 + a_r.shape[0], :a_r.shape[1]] = a_r
    return PackedRadiation(
        rad_hull=np.asarray(rad_hull, dtype=float).reshape(-1, L.N_RAD_HULL),
        rad_pair=np.vstack(pair_rows) if pair_rows else np.zeros((0, L.N_RAD_PAIR)),
        rad_a=rad_a,
        rad_b=np.concatenate(b_rows) if b_rows else np.zeros(0),
        rad_c=np.concatenate(c_rows) if c_rows else np.zeros(0),
        rad_mass=np.ascontiguousarray(np.stack(masses)),
        rad_damp=np.ascontiguousarray(np.stack(damps)),
        hull_rows=hull_rows, state_names=state_names)

"""Mass properties: lightship plus point masses -> total mass, CG, inertia tensor, M^-1.

The generalised mass is M_rb + A_file + A_app + A_sail: the boat file's ``mass.added_mass``
(any extra term the user knows), the appendages' added mass from their geometry (eq. 58) and
the sails' (eq. 73 generalised, dvpp.elements.added_mass), which
dvpp.simulation.model.build_model fills in.

The body frame Rb has its origin at the total centre of gravity with axes parallel to the design
frame (x forward, y port, z up), so every design-frame position p maps to p - cg in Rb.
Inertia follows thesis eq. 7: I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]],
about the CG; point masses add m (|d|^2 1 - d d^T) (parallel-axis theorem).
"""

from dataclasses import dataclass, field

import numpy as np

from dvpp.core.layout import DOF_NAMES


@dataclass(frozen=True)
class MassProperties:
    """Total mass [kg], CG in the design frame [m], inertia about CG in Rb [kg m^2]."""

    mass: float
    cg_design: np.ndarray
    inertia: np.ndarray
    added_mass: np.ndarray  # (6, 6) [kg, kg m, kg m^2], the boat file's mass.added_mass
    damping: np.ndarray  # (6, 6) [N s/m, N s, N m s]
    #: (6, 6) appendages' added mass from their geometry (eq. 58), zero until build_model
    appendage_added_mass: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    #: (6, 6) the sail set's added mass (eq. 73 generalised), zero until build_model
    sail_added_mass: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))

    @property
    def generalised_mass(self):
        """M_rb + A (6x6): diag(m, m, m) and the inertia tensor, plus the added masses (the boat
        file's, the appendages' and the sails')."""
        m = np.zeros((6, 6))
        m[:3, :3] = self.mass * np.eye(3)
        m[3:, 3:] = self.inertia
        return m + self.added_mass + self.appendage_added_mass + self.sail_added_mass


def _dof_matrix(terms):
    """6x6 symmetric matrix from a mapping of 'dof' or 'dof_dof' keys to SI values."""
    out = np.zeros((6, 6))
    for key, value in (terms or {}).items():
        if value is None:
            continue
        parts = key.split("_")
        i = DOF_NAMES.index(parts[0])
        j = DOF_NAMES.index(parts[-1])
        out[i, j] = out[j, i] = float(value)
    return out


def _terms(model):
    """The set terms of an added-mass / damping config object as a dict."""
    if model is None:
        return {}
    data = model if isinstance(model, dict) else model.model_dump()
    return {k: v for k, v in data.items() if v is not None}


def mass_properties(boat):
    """Total mass properties of a validated boat (dvpp.config.BoatConfig)."""
    cfg = boat.mass
    m0 = cfg.lightship
    cg0 = np.asarray(cfg.cg, dtype=float)
    if cfg.gyradius is not None:
        k = np.asarray(cfg.gyradius, dtype=float)
        i0 = np.diag(m0 * k ** 2)
    else:
        i0 = np.diag([cfg.inertia.ixx, cfg.inertia.iyy, cfg.inertia.izz])
    prod = cfg.products_of_inertia
    i0[0, 1] = i0[1, 0] = -prod.ixy
    i0[0, 2] = i0[2, 0] = -prod.ixz
    i0[1, 2] = i0[2, 1] = -prod.iyz
    masses = [(m0, cg0)] + [(pm.mass, np.asarray(pm.position, dtype=float))
                           for pm in boat.point_masses]
    total = sum(m for m, _ in masses)
    cg = sum(m * p for m, p in masses) / total
    inertia = i0.copy()
    for m, p in masses:
        d = p - cg
        inertia += m * (d @ d * np.eye(3) - np.outer(d, d))
    # the lightship's own inertia is about cg0: shifting it is included above (d = cg0 - cg)
    return MassProperties(
        mass=total,
        cg_design=cg,
        inertia=inertia,
        added_mass=_dof_matrix(_terms(cfg.added_mass)),
        damping=_dof_matrix(_terms(cfg.linear_damping)),
    )

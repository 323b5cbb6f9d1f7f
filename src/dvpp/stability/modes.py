"""Eigen-analysis of a linearisation: eigenvalues, damping, periods, mode shapes by DOF.

Each eigenvalue lambda = sigma + i omega of A [1/s] gives a mode with

* decay time constant tau = -1 / sigma [s] (amplitude divided by e in tau; negative when the
  mode grows) and time to halve 0.693 tau,
* damping ratio zeta = -sigma / |lambda| (1 for a real decaying mode, < 0 when unstable),
* period 2 pi / |omega| [s] (None for a real mode).

The mode shape is the eigenvector in reduced coordinates (dvpp.stability.linearize). To name it
by its dominant DOFs the rate of every DOF is compared in one unit: translational velocities
in m/s and angular rates times the boat's radius of gyration l_ref = sqrt(trace(I) / 3m)
(the speed of a point at that distance), so a heave of 1 cm and a pitch of 1 cm at l_ref
weigh the same. The DOFs whose weight is at least ``DOMINANT_FRACTION`` of the largest name
the mode, largest first ('heave-pitch').

A state is **stable with fixed controls** when every eigenvalue has sigma < -STABILITY_MARGIN;
the margin (1e-3 1/s: a time constant of 1000 s, beyond any run) keeps a neutral mode whose
sigma is central-difference noise from being called stable or unstable by its sign alone.
"""

import math

import numpy as np

DOMINANT_FRACTION = 0.3
STABILITY_MARGIN = 1e-3  # [1/s]
DOF_OF_COORDINATE = {
    "heave": "heave", "heel": "roll", "trim": "pitch", "heading": "yaw",
    "surge_velocity": "surge", "sway_velocity": "sway", "heave_velocity": "heave",
    "roll_rate": "roll", "pitch_rate": "pitch", "yaw_rate": "yaw",
}
VELOCITY_COORDINATES = ("surge_velocity", "sway_velocity", "heave_velocity", "roll_rate",
                        "pitch_rate", "yaw_rate")


def is_stable(eigenvalues, margin=STABILITY_MARGIN):
    """True if every eigenvalue [1/s] has a real part below ``-margin``."""
    lam = np.asarray(eigenvalues)
    return bool(lam.size == 0 or np.max(lam.real) < -margin)


def mode_table(lin, l_ref):
    """One dict per mode of a :class:`Linearisation` (complex pairs once, positive omega).

    Keys: eigenvalue (complex), real_1_s, imag_1_s, damping_ratio, period_s (None for a real
    mode), time_constant_s (None if sigma = 0), stable, dominant_dofs (list), shape (dict
    DOF -> weight normalised to the largest = 1).
    """
    lam, vec = np.linalg.eig(lin.a)
    order = np.argsort(-lam.real, kind="stable")
    out = []
    for i in order:
        if lam[i].imag < -1e-12:
            continue  # the conjugate of a listed pair
        out.append(_mode(lam[i], vec[:, i], lin.state_names, l_ref))
    return out


def _mode(lam, v, names, l_ref):
    weight = {}
    for name, comp in zip(names, v):
        if name not in VELOCITY_COORDINATES:
            continue
        scale = 1.0 if name in ("surge_velocity", "sway_velocity", "heave_velocity") else l_ref
        dof = DOF_OF_COORDINATE[name]
        weight[dof] = weight.get(dof, 0.0) + abs(comp) * scale
    if not any(w > 0 for w in weight.values()):
        # a mode with no velocity part (lambda = 0): use the positions instead
        for name, comp in zip(names, v):
            if name in VELOCITY_COORDINATES or name not in DOF_OF_COORDINATE:
                continue  # a velocity, or a controller's state (dvpp.stability.closed_loop)
            scale = 1.0 if name == "heave" else l_ref
            weight[DOF_OF_COORDINATE[name]] = abs(comp) * scale
    top = max(weight.values()) if weight else 1.0
    shape = {k: (w / top if top > 0 else 0.0) for k, w in weight.items()}
    dominant = [k for k, w in sorted(shape.items(), key=lambda kv: -kv[1])
                if w >= DOMINANT_FRACTION]
    sigma, omega = float(lam.real), float(abs(lam.imag))
    mag = math.hypot(sigma, omega)
    return {
        "eigenvalue": complex(sigma, omega),
        "real_1_s": sigma,
        "imag_1_s": omega,
        "damping_ratio": (-sigma / mag) if mag > 0 else None,
        "period_s": (2 * math.pi / omega) if omega > 1e-9 else None,
        "time_constant_s": (-1.0 / sigma) if sigma != 0 else None,
        "stable": sigma < -STABILITY_MARGIN,
        "dominant_dofs": dominant,
        "name": "-".join(dominant),
        "shape": shape,
    }


def least_damped(modes, dof=None):
    """The mode with the largest real part (optionally among those dominated by ``dof``)."""
    pool = [m for m in modes if dof is None or (m["dominant_dofs"] and dof in m["dominant_dofs"])]
    return max(pool, key=lambda m: m["real_1_s"]) if pool else None

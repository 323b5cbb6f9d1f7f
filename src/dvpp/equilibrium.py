"""Steady equilibrium: the state where the net loads vanish, with the same loads function.

Unknowns (each only if its DOF is free): boat speed V, leeway, CG height z0, heel, trim; plus,
when the scenario asks for it, one common sail ``flat`` (to reach a target boat speed, V then
being fixed, or a target ride height) and, when yaw is free, one common rudder angle to balance
the yaw moment. The residuals are the constrained body accelerations of the steady state
(p = q = r = 0, horizontal velocity): locked DOFs are held by their constraint forces, as in
the simulation, so their residual vanishes by construction. They are scaled by g (and by a
reference length for the angular ones) and driven to zero by scipy's bounded least squares
(trust-region reflective), starting from the scenario's guess and then from a few standard
guesses (hull-borne, flying) until one converges.
"""

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from dvpp.core import layout as L
from dvpp.core.loads import accelerations
from dvpp.simulation.model import set_constant_controls
from dvpp.simulation.state import (lock_values, readable_states, state_from_attitude,
                                   z0_for_ride_height)

KN = 1852.0 / 3600.0
DEG = math.pi / 180.0
#: Converged when every scaled residual (acceleration / g) is below this.
RESIDUAL_TOL = 1e-7
#: Heel [rad] to windward beyond which a converged state is set aside for another start.
WINDWARD_HEEL = 1.0 * math.pi / 180.0
#: Time at which loads are evaluated: before any scheduled change or impulse.
T_STEADY = -1.0


class EquilibriumNotFound(RuntimeError):
    """No steady state with vanishing loads was found within the bounds."""


@dataclass
class Equilibrium:
    """A solved steady state [SI] and its settings."""

    state: np.ndarray  # (12,)
    controls: np.ndarray  # value of every control channel
    quantities: dict  # boat_speed, leeway, heel, trim, ride_height, heading, awa, aws
    residual_force: float  # max |generalised residual force| [N]
    residual_moment: float  # max |generalised residual moment| [N m]
    flat: float = float("nan")
    rudder_angle: float = float("nan")
    evaluations: int = 0
    depowered: bool = False  # full sail had no equilibrium: flat reduced (solve_depowered)
    element_loads: np.ndarray = field(default=None)  # (n_elem, 6)
    element_diag: np.ndarray = field(default=None)  # (n_elem, N_DIAG)

    def summary(self):
        """The designer's summary in edge units (knots, degrees, metres)."""
        q = self.quantities
        return {
            "boat_speed_kn": q["boat_speed"] / KN,
            "heel_deg": q["heel"] / DEG,
            "trim_deg": q["trim"] / DEG,
            "leeway_deg": q["leeway"] / DEG,
            "ride_height_m": q["ride_height"],
            "awa_deg": q["awa"] / DEG,
            "aws_kn": q["aws"] / KN,
        }


def _first_sail(built):
    for i, k in enumerate(built.element_kinds):
        if k == "sail":
            return i
    return None


class _Problem:
    """Maps the unknown vector to a state and controls, and evaluates the scaled residual."""

    def __init__(self, built):
        self.built = built
        self.model = built.model
        self.scr = built.scratch()
        sc = built.scenario
        eq = sc.equilibrium
        locked = set(sc.dofs.locked)
        self.adjust = eq.adjust
        self.names = []
        fixed_speed = "surge" in locked or self.adjust == "flat_for_boat_speed"
        for name, dof in (("boat_speed", "surge"), ("leeway", "sway"), ("z0", "heave"),
                          ("heel", "roll"), ("trim", "pitch")):
            if name == "boat_speed" and fixed_speed:
                continue
            if name != "boat_speed" and dof in locked:
                continue
            self.names.append(name)
        self.flat_channels = [i for i, n in enumerate(built.control_names) if n.endswith(".flat")]
        self.rudder_channels = [i for i, n in enumerate(built.control_names)
                                if n.endswith(".rudder_angle")]
        if self.adjust != "none":
            if not self.flat_channels:
                raise EquilibriumNotFound("equilibrium.adjust needs a sail with a flat control")
            self.names.append("flat")
        if "yaw" not in locked and self.rudder_channels:
            self.names.append("rudder")
        self.target_speed = eq.target_boat_speed
        self.target_ride = eq.target_ride_height
        mp = built.mass
        self.l_ref = math.sqrt(max(np.trace(mp.inertia) / (3.0 * mp.mass), 1e-6))
        self.g = self.model.body[L.B_G]
        self.fixed = {}

    def unpack(self, u):
        vals = dict(self.fixed)
        vals.update(zip(self.names, u))
        if self.adjust == "flat_for_boat_speed":
            vals["boat_speed"] = self.target_speed
        b = self.built
        x = state_from_attitude(vals["boat_speed"], vals["leeway"], vals["heel"], vals["trim"],
                                vals["z0"], b.scenario.heading, b.tack_sign)
        ctrl = b.control_base.copy()
        if "flat" in vals:
            ctrl[self.flat_channels] = vals["flat"]
        if "rudder" in vals:
            ctrl[self.rudder_channels] = vals["rudder"]
        return x, ctrl, vals

    def residual(self, u):
        x, ctrl, _ = self.unpack(u)
        set_constant_controls(self.model, ctrl)
        # a locked surge / sway holds the candidate's own velocity (no drift correction)
        self.model.lock_value[:] = lock_values(x, self.model.locked)
        accelerations(T_STEADY, x, self.model, self.scr, False)
        acc = self.scr.acc
        r = np.concatenate([acc[:3] / self.g, acc[3:] * self.l_ref / self.g])
        if self.adjust == "flat_for_ride_height":
            ride = readable_states(x, self.built.tack_sign, self.built.main_hull_points_b)
            r = np.append(r, (ride["ride_height"] - self.target_ride) / 10.0)
        if not np.all(np.isfinite(r)):
            return np.full_like(r, 1e3)
        return r


_BOUNDS = {
    "boat_speed": (0.05, 50.0), "leeway": (-15 * DEG, 30 * DEG), "heel": (-30 * DEG, 50 * DEG),
    "trim": (-15 * DEG, 15 * DEG), "flat": (0.0, 1.0), "rudder": (-15 * DEG, 15 * DEG),
}
_SCALE = {"boat_speed": 1.0, "leeway": 0.01, "z0": 0.1, "heel": 0.01, "trim": 0.01,
          "flat": 0.1, "rudder": 0.01}


def _guesses(built, problem):
    """Starting points: the scenario's guess, then hull-borne and flying standard guesses."""
    g = built.scenario.equilibrium.initial_guess
    sc = built.scenario
    pts = built.main_hull_points_b
    draft = -min(0.0, float(readable_states(np.zeros(L.N_STATE), 1.0, pts)["ride_height"]))
    v_target = problem.target_speed
    user = {
        "boat_speed": g.boat_speed if g.boat_speed is not None else (v_target or 8.0),
        "leeway": g.leeway if g.leeway is not None else 2 * DEG,
        "heel": g.heel if g.heel is not None else 3 * DEG,
        "trim": g.trim if g.trim is not None else 0.0,
        "ride_height": g.ride_height if g.ride_height is not None else -0.5 * draft,
        "flat": 0.7, "rudder": 0.0,
    }
    if sc.simulation.initial_state is not None and sc.simulation.start == "state":
        s = sc.simulation.initial_state
        user.update(boat_speed=s.boat_speed, leeway=s.leeway, heel=s.heel, trim=s.trim,
                    ride_height=s.ride_height)
    out = [user]
    locked = set(sc.dofs.locked)
    keep = {"boat_speed": "surge" in locked or problem.target_speed is not None,
            "ride_height": "heave" in locked, "heel": "roll" in locked}
    for speed, ride, heel in ((5.0, -0.6 * draft, 2 * DEG), (10.0, -0.3 * draft, 5 * DEG),
                              (16.0, 1.0, 8 * DEG), (20.0, 1.5, 10 * DEG), (12.0, 0.5, 6 * DEG)):
        alt = {"boat_speed": speed, "ride_height": ride, "heel": heel}
        out.append(dict(user, **{k: v for k, v in alt.items() if not keep[k]}))
    return out


def solve_equilibrium(built, max_starts=None):
    """Solve the steady state of ``built`` (a BuiltModel); raise EquilibriumNotFound."""
    problem = _Problem(built)
    model = built.model
    saved = model.ctrl_v.copy()
    saved_locks = model.lock_value.copy()
    best = None
    windward = None  # first converged state heeled to windward
    n_eval = 0
    try:
        for k, g in enumerate(_guesses(built, problem)):
            if max_starts is not None and k >= max_starts:
                break
            z0 = z0_for_ride_height(g["ride_height"], g["heel"], g["trim"], built.tack_sign,
                                    built.main_hull_points_b)
            if k == 0:
                z0_user = z0
            elif "z0" not in problem.names:
                z0 = z0_user  # a locked heave keeps the CG height of the scenario's guess
            start = dict(g, z0=z0)
            problem.fixed = {n: start[n] for n in ("boat_speed", "leeway", "z0", "heel", "trim")}
            u0 = np.array([start[n] for n in problem.names])
            lo = np.array([_BOUNDS.get(n, (z0 - 15.0, z0 + 15.0))[0] for n in problem.names])
            hi = np.array([_BOUNDS.get(n, (z0 - 15.0, z0 + 15.0))[1] for n in problem.names])
            u0 = np.clip(u0, lo + 1e-9, hi - 1e-9)
            sol = least_squares(problem.residual, u0, bounds=(lo, hi),
                                x_scale=np.array([_SCALE[n] for n in problem.names]),
                                method="trf", xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=600)
            n_eval += sol.nfev
            err = float(np.max(np.abs(sol.fun))) if sol.fun.size else 0.0
            candidate = (err, sol.x, problem.fixed)
            if best is None or err < best[0]:
                best = candidate
            if err < RESIDUAL_TOL:
                # a state heeled to windward (its foil raised, the windward float in the water)
                # is kept only if no other start gives one heeled to leeward
                if problem.unpack(sol.x)[2]["heel"] >= -WINDWARD_HEEL:
                    best = candidate
                    break
                windward = windward or candidate
    finally:
        model.ctrl_v[:, :] = saved
        model.lock_value[:] = saved_locks
    if best[0] >= RESIDUAL_TOL and windward:
        best = windward
    err, u, fixed = best
    problem.fixed = fixed
    x, ctrl, vals = problem.unpack(u)
    if err >= RESIDUAL_TOL:
        q = readable_states(x, built.tack_sign, built.main_hull_points_b)
        raise EquilibriumNotFound(
            f"no equilibrium found within the bounds: best scaled residual {err:.2e} "
            f"(tolerance {RESIDUAL_TOL:.0e}) at boat speed {q['boat_speed'] / KN:.1f} kn, "
            f"heel {q['heel'] / DEG:.1f} deg, trim {q['trim'] / DEG:.1f} deg, leeway "
            f"{q['leeway'] / DEG:.1f} deg; try equilibrium.initial_guess or equilibrium.adjust")
    return _finish(built, problem, x, ctrl, vals, n_eval)


def _finish(built, problem, x, ctrl, vals, n_eval):
    model = built.model
    saved = model.ctrl_v.copy()
    scr = problem.scr
    saved_locks = model.lock_value.copy()
    set_constant_controls(model, ctrl)
    model.lock_value[:] = lock_values(x, model.locked)
    accelerations(T_STEADY, x, model, scr, True)
    model.ctrl_v[:, :] = saved
    model.lock_value[:] = saved_locks
    m = built.mass.generalised_mass
    gen = m @ scr.acc
    q = readable_states(x, built.tack_sign, built.main_hull_points_b)
    q = {k: float(v) for k, v in q.items()}
    i_sail = _first_sail(built)
    if i_sail is not None:
        q["awa"] = abs(float(scr.diag[i_sail, 0]))
        q["aws"] = float(scr.diag[i_sail, 1])
    else:
        q["awa"] = q["aws"] = float("nan")
    return Equilibrium(
        state=x, controls=ctrl, quantities=q,
        residual_force=float(np.max(np.abs(gen[:3]))),
        residual_moment=float(np.max(np.abs(gen[3:]))),
        flat=float(vals.get("flat", np.nan)), rudder_angle=float(vals.get("rudder", np.nan)),
        evaluations=n_eval, element_loads=scr.elem.copy(), element_diag=scr.diag.copy())


#: Flat step and lower limit of the depowering search of :func:`solve_depowered`.
DEPOWER_STEP = 0.05
DEPOWER_MIN_FLAT = 0.2


def solve_depowered(built):
    """Equilibrium at the configured sail power, or else at the largest flat that has one.

    A boat overpowered at full sail (no steady state within the bounds: it would heel past the
    bounds or accelerate beyond them) is depowered the way a VPP trims: the common flat of the
    sails is reduced in steps of DEPOWER_STEP down to DEPOWER_MIN_FLAT, and the first flat
    with an equilibrium, the fastest, is kept (``Equilibrium.depowered`` is then True).
    """
    try:
        return solve_equilibrium(built)
    except EquilibriumNotFound as first:
        failure = first
    channels = [i for i, n in enumerate(built.control_names) if n.endswith(".flat")]
    if not channels:
        raise failure
    base = built.control_base.copy()
    start = float(np.max(base[channels]))
    try:
        for flat in np.arange(start - DEPOWER_STEP, DEPOWER_MIN_FLAT - 1e-9, -DEPOWER_STEP):
            built.control_base[channels] = flat
            try:
                eq = solve_equilibrium(built)
            except EquilibriumNotFound:
                continue
            eq.flat = round(float(flat), 6)
            eq.depowered = True
            return eq
    finally:
        built.control_base[:] = base
    raise EquilibriumNotFound(f"{failure} (also with the sails depowered down to flat "
                              f"{DEPOWER_MIN_FLAT})")

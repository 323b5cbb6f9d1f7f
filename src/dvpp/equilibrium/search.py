"""Branch-aware equilibrium search: every distinct steady state, classified, with its stability.

A foiling trimaran has several steady states in the same wind: hull-borne (displacement), partly
foil-borne with a hull in the water (hybrid) and fully flying; a solver started from one guess
returns whichever it falls into. :func:`find_equilibria` therefore solves from a documented set
of starts (:func:`standard_starts`: the scenario's guess, displacement, hybrid on the central
hull, hybrid on the leeward float, flying low and high, and any ``extra_starts`` such as the
neighbouring solutions of a sweep: continuation), keeps the distinct converged states, and gives
each

* ``hulls_in_water``: the hulls whose immersed volume exceeds ``WET_VOLUME_FRACTION`` of the
  boat's displaced volume;
* ``branch``: 'flying' when no hull is in the water, else 'hybrid' when the appendages carry at
  least ``FOIL_BORNE_HYBRID`` of the weight (vertical force in R0), else 'displacement';
* ``stable`` and ``eigenvalues``: the linearisation with fixed controls (dvpp.stability).

States heeled to windward (heel below ``-WINDWARD_HEEL``) are set aside unless
``allow_windward``; the solver's bounds keep heel and trim inside the capsize and pitch-pole
limits, and a state at a bound is rejected (it is not an equilibrium of the free problem).

:func:`select` applies the rule: among the states of the requested branch ('fastest' = any),
the fastest stable one; when none is stable, the fastest one (its ``stable`` is False and the
caller is told). :func:`solve_depowered` searches the sail settings too: full sail, then the
flat in steps of ``DEPOWER_STEP`` down to ``DEPOWER_MIN_FLAT``, then the reef in steps of
``REEF_STEP`` down to ``DEPOWER_MIN_REEF`` at the smallest flat, each with continuation from the
previous setting's states; then, for the tip depths ``TIP_TRIM_DEPTHS``, the flat that holds
the ride height at which the L-foil tips are that deep upright (a stable flying band can be
narrower in flat than the grid's step); it refines the flat by half a step around the best and
returns the fastest stable state over all of them.
"""

import dataclasses
import math

import numpy as np

from dvpp.core import layout as L
from dvpp.equilibrium.problem import (DEG, KN, RESIDUAL_TOL, EquilibriumNotFound,
                                      SteadyProblem)
from dvpp.simulation.state import readable_states, z0_for_ride_height
from dvpp.stability import is_stable, linearize, mode_table

#: A hull is in the water when its immersed volume exceeds this fraction of the boat's.
WET_VOLUME_FRACTION = 1e-3
#: Hybrid (rather than displacement) when the appendages carry at least this weight fraction.
FOIL_BORNE_HYBRID = 0.5
#: Heel [rad] to windward beyond which a state is windward-heeled.
WINDWARD_HEEL = 1.0 * DEG
#: Start "flying on the tips": the deepest horizontal lifting strip this deep [m].
TIP_START_DEPTH = 0.3
#: Depowering also trims the flat for the L-foil tips this deep [m], upright: a foiler's
#: stable flying band is often that narrow in flat (docs/models.md §8).
TIP_TRIM_DEPTHS = (0.1, 0.2)
#: Two states are the same when they differ by less than these (SI).
SAME_STATE = {"boat_speed": 0.05, "heel": 0.2 * DEG, "trim": 0.1 * DEG, "leeway": 0.1 * DEG,
              "ride_height": 0.01, "flat": 1e-3}
#: Depowering search.
DEPOWER_STEP = 0.1
DEPOWER_MIN_FLAT = 0.2
REEF_STEP = 0.2
DEPOWER_MIN_REEF = 0.6
BRANCHES = ("fastest", "flying", "hybrid", "displacement")


def _draft(built):
    pts = built.main_hull_points_b
    return -min(0.0, float(readable_states(np.zeros(L.N_STATE), 1.0, pts)["ride_height"]))


def _lifting_depth(built, foils_only=False):
    """Depth [m] below the main hull's lowest point of the deepest horizontal lifting strip
    (|n.z_b| > 0.7: tips, elevators) of the deployed appendages (L-foils only with
    ``foils_only``), upright (0 if none)."""
    strips, par = built.model.strip, built.model.app_par
    pts = built.main_hull_points_b
    bottom = float(np.min(pts[:, 2]))
    deepest = bottom
    kinds = [a.kind for a in built.boat.appendages]
    for a in range(par.shape[0]):
        if par[a, L.A_ACTIVE] == 0.0 or (foils_only and kinds[a] != "l_foil"):
            continue
        s0, n = int(par[a, L.A_STRIP0]), int(par[a, L.A_NSTRIP])
        rows = strips[s0:s0 + n]
        flat = np.abs(rows[:, L.S_NZ]) > 0.7
        if flat.any():
            deepest = min(deepest, float(np.min(rows[flat, L.S_Z])))
    return bottom - deepest


def standard_starts(built, problem, initial_guess=None):
    """The documented starts (list of (label, dict of boat_speed, leeway, heel, trim,
    ride_height, flat, rudder)).

    Speeds scale with the true wind speed (TWS, floor 3 m/s) since a foiler sails at 0.5-2
    times it; ride heights with the main hull's draught, and, for the start flying on the
    tips, with the depth of the deepest horizontal lifting strip (tip, elevator) below the main
    hull, put ``TIP_START_DEPTH`` under the surface. Values a locked DOF or a target fixes are
    taken from the scenario's guess.
    """
    sc = built.scenario
    g = sc.equilibrium.initial_guess
    tws = max(sc.wind.tws, 3.0)
    draft = _draft(built)
    user = {
        "boat_speed": g.boat_speed if g.boat_speed is not None else (
            problem.target_speed or 0.8 * tws),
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
    if initial_guess:
        user.update({k: v for k, v in initial_guess.items() if v is not None})
    locked = set(sc.dofs.locked)
    keep = {"boat_speed": "surge" in locked or problem.target_speed is not None,
            "ride_height": "heave" in locked or problem.target_ride is not None,
            "heel": "roll" in locked, "trim": "pitch" in locked}
    target_ride = problem.target_ride
    families = [
        ("displacement", 0.6 * tws, -0.6 * draft, 2 * DEG, 0.0),
        ("hybrid_central", 1.2 * tws, -0.2 * draft, 3 * DEG, 0.3 * DEG),
        ("hybrid_float", 1.4 * tws, 0.4, 10 * DEG, 0.3 * DEG),
        ("flying_low", 1.6 * tws, 0.6, 6 * DEG, 0.3 * DEG),
        ("flying_high", 2.0 * tws, 1.3, 8 * DEG, 0.3 * DEG),
        ("flying_on_tips", 2.0 * tws, max(_lifting_depth(built) - TIP_START_DEPTH, 0.2),
         3 * DEG, 0.0),
    ]
    out = [("guess", user)]
    for label, speed, ride, heel, trim in families:
        alt = {"boat_speed": speed, "ride_height": ride, "heel": heel, "trim": trim}
        start = dict(user, **{k: v for k, v in alt.items() if not keep[k]})
        if target_ride is not None and "heave" not in locked:
            start["ride_height"] = target_ride
        out.append((label, start))
    return out


def _with_z0(built, problem, start):
    if "z0" in start:
        return dict(start)
    z0 = z0_for_ride_height(start["ride_height"], start["heel"], start["trim"],
                            built.tack_sign, built.main_hull_points_b)
    return dict(start, z0=z0)


def classify(built, eq):
    """Set ``hulls_in_water``, ``foil_borne_fraction`` and ``branch`` of an Equilibrium."""
    body = built.model.body
    weight = body[L.B_MASS] * body[L.B_G]
    volume = body[L.B_MASS] / body[L.B_RHO_W]
    r_0b_z = _earth_z_row(eq.state)
    elements = built.elements
    wet = [elements.names[e] for e in elements.with_role("buoyant")
           if eq.element_diag[e, L.DG_HULL_VOLUME] > WET_VOLUME_FRACTION * volume]
    app_fz = sum(float(r_0b_z @ eq.element_loads[e, :3]) for e in elements.with_role("lifting"))
    eq.hulls_in_water = wet
    eq.foil_borne_fraction = app_fz / weight
    if not wet:
        eq.branch = "flying"
    elif eq.foil_borne_fraction >= FOIL_BORNE_HYBRID:
        eq.branch = "hybrid"
    else:
        eq.branch = "displacement"
    return eq


def _earth_z_row(x):
    phi, theta = x[L.PHI], x[L.THETA]
    return np.array([-math.sin(theta), math.cos(theta) * math.sin(phi),
                     math.cos(theta) * math.cos(phi)])


def assess_stability(built, eq):
    """Linearise at ``eq`` with fixed controls: set eigenvalues, modes and stable."""
    lin = linearize(built, eq.state, eq.controls, controls=False)
    mp = built.mass
    l_ref = math.sqrt(max(np.trace(mp.inertia) / (3.0 * mp.mass), 1e-6))
    eq.eigenvalues = lin.eigenvalues
    eq.modes = mode_table(lin, l_ref)
    eq.stable = is_stable(eq.eigenvalues)
    return eq


def _same(a, b):
    qa, qb = a.quantities, b.quantities
    for key in ("boat_speed", "heel", "trim", "leeway", "ride_height"):
        if abs(qa[key] - qb[key]) > SAME_STATE[key]:
            return False
    fa, fb = a.flat, b.flat
    return not (np.isfinite(fa) and np.isfinite(fb) and abs(fa - fb) > SAME_STATE["flat"])


def _at_bound(problem, u, z0):
    lo, hi = problem.bounds(z0)
    span = hi - lo
    return bool(np.any((u - lo < 1e-6 * span) | (hi - u < 1e-6 * span)))


def find_equilibria(built, control_base=None, extra_starts=(), initial_guess=None,
                    allow_windward=False, stability=True, standard=True):
    """Every distinct accepted equilibrium from the starts (module docstring).

    Returns (list of Equilibrium, fastest first; the best residual met, as (scaled residual,
    readable quantities[, reasons the converged states were set aside]) or None; number of
    loads evaluations).
    """
    problem = SteadyProblem(built, control_base)
    starts = standard_starts(built, problem, initial_guess) if standard else []
    starts += [("continuation", s) for s in extra_starts]
    found, best, n_eval = [], None, 0
    rejected = []
    z0_guess = None
    for k, (label, start) in enumerate(starts):
        start = _with_z0(built, problem, start)
        if k == 0:
            z0_guess = start["z0"]
        elif "z0" not in problem.names and label != "continuation":
            start["z0"] = z0_guess  # a locked heave keeps the CG height of the guess
        err, u, fixed, nfev = problem.solve(start)
        n_eval += nfev
        if best is None or err < best[0]:
            x, _, _ = problem.unpack(u)
            best = (err, readable_states(x, built.tack_sign, built.main_hull_points_b))
        if err >= RESIDUAL_TOL:
            continue
        if _at_bound(problem, u, start["z0"]):
            rejected.append("at a bound of the search (heel and trim within the boat's limits)")
            continue
        eq = problem.finish(u, fixed, n_eval)
        if eq.quantities["heel"] < -WINDWARD_HEEL and not allow_windward:
            rejected.append(f"heeled to windward ({eq.quantities['heel'] / DEG:.1f} deg; "
                            f"equilibrium.allow_windward keeps it)")
            continue
        if any(_same(eq, other) for other in found):
            continue
        classify(built, eq)
        if stability:
            assess_stability(built, eq)
        found.append(eq)
    found.sort(key=lambda e: -e.quantities["boat_speed"])
    if best is not None and rejected:
        best = (best[0], best[1], rejected)
    return found, best, n_eval


def select(states, branch="fastest"):
    """The state chosen by the rule of the module docstring, or None."""
    if branch not in BRANCHES:
        raise ValueError(f"branch must be one of {', '.join(BRANCHES)}, got {branch!r}")
    pool = [s for s in states if branch == "fastest" or s.branch == branch]
    if not pool:
        return None
    stable = [s for s in pool if s.stable]
    return max(stable or pool, key=lambda s: s.quantities["boat_speed"])


def _not_found(built, best, what):
    if best is None:
        return EquilibriumNotFound(f"no equilibrium found ({what})")
    err, q = best[0], best[1]
    if len(best) > 2 and best[2]:
        reasons = sorted(set(best[2]))
        return EquilibriumNotFound(
            f"no accepted equilibrium{' on the ' + what + ' branch' if what != 'fastest' else ''}"
            f": the states found were set aside: {'; '.join(reasons)}")
    return EquilibriumNotFound(
        f"no equilibrium found{' on the ' + what + ' branch' if what != 'fastest' else ''} "
        f"within the bounds: best scaled residual {err:.2e} (tolerance {RESIDUAL_TOL:.0e}) at "
        f"boat speed {float(q['boat_speed']) / KN:.1f} kn, heel {float(q['heel']) / DEG:.1f} "
        f"deg, trim {float(q['trim']) / DEG:.1f} deg, leeway {float(q['leeway']) / DEG:.1f} "
        f"deg; try equilibrium.initial_guess or equilibrium.adjust")


def solve_equilibrium(built, branch="fastest", initial_guess=None, allow_windward=False,
                      extra_starts=()):
    """The equilibrium chosen by :func:`select` among all found; ``.branches`` lists them all.

    Raises EquilibriumNotFound when no start converges to an accepted state of that branch.
    """
    states, best, n_eval = find_equilibria(built, extra_starts=extra_starts,
                                           initial_guess=initial_guess,
                                           allow_windward=allow_windward)
    chosen = select(states, branch)
    if chosen is None:
        raise _not_found(built, best, branch)
    chosen.branches = states
    chosen.evaluations = n_eval
    return chosen


def _settings(built):
    """Coarse sail settings of the depowering search: (flat, reef) pairs, full sail first."""
    names = built.control_names
    has_flat = any(n.endswith(".flat") for n in names)
    has_reef = any(n.endswith(".reef") for n in names)
    out = [(None, None)]
    if has_flat:
        for flat in np.arange(1.0 - DEPOWER_STEP, DEPOWER_MIN_FLAT - 1e-9, -DEPOWER_STEP):
            out.append((round(float(flat), 6), None))
    if has_reef:
        for reef in np.arange(1.0 - REEF_STEP, DEPOWER_MIN_REEF - 1e-9, -REEF_STEP):
            out.append((DEPOWER_MIN_FLAT if has_flat else None, round(float(reef), 6)))
    return out


def _base_at(built, flat, reef):
    names = built.control_names
    base = built.control_base.copy()
    flat_ch = [i for i, n in enumerate(names) if n.endswith(".flat")]
    reef_ch = [i for i, n in enumerate(names) if n.endswith(".reef")]
    if flat is not None:
        base[flat_ch] = np.minimum(base[flat_ch], flat)
    if reef is not None:
        base[reef_ch] = np.minimum(base[reef_ch], reef)
    return base


def _select_lazily(built, candidates, branch):
    """:func:`select` assessing stability only as far as needed (fastest first)."""
    pool = [c for c in candidates if branch == "fastest" or c.branch == branch]
    pool.sort(key=lambda c: -c.quantities["boat_speed"])
    for c in pool:
        if c.stable is None:
            assess_stability(built, c)
        if c.stable:
            return c
    return pool[0] if pool else None


def solve_depowered(built, branch="fastest", initial_guess=None, allow_windward=False,
                    extra_starts=()):
    """The fastest stable state over the sail settings (module docstring).

    Settings: full sail, then the flat from 1 - DEPOWER_STEP down to DEPOWER_MIN_FLAT, then the
    reef down to DEPOWER_MIN_REEF at that flat; each setting starts from the states of the
    previous one (continuation; the standard starts where there are none) and from the two
    flying starts. Then the flats that put the L-foil tips TIP_TRIM_DEPTHS deep
    (:func:`_tip_trim_states`). Around the flat of the chosen state the search is refined by
    half a step on each side. Stability is
    assessed lazily, fastest state first. ``depowered`` is True when the chosen state is at a
    reduced flat or reef; ``branches`` holds every distinct state at the chosen setting.
    """
    candidates, best, n_total = [], None, 0
    by_setting = {}
    previous = []

    def solve_at(flat, reef, starts, standard):
        nonlocal best, n_total
        states, b, n_eval = find_equilibria(built, _base_at(built, flat, reef), starts,
                                            initial_guess, allow_windward, stability=False,
                                            standard=standard)
        n_total += n_eval
        if b is not None and (best is None or b[0] < best[0] or len(b) > 2):
            best = b
        for st in states:
            st.depowered = flat is not None or reef is not None
        by_setting[(flat, reef)] = states
        candidates.extend(states)
        return states

    # the flying starts are tried at every setting: a flying branch often exists only over a
    # band of sail power, which continuation from hull-borne states does not reach
    flying_starts = [st for label, st in standard_starts(built, SteadyProblem(built),
                                                         initial_guess)
                     if label in ("flying_high", "flying_on_tips")]
    for flat, reef in _settings(built):
        full = flat is None and reef is None
        starts = (list(extra_starts) if full else
                  [_state_start(e) for e in previous] + ([] if not previous else flying_starts))
        states = solve_at(flat, reef, starts, standard=full or not previous)
        previous = states or previous
    # flying with the foil tips just under the surface: the flat that holds that ride height
    for depth in TIP_TRIM_DEPTHS:
        states, n_eval = _tip_trim_states(built, depth, initial_guess, allow_windward)
        n_total += n_eval
        by_setting[("tips", depth)] = states
        candidates.extend(states)
    chosen = _select_lazily(built, candidates, branch)
    if chosen is not None and chosen.depowered and np.isfinite(chosen.reef) and chosen.reef >= 1.0:
        for flat in (chosen.flat + 0.5 * DEPOWER_STEP, chosen.flat - 0.5 * DEPOWER_STEP):
            if DEPOWER_MIN_FLAT - 1e-9 <= flat < 1.0:
                solve_at(round(float(flat), 6), None, [_state_start(chosen)], standard=False)
        chosen = _select_lazily(built, candidates, branch)
    if chosen is None:
        raise _not_found(built, best, branch)
    for setting, states in by_setting.items():
        if any(st is chosen for st in states):
            for st in states:
                if st.stable is None:
                    assess_stability(built, st)
            chosen.branches = states
    chosen.evaluations = n_total
    return chosen


def solve_case_equilibrium(built, extra_starts=(), first_starts=()):
    """The scenario's equilibrium: its branch rule, depowering when nothing is adjusted.

    ``extra_starts``: further starts (dicts like :func:`state_start`'s), e.g. the trim of a
    neighbouring design in a study. (Used by dvpp.run and dvpp.studies, which may not import
    dvpp.run.)

    ``first_starts`` (a study's fast path, :func:`quick_equilibrium`): when the scenario
    adjusts a setting (``equilibrium.adjust`` is not 'none'), these starts are solved alone
    first, and a state they reach is returned when it is on the requested branch and stable;
    otherwise the full search follows (with ``first_starts`` among its extra starts).
    """
    eq_cfg = built.scenario.equilibrium
    if eq_cfg.adjust == "crew":
        from dvpp.equilibrium.trim import trim_like_a_crew

        return trim_like_a_crew(built, rule=eq_cfg.rule, branch=eq_cfg.branch,
                                extra_starts=list(extra_starts) + list(first_starts),
                                allow_windward=eq_cfg.allow_windward).chosen
    if eq_cfg.adjust != "none" and first_starts:
        quick = quick_equilibrium(built, first_starts, eq_cfg.branch, eq_cfg.allow_windward)
        if quick is not None:
            return quick
        extra_starts = list(extra_starts) + list(first_starts)
    solve = solve_depowered if eq_cfg.adjust == "none" else solve_equilibrium
    return solve(built, branch=eq_cfg.branch, allow_windward=eq_cfg.allow_windward,
                 extra_starts=extra_starts)


def quick_equilibrium(built, starts, branch="fastest", allow_windward=False):
    """The state reached from ``starts`` alone when it is stable and on ``branch``, else None.

    The selection rule of :func:`select` is applied to the states these starts reach, with
    the same acceptance tests as the full search (residual, bounds, windward heel), so the
    result is a deterministic function of the starts. It is the full search's choice whenever
    the requested branch has one stable state at the scenario's target (the flying branch at
    a target ride height, as in the study files); when that branch has several stable states,
    the full search could return a faster one that these starts do not reach. ``branches``
    lists only the states these starts reached.
    """
    states, _, n_eval = find_equilibria(built, extra_starts=starts,
                                        allow_windward=allow_windward, standard=False)
    chosen = select(states, branch)
    if chosen is None or not chosen.stable:
        return None
    chosen.branches = states
    chosen.evaluations = n_eval
    return chosen


def state_start(eq):
    """A start of the search (for ``extra_starts``) at the solved state ``eq``."""
    return _state_start(eq)


def _tip_trim_states(built, depth, initial_guess, allow_windward):
    """States with the sail flat solved for the ride height at which the L-foil tips are
    ``depth`` [m] under the surface (upright), from the flying starts; (states, evaluations)."""
    ride = _lifting_depth(built, foils_only=True) - depth
    if ride <= 0.0 or not any(n.endswith(".flat") for n in built.control_names):
        return [], 0
    sc = built.scenario
    eq_cfg = sc.equilibrium.model_copy(update={"adjust": "flat_for_ride_height",
                                               "target_ride_height": float(ride)})
    trimmed = dataclasses.replace(built, scenario=sc.model_copy(update={"equilibrium": eq_cfg}))
    starts = [st for label, st in standard_starts(trimmed, SteadyProblem(trimmed), initial_guess)
              if label.startswith("flying")]
    states, _, n_eval = find_equilibria(trimmed, extra_starts=starts,
                                        allow_windward=allow_windward, stability=False,
                                        standard=False)
    states = [st for st in states if DEPOWER_MIN_FLAT - 1e-9 <= st.flat < 1.0]
    for st in states:
        st.depowered = True
    return states, n_eval


def _state_start(eq):
    q = eq.quantities
    return {"boat_speed": q["boat_speed"], "leeway": q["leeway"], "heel": q["heel"],
            "trim": q["trim"], "ride_height": q["ride_height"], "z0": float(eq.state[L.Z0]),
            "flat": eq.flat if np.isfinite(eq.flat) else 0.7,
            "rudder": eq.rudder_angle if np.isfinite(eq.rudder_angle) else 0.0}

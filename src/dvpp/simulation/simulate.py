"""Time-domain simulation driver: start state, schedules, chunked numba integration, result.

The run starts from the scenario's equilibrium (solved here unless given) or from a given
state, integrates with the compiled RK4 kernel in chunks (so that a progress bar can follow),
stops cleanly on an event and returns a :class:`SimulationResult` holding everything recorded
up to then.
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from dvpp.core import layout as L
from dvpp.core.integrate import integrate
from dvpp.equilibrium import solve_depowered, solve_equilibrium
from dvpp.simulation.convergence import BY_STATE_NAMES, convergence_times_by_state
from dvpp.simulation.model import calm_copy, control_schedule
from dvpp.simulation.results import make_dataset
from dvpp.simulation.state import lock_values, state_from_attitude, z0_for_ride_height

N_CHUNKS = 50


@dataclass
class SimulationResult:
    """A finished (or stopped) run."""

    dataset: object  # xarray.Dataset
    equilibrium: object  # dvpp.equilibrium.Equilibrium or None
    status: str  # 'completed' or the event that stopped the run
    events: list = field(default_factory=list)
    simulated_time: float = 0.0  # [s]
    wall_time: float = 0.0  # [s] of the integration (JIT compilation excluded)
    convergence_time: float = None  # [s] after the last perturbation, None if never
    convergence_by_state: dict = field(default_factory=dict)  # state -> [s] or None

    @property
    def completed(self):
        return self.status == "completed"


def initial_state(built, equilibrium):
    """State (12) and control baseline at t = 0."""
    sim = built.scenario.simulation
    if sim.start == "equilibrium":
        return equilibrium.state.copy(), equilibrium.controls.copy()
    s = sim.initial_state
    z0 = z0_for_ride_height(s.ride_height, s.heel, s.trim, built.tack_sign,
                            built.main_hull_points_b)
    x = state_from_attitude(s.boat_speed, s.leeway, s.heel, s.trim, z0,
                            built.scenario.heading, built.tack_sign)
    return x, built.control_base.copy()


def simulate(built, equilibrium=None, progress=None):
    """Run the scenario of ``built`` (a BuiltModel); ``progress(fraction)`` is called per chunk.

    Raises dvpp.equilibrium.EquilibriumNotFound if the run starts from an equilibrium that
    does not exist; without an ``equilibrium.adjust`` target an overpowered boat is first
    depowered (dvpp.equilibrium.solve_depowered).
    """
    sc = built.scenario
    sim = sc.simulation
    model = built.model
    if sim.start == "equilibrium" and equilibrium is None:
        solve = solve_depowered if sc.equilibrium.adjust == "none" else solve_equilibrium
        # in waves, the boat is trimmed in calm water, then sails into the (ramped-in) sea
        equilibrium = solve(calm_copy(built), branch=sc.equilibrium.branch,
                            allow_windward=sc.equilibrium.allow_windward)
    x0, base = initial_state(built, equilibrium)
    ctrl_t, ctrl_v, ctrl_n = control_schedule(base, built.control_names, sc.perturbations,
                                              sim.duration)
    # this run's schedule, around the trimmed controls, in a copy of the model tuple
    model = model._replace(ctrl_t=ctrl_t, ctrl_v=ctrl_v, ctrl_n=ctrl_n)
    dt = sim.dt
    n_steps = int(round(sim.duration / dt))
    every = max(int(round(sim.record_every / dt)), 1)
    n_rec = n_steps // every + 2
    n_elem = len(built.element_names)
    rec_t = np.full(n_rec, np.nan)
    rec_x = np.full((n_rec, L.N_STATE), np.nan)
    rec_tau = np.full((n_rec, 6), np.nan)
    rec_elem = np.full((n_rec, n_elem, 6), np.nan)
    rec_diag = np.full((n_rec, n_elem, L.N_DIAG), np.nan)
    rec_ctrl = np.full((n_rec, len(built.control_names)), np.nan)
    scr = built.scratch()
    scr.lock_value[:] = lock_values(x0, model.locked)
    # zero steps: compiles (or loads) the kernel and records the initial row, so that the wall
    # time below measures the integration alone
    integrate(x0, 0.0, 0, dt, every, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag,
              rec_ctrl)
    wall0 = time.perf_counter()
    chunk = max(every * int(math.ceil(n_steps / every / N_CHUNKS)), every)
    x = x0.copy()
    j = 0  # rows filled
    t = 0.0
    status = L.ST_OK
    done = 0
    while done < n_steps:
        steps = min(chunk, n_steps - done)
        start = max(j - 1, 0)  # the chunk's first row re-records the last state
        rows, status, t = integrate(
            x, done * dt, steps, dt, every, model, scr, rec_t[start:], rec_x[start:],
            rec_tau[start:], rec_elem[start:], rec_diag[start:], rec_ctrl[start:])
        j = start + rows
        x = rec_x[j - 1].copy()
        done += steps
        if progress is not None:
            progress(done / n_steps)
        if status != L.ST_OK:
            break
    wall = time.perf_counter() - wall0
    ds = make_dataset(built, rec_t[:j], rec_x[:j], rec_tau[:j], rec_elem[:j], rec_diag[:j],
                      rec_ctrl[:j], scr.oob)
    status_name = L.STATUS_NAMES[status]
    events = []
    if status != L.ST_OK:
        events.append({"type": status_name, "time_s": float(t)})
    t_conv = None
    by_state = {name: None for name in BY_STATE_NAMES.values()}
    if status == L.ST_OK:
        by_state = convergence_times_by_state(ds, sc, equilibrium)
        t_conv = None if any(v is None for v in by_state.values()) else max(by_state.values())
    ds.attrs["status"] = status_name
    ds.attrs["convergence_time_s"] = np.nan if t_conv is None else t_conv
    return SimulationResult(dataset=ds, equilibrium=equilibrium, status=status_name,
                            events=events, simulated_time=float(rec_t[j - 1]), wall_time=wall,
                            convergence_time=t_conv, convergence_by_state=by_state)

"""The live simulation behind ``dvpp play``: the one module that steps the boat.

Interface (kept small so that it can be ported onto a controller hook)::

    engine = PlayEngine(speed=1.0)
    engine.start(built)                 # trim (equilibrium) and first state
    engine.step(commands, wall_dt)      # advance wall_dt [s] of wall time x speed
    engine.state()                      # dict for the page (SI; see :meth:`PlayEngine.state`)

The integration is the compiled one of every run (dvpp.core.integrate.integrate, the same
loads function), in sub-chunks of :data:`CONTROL_DT` of simulated time during which the
controls are constant: the model's schedule (ctrl_t, ctrl_v, ctrl_n) holds one point per
channel, the commanded value. ``commands`` (all optional; SI):

* ``rudder`` [rad]: the rudder angle of every rudder (added to the trim's), positive trailing
  edge to port, which yaws the boat to port (psi increases);
* ``flat`` [-]: the flat of every sail of the set (0..1, 1 = full power);
* ``rake`` [rad]: added to the trim's rake of every L-foil (positive: tip forward);
* ``heading_hold`` (bool) and ``heading_target`` [rad, R0]: a proportional-derivative law on
  the rudder, delta = K_PSI (psi_target - psi) - K_R r, clipped to +-RUDDER_MAX, evaluated
  once per sub-chunk (10 Hz), replacing the manual rudder; a stand-in until the controllers
  exist;
* ``gust``: a true-wind gust of GUST_FACTOR x TWS, ramped up over GUST_RAMP, held GUST_HOLD
  and ramped down (constant per sub-chunk), started when the value changes (a counter).

Yaw is free (the scenario's ``dofs.locked`` minus yaw: the sailor steers) and the scenario's
perturbations are not applied. A run stopped by an event (capsize, pitch-pole, NaN) stays
stopped until :meth:`PlayEngine.reset`. Recorded rows (:meth:`start_recording`) become a
SimulationResult (:meth:`stop_recording`) that dvpp.run.write_outputs writes as a normal
result directory.
"""

import math
import time

import numpy as np

from dvpp.core import layout as L
from dvpp.core.integrate import integrate
from dvpp.equilibrium import solve_depowered, solve_equilibrium
from dvpp.simulation.internal import with_internal_states
from dvpp.simulation.model import calm_copy
from dvpp.simulation.results import make_dataset
from dvpp.simulation.simulate import SimulationResult, initial_state
from dvpp.simulation.state import lock_values, readable_states

CONTROL_DT = 0.1  # [s] simulated time with constant controls (the heading law's period)
MAX_WALL_DT = 0.25  # [s] a longer wall gap (a stalled page) is not caught up
K_PSI = 1.5  # [rad/rad] heading law: rudder per heading error
K_R = 2.0  # [rad/(rad/s)] heading law: rudder per yaw rate
RUDDER_MAX = math.radians(10.0)  # [rad] limit of the rudder command
GUST_FACTOR, GUST_RAMP, GUST_HOLD = 1.3, 2.0, 4.0  # [-], [s], [s]
MAX_RECORD_S = 3600.0  # [s] a recording stops growing after this (memory bound)


def play_scenario(scenario):
    """The scenario as played: yaw free, no perturbation."""
    dofs = scenario.dofs.model_copy(update={"locked": [d for d in scenario.dofs.locked
                                                       if d != "yaw"]})
    return scenario.model_copy(update={"dofs": dofs, "perturbations": []})


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class PlayEngine:
    """Real-time stepping of a BuiltModel (see the module docstring)."""

    def __init__(self, speed=1.0):
        self.speed = float(speed)  # simulated seconds per wall second
        self.built = None

    # --- set-up ------------------------------------------------------------------------
    def start(self, built, equilibrium=None):
        """Trim ``built`` (solved here unless ``equilibrium`` is given) and reset to it."""
        self.built = built
        sc = built.scenario
        if equilibrium is None:
            solve = solve_depowered if sc.equilibrium.adjust == "none" else solve_equilibrium
            equilibrium = solve(calm_copy(built), branch=sc.equilibrium.branch,
                                allow_windward=sc.equilibrium.allow_windward)
        self.equilibrium = equilibrium
        self.dt = sc.simulation.dt
        self.every = max(int(round(0.05 / self.dt)), 1)
        self.n_sub = max(self.every * int(round(CONTROL_DT / self.dt / self.every)), self.every)
        names = built.control_names
        self.i_rudder = [i for i, n in enumerate(names) if n.endswith(".rudder_angle")]
        self.i_flat = [i for i, n in enumerate(names) if n.endswith(".flat")]
        foils = {a.name for a in built.boat.appendages if a.kind == "l_foil"}
        self.i_rake = [i for i, n in enumerate(names)
                       if n.endswith(".rake") and n.split(".")[0] in foils]
        self.i_sail = built.elements.with_role("apparent_wind")
        self.tws0 = float(built.model.wind_par[L.W_TWS])
        self.chi = float(built.model.wind_par[L.W_CHI])
        self.scr = built.scratch()
        self.reset()

    def reset(self):
        """Back to the trim: state, controls, time 0, no gust; recording stopped."""
        built = self.built
        x0, base = initial_state(built, self.equilibrium)
        self.base = np.asarray(base, float).copy()
        self.model = built.model._replace(dirac=np.zeros((0, 3)))
        self.x = with_internal_states(self._model_with(self.base), x0)
        self.scr.lock_value[:] = lock_values(self.x, self.model.locked)
        self.t = 0.0
        self.status = "running"
        self.heading_target = float(self.x[L.PSI])
        self.gust_t0, self.gust_seen = None, None
        self.wall_in_integration = 0.0
        self.sim_integrated = 0.0
        self.recording = None
        n_rec = self.n_sub // self.every + 2
        n_el = len(built.element_names)
        self._rec = (np.zeros(n_rec), np.zeros((n_rec, self.x.shape[0])), np.zeros((n_rec, 6)),
                     np.zeros((n_rec, n_el, 6)), np.zeros((n_rec, n_el, L.N_DIAG)),
                     np.zeros((n_rec, len(built.control_names))))
        self.commanded = self.base.copy()
        rows = self._integrate(0, self.base)  # row 0 with its loads (compiles the kernel once)
        self._last = tuple(a[rows - 1].copy() for a in self._rec)

    def _model_with(self, u, wind_factor=1.0):
        nc = len(u)
        m = self.model._replace(ctrl_t=np.zeros((nc, 1)), ctrl_v=np.array(u, dtype=float).reshape(-1, 1),
                                ctrl_n=np.ones(nc))
        if wind_factor != 1.0:
            par = m.wind_par.copy()
            par[L.W_TWS] = self.tws0 * wind_factor
            m = m._replace(wind_par=par)
        return m

    def _integrate(self, n_steps, u, wind_factor=1.0):
        rec = self._rec
        rows, status, t = integrate(self.x, self.t, n_steps, self.dt, self.every,
                                    self._model_with(u, wind_factor), self.scr, *rec)
        if status != L.ST_OK:
            self.status = L.STATUS_NAMES[status]
        self.x = rec[1][rows - 1].copy()
        self.t = float(rec[0][rows - 1])
        return rows

    # --- commands ----------------------------------------------------------------------
    def gust_factor(self, t):
        """True-wind speed factor [-] of the current gust at time ``t`` [s]."""
        if self.gust_t0 is None:
            return 1.0
        s = t - self.gust_t0
        up = min(max(s / GUST_RAMP, 0.0), 1.0)
        down = min(max((GUST_RAMP + GUST_HOLD + GUST_RAMP - s) / GUST_RAMP, 0.0), 1.0)
        return 1.0 + (GUST_FACTOR - 1.0) * min(up, down)

    def controls_for(self, commands):
        """Control vector [rad or -] for ``commands`` at the current state."""
        u = self.base.copy()
        if commands.get("heading_hold"):
            target = commands.get("heading_target", self.heading_target)
            self.heading_target = float(target)
            err = _wrap(self.heading_target - float(self.x[L.PSI]))
            rudder = min(max(K_PSI * err - K_R * float(self.x[L.R]), -RUDDER_MAX), RUDDER_MAX)
        else:
            rudder = min(max(float(commands.get("rudder", 0.0)), -RUDDER_MAX), RUDDER_MAX)
            self.heading_target = float(self.x[L.PSI])
        for i in self.i_rudder:
            u[i] = self.base[i] + rudder
        if "flat" in commands:
            for i in self.i_flat:
                u[i] = min(max(float(commands["flat"]), 0.0), 1.0)
        for i in self.i_rake:
            u[i] = self.base[i] + float(commands.get("rake", 0.0))
        return u

    def step(self, commands, wall_dt):
        """Advance ``wall_dt`` [s] of wall time (at most MAX_WALL_DT) times ``speed``, in
        sub-chunks of CONTROL_DT with the controls of ``commands``; returns the simulated
        time advanced [s]."""
        if self.status != "running":
            return 0.0
        gust = commands.get("gust")
        if gust is not None and gust != self.gust_seen:
            if self.gust_seen is not None:
                self.gust_t0 = self.t
            self.gust_seen = gust
        n_total = int(round(min(wall_dt, MAX_WALL_DT) * self.speed / self.dt))
        t_start = self.t
        while n_total > 0 and self.status == "running":
            n = min(self.n_sub, n_total)
            u = self.controls_for(commands)
            self.commanded = u
            w0 = time.perf_counter()
            rows = self._integrate(n, u, self.gust_factor(self.t))
            self.wall_in_integration += time.perf_counter() - w0
            self.sim_integrated += n * self.dt
            self._last = tuple(a[rows - 1].copy() for a in self._rec)
            if self.recording is not None and self.t - self.recording["t0"] <= MAX_RECORD_S:
                for buf, a in zip(self.recording["rows"], self._rec):
                    buf.append(a[1:rows].copy())
            n_total -= n
        return self.t - t_start

    # --- output ------------------------------------------------------------------------
    def realtime_margin(self):
        """Wall time of the integration per simulated second [-] (< 1: faster than real
        time; None before any step)."""
        return self.wall_in_integration / self.sim_integrated if self.sim_integrated else None

    def state(self):
        """The current state for the page (SI): time [s], status, pose (x0, y0, z0 [m],
        phi, theta, psi [rad]), the readable states (boat_speed [m/s], heel, trim, leeway
        [rad], ride_height [m]), awa [rad], aws [m/s], vmg [m/s] (towards the true wind), the
        controls (names, values), the element forces (Rb [N]), the heading target [rad]."""
        b = self.built
        t, x, tau, elem, diag, ctrl = self._last
        rd = readable_states(x[None, :], b.tack_sign, b.main_hull_points_b)
        vx, vy = _earth_velocity(x)
        vmg = -(vx * math.cos(self.chi) + vy * math.sin(self.chi))
        awa = float(abs(diag[self.i_sail[0], 0])) if self.i_sail else None
        aws = float(diag[self.i_sail[0], 1]) if self.i_sail else None
        return {
            "t": float(t), "status": self.status, "recording": self.recording is not None,
            "pose": [float(v) for v in x[:6]], "rates": [float(v) for v in x[6:12]],
            "boat_speed": float(rd["boat_speed"][0]), "heel": float(rd["heel"][0]),
            "trim": float(rd["trim"][0]), "leeway": float(rd["leeway"][0]),
            "ride_height": float(rd["ride_height"][0]), "awa": awa, "aws": aws,
            "vmg": float(vmg), "tws": self.tws0 * self.gust_factor(float(t)),
            "controls": [float(v) for v in ctrl], "force": elem[:, :3].tolist(),
            "heading_target": self.heading_target, "speed": self.speed,
            "realtime_margin": self.realtime_margin(),
        }

    def start_recording(self):
        """Keep every recorded row from now on (the current state first)."""
        self.recording = {"t0": self.t, "wall0": time.perf_counter(),
                          "rows": [[a[None].copy()] for a in self._last]}

    def stop_recording(self):
        """The recorded rows as a SimulationResult (None when not recording); status
        'completed', or the event that stopped the boat."""
        rec, self.recording = self.recording, None
        if rec is None:
            return None
        t, x, tau, elem, diag, ctrl = (np.concatenate(r) for r in rec["rows"])
        ds = make_dataset(self.built, t, x, tau, elem, diag, ctrl, self.scr.oob)
        status = "completed" if self.status == "running" else self.status
        ds.attrs["status"] = status
        ds.attrs["convergence_time_s"] = np.nan
        ds.attrs["recorded_by"] = "dvpp play"
        events = [] if status == "completed" else [{"type": status, "time_s": float(t[-1])}]
        return SimulationResult(dataset=ds, equilibrium=self.equilibrium, status=status,
                                events=events, simulated_time=float(t[-1]),
                                wall_time=time.perf_counter() - rec["wall0"],
                                duration=float(t[-1] - t[0]))


def _earth_velocity(x):
    """Horizontal CG velocity (vx, vy) [m/s, R0] of a state."""
    from dvpp.core.frames import rotation_matrix

    v = rotation_matrix(x[L.PHI], x[L.THETA], x[L.PSI]) @ x[L.U:L.U + 3]
    return float(v[0]), float(v[1])

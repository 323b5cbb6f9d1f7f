"""Build the packed Model from a validated boat and scenario; control schedules; wind.

``build_model`` returns a :class:`BuiltModel`: the numba ``Model`` (float64 arrays) and the
metadata the user layer needs to read results back (element and control names, mass
properties, the tack, the main hull's offsets for the ride height).
"""

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from dvpp.core import layout as L
from dvpp.core.model import Model, make_scratch
from dvpp.core.unsteady_lift import N_LAG_STATES
from dvpp.core.waves import WP_N
from dvpp.elements.added_mass import appendage_added_mass, sail_added_mass
from dvpp.elements.appendage import appendage_controls, pack_appendage
from dvpp.elements.controllers import law_state_names, pack_control_laws
from dvpp.elements.hull import ANGLE_MARGIN, pack_hull, table_grid
from dvpp.elements.hull_radiation import pack_radiation
from dvpp.elements.hull_waves import pack_hull_stations, pack_pressure_panels
from dvpp.elements.mass import mass_properties
from dvpp.elements.registry import KINDS, ElementIndex
from dvpp.elements.planing_hull import pack_planing
from dvpp.elements.unsteady_lift import lag_state_names, lag_table
from dvpp.elements.sail import pack_sail, pack_windage, sail_controls
from dvpp.elements.table import pack_tables
from dvpp.environment.waves import build_sea, calm_sea
from dvpp.preprocess.cache import cached, geometry_key
from dvpp.preprocess.lifting_line import circulation_table

#: Velocity-constraint drift correction of locked DOFs [1/s].
BAUMGARTE_RATE = 5.0


@dataclass
class BuiltModel:
    """The packed model and everything needed to interpret its arrays."""

    model: Model
    boat: object
    scenario: object
    mass: object
    #: the elements in scr.elem order, their kinds and load models (dvpp.elements.registry)
    elements: ElementIndex
    control_names: list  # "element.control"
    control_base: np.ndarray  # baseline value of each control channel [rad or -]
    tack_sign: float  # +1 wind over port (leeward = starboard), -1 starboard tack
    main_hull_points_b: np.ndarray  # (n, 3) offsets points of the first hull in Rb [m]
    sail_names: list = field(default_factory=list)
    #: lifting surfaces with a circulation lag ('appendage.panelJ'), in internal-state order
    lag_names: list = field(default_factory=list)
    #: radiation memory states ('hull.force-dof_velocity-dof.k'), after the lag states
    radiation_state_names: list = field(default_factory=list)
    #: hulls with BEM radiation (hydrodynamics.radiation)
    radiation_hulls: list = field(default_factory=list)
    #: controllers' internal states ('law.integral', dvpp.core.controllers), after the
    #: radiation states
    controller_state_names: list = field(default_factory=list)

    def scratch(self):
        """Fresh scratch buffers for this model."""
        return make_scratch(self.model)

    @property
    def element_names(self):
        """Name of every element, in scr.elem order."""
        return list(self.elements.names)

    @property
    def element_kinds(self):
        """Kind of every element ('hull', 'appendage', 'sail', 'windage')."""
        return list(self.elements.kinds)

    def control_index(self, target):
        """Channel index of a control 'element.control'."""
        return self.control_names.index(target)

    @property
    def n_hull(self):
        return self.model.hull_par.shape[0]

    @property
    def n_app(self):
        return self.model.app_par.shape[0]


def _pad(rows, width):
    out = np.zeros((len(rows), width))
    for i, r in enumerate(rows):
        out[i, :len(r)] = r
    return out


def _hull_points(hull, cg_design):
    """All offsets points (both sides) of a hull in Rb [m], for the ride height."""
    pts = []
    for s in hull.stations:
        for z, hb in zip(s.z, s.half_breadth):
            for y in (hb, -hb):
                pts.append((s.x, y, z))
    return np.asarray(pts) + np.asarray(hull.position, dtype=float) - cg_design


def wind_direction_to(scenario):
    """R0 angle chi0 [rad] toward which the true wind blows, from TWA/tack or TWD."""
    wind = scenario.wind
    if wind.twa is not None:
        s = 1.0 if wind.tack == "port" else -1.0
        from_angle = scenario.heading + s * wind.twa
    else:
        from_angle = -wind.twd  # meteorological (clockwise from North) -> R0 (towards West)
    return from_angle + math.pi


def tack_sign(scenario):
    """+1 when the true wind comes over port at the initial heading (port tack), else -1."""
    wind = scenario.wind
    if wind.twa is not None:
        return 1.0 if wind.tack == "port" else -1.0
    from_angle = -wind.twd  # R0 angle the wind comes from
    relative = math.atan2(math.sin(from_angle - scenario.heading),
                          math.cos(from_angle - scenario.heading))
    return 1.0 if relative >= 0.0 else -1.0


def dirac_table(perturbations, locked, tack):
    """(n, 3) rows (time [s], DOF index, displacement) of the Dirac perturbations.

    Roll and sway amounts are given to leeward (more heel, drift to leeward) like heel and
    leeway, so they take the tack's sign; a Dirac on a locked DOF has no effect and is dropped.
    """
    rows = []
    for p in perturbations:
        if p.type != "dirac" or p.dof in locked:
            continue
        k = L.DOF_NAMES.index(p.dof)
        amount = p.amount
        if p.dof == "roll":
            amount *= tack
        elif p.dof == "sway":
            amount *= -tack
        rows.append([p.at, k, amount])
    return np.asarray(sorted(rows), float).reshape(-1, 3)


def wind_time_table(wind):
    """Piecewise-linear (time [s], speed factor [-], direction change [rad, R0 sense]).

    Steps and ramps in ``changes`` give a base series; the gust ``table`` multiplies its speed
    factor and adds its direction change (sampled at the union of the break points). Positive
    direction changes in the file are veers (clockwise seen from above): negative in R0.
    """
    tws0 = wind.tws
    times = [0.0]
    factor = [1.0]
    dirs = [0.0]
    for ch in sorted(wind.changes, key=lambda c: c.at):
        f_new = (ch.tws / tws0 if tws0 > 0 else 1.0) if ch.tws is not None else factor[-1]
        d_new = -ch.direction_change if ch.direction_change is not None else dirs[-1]
        t_end = ch.at + (ch.duration if ch.kind == "ramp" and ch.duration else 1e-6)
        times += [ch.at, t_end]
        factor += [factor[-1], f_new]
        dirs += [dirs[-1], d_new]
    times, factor, dirs = np.array(times), np.array(factor), np.array(dirs)
    if wind.table is not None:
        tt = np.asarray(wind.table.time, float)
        tf = np.asarray(wind.table.tws_factor, float)
        td = -np.asarray(wind.table.direction_changes(), float)
        grid = np.unique(np.concatenate([times, tt]))
        factor = np.interp(grid, times, factor) * np.interp(grid, tt, tf)
        dirs = np.interp(grid, times, dirs) + np.interp(grid, tt, td)
        times = grid
    if len(times) == 1:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    return times, factor, dirs


def _wind_par(scenario, n_tab):
    wind = scenario.wind
    par = np.zeros(L.N_WIND_PAR)
    par[L.W_TWS] = wind.tws
    par[L.W_CHI] = wind_direction_to(scenario)
    law = wind.gradient.law
    par[L.W_LAW] = {"none": L.LAW_NONE, "power": L.LAW_POWER, "log": L.LAW_LOG}[law]
    par[L.W_EXP] = wind.gradient.exponent or 0.0
    par[L.W_Z0] = wind.gradient.roughness or 0.0
    par[L.W_ZREF] = wind.gradient.reference_height
    par[L.W_NTAB] = n_tab
    return par


def control_schedule(base, names, perturbations, t_end):
    """Schedule arrays (ctrl_t, ctrl_v, ctrl_n) from baseline values and control perturbations.

    A step is a 1 microsecond ramp (well below any time step); values hold outside the table.
    """
    pts = [[(0.0, float(b))] for b in base]
    for p in sorted((p for p in perturbations if p.type == "control"), key=lambda p: p.at):
        c = names.index(p.target)
        last = pts[c][-1][1]
        dur = p.duration if p.kind == "ramp" and p.duration else 1e-6
        pts[c] += [(p.at, last), (p.at + dur, float(p.value))]
    n_max = max((len(p) for p in pts), default=1)
    ctrl_t = np.zeros((len(base), n_max))
    ctrl_v = np.zeros((len(base), n_max))
    ctrl_n = np.zeros(len(base))
    for c, p in enumerate(pts):
        p = sorted(p, key=lambda tv: tv[0])
        for k, (t, v) in enumerate(p):
            ctrl_t[c, k], ctrl_v[c, k] = t, v
        ctrl_n[c] = len(p)
    return ctrl_t, ctrl_v, ctrl_n


def _register_controls(element, defaults, settings, names, base):
    """Append the control channels of an element; return {control name: channel index}.

    ``defaults`` maps each control to the boat file's value; the scenario's ``settings`` entry
    for the element (if any) overrides it.
    """
    setting = settings.get(element.name)
    idx = {}
    for cname, default in defaults.items():
        value = getattr(setting, cname, None) if setting is not None else None
        idx[cname] = len(names)
        names.append(f"{element.name}.{cname}")
        base.append(default if value is None else value)
    return idx


FREE_SURFACE_CODES = {"auto": L.FS_AUTO, "negative": L.FS_NEGATIVE, "wall": L.FS_WALL,
                      "none": L.FS_NONE}


def set_appendage_model(app, packed):
    """Fill the load-model columns of a packed appendage row; return its lifting-line table
    (s nodes [m], K [m]) or None for the strip model."""
    row, strips = packed.row, packed.strips
    row[L.A_A0] = app.section.lift_slope
    row[L.A_CREF] = strips[0, L.S_CHORD]
    row[L.A_FS] = FREE_SURFACE_CODES[app.free_surface]
    if app.model in ("strip", "table"):  # a table's: dvpp.elements.table marks it
        row[L.A_MODEL] = L.MODEL_STRIP
        row[L.A_NSNODE] = 0
        return None
    row[L.A_MODEL] = L.MODEL_LIFTING_LINE
    # cached by the appendage's geometry (its packed strips, section slope, first panel) and
    # the table's nodes per strip
    per_strip = int(app.immersion_nodes_per_strip)
    key = geometry_key(strips, float(app.section.lift_slope), float(row[L.A_L1]), per_strip)
    nodes, table = cached("lifting_line", key, lambda: circulation_table(
        strips, app.section.lift_slope, row[L.A_L1], per_strip))
    row[L.A_NSNODE] = nodes.size
    row[L.A_NPS] = per_strip
    return nodes, table


def pack_lifting_line_tables(tables):
    """Zero-padded (n_app, n_s) nodes and (n_app, size) tables, each appendage's
    (n_s_a, N_LL_K, 2, n_a, n_a) table with each matrix transposed, flattened in C order
    (dvpp.core.lifting_line sweeps it by columns)."""
    used = [t for t in tables if t is not None]
    n_s = max((t[0].size for t in used), default=1)
    size = max((t[1].size for t in used), default=1)
    ll_s = np.zeros((max(len(tables), 1), n_s))
    ll_k = np.zeros((max(len(tables), 1), size))
    for a, t in enumerate(tables):
        if t is None:
            continue
        nodes, table = t
        ll_s[a, :nodes.size] = nodes
        ll_k[a, :table.size] = table.transpose(0, 1, 2, 4, 3).ravel()
    return ll_s, ll_k


@dataclass
class _Build:
    """What the packing stages of :func:`build_model` share: the validated inputs, their mass
    properties, the tack, the sail set, the element index and the control channels."""

    boat: object
    scenario: object
    mass: object
    tack: float
    sails: list
    elements: ElementIndex
    control_names: list
    control_base: list
    app_controls: list  # per appendage: {control: channel}
    sail_controls: list  # per sail of the set: {control: channel}

    @property
    def cg(self):
        return self.mass.cg_design

    @classmethod
    def of(cls, boat, scenario):
        sails = boat.sails_in_set(scenario.sail_set)
        names, base = [], []  # controls: appendages then sails
        app_idx = [_register_controls(a, appendage_controls(a), scenario.settings.appendages,
                                      names, base) for a in boat.appendages]
        sail_idx = [_register_controls(s, sail_controls(s), scenario.settings.sails, names, base)
                    for s in sails]
        return cls(boat=boat, scenario=scenario, mass=mass_properties(boat),
                   tack=tack_sign(scenario), sails=sails,
                   elements=ElementIndex.of(boat, scenario, sails), control_names=names,
                   control_base=base, app_controls=app_idx, sail_controls=sail_idx)

    def limits(self):
        """(capsize heel, pitch-pole trim) [rad]: the scenario's event limits, else the boat's."""
        ev, lim = self.scenario.events, self.boat.limits
        return ev.capsize_heel or lim.capsize_heel, ev.pitchpole_trim or lim.pitchpole_trim


def _pack_hulls(b):
    """The hull rows (a list, completed by later stages) and the hulls' tables: hydrostatics
    (hull.hydrostatic), added-volume stations and pressure panels (waves), 2D+t sections
    (hull.planing)."""
    capsize, pitchpole = b.limits()
    theta_max = min(pitchpole + ANGLE_MARGIN, math.radians(80.0))
    phi_max = min(capsize + ANGLE_MARGIN, math.radians(85.0))
    z_ranges, grid = table_grid(b.boat.hulls, theta_max, phi_max)
    rows, tabs, rr_fn, rr = [], [], [], []
    for h, z_range in zip(b.boat.hulls, z_ranges):
        row, tab, (fn, r) = pack_hull(h, b.cg, z_range, grid, theta_max, phi_max)
        rows.append(row)
        tabs.append(tab)
        rr_fn.append(fn)
        rr.append(r)
    st_tabs = [pack_hull_stations(h, b.cg) for h in b.boat.hulls]
    n_st = max(t.shape[0] for t in st_tabs)
    hull_st = np.zeros((len(st_tabs), n_st, L.N_HS))
    for i, tab in enumerate(st_tabs):
        hull_st[i, :tab.shape[0]] = tab
        rows[i][L.H_NST] = tab.shape[0]
    waves = getattr(b.scenario, "waves", None)
    return rows, {
        "hull_tab": np.ascontiguousarray(np.stack(tabs)),
        "hull_rr_fn": _pad(rr_fn, max(len(f) for f in rr_fn)),
        "hull_rr": _pad(rr, max(len(f) for f in rr)),
        "hull_st": hull_st,
        "plan_sec": pack_planing(b.boat.hulls, b.cg, rows),  # dvpp.core.planing_hull
        "hull_fk": pack_pressure_panels(b.boat.hulls, b.cg, rows,
                                        waves is not None and waves.froude_krylov == "pressure"),
    }


def _pack_appendages(b):
    """(first strip of each appendage, fields): the appendage rows and strips, the
    lifting-line tables (appendage.lifting_line) and the strip model's presence."""
    windward_side = "port" if b.tack > 0 else "starboard"
    rows, strips, ll_tables, strip0 = [], [], [], []
    n_strip = 0
    for i, a in enumerate(b.boat.appendages):
        active = not (a.retract_when_windward and a.side == windward_side)
        strip0.append(n_strip)
        packed = pack_appendage(a, i, n_strip, b.cg, b.app_controls[i], active)
        ll_tables.append(set_appendage_model(a, packed))
        rows.append(packed.row)
        strips.append(packed.strips)
        n_strip += packed.strips.shape[0]
    ll_s, ll_k = pack_lifting_line_tables(ll_tables)
    return strip0, {
        "app_par": _pad(rows, L.N_APP_PAR),
        "strip": np.vstack(strips) if strips else np.zeros((0, L.N_STRIP_PAR)),
        "ll_s": ll_s,
        "ll_k": ll_k,
        "strip_model": (np.ones(1) if any("appendage.strip" in m for m in b.elements.models)
                        else None),
    }


def _pack_sails(b):
    """The sails of the set, then the windage elements (one kernel, dvpp.core.sail)."""
    rows, tabs = [], []
    for s, idx in zip(b.sails, b.sail_controls):
        row, tab = pack_sail(s, b.cg, idx)
        rows.append(row)
        tabs.append(tab)
    for wnd in b.boat.windage:
        rows.append(pack_windage(wnd, b.cg))
        tabs.append((np.zeros(1), np.zeros(1), np.zeros(1)))
    n_tab = max(len(t[0]) for t in tabs) if tabs else 1
    return {"sail_par": _pad(rows, L.N_SAIL_PAR),
            "sail_awa": _pad([t[0] for t in tabs], n_tab),
            "sail_cl": _pad([t[1] for t in tabs], n_tab),
            "sail_cd": _pad([t[2] for t in tabs], n_tab)}


def _pack_scenario(b):
    """Wind, sea, locked DOFs, control schedule and perturbations of the scenario."""
    sc, env = b.scenario, b.boat.environment
    wt, wf, wd = wind_time_table(sc.wind)
    wave, wave_par = build_sea(getattr(sc, "waves", None), sc.heading, env.gravity)
    ctrl_t, ctrl_v, ctrl_n = control_schedule(np.asarray(b.control_base, dtype=float),
                                              b.control_names, sc.perturbations,
                                              sc.simulation.duration)
    impulses = [[p.at, p.at + p.duration, *p.force, *p.moment]
                for p in sc.perturbations if p.type == "impulse"]
    return {
        "locked": np.array([1.0 if d in sc.dofs.locked else 0.0 for d in L.DOF_NAMES]),
        "wind_par": _wind_par(sc, len(wt)),
        "wind_t": np.asarray(wt, float) if len(wt) else np.zeros(1),
        "wind_f": np.asarray(wf, float) if len(wt) else np.ones(1),
        "wind_d": np.asarray(wd, float) if len(wt) else np.zeros(1),
        "ctrl_t": ctrl_t, "ctrl_v": ctrl_v, "ctrl_n": ctrl_n,
        "impulse": np.asarray(impulses, float).reshape(-1, 8),
        "dirac": dirac_table(sc.perturbations, sc.dofs.locked, b.tack),
        "wave": wave, "wave_par": wave_par,
    }


def _pack_body(b, app_par, strip):
    """(mass properties with the added masses, fields): the body scalars, inertia, generalised
    mass and its inverse, damping. The appendages' added mass comes from their wetted strips
    (eq. 58) at rest upright on the DWL, the sail set's from eq. 73 generalised (each sail a
    plate lumped at its CE)."""
    env = b.boat.environment
    capsize, pitchpole = b.limits()
    body = np.zeros(L.N_BODY)
    body[L.B_MASS] = b.mass.mass
    body[L.B_G] = env.gravity
    body[L.B_RHO_W] = env.water_density
    body[L.B_RHO_A] = env.air_density
    body[L.B_NU_W] = env.water_kinematic_viscosity
    body[L.B_CAPSIZE] = capsize
    body[L.B_PITCHPOLE] = pitchpole
    body[L.B_BAUMGARTE] = BAUMGARTE_RATE
    base = np.asarray(b.control_base, dtype=float)
    mp = dataclasses.replace(b.mass, appendage_added_mass=appendage_added_mass(
        app_par, strip, base, env.water_density, -b.cg[2]),
        sail_added_mass=sail_added_mass(b.sails, b.cg, env.air_density))
    return mp, {"body": body, "inertia": mp.inertia.copy(),
                "minv": np.linalg.inv(mp.generalised_mass), "damping": mp.damping.copy(),
                "gmass": mp.generalised_mass}


def _pack_internal_states(b, hull_rows, app_strip0, wave_par):
    """(lag on, radiation, fields): the internal states after the 12 body states, in order: the
    circulation lag of every panel (docs/models.md §12.1), the hulls' radiation memory (§12.2,
    hull.radiation; marks the radiating hulls' rows), the controllers' (§9b)."""
    sc, boat, env = b.scenario, b.boat, b.boat.environment
    lag_on = sc.hydrodynamics.lift_lag_on(wave_par[WP_N] > 0.0) and len(boat.appendages) > 0
    lag_par = (lag_table(boat.appendages, app_strip0, L.N_STATE) if lag_on
               else np.zeros((0, L.N_LAG_PAR)))
    first = L.N_STATE + N_LAG_STATES * lag_par.shape[0]
    radiation = pack_radiation(boat, sc.hydrodynamics.radiation, b.cg, first,
                               env.water_density, env.gravity)
    for h, r in radiation.hull_rows.items():
        hull_rows[h][L.H_RAD] = r + 1
    first += radiation.rad_b.shape[0]
    ctrl_law, ctrl_tab = pack_control_laws(sc.control, b.control_names, b.tack, first,
                                           boat.actuators, sc.simulation.duration,
                                           sc.simulation.dt)
    return lag_on, radiation, {
        "lag_par": lag_par, "rad_hull": radiation.rad_hull, "rad_pair": radiation.rad_pair,
        "rad_a": radiation.rad_a, "rad_b": radiation.rad_b, "rad_c": radiation.rad_c,
        "rad_mass": radiation.rad_mass, "rad_damp": radiation.rad_damp,
        "ctrl_law": ctrl_law, "ctrl_tab": ctrl_tab,
        "ctrl_model": np.ones(1) if ctrl_law.shape[0] > 0 else None,
    }


def build_model(boat, scenario):
    """Pack a validated boat and scenario (dvpp.config objects) into a :class:`BuiltModel`.

    One stage per part of the model (the element kinds' packers, the scenario, the body, the
    internal states), each returning its Model fields; the element order, spans and load
    models come from the registry (dvpp.elements.registry.ElementIndex).
    """
    b = _Build.of(boat, scenario)
    hull_rows, fields = _pack_hulls(b)
    app_strip0, app_fields = _pack_appendages(b)
    fields.update(app_fields)
    fields.update(_pack_sails(b))
    fields.update(_pack_scenario(b))
    mp, body_fields = _pack_body(b, fields["app_par"], fields["strip"])
    fields.update(body_fields)
    lag_on, radiation, internal = _pack_internal_states(b, hull_rows, app_strip0,
                                                        fields["wave_par"])
    fields.update(internal)
    fields.update(pack_tables(b, fields, hull_rows))  # model: table (dvpp.elements.table)
    fields["hull_par"] = _pad(hull_rows, L.N_HULL_PAR)
    fields["elem_span"] = np.array([b.elements.span(kind.name) for kind in KINDS], dtype=float)
    return BuiltModel(
        model=Model(**fields), boat=boat, scenario=scenario, mass=mp, elements=b.elements,
        control_names=b.control_names, control_base=np.asarray(b.control_base, dtype=float),
        tack_sign=b.tack, main_hull_points_b=_hull_points(boat.hulls[0], b.cg),
        sail_names=[s.name for s in b.sails],
        lag_names=lag_state_names(boat.appendages) if lag_on else [],
        radiation_state_names=radiation.state_names,
        radiation_hulls=[boat.hulls[h].name for h in radiation.hull_rows],
        controller_state_names=law_state_names(scenario.control, boat.actuators,
                                               b.control_names),
    )


def with_true_wind(built, tws, twa):
    """A copy of ``built`` in another steady true wind on the same tack: TWS [m/s], TWA [rad].

    Only the wind parameters change (the hull tables, strips and controls are shared), so a
    polar sweep does not rebuild the model; a change of tack changes which appendages are
    raised and needs :func:`build_model`.
    """
    wind = built.scenario.wind.model_copy(update={"tws": float(tws), "twa": float(twa),
                                                  "twd": None})
    scenario = built.scenario.model_copy(update={"wind": wind})
    par = _wind_par(scenario, int(built.model.wind_par[L.W_NTAB]))
    return dataclasses.replace(built, scenario=scenario, model=built.model._replace(wind_par=par))


def calm_copy(built):
    """A copy of ``built`` in calm water (the same boat and scenario, no wave component): the
    equilibrium a run in waves starts from is trimmed in calm water."""
    if built.model.wave_par[WP_N] == 0.0:
        return built
    wave, wave_par = calm_sea()
    return dataclasses.replace(built, model=built.model._replace(wave=wave, wave_par=wave_par))

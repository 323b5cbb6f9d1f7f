"""Tables sampled from dvpp's own physical element models (the round trip of docs/surfaces.md:
a table of a model's loads must reproduce that model's loads and trim).

A hull's table holds its *hydrodynamic* loads only (friction, residuary resistance, side force,
Munk moment, 2D+t dynamic lift), in Rb about the design CG: the physical loads of the hull
minus those of the same hull with its hydrodynamics off (``H_TABLE`` set, the hydrostatics
alone), since on ``model: table`` the hydrostatics stay the offsets' (dvpp.elements.table).
Each node is a steady state: the reference point at the given height, the attitude (heel,
trim, heading 0), and the boat moving horizontally over calm water at the given speed and
leeway (the heading-frame angle of dvpp.core.table's ``leeway``), no rotation.
"""

import itertools

import numpy as np

from dvpp.config.table_file import INPUTS, ResponseTable
from dvpp.core import layout as L
from dvpp.core.frames import rotation_zyx
from dvpp.core.loads import loads
from dvpp.elements.table import probe_points


def steady_state(speed, leeway, heel, trim, height, ref_b):
    """State x (12) of a steady calm-water state: reference point ``ref_b`` (Rb) [m] at earth
    height ``height`` [m], heel and trim [rad], heading 0, horizontal velocity ``speed`` [m/s]
    at ``leeway`` [rad] from the heading (> 0 towards +y0)."""
    x = np.zeros(L.N_STATE)
    r = np.zeros((3, 3))
    rotation_zyx(heel, trim, 0.0, r)
    x[L.PHI], x[L.THETA] = heel, trim
    x[L.Z0] = height - float(r[2] @ np.asarray(ref_b, float))
    v0 = np.array([speed * np.cos(leeway), speed * np.sin(leeway), 0.0])
    x[L.U:L.U + 3] = r.T @ v0
    return x


def hull_hydrodynamic_loads(built, hull, states, ctrl=None):
    """(n, 6) hydrodynamic loads [N, N m] in Rb about the CG of hull row ``hull`` at each state
    of ``states`` (n, 12): the physical loads minus the hydrostatics alone (module doc)."""
    e = built.elements.span("hull")[0] + hull
    hp = built.model.hull_par.copy()
    hp[hull, L.H_TABLE] = 1.0
    hp[hull, L.H_PLAN] = 0.0
    static = built.model._replace(hull_par=hp)
    ctrl = np.asarray(built.control_base if ctrl is None else ctrl, float)
    scr = built.scratch()
    tau = np.zeros(6)
    out = np.zeros((len(states), 6))
    for i, x in enumerate(states):
        loads(0.0, x, ctrl, built.model, scr, False, tau)
        full = scr.elem[e].copy()
        loads(0.0, x, ctrl, static, scr, False, tau)
        out[i] = full - scr.elem[e]
    return out


def sample_hull_table(built, hull_name, axes, source=""):
    """A :class:`ResponseTable` of hull ``hull_name``'s hydrodynamic loads over ``axes``
    ({name: nodes [SI]} with names among speed, leeway, heel, trim, height; the others are
    held at 0, the height at the design CG's), in the body frame about the design CG."""
    hull = [h.name for h in built.boat.hulls].index(hull_name)
    names = list(axes)
    bad = [n for n in names if n not in ("speed", "leeway", "heel", "trim", "height")]
    if bad:
        raise ValueError(f"cannot sample a hull over '{bad[0]}'")
    nodes = [np.asarray(axes[n], float) for n in names]
    ref_b = np.zeros(3)  # the design CG, Rb origin
    states = []
    for combo in itertools.product(*nodes):
        v = dict(zip(names, combo))
        states.append(steady_state(v.get("speed", 0.0), v.get("leeway", 0.0),
                                   v.get("heel", 0.0), v.get("trim", 0.0),
                                   v.get("height", 0.0), ref_b))
    values = hull_hydrodynamic_loads(built, hull, states)
    shape = tuple(n.size for n in nodes)
    assert all(n in INPUTS["hull"] for n in names)
    return ResponseTable(
        "hull", list(zip(names, nodes)), values.reshape(shape + (6,)), "body",
        tuple(float(c) for c in built.mass.cg_design), attrs={
            "source": source or f"dvpp physical model of hull '{hull_name}' of boat "
                                f"'{built.boat.name}' (dvpp.surfaces.sample)"})


_FILE_KEYS = ("offsets", "coefficients", "table")


def boat_with_tables(boat_path, tables, out_path, options=None):
    """Write to ``out_path`` a copy of the boat file ``boat_path`` whose elements named in
    ``tables`` ({element name: table file}) are on ``model: table`` (with ``options``
    {element name: {interpolation, out_of_domain}}), every data file path made absolute so
    that the copy loads from anywhere; return ``out_path``."""
    from pathlib import Path

    import yaml

    boat_path = Path(boat_path)
    data = yaml.safe_load(boat_path.read_text())
    base = boat_path.resolve().parent
    found = set()
    for section in ("hulls", "appendages", "sails"):
        for el in data.get(section) or []:
            for key in _FILE_KEYS:
                if key in el and not Path(str(el[key])).is_absolute():
                    el[key] = str(base / el[key])
            if el.get("name") in tables:
                found.add(el["name"])
                el["model"] = "table"
                el["table"] = str(Path(tables[el["name"]]).resolve())
                el.update((options or {}).get(el["name"], {}))
                if section == "appendages":
                    el.pop("free_surface", None)
    missing = set(tables) - found
    if missing:
        raise ValueError(f"no hull, appendage or sail named {sorted(missing)[0]!r}")
    Path(out_path).write_text(yaml.safe_dump(data, sort_keys=False))
    return Path(out_path)


def _appendage_geometry(built, app):
    """What :func:`appendage_state` needs of appendage row ``app``, computed once: its element
    axes at zero controls (x_e the reference strip's chord, y_e = z_e ^ x_e, z_e its normal;
    Rb), its probe points (Rb [m], dvpp.elements.table.probe_points) and the lowest of their
    z_b (the upright depth reference)."""
    strips = built.model.strip
    a_row = built.model.app_par[app]
    ref = int(a_row[L.A_REF])
    c = strips[ref, L.S_CX:L.S_CX + 3]
    n = strips[ref, L.S_NX:L.S_NX + 3]
    s0, ns = int(a_row[L.A_STRIP0]), int(a_row[L.A_NSTRIP])
    ends = [strips[i, L.S_Z] + sgn * 0.5 * strips[i, L.S_DS] * strips[i, L.S_SZ]
            for i in range(s0, s0 + ns) for sgn in (-1.0, 1.0)]
    return c, np.cross(n, c), n, probe_points(a_row, strips)[:, :3], min(ends)


def _states(geometry, speed, aoa, sideslip, immersion, heel):
    """States (n, 12) of :func:`appendage_state` for the input arrays (n,) [SI], on the
    precomputed ``geometry`` of :func:`_appendage_geometry`."""
    c, y, n, pts_b, z_low_b = geometry
    speed, aoa, sideslip, immersion, heel = np.broadcast_arrays(
        *(np.asarray(v, float) for v in (speed, aoa, sideslip, immersion, heel)))
    v0 = speed * (np.cos(sideslip) * np.cos(aoa))
    v1 = speed * (np.sin(sideslip) * np.cos(aoa))
    v2 = speed * np.sin(aoa)
    water_b = v0[:, None] * c + v1[:, None] * y + v2[:, None] * n
    x = np.zeros((speed.size, L.N_STATE))
    x[:, L.Z0] = -immersion - z_low_b
    r_0b = np.zeros((3, 3))
    for phi in np.unique(heel[heel != 0.0]):  # the deepest probe point heeled at the immersion
        rotation_zyx(float(phi), 0.0, 0.0, r_0b)
        rows = heel == phi
        x[rows, L.PHI] = phi
        x[rows, L.Z0] = -immersion[rows] - float(np.min(pts_b @ r_0b[2]))
    x[:, L.U:L.U + 3] = -water_b
    return x


def appendage_state(built, app, speed, aoa, sideslip, immersion, heel=0.0):
    """State x (12) at which appendage row ``app`` of ``built`` sees the table inputs
    ``speed`` [m/s], ``aoa``, ``sideslip`` [rad] (eq. 53-57 in its axes at zero controls,
    dvpp.core.table), ``immersion`` [m] (its deepest probe point below the calm surface) and
    ``heel`` [rad] (phi, the roll of Rb relative to the calm surface, > 0 starboard side
    down; docs/conventions.md): trim 0, heading 0, no rotation. The root's flow is given in
    Rb, so the heel changes only where the surface cuts the appendage; upright (heel 0) the
    state is the upright one of before the heel axis, bit for bit."""
    return _states(_appendage_geometry(built, app), *np.atleast_1d(
        speed, aoa, sideslip, immersion, heel))[0]


#: the inputs an appendage can be sampled over (the others are held at 0)
APPENDAGE_SAMPLE_AXES = ("speed", "aoa", "sideslip", "immersion", "heel")


def sample_appendage_table(built, name, axes, ctrl=None):
    """A :class:`ResponseTable` of appendage ``name``'s loads (its physical model: lifting line
    or strips) over ``axes`` ({name: nodes [SI]} among speed, aoa, sideslip, immersion, heel),
    the controls at ``ctrl`` (default the build's base values), in the body frame about its
    root (the boat file's design frame), from the states of :func:`appendage_state` (heeled
    when ``heel`` is an axis, else upright)."""
    app = [a.name for a in built.boat.appendages].index(name)
    names = list(axes)
    bad = [n for n in names if n not in APPENDAGE_SAMPLE_AXES]
    if bad:
        raise ValueError(f"cannot sample an appendage over '{bad[0]}'")
    nodes = [np.asarray(axes[n], float) for n in names]
    e = built.elements.span("appendage")[0] + app
    root = np.asarray(built.boat.appendages[app].root, float)
    r = root - built.mass.cg_design
    ctrl = np.asarray(built.control_base if ctrl is None else ctrl, float)
    scr = built.scratch()
    tau = np.zeros(6)
    grids = np.meshgrid(*nodes, indexing="ij")  # C order over the axes, as the table's
    inputs = {n: g.ravel() for n, g in zip(names, grids)}
    states = _states(_appendage_geometry(built, app),
                     *(inputs.get(n, 0.0) for n in APPENDAGE_SAMPLE_AXES))
    out = np.zeros((states.shape[0], 6))
    for i in range(states.shape[0]):
        loads(0.0, states[i], ctrl, built.model, scr, False, tau)
        out[i] = scr.elem[e]
    out[:, 3:] -= np.cross(r, out[:, :3])  # about the root
    shape = tuple(n.size for n in nodes)
    return ResponseTable(
        "appendage", list(zip(names, nodes)), out.reshape(shape + (6,)), "body",
        tuple(float(c) for c in root), attrs={
            "source": f"dvpp physical model of appendage '{name}' of boat "
                      f"'{built.boat.name}' (dvpp.surfaces.sample)"})

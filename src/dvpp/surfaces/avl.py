"""AVL response surfaces of a boat file's appendages (``dvpp surfaces avl``, docs/surfaces.md).

For one appendage, the table's input axes are those of dvpp.surfaces.sample and of the table
kernel dvpp.core.table: the angle of attack ``aoa`` and side-slip ``sideslip`` of the water
past its root in its element axes at zero controls (eq. 53-57, as
dvpp.surfaces.sample.appendage_state builds them), its ``immersion`` (the depth below the calm
surface of its deepest probe point, the strip ends at zero controls), and optionally its
controls ``rake``, ``rudder_angle``, ``extension`` and ``flap`` (AVL's control surface on a
flapped tip or elevator, :data:`N_CHORD_FLAP` chordwise vortices). Each node is one upright steady state, the boat not rotating, as in the sampled
tables.

What is computed at a node
--------------------------
* **Geometry**: the appendage's packed strips (dvpp.elements.appendage.pack_appendage) at the
  boat file's control settings (rake, rudder angle, extension; the node's value for a control
  that is an axis of the table), moved as dvpp.core.appendage.place_strips moves them; the part of the
  first panel still inside the hull (extension < 1) is left out.
* **Wetted part**: every panel crossing the calm surface (upright: the horizontal plane
  ``immersion`` above the deepest probe point) is cut where its section's highest point
  reaches it (:func:`wet_panels`), and the AVL lattice (dvpp.surfaces.avl_geometry) is built
  on the wet part only, with a SECTION at the cut; AVL's Z-symmetry plane at the surface with the negative image (iZsym = -1: the
  free surface at high Froude number, Faltinsen 2005 ch. 6, the same image as dvpp's lifting
  line with ``free_surface: negative``, the high-Froude limit of ``auto``). A horizontal panel
  is wet or dry as a whole; panels shorter than ``MIN_WET`` are left out.
* **Inviscid loads**: AVL's total force and moment about the root (CFTOT, CMTOT). At Mach 0 the
  lattice is linear in the freestream (the circulations are, and the Kutta-Joukowski forces are
  products of the velocity and the circulation), so every force, moment and strip load is a
  quadratic form of the freestream's unit vector u: six coefficients per output. Each geometry
  is solved at ``len(DIRECTIONS)`` = 7 directions and the quadratic forms fitted by least
  squares (7 runs for 6 unknowns: the residual is checked, ``LINEARITY_TOL``), then evaluated
  at every (aoa, sideslip) node: the table holds AVL's own numbers at the nodes (tested
  against direct optvl runs, tests/validation/test_avl_surfaces.py), at 7 runs per geometry
  instead of one run per node.
* **Profile drag** from the boat file's section polar, as dvpp's lifting line applies it:
  per AVL strip, the effective angle alpha_e = c_n / a0 (c_n its normal-force coefficient,
  AVL's c c_n over c), c_d = cd0 + cd2 alpha_e^2, the force 1/2 rho q_p^2 A c_d along the
  in-plane flow (the flow with its spanwise component removed, q_p its speed; A the strip
  area); and the spray drag 1/2 rho q_p^2 C_spray t^2 of a panel cut by the surface (t the
  thickness there; Hoerner, Fluid-Dynamic Drag, ch. 10; dvpp.core.appendage). No stall: AVL
  is linear, so the table is right only below the section's stall angle (the default axes stay
  within +-8 deg of the element axes; the section stalls at 12 deg on ultime32).
* **Speed** is not an axis: with no Reynolds- or Froude-number dependence (a Mach-0 lattice,
  the high-Froude image, a constant section polar) every load is q = 1/2 rho V^2 times a
  coefficient, so the table holds coefficients (``load_type: coefficients``, reference area
  the appendage's planform area, reference length its mean chord) and the table kernel
  multiplies them by 1/2 rho V^2 at the root's speed V: exact at any speed.

Loads are in the body frame Rb about the root (the table's reference point, the boat file's
``root``), SI. Cache: the table is keyed by a hash of the geometry (the packed strips relative
to the root, the rudder axis, the control settings, the section polar and spray coefficient),
the axes' nodes, the discretisation and optvl's version: an unchanged appendage is never
recomputed (the table is copied from the cache, or left alone when the output is current).
"""

import math
import os
import time
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np

from dvpp.core import layout as L
from dvpp.surfaces.avl_geometry import (FLAP_CONTROL, IZSYM, N_CHORD, SPAN_DENSITY, Panel,
                                        avl_to_b, b_to_avl, flow_dir_b, lattice_input,
                                        new_solver, split_panels, surfaces_input)

#: chordwise vortices of a flapped appendage's lattice: AVL resolves the hinge with them, and
#: the flap's lift at 8 is 5-8 % low, at 24 about 1 % below 48's (tests/validation/test_flap.py)
N_CHORD_FLAP = 24


def chordwise_vortices(geom):
    """Chordwise vortices of ``geom``'s lattices: N_CHORD_FLAP with a flap, else N_CHORD."""
    return N_CHORD_FLAP if geom.flap_chord_ratio else N_CHORD

#: version of this module's table layout and method (part of the cache key)
AVL_TABLE_FORMAT = 6
#: AVL (alpha, beta) [deg] of the runs from which the quadratic forms are fitted
DIRECTIONS = ((0.0, 0.0), (25.0, 0.0), (-25.0, 0.0), (0.0, 25.0), (0.0, -25.0), (25.0, 25.0),
              (-20.0, -15.0))
#: largest relative residual of the quadratic fit (AVL is linear: round-off only)
LINEARITY_TOL = 1e-6
#: panels with less wet span than this [m] are left out of the lattice
MIN_WET = 0.005
#: appendage kinds with a table (every kind of dvpp.config.schema.AppendageKind)
KINDS = ("l_foil", "t_rudder", "board")


class AvlInputError(ValueError):
    """Bad input to ``dvpp surfaces avl``; one line naming the key."""


def optvl_version():
    try:
        return metadata.version("optvl")
    except metadata.PackageNotFoundError:  # pragma: no cover (a runtime dependency)
        return "missing"


def default_cache_dir():
    """``$DVPP_AVL_CACHE`` or ``~/.cache/dvpp/avl``."""
    env = os.environ.get("DVPP_AVL_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "dvpp" / "avl"


# --------------------------------------------------------------------------- geometry

@dataclass
class AppendageGeometry:
    """One appendage's packed strips relative to its root (Rb directions, zero controls) and
    what the sweep needs (picklable: sent to dask workers)."""

    name: str
    kind: str
    root: tuple  # design frame [m]
    strips: np.ndarray  # (n, N_STRIP_PAR), positions relative to the root
    rudder_axis: np.ndarray  # first panel's span direction (Rb)
    l_first: float  # first panel's span [m]
    controls: dict  # control name -> boat file value [rad or -]
    a0: float  # section lift slope [1/rad]
    cd0: float
    cd2: float
    spray: float  # spray drag coefficient [-]
    ref_strip: int  # row of the element-axes strip (A_REF)
    flap_chord_ratio: float = 0.0  # the tip's or elevator's flap (0: none) [-]

    @property
    def s_ref(self):
        return float(self.strips[:, L.S_AREA].sum())

    @property
    def b_ref(self):
        return float(sum(p.length for p in split_panels(self.strips, np.arange(len(self.strips)))))

    @property
    def l_ref(self):
        return self.s_ref / self.b_ref

    def probe_ends(self):
        """(2n, 3) strip ends at zero controls (the table kernel's probe points) [m]."""
        s = self.strips
        half = 0.5 * s[:, L.S_DS][:, None] * s[:, L.S_SX:L.S_SX + 3]
        return np.vstack([s[:, L.S_X:L.S_X + 3] - half, s[:, L.S_X:L.S_X + 3] + half])

    def element_axes(self):
        """(x_e chord, y_e = z_e ^ x_e, z_e normal) of the reference strip (Rb, zero controls)."""
        c = self.strips[self.ref_strip, L.S_CX:L.S_CX + 3]
        n = self.strips[self.ref_strip, L.S_NX:L.S_NX + 3]
        return c, np.cross(n, c), n

    def depth_extent(self):
        """Immersion [m] at which the whole appendage is wet (root at the surface)."""
        return float(-self.probe_ends()[:, 2].min())


def appendage_geometry(app):
    """:class:`AppendageGeometry` of a validated appendage config ``app``."""
    from dvpp.elements.appendage import appendage_controls, pack_appendage

    controls = appendage_controls(app)
    index = {k: i for i, k in enumerate(controls)}
    packed = pack_appendage(app, 0, 0, np.asarray(app.root, float), index, True)
    par = packed.row
    sec = app.section
    return AppendageGeometry(
        app.name, app.kind, tuple(float(c) for c in app.root), packed.strips,
        par[L.A_RAX:L.A_RAX + 3].copy(), float(par[L.A_L1]), dict(controls),
        float(sec.lift_slope), float(sec.cd0), float(sec.cd2), float(par[L.A_SPRAY]),
        int(par[L.A_REF]), float(app.flap_chord_ratio or 0.0))


def control_rotation(geom, rake, rudder_angle):
    """Rotation (3x3, Rb) by the rudder angle about the rudder axis then the rake about yb,
    as dvpp.core.appendage.control_rotation."""
    ax = geom.rudder_axis
    c, s = math.cos(rudder_angle), math.sin(rudder_angle)
    k = np.array([[0.0, -ax[2], ax[1]], [ax[2], 0.0, -ax[0]], [-ax[1], ax[0], 0.0]])
    r_rud = c * np.eye(3) + s * k + (1.0 - c) * np.outer(ax, ax)
    cr, sr = math.cos(rake), math.sin(rake)
    r_rake = np.array([[cr, 0.0, -sr], [0.0, 1.0, 0.0], [sr, 0.0, cr]])
    return r_rake @ r_rud


def controlled_strips(geom, settings):
    """(strips at the controls ``settings`` {rake, rudder_angle, extension}, retracted length
    of the first panel [m]): positions, chord, normal and span directions moved as
    dvpp.core.appendage.place_strips moves them (about the root)."""
    rake = settings.get("rake", 0.0)
    delta = settings.get("rudder_angle", 0.0)
    ext = settings.get("extension", 1.0)
    rot = control_rotation(geom, rake, delta)
    retracted = (1.0 - ext) * geom.l_first
    out = geom.strips.copy()
    shift = -retracted * (rot @ geom.rudder_axis)
    out[:, L.S_X:L.S_X + 3] = geom.strips[:, L.S_X:L.S_X + 3] @ rot.T + shift
    for col in (L.S_CX, L.S_NX, L.S_SX):
        out[:, col:col + 3] = geom.strips[:, col:col + 3] @ rot.T
    return out, retracted


def _chord_at(p, t):
    ts = np.array([a for a, _ in p.sections])
    cs = np.array([c for _, c in p.sections])
    return float(np.interp(t, ts, cs))


def _section_top(p, t):
    """Height [m] of the highest point of the section at ``t`` above its quarter-chord point
    (its leading or trailing edge, the chord being tilted by the rake or the cant)."""
    cz = p.chord_dir[2]
    return _chord_at(p, t) * max(-0.25 * cz, 0.75 * cz)


def wet_panels(panels, z_surface, retracted=0.0):
    """The wet parts of ``panels`` under the horizontal surface z_b = ``z_surface`` [m], the
    first panel also cut at ``retracted`` [m] from its start.

    A panel crossing the surface ends where its section's highest point (leading or trailing
    edge) reaches it: a raked shaft's section cut at its quarter chord would cross the image
    plane, and the lattice with it (its lift then jumps by 10 % from one centimetre of
    immersion to the next). The wet part of an interval between sections gets
    ``span_density`` spanwise vortices per metre (dvpp.surfaces.avl_geometry), blended
    between two counts where it is fractional (:func:`count_blend`). (A count kept from the
    whole interval makes the vortices of a short wet stub too narrow for its chord: AVL's
    elevator lift 0.1 m deep was then 170 times too large.) Returns (clipped panels, their indices, [(cut point (3,), thickness
    [m], span direction)] of the panels cut by the surface, the cut at the quarter chord)."""
    out, keep, cuts = [], [], []
    for k, p in enumerate(panels):
        lo, hi = (retracted if k == 0 else 0.0), p.length
        sz, z0 = p.span_dir[2], p.start[2]
        cut = None
        if abs(sz) < 1e-9:
            if z0 + _section_top(p, 0.0) >= z_surface:
                continue
        else:
            tq = (z_surface - z0) / sz  # the quarter-chord line at the surface
            tc = tq
            for _ in range(3):  # the section's top at the surface (its chord varies with t)
                tc = tq - _section_top(p, min(max(tc, 0.0), p.length)) / sz
            if sz > 0.0 and tc < hi:
                hi, cut = tc, min(tq, p.length)
            elif sz < 0.0 and tc > lo:
                lo, cut = tc, max(tq, 0.0)
        if hi - lo < MIN_WET:
            continue
        inner = [(t, c) for t, c in p.sections if lo + 1e-6 < t < hi - 1e-6]
        secs = [(lo, _chord_at(p, lo))] + inner + [(hi, _chord_at(p, hi))]
        start = p.start + lo * p.span_dir
        inside = (p.t > lo) & (p.t < hi)
        q = Panel(start, p.span_dir, p.chord_dir, p.normal, hi - lo, p.t[inside] - lo,
                  p.ds[inside], p.chord[inside], p.rows[inside],
                  [(t - lo, c) for t, c in secs], p.thick[inside])
        if cut is not None:
            q.cut_interval = 0 if sz < 0.0 else len(secs) - 2
        out.append(q)
        keep.append(k)
        if cut is not None:
            cuts.append((p.start + cut * p.span_dir, float(np.interp(cut, p.t, p.thick)),
                         p.span_dir.copy()))
    return out, keep, cuts


# --------------------------------------------------------------------------- one geometry

def _quad_basis(u):
    """(n, 6) monomials of unit vectors ``u`` (n, 3): ux^2, uy^2, uz^2, ux uy, ux uz, uy uz."""
    u = np.atleast_2d(u)
    return np.column_stack([u[:, 0] ** 2, u[:, 1] ** 2, u[:, 2] ** 2, u[:, 0] * u[:, 1],
                            u[:, 0] * u[:, 2], u[:, 1] * u[:, 2]])


def node_water_dirs(geom, aoa, sideslip):
    """(n_aoa, n_ss, 3) unit water velocity past the root (Rb) at the table's (aoa, sideslip)
    nodes [rad], as dvpp.surfaces.sample.appendage_state."""
    c, y, n = geom.element_axes()
    a, b = np.meshgrid(np.asarray(aoa, float), np.asarray(sideslip, float), indexing="ij")
    ve = np.stack([np.cos(b) * np.cos(a), np.sin(b) * np.cos(a), np.sin(a)], axis=-1)
    return ve[..., 0:1] * c + ve[..., 1:2] * y + ve[..., 2:3] * n


@dataclass
class GeometryTask:
    """One lattice: the appendage at one immersion (and rake), and the nodes to evaluate."""

    name: str
    index: tuple  # (immersion index, rake index)
    geom: AppendageGeometry
    immersion: float
    settings: dict
    aoa: np.ndarray
    sideslip: np.ndarray
    span_density: float = SPAN_DENSITY
    n_chord: int = N_CHORD


def heel_rotation(heel):
    """R_0b (3x3) of a boat heeled by ``heel`` [rad] (phi; trim and heading 0): earth
    components v_0 = R_0b v_b (docs/conventions.md)."""
    c, s = math.cos(heel), math.sin(heel)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def heeled_strips(strips, heel):
    """``strips`` (Rb, about the root) with their positions and directions in the axes of the
    boat heeled by ``heel`` [rad] (x_b, then the earth vertical: R_0b applied), so that the
    calm surface is horizontal there (the same array when ``heel`` is 0)."""
    if heel == 0.0:
        return strips
    rot = heel_rotation(heel)
    out = strips.copy()
    for col in (L.S_X, L.S_CX, L.S_NX, L.S_SX):
        out[:, col:col + 3] = strips[:, col:col + 3] @ rot.T
    return out


def lattice_of(task, counts=None):
    """(optvl input dict or None when nothing is wet, wet panels, cuts) of ``task``;
    ``counts`` as dvpp.surfaces.avl_geometry.surfaces_input's. At a heel setting the lattice
    is built in the heeled boat's axes (:func:`heeled_strips`): the surface cuts the
    appendage obliquely (a heeled elevator is partly wet) and the image plane is the calm
    surface's; the loads are turned back into Rb by :func:`_lattice_values`."""
    geom = task.geom
    heel = float(task.settings.get("heel", 0.0))
    strips, retracted = controlled_strips(geom, task.settings)
    strips = heeled_strips(strips, heel)
    panels = split_panels(strips, np.arange(len(strips)))
    ends = geom.probe_ends()
    if heel != 0.0:
        ends = ends @ heel_rotation(heel).T
    z_surface = float(ends[:, 2].min()) + task.immersion
    wet, keep, cuts = wet_panels(panels, z_surface, retracted)
    if not wet:
        return None, wet, cuts
    flaps = {k: geom.flap_chord_ratio for k, p in enumerate(wet)
             if geom.flap_chord_ratio and np.all(strips[p.rows, L.S_FLAP] > 0.0)}
    surfaces, _ = surfaces_input(wet, keep, geom.a0, task.span_density, task.n_chord, counts,
                                 flaps=flaps)
    d = lattice_input(f"{geom.name} immersion {task.immersion:.4f} m", surfaces,
                      IZSYM["negative"], z_surface, np.zeros(3), geom.s_ref, geom.b_ref)
    return d, wet, cuts


def count_blend(wet, span_density=SPAN_DENSITY):
    """(counts at the floor, counts at the floor + 1, weight f of the latter) of the section
    intervals cut by the surface: x = ``span_density`` times the interval's wet length is
    fractional, and the loads are those of floor(x) and floor(x) + 1 vortices blended by
    f = x - floor(x) (f from the first cut interval), so that they follow the immersion
    continuously instead of stepping by about 0.1 % at each change of count. None when no
    interval is cut or x < 2 (2 vortices)."""
    lo, hi, f = {}, {}, None
    for k, p in enumerate(wet):
        if p.cut_interval is None:
            continue
        ts = [t for t, _ in p.sections]
        x = span_density * (ts[p.cut_interval + 1] - ts[p.cut_interval])
        if x < 2.0:
            continue
        n = int(math.floor(x))
        lo[(k, p.cut_interval)], hi[(k, p.cut_interval)] = n, n + 1
        f = x - n if f is None else f
    return (lo, hi, f) if lo else None


def solve_geometry(task):
    """Coefficients (n_aoa, n_sideslip, 6) [-] (cfx cfy cfz on q S_ref, cmx cmy cmz on
    q S_ref L_ref, Rb about the root) of ``task``'s lattice at its nodes, and an info dict
    (n_vortex, AVL runs, fit residual, seconds). Module doc: the method; a lattice cut by the
    surface is solved at two spanwise counts and blended (:func:`count_blend`)."""
    t0 = time.perf_counter()
    d, wet, cuts = lattice_of(task)
    shape = (len(task.aoa), len(task.sideslip))
    if d is None:
        return np.zeros(shape + (6,)), {"n_vortex": 0, "runs": 0, "residual": 0.0,
                                        "seconds": time.perf_counter() - t0}
    blend = count_blend(wet, task.span_density)
    if blend is None:
        out, info = _lattice_values(task, d, wet, cuts)
    else:
        lo, hi, f = blend
        out_lo, info = _lattice_values(task, lattice_of(task, lo)[0], wet, cuts)
        out_hi, info_hi = _lattice_values(task, lattice_of(task, hi)[0], wet, cuts)
        out = (1.0 - f) * out_lo + f * out_hi
        info = {"n_vortex": max(info["n_vortex"], info_hi["n_vortex"]),
                "runs": info["runs"] + info_hi["runs"],
                "residual": max(info["residual"], info_hi["residual"])}
    info["seconds"] = time.perf_counter() - t0
    return out, info


def _lattice_values(task, d, wet, cuts):
    """solve_geometry's values and info on the lattice ``d`` (its wet panels, cuts)."""
    geom = task.geom
    shape = (len(task.aoa), len(task.sideslip))
    solver = new_solver(d)
    if FLAP_CONTROL in d.get("dname", ()):  # the flap at the node's (or the boat's) setting
        solver.set_control_deflection(FLAP_CONTROL, math.degrees(float(
            task.settings.get("flap", 0.0))))
    n_vortex = int(solver.get_avl_fort_arr("CASE_I", "NVOR"))
    names = list(d["surfaces"])
    rows, geo = [], None
    for alpha, beta in DIRECTIONS:
        solver.set_variable("alpha", alpha)
        solver.set_variable("beta", beta)
        solver.execute_run()
        cf = np.array(solver.get_avl_fort_arr("CASE_R", "CFTOT"), float)
        cm = np.array(solver.get_avl_fort_arr("CASE_R", "CMTOT"), float)
        with np.errstate(all="ignore"):  # optvl's C.P. x/c divides by a zero strip CL
            sd = solver.get_strip_forces()
        if geo is None:
            geo = [(sd[n]["X LE"], sd[n]["Y LE"], sd[n]["Z LE"], sd[n]["chord"], sd[n]["area"])
                   for n in names]
        rows.append(np.concatenate([cf, cm] + [np.asarray(sd[n]["spanloading"], float)
                                              for n in names]))
    y = np.asarray(rows)
    u_runs = np.array([b_to_avl(flow_dir_b(math.radians(a), math.radians(b)))
                       for a, b in DIRECTIONS])
    phi = _quad_basis(u_runs)
    coef, *_ = np.linalg.lstsq(phi, y, rcond=None)
    scale = np.maximum(np.abs(y).max(axis=0), 1e-12)
    residual = float((np.abs(phi @ coef - y) / scale).max())
    if residual > LINEARITY_TOL:
        raise RuntimeError(f"{geom.name}: AVL's loads are not quadratic in the freestream "
                           f"direction (residual {residual:.2e})")
    w = node_water_dirs(geom, task.aoa, task.sideslip).reshape(-1, 3)
    heel = float(task.settings.get("heel", 0.0))
    if heel != 0.0:  # the lattice's axes are the heeled boat's (lattice_of)
        rot = heel_rotation(heel)
        w = w @ rot.T
    vals = _quad_basis(b_to_avl(w)) @ coef  # (n_nodes, 6 + n_strips)
    s_ref, b_ref = geom.s_ref, geom.b_ref
    c_ref = s_ref / b_ref
    force = avl_to_b(vals[:, 0:3]) * s_ref  # per q [m^2]
    moment = avl_to_b(vals[:, 3:6] * np.array([b_ref, c_ref, b_ref])) * s_ref  # per q [m^3]
    # profile drag of every AVL strip, spray drag at the cuts (module doc)
    j = 6
    for p, (xle, yle, zle, chord, area) in zip(wet, geo):
        chord = np.asarray(chord, float)
        le_b = avl_to_b(np.column_stack([xle, yle, zle]))
        r = le_b + 0.25 * chord[:, None] * p.chord_dir
        cn = vals[:, j:j + chord.size] / chord  # (n_nodes, n_strips)
        j += chord.size
        alpha_e = cn / geom.a0
        cd = geom.cd0 + geom.cd2 * alpha_e ** 2
        v_ip = w - np.outer(w @ p.span_dir, p.span_dir)
        q_ip = np.linalg.norm(v_ip, axis=1)
        df = (cd * np.asarray(area, float))[:, :, None] * (q_ip[:, None] * v_ip)[:, None, :]
        force += df.sum(axis=1)
        moment += np.cross(r[None, :, :], df).sum(axis=1)
    for point, thick, s_dir in cuts:
        v_ip = w - np.outer(w @ s_dir, s_dir)
        q_ip = np.linalg.norm(v_ip, axis=1)
        df = geom.spray * thick ** 2 * q_ip[:, None] * v_ip
        force += df
        moment += np.cross(point, df)
    if heel != 0.0:  # back into Rb: v_b = R_0b^T v_0
        force, moment = force @ rot, moment @ rot
    out = np.concatenate([force / s_ref, moment / (s_ref * c_ref)], axis=1).reshape(shape + (6,))
    return out, {"n_vortex": n_vortex, "runs": len(DIRECTIONS), "residual": residual}

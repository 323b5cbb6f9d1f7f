"""AVL (vortex-lattice) reference for dvpp's appendage loads, built from dvpp's packed strip table.

This is a helper module of tests/validation/test_avl_appendages.py (not a test file); the AVL
geometry builder itself (split_panels, avl_input, AvlAppendage and the axis conversions) lives in
the package, dvpp.surfaces.avl_geometry, which ``dvpp surfaces avl`` also uses. It runs
AVL live through optvl (the Python/Fortran AVL of the MDO Lab, ``optvl==2.5.0``, AVL 3.5x
numerics; M. Drela & H. Youngren, *AVL 3.x User Primer*, MIT) and gives, for one appendage:
lift and side-force slopes, the cant couplings, the Trefftz-plane induced drag at a given lift
and the spanwise load c*c_n, with the same definitions as dvpp.

Geometry (independent of how dvpp implants the appendage)
----------------------------------------------------------
The AVL lattice is built from the *packed* strip table ``built.model.strip`` of the appendage
(columns in dvpp.core.layout): its strips are split into panels (runs of consecutive strips
with the same span direction S_SX..S_SZ); each panel is one AVL SURFACE whose SECTIONs sit at
the panel ends and at the chord breaks (e.g. the centre of a tapered T-rudder elevator). The
strip centre S_X.. is the quarter-chord point, so a section's leading edge is
``r_c/4 - c/4 * x_e`` with x_e the chord direction S_CX.. (aft); the chord at a section is the
linear fit of the strip chords on that side of the section; the incidence Ainc is the angle of
x_e out of the AVL x axis about the section's spanwise axis (AVL rotates the camber line about
it, leading edge up for Ainc > 0). All panels of an appendage are one AVL COMPONENT (no finite
vortex core between the shaft and the tip, or the blade and the elevator, AVL 3.x User Primer,
"COMPONENT"). Sections are flat plates (AVL's default camber line: thin-aerofoil slope 2 pi);
CLAF = a0 / (2 pi) scales the section slope to dvpp's a0 (6.0 /rad for ultime32).
Lattice: ``SPAN_DENSITY`` = 8 spanwise vortices per metre of panel, cosine-spaced on every
interval between sections (Sspace = 1 per section: dense at the panel ends, at the elbow and at
the T junction, where the elevator's centre break is), and ``N_CHORD`` = 8 cosine-spaced
chordwise vortices (Cspace = 1). Doubling either changes the results by < 0.5 % (tested). Reference point XYZref at
the appendage root (A_PX.. of ``built.model.app_par``), Sref the strip-table area (sum of
chord * strip span), Bref the length along the span, Cref = Sref / Bref.

Axes (read this before touching a sign)
---------------------------------------
AVL geometry axes: x aft, y right (starboard), z up. dvpp body axes Rb: x forward, y port, z up.
The two differ by a rotation of 180 deg about z (both right-handed):
``(x, y, z)_AVL = (-x_b, -y_b, z_b)`` for points, vectors and forces alike.
AVL's freestream is V (cos a cos b, -sin b, sin a cos b) in its geometry axes (alpha: flow from
below, beta: flow from the right, i.e. from starboard), hence in Rb the water moves relative to
the boat along (-cos a cos b, +sin b, sin a cos b): aft, to port for beta > 0 and up for
alpha > 0. dvpp's boat velocity for the same flow is (u, v, w) = V (cos a cos b, -sin b,
-sin a cos b): *beta is leeway* (the boat drifting to starboard, port tack) and *alpha the
angle of attack in the body x-z plane* (the boat moving down through the water).
Forces are read from AVL's geometry-axis total CFTOT (CASE_R), not from the printed "body
axes" CX, CY, CZ (those are X forward, Z down), and converted to Rb:
F_b = q Sref (-CF_x, -CF_y, CF_z), q = 1/2 rho V^2.
Lift L = F_b . z_b (up, +z_b) and side force S = F_b . y_b (to port, +y_b), body-axis
components. Induced drag D_i = q Sref CDff (Trefftz plane, along the freestream), and "lift" for
the drag comparison the magnitude of the force normal to the freestream.

Free surface
------------
AVL's Z-symmetry plane z = Zsym (iZsym): 0 none, -1 negative image (antisymmetric: the free
surface at high Froude number, where the disturbance potential vanishes), +1 positive image
(a wall). Zsym is the horizontal plane through the root (where the appendage leaves the water);
the whole appendage lies below it. dvpp is placed the same way: attitude zero and the earth
height of the CG z0 = -A_PZ, so that the root is exactly at the calm surface.

dvpp side
---------
``element_loads`` is the one function through which the tests read dvpp; for now it uses
``strip_probe`` (below), a small equivalent of ``dvpp.probe.probe_element`` (being written
elsewhere): the element's force from ``dvpp.core.loads.total_loads`` -> ``scr.elem[n_hull +
app]``, and its per-strip loads by evaluating the same kernel with the appendage restricted to
one strip at a time (exact for today's strip model, whose strips do not interact; a lifting-line
model will need the real probe).
"""

import copy
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from dvpp.config import load_boat
from dvpp.config.schema import AppendageConfig, ScenarioConfig
from dvpp.core.layout import (A_NSTRIP, A_PZ, A_STRIP0, N_STATE, S_AREA, S_CX, S_DS, S_NX, U, V,
                              W, Z0)
from dvpp.core.loads import total_loads
from dvpp.simulation.model import build_model
# the AVL geometry is the package's (dvpp surfaces avl builds its tables from the same code)
from dvpp.surfaces.avl_geometry import (IZSYM, N_CHORD, SPAN_DENSITY, AvlAppendage,  # noqa: F401
                                        Panel, appendage_strips, avl_input, avl_to_b, b_to_avl,
                                        flow_dir_b, split_panels)

OPTVL_VERSION = "2.5.0"
SPEED = 15.0  # [m/s] (AvlAppendage's default)
RHO = 1025.0  # [kg/m^3]
STEP_DEG = 2.0  # central-difference half step [deg]
LOAD_DEG = 3.0  # angle of the induced-drag state [deg]
REPO = Path(__file__).resolve().parents[2]


def central(fun, h):
    """Central difference of ``fun`` (array valued) at 0 with half step ``h``."""
    return (np.asarray(fun(h)) - np.asarray(fun(-h))) / (2.0 * h)


@dataclass
class Derivatives:
    """Force slopes [N/rad] at alpha = beta = 0 and per-panel span-load slopes [1/rad]."""

    dL_dalpha: float
    dS_dbeta: float
    dS_dalpha: float
    dL_dbeta: float
    load_alpha: list  # per panel (t [m], d(c c_n)/d alpha [m/rad])
    load_beta: list


def avl_derivatives(avl, step_deg=STEP_DEG):
    h = math.radians(step_deg)
    res = {}
    for key, ab in (("alpha", (1.0, 0.0)), ("beta", (0.0, 1.0))):
        plus = avl.run(ab[0] * step_deg, ab[1] * step_deg)
        minus = avl.run(-ab[0] * step_deg, -ab[1] * step_deg)
        df = (plus["force_b"] - minus["force_b"]) / (2 * h)
        loads = [(sp["t"], (sp["c_cn"] - sm["c_cn"]) / (2 * h))
                 for sp, sm in zip(plus["strips"], minus["strips"])]
        res[key] = (df, loads)
    fa, la = res["alpha"]
    fb, lb = res["beta"]
    return Derivatives(dL_dalpha=fa[2], dS_dbeta=fb[1], dS_dalpha=fa[1], dL_dbeta=fb[2],
                       load_alpha=la, load_beta=lb)


# --------------------------------------------------------------------------- dvpp boats

#: Keys of the other engineer's appendage schema (accepted only if the schema has them).
DVPP_MODEL = "lifting_line"

SCENARIO = ScenarioConfig.model_validate({"name": "avl", "wind": {"tws": "0 kn", "twa": "90 deg"},
                                         "dofs": {"locked": []}})

_BOX = {
    "name": "avl_box",
    "mass": {"lightship": "2 t", "cg": ["5 m", "0 m", "0.3 m"],
             "gyradius": ["0.8 m", "2.5 m", "2.6 m"]},
    "hulls": [{"name": "hull", "position": ["0 m", "0 m", "0 m"], "offsets": "data/box.csv",
               "lwl": "10 m", "form_factor": 0.0,
               "residuary": {"froude": [0.0, 1.0], "rr_over_weight": [0.0, 0.0]}}],
    "sails": [{"name": "main", "kind": "main", "area": "1 m^2", "ce": ["5 m", "0 m", "3 m"],
               "coefficients": "data/zero_sail.csv", "effective_height": "3 m"}],
    "sail_sets": {"upwind": ["main"]},
}


def _box_csv(length=10.0, beam=2.0, depth=1.5):
    lines = ["x_m,z_m,half_breadth_m"]
    for x in np.linspace(0.0, length, 5):
        for z in np.linspace(0.0, depth, 4):
            lines.append(f"{x:.6g},{z:.6g},{0.5 * beam:.6g}")
    return "\n".join(lines) + "\n"


def ultime32_appendage(name):
    """A dict copy of an appendage entry of boats/ultime32.yaml (YAML unit strings)."""
    data = yaml.safe_load((REPO / "boats" / "ultime32.yaml").read_text())
    return copy.deepcopy(next(a for a in data["appendages"] if a["name"] == name))


def prepare_appendage(entry, free_surface):
    """The appendage entry for the comparison: no profile or spray drag (so that the drag is the
    induced drag), no rake (the packed strip table is at zero controls), always deployed; the
    ``free_surface`` and ``model`` keys only if dvpp's schema has them."""
    app = copy.deepcopy(entry)
    sec = dict(app.get("section", {}))
    sec.update({"cd0": 0.0, "cd2": 0.0})
    app["section"] = sec
    app["spray_drag_coefficient"] = 0.0
    app["rake"] = "0 deg"
    app["retract_when_windward"] = False
    fields = AppendageConfig.model_fields
    if "free_surface" in fields:
        app["free_surface"] = free_surface
    if "model" in fields:
        app["model"] = DVPP_MODEL
    return app


def single_appendage_boat(entry, folder=None):
    """A BoatConfig of the small box boat carrying only ``entry`` (an appendage dict)."""
    folder = Path(folder or tempfile.mkdtemp(prefix="dvpp_avl_"))
    (folder / "data").mkdir(parents=True, exist_ok=True)
    (folder / "data" / "box.csv").write_text(_box_csv())
    (folder / "data" / "zero_sail.csv").write_text("awa_deg,cl,cd\n0,0,0\n90,0,0\n180,0,0\n")
    data = copy.deepcopy(_BOX)
    data["appendages"] = [entry]
    path = folder / "boat.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_boat(path)


def rectangular_wing(aspect, chord=0.5, n_strips=20):
    """A free rectangular wing of aspect ratio ``aspect`` as the elevator of a T-rudder with a
    5 cm blade stub (lift slope 2 pi, no drag); AVL models the elevator alone."""
    return {"name": f"wing_ar{aspect:g}", "kind": "t_rudder", "root": ["5 m", "0 m", "0 m"],
            "section": {"lift_slope": 2.0 * math.pi, "stall_angle": "40 deg", "cd0": 0.0,
                        "cd2": 0.0},
            "blade": {"span": "0.05 m", "chord_root": "0.3 m", "chord_tip": "0.3 m",
                      "n_strips": 1},
            "elevator": {"span": f"{aspect * chord} m", "chord_root": f"{chord} m",
                         "chord_tip": f"{chord} m", "n_strips": n_strips, "incidence": "0 deg"}}


# --------------------------------------------------------------------------- dvpp probe

def dvpp_state(built, app, speed, alpha, beta, root_depth=0.0):
    """State vector: attitude zero, root ``root_depth`` [m] below the calm surface, water flow
    at AVL angles ``alpha``, ``beta`` [rad] (see the module docstring for the signs)."""
    x = np.zeros(N_STATE)
    x[Z0] = -built.model.app_par[app, A_PZ] - root_depth
    x[U] = speed * math.cos(alpha) * math.cos(beta)
    x[V] = -speed * math.sin(beta)
    x[W] = -speed * math.sin(alpha) * math.cos(beta)
    return x


@dataclass
class ProbeResult:
    force_b: np.ndarray  # (3,) Rb [N]
    moment_b: np.ndarray  # (3,) Rb about the CG [N m]
    rows: np.ndarray  # strip rows of the packed table
    c_cn: np.ndarray  # per strip: normal force / (q ds) along the section normal's y-z part [m]
    alpha_eff: np.ndarray  # per strip geometric angle of attack [rad]
    wet_fraction: np.ndarray
    gamma: np.ndarray  # per strip circulation L' / (rho V) [m^2/s]


def strip_probe(built, app, x, scr=None):
    """Loads of appendage ``app`` alone at state ``x``: its element force and moment, and its
    strips one at a time (valid for the strip model, whose strips are independent)."""
    model = built.model
    scr = scr or built.scratch()
    tau = np.zeros(6)
    e = built.n_hull + app
    scr.strip_ctrl[:] = np.nan
    total_loads(0.0, x, built.control_base, model, scr, True, tau)
    force, moment = scr.elem[e, :3].copy(), scr.elem[e, 3:].copy()
    rows = appendage_strips(built, app)
    par = model.app_par.copy()
    one = model._replace(app_par=par)
    rho = built.boat.environment.water_density
    vel = -x[U:U + 3]
    speed = float(np.linalg.norm(vel))
    d = vel / speed
    q = 0.5 * rho * speed ** 2
    strip = model.strip
    c_cn, aeff, wet, gam = [], [], [], []
    for i in rows:
        par[app, A_STRIP0], par[app, A_NSTRIP] = i, 1
        scr.strip_ctrl[:] = np.nan
        total_loads(0.0, x, built.control_base, one, scr, True, tau)
        f = scr.elem[e, :3]
        n = strip[i, S_NX:S_NX + 3] * np.array([0.0, 1.0, 1.0])
        n /= np.linalg.norm(n)
        c_cn.append(f @ n / (q * strip[i, S_DS]))
        c = strip[i, S_CX:S_CX + 3]
        aeff.append(math.atan2(vel @ strip[i, S_NX:S_NX + 3], vel @ c))
        wet.append(scr.diag[e, 0] / strip[i, S_AREA])
        gam.append(np.linalg.norm(f - (f @ d) * d) / (rho * speed * strip[i, S_DS]))
    return ProbeResult(force, moment, rows, np.array(c_cn), np.array(aeff), np.array(wet),
                       np.array(gam))


def model_probe(built, app, x, scr=None):
    """Loads of appendage ``app`` at state ``x`` from one loads evaluation: the element force
    and moment and the per-strip load shape the kernel writes (dvpp.probe.element_loads;
    valid for both models, the lifting line's strips being coupled)."""
    from dvpp.core.layout import LD_ALPHA, LD_CCN, LD_GAMMA, LD_WET
    from dvpp.probe import element_loads as probe_loads

    force, moment, sl, _ = probe_loads(built, app, x, scr)
    return ProbeResult(force, moment, appendage_strips(built, app), sl[:, LD_CCN].copy(),
                       sl[:, LD_ALPHA].copy(), sl[:, LD_WET].copy(), sl[:, LD_GAMMA].copy())


def element_loads(built, app, speed, alpha, beta, root_depth=0.0, scr=None):
    """The one entry point of the tests into dvpp: the probe's loads function."""
    return model_probe(built, app, dvpp_state(built, app, speed, alpha, beta, root_depth), scr)


def dvpp_derivatives(built, app, speed=SPEED, root_depth=0.0, step_deg=STEP_DEG):
    """Same quantities as :func:`avl_derivatives` from dvpp (per-strip loads on its strips)."""
    h = math.radians(step_deg)
    scr = built.scratch()
    strip = built.model.strip
    panels = split_panels(strip, appendage_strips(built, app))
    res = {}
    for key, ab in (("alpha", (h, 0.0)), ("beta", (0.0, h))):
        p = element_loads(built, app, speed, ab[0], ab[1], root_depth, scr)
        m = element_loads(built, app, speed, -ab[0], -ab[1], root_depth, scr)
        df = (p.force_b - m.force_b) / (2 * h)
        dl = (p.c_cn - m.c_cn) / (2 * h)
        loads, k = [], 0
        for pan in panels:
            n = len(pan.rows)
            loads.append((pan.t, dl[k:k + n]))
            k += n
        res[key] = (df, loads)
    fa, la = res["alpha"]
    fb, lb = res["beta"]
    return Derivatives(dL_dalpha=fa[2], dS_dbeta=fb[1], dS_dalpha=fa[1], dL_dbeta=fb[2],
                       load_alpha=la, load_beta=lb)


def dvpp_drag_at_lift(built, app, lift, along="alpha", speed=SPEED, root_depth=0.0):
    """dvpp's drag [N] (force along the flow) at the angle (``along`` = 'alpha' or 'beta')
    where its force normal to the flow has magnitude ``lift`` [N] (secant iteration)."""
    scr = built.scratch()

    def at(theta):
        a, b = (theta, 0.0) if along == "alpha" else (0.0, theta)
        r = element_loads(built, app, speed, a, b, root_depth, scr)
        d = flow_dir_b(a, b)
        f = r.force_b
        return float(np.linalg.norm(f - (f @ d) * d)), float(f @ d)

    t0, t1 = math.radians(1.0), math.radians(LOAD_DEG)
    l0, l1 = at(t0)[0], at(t1)[0]
    for _ in range(20):
        t2 = t1 + (lift - l1) * (t1 - t0) / (l1 - l0)
        t0, l0 = t1, l1
        t1 = t2
        l1, drag = at(t1)
        if abs(l1 - lift) < 1e-9 * lift:
            break
    return drag, t1


# --------------------------------------------------------------------------- cases

@dataclass(frozen=True)
class Case:
    """One comparison: an appendage, its free-surface condition and what is compared."""

    name: str
    entry: object  # () -> appendage dict (YAML unit strings)
    free_surface: str  # 'none' | 'negative' | 'wall' (AVL iZsym 0, -1, +1; dvpp key)
    root_depth: float  # root below the calm surface in dvpp [m] (0: exactly at it)
    avl_panels: tuple = None  # panels given to AVL (None: all)
    slopes: tuple = ("dL_dalpha",)  # principal slopes compared (5 %)
    couplings: tuple = ()  # cant couplings compared (10 %)
    loads: tuple = ("alpha",)  # span-load derivatives compared
    drag_along: str = "alpha"  # angle varied for the induced-drag state


def _lfoil():
    return ultime32_appendage("foil_starboard")


def _t_rudder():
    # elevator incidence 0: the slopes are taken about the unloaded state; with the elevator
    # loaded (1 deg incidence) AVL's side-force slope of the T junction scatters by +-8 % with
    # the lattice (interaction of the loaded elevator's bound vortices with the blade tip)
    e = ultime32_appendage("rudder_central")
    e["elevator"]["incidence"] = "0 deg"
    return e


CASES = {c.name: c for c in (
    Case("wing_ar4", lambda: rectangular_wing(4.0), "none", 10.0, avl_panels=(1,)),
    Case("wing_ar8", lambda: rectangular_wing(8.0), "none", 10.0, avl_panels=(1,)),
    Case("lfoil_free", _lfoil, "none", 0.0, slopes=("dL_dalpha", "dS_dbeta"),
         couplings=("dS_dalpha", "dL_dbeta"), loads=("alpha", "beta")),
    Case("lfoil_negative", _lfoil, "negative", 0.0, slopes=("dL_dalpha", "dS_dbeta"),
         couplings=("dS_dalpha", "dL_dbeta"), loads=("alpha", "beta")),
    Case("t_rudder_negative", _t_rudder, "negative", 0.0, slopes=("dL_dalpha", "dS_dbeta"),
         loads=("alpha", "beta")),
    Case("board_negative", lambda: ultime32_appendage("board"), "negative", 0.0,
         slopes=("dS_dbeta",), loads=("beta",), drag_along="beta"),
)}

SLOPES = ("dL_dalpha", "dS_dbeta", "dS_dalpha", "dL_dbeta")


def junction_points(panels):
    """End points of a panel lying on another panel (L-foil elbow, T-rudder blade tip)."""
    pts = []
    for i, p in enumerate(panels):
        for end in (p.start, p.start + p.length * p.span_dir):
            for j, o in enumerate(panels):
                if i == j:
                    continue
                t = np.clip((end - o.start) @ o.span_dir, 0.0, o.length)
                if np.linalg.norm(o.start + t * o.span_dir - end) < 1e-6:
                    pts.append(end)
    return pts


def span_load_error(dvpp_loads, avl_loads, dvpp_panels, avl_panels, panel_index):
    """Largest |dvpp - AVL| of the span-load derivative over dvpp's strips, as a fraction of the
    AVL peak, excluding strips within one chord of a junction; AVL interpolated (linearly, on
    the panel's spanwise coordinate) at dvpp's strip centres.
    Returns (error, rows of per-strip detail (panel, t, dvpp, AVL, excluded))."""
    peak = max(np.max(np.abs(load)) for _, load in avl_loads)
    junctions = junction_points(avl_panels)
    worst, rows = 0.0, []
    for (t_a, load_a), k in zip(avl_loads, panel_index):
        p = dvpp_panels[k]
        t_d, load_d = dvpp_loads[k]
        order = np.argsort(t_a)
        ref = np.interp(t_d, t_a[order], load_a[order])
        for t, ld, la, c in zip(t_d, load_d, ref, p.chord):
            r = p.start + t * p.span_dir
            near = any(np.linalg.norm(r - j) < c for j in junctions)
            rows.append((k, float(t), float(ld), float(la), near))
            if not near:
                worst = max(worst, abs(ld - la) / peak)
    return worst, rows


@dataclass
class Comparison:
    case: Case
    avl: Derivatives
    dvpp: Derivatives
    avl_fine_span: Derivatives  # spanwise density doubled
    avl_fine_chord: Derivatives  # chordwise density doubled
    sref: float
    q: float
    n_vortex: int
    lift: float  # force normal to the flow at the drag state [N] (AVL)
    di_avl: float  # Trefftz induced drag at that lift [N]
    di_avl_fine: tuple  # the same with the spanwise / chordwise density doubled
    di_dvpp: float  # dvpp drag at equal lift [N]
    dvpp_angle: float  # dvpp angle of that state [rad]
    load_error: dict  # load case -> (error, detail rows)
    avl_seconds: float


_CACHE = {}


def compare(name):
    """AVL and dvpp results of case ``name`` (cached per process)."""
    if name in _CACHE:
        return _CACHE[name]
    import time

    case = CASES[name]
    boat = single_appendage_boat(prepare_appendage(case.entry(), case.free_surface))
    built = build_model(boat, SCENARIO)
    t0 = time.perf_counter()
    panels = list(case.avl_panels) if case.avl_panels is not None else None
    avl = AvlAppendage(built, 0, case.free_surface, panels=panels)
    d_avl = avl_derivatives(avl)
    ab = (LOAD_DEG, 0.0) if case.drag_along == "alpha" else (0.0, LOAD_DEG)
    state = avl.run(*ab)
    fine = []
    for kw in ({"span_density": 2 * SPAN_DENSITY}, {"n_chord": 2 * N_CHORD}):
        a = AvlAppendage(built, 0, case.free_surface, panels=panels, **kw)
        fine.append((avl_derivatives(a), a.run(*ab)["di"]))
    seconds = time.perf_counter() - t0
    d_dvpp = dvpp_derivatives(built, 0, root_depth=case.root_depth)
    di_dvpp, angle = dvpp_drag_at_lift(built, 0, state["lift"], case.drag_along,
                                       root_depth=case.root_depth)
    dvpp_panels = split_panels(built.model.strip, appendage_strips(built, 0))
    index = panels if panels is not None else list(range(len(dvpp_panels)))
    errors = {}
    for key in case.loads:
        errors[key] = span_load_error(getattr(d_dvpp, f"load_{key}"), getattr(d_avl, f"load_{key}"),
                                      dvpp_panels, avl.panels, index)
    out = Comparison(case, d_avl, d_dvpp, fine[0][0], fine[1][0], avl.sref, avl.q, avl.n_vortex,
                     state["lift"], state["di"], (fine[0][1], fine[1][1]), di_dvpp, angle, errors,
                     seconds)
    _CACHE[name] = out
    return out


def kn_per_deg(x):
    return x * math.pi / 180.0 / 1000.0


def report(c):
    """Text summary of a comparison (used by the tests' output and the SOURCE note)."""
    lines = [f"{c.case.name}: free surface {c.case.free_surface}, Sref {c.sref:.4f} m^2, "
             f"{c.n_vortex} vortices, AVL {c.avl_seconds:.2f} s"]
    for k in SLOPES:
        a, d = getattr(c.avl, k), getattr(c.dvpp, k)
        fs, fc = getattr(c.avl_fine_span, k), getattr(c.avl_fine_chord, k)
        rel = f"{100 * (d / a - 1):+7.1f} %" if abs(a) > 1e-6 * abs(c.avl.dL_dalpha + c.avl.dS_dbeta) else "   (zero)"
        lines.append(f"  {k:10s} AVL {kn_per_deg(a):8.3f} kN/deg  dvpp {kn_per_deg(d):8.3f} kN/deg {rel}"
                     f"   [AVL 2x span {kn_per_deg(fs):8.3f}, 2x chord {kn_per_deg(fc):8.3f}]")
    qs = c.q * c.sref
    lines.append(f"  CDi at lift {c.lift / 1000:.3f} kN (CL {c.lift / qs:.4f}): AVL {c.di_avl / qs:.6f} "
                 f"[2x span {c.di_avl_fine[0] / qs:.6f}, 2x chord {c.di_avl_fine[1] / qs:.6f}]  "
                 f"dvpp {c.di_dvpp / qs:.6f} ({100 * (c.di_dvpp / c.di_avl - 1):+.1f} %) "
                 f"at {math.degrees(c.dvpp_angle):.3f} deg")
    for key, (err, rows) in c.load_error.items():
        lines.append(f"  span load d(c c_n)/d{key} [m/rad]: max error {100 * err:.1f} % of the AVL peak")
        for k, t, ld, la, near in rows:
            lines.append(f"     panel {k} t {t:6.3f} m  dvpp {ld:7.4f}  AVL {la:7.4f}{'  (junction)' if near else ''}")
    return "\n".join(lines)


if __name__ == "__main__":
    for n in CASES:
        print(report(compare(n)))

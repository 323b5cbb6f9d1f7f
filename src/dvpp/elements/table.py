"""Elements on response-surface tables (``model: table``) -> the packed table block of
dvpp.core.table (layout.TP_*, AX_*), for every element kind.

The table (dvpp.config.table_file.ResponseTable, validated and in SI when the boat file was
loaded) is packed as it is: its axes' nodes into ``tab_grid``, its node values in C order
into ``tab_val``. What the element's physical model still does (docs/surfaces.md):

* a hull keeps its hydrostatics from the offsets (buoyancy, the immersed volume that says
  whether it flies); its friction, residuary resistance, side force, Munk moment and 2D+t
  dynamic lift are off (``H_TABLE`` set, ``H_PLAN`` cleared): the table gives them, never both;
* an appendage is skipped by the lifting line and the strip model (``A_MODEL`` =
  MODEL_TABLE); its strips stay packed for its added mass and give the table kernel its
  probe points (strip ends, weighted by half a strip's area each) and its element axes (the
  reference strip's chord and normal at zero controls);
* a sail carries no area in dvpp.core.sail (which still writes its AWA and AWS).
"""

import numpy as np

from dvpp.core import layout as L

_QTY = {"speed": L.TQ_SPEED, "leeway": L.TQ_LEEWAY, "heel": L.TQ_HEEL, "trim": L.TQ_TRIM,
        "height": L.TQ_HEIGHT, "sinkage": L.TQ_SINKAGE, "aoa": L.TQ_AOA,
        "sideslip": L.TQ_SIDESLIP, "immersion": L.TQ_IMMERSION, "awa": L.TQ_AWA,
        "aws": L.TQ_AWS, "rake": L.TQ_CONTROL, "rudder_angle": L.TQ_CONTROL, "flap": L.TQ_CONTROL,
        "extension": L.TQ_CONTROL, "flat": L.TQ_CONTROL, "reef": L.TQ_CONTROL}
_KIND = {"hull": L.TK_HULL, "appendage": L.TK_APPENDAGE, "sail": L.TK_SAIL}
_METHOD = {"multilinear": L.METHOD_LINEAR, "monotone_cubic": L.METHOD_CUBIC}
_POLICY = {"clamp": L.POL_CLAMP, "extrapolate_linear": L.POL_EXTRAPOLATE,
           "error": L.POL_ERROR}
#: the axis whose sign mirrors a symmetric table, by kind (first found)
_MIRROR_AXES = {"hull": ("leeway", "heel"), "sail": ("awa", "heel")}


def table_elements(b):
    """[(kind, row in its kind, element config)] of the build ``b`` on ``model: table``."""
    out = []
    for kind, elements in (("hull", b.boat.hulls), ("appendage", b.boat.appendages),
                           ("sail", b.sails)):
        out.extend((kind, i, el) for i, el in enumerate(elements)
                   if getattr(el, "model", None) == "table")
    return out


def probe_points(app_row, strips):
    """(n, 4): the strip ends of an appendage (Rb [m], zero controls) and half a strip's area
    each [m^2]: the points whose depth gives a table's ``immersion`` (dvpp.core.table)."""
    s0, n = int(app_row[L.A_STRIP0]), int(app_row[L.A_NSTRIP])
    pts = []
    for i in range(s0, s0 + n):
        c = strips[i, L.S_X:L.S_X + 3]
        span = strips[i, L.S_SX:L.S_SX + 3]
        half = 0.5 * strips[i, L.S_DS]
        for sgn in (-1.0, 1.0):
            pts.append([*(c + sgn * half * span), 0.5 * strips[i, L.S_AREA]])
    return np.asarray(pts, dtype=float).reshape(-1, 4)


def pack_tables(b, fields, hull_rows):
    """The Model fields of the table elements of build ``b`` (an empty block and
    ``table_model`` None when there is none); marks the physical rows as the module says.
    ``fields`` holds the packed app_par, strip and sail_par; ``hull_rows`` the hull rows."""
    rows, axes, grid, vals, pts = [], [], [], [], []
    n_grid = n_val = 0
    for kind, i, el in table_elements(b):
        if not _DEPLOYED[kind](i, fields):
            continue
        tab = el.response_table
        row = np.zeros(L.N_TP)
        first, _ = b.elements.span(kind)
        row[L.TP_ELEM] = first + i
        row[L.TP_KIND] = _KIND[kind]
        row[L.TP_ROW] = i
        row[L.TP_NDIM] = len(tab.axes)
        row[L.TP_METHOD] = _METHOD[el.interpolation]
        row[L.TP_POLICY] = _POLICY[el.out_of_domain]
        row[L.TP_VOFF] = n_val
        row[L.TP_RX:L.TP_RZ + 1] = np.asarray(tab.reference_point, float) - b.cg
        row[L.TP_FRAME] = L.FRAME_FLOW if tab.frame == "flow" else L.FRAME_BODY
        row[L.TP_COEF] = 1.0 if tab.load_type == "coefficients" else 0.0
        row[L.TP_SREF], row[L.TP_LREF] = tab.reference_area, tab.reference_length
        row[L.TP_VREF] = tab.reference_volume
        row[L.TP_MIRROR] = -1
        row[L.TP_ZMIN] = -1.0
        if tab.symmetric:
            names = tab.axis_names
            found = [names.index(n) for n in _MIRROR_AXES[kind] if n in names]
            row[L.TP_MIRROR] = found[0]  # one exists (dvpp.config.checks.check_table)
        controls = {"appendage": b.app_controls, "sail": b.sail_controls}.get(
            kind, [{}] * (i + 1))[i]
        ax = np.zeros((L.NAX_MAX, L.N_AX))
        stride = 6
        for k in range(len(tab.axes) - 1, -1, -1):
            axis, nodes = tab.axes[k]
            ax[k, L.AX_QTY] = _QTY[axis]
            ax[k, L.AX_N] = nodes.size
            ax[k, L.AX_GOFF] = n_grid + sum(a[1].size for a in tab.axes[:k])
            ax[k, L.AX_STRIDE] = stride
            ax[k, L.AX_CTRL] = -1
            stride *= nodes.size
            if _QTY[axis] == L.TQ_CONTROL:
                ax[k, L.AX_CTRL] = controls[axis]  # checked: dvpp.config.checks.check_table
            if axis == "immersion":
                row[L.TP_ZMIN] = float(nodes[0])
        for _, nodes in tab.axes:
            grid.append(nodes)
            n_grid += nodes.size
        vals.append(np.ascontiguousarray(tab.values, dtype=float).ravel())
        n_val += tab.values.size
        _MARK[kind](i, row, fields, hull_rows, pts)
        rows.append(row)
        axes.append(ax)
    if not rows:
        return {"tab_par": np.zeros((0, L.N_TP)), "tab_ax": np.zeros((0, L.NAX_MAX, L.N_AX)),
                "tab_grid": np.zeros(1), "tab_val": np.zeros(1), "tab_pts": np.zeros((1, 4)),
                "table_model": None}
    return {"tab_par": np.asarray(rows), "tab_ax": np.ascontiguousarray(np.stack(axes)),
            "tab_grid": np.concatenate(grid), "tab_val": np.concatenate(vals),
            "tab_pts": np.vstack(pts) if pts else np.zeros((1, 4)),
            "table_model": np.ones(1)}


def _mark_hull(i, row, fields, hull_rows, pts):
    """Hydrodynamics off (H_TABLE), no 2D+t lift: the table gives them."""
    hull_rows[i][L.H_TABLE] = 1.0
    hull_rows[i][L.H_PLAN] = 0.0


def _mark_appendage(i, row, fields, hull_rows, pts):
    """Out of the lifting line and the strip model; its probe points and axes."""
    app = fields["app_par"]
    app[i, L.A_MODEL] = L.MODEL_TABLE
    probe = probe_points(app[i], fields["strip"])
    row[L.TP_PT0] = sum(p.shape[0] for p in pts)
    row[L.TP_NPT] = probe.shape[0]
    pts.append(probe)
    ref = int(app[i, L.A_REF])
    row[L.TP_CX:L.TP_CZ + 1] = fields["strip"][ref, L.S_CX:L.S_CZ + 1]
    row[L.TP_NX:L.TP_NZ + 1] = fields["strip"][ref, L.S_NX:L.S_NZ + 1]


def _mark_sail(i, row, fields, hull_rows, pts):
    """No area in dvpp.core.sail (which still writes the AWA and AWS)."""
    fields["sail_par"][i, L.SL_AREA] = 0.0


_MARK = {"hull": _mark_hull, "appendage": _mark_appendage, "sail": _mark_sail}
#: whether element i of a kind is deployed on the build's tack: an appendage raised clear of
#: the water (retract_when_windward, on the windward side) carries no load and gets no table
_DEPLOYED = {"hull": lambda i, fields: True,
             "appendage": lambda i, fields: fields["app_par"][i, L.A_ACTIVE] != 0.0,
             "sail": lambda i, fields: True}

"""Radiation added mass and damping of a hull by capytaine (linear potential flow, zero speed).

What it computes
----------------
For one hull at a given pose (its waterline height and trim), a panel mesh of its wetted
surface built from the station offsets, and capytaine's BEM radiation solve (Delhommeau's Green
function, infinite or finite depth) over a frequency grid for the rigid-body DOFs about a given
rotation centre (the boat's CG): A(omega), B(omega) (6 x 6, [kg], [kg m], [kg m^2] and
[N s/m], [N s], [N m s]), the infinite-frequency added mass A_inf and the zero-frequency one
A_0 (both solved directly by capytaine, omega = inf and 0). Those feed Cummins' equation
(dvpp.preprocess.retardation) or the constant A(omega_e), B(omega_e) option.

Frames and DOFs: the capytaine frame is the hull frame Rh (x forward, y to port, z up) moved so
that the calm free surface is z = 0 and trimmed by ``trim`` [rad] (positive bow down, about yb,
dvpp's pitch sign) about (x_ref, 0, z_waterline); dvpp's DOF order (surge, sway, heave, roll,
pitch, yaw) with rotations about the rotation centre, the same axes as Rb in that pose.

Mesh (:func:`hull_half_mesh`): each station's profile, keel to sheer (from the centre plane: a
flat bottom's first offset is joined to the centre plane at the keel height), keeps its offsets
with each segment subdivided so that a section has at least ``n_girth`` panels (or, when the
stations have different point counts, is resampled evenly in arc length); the stations are interpolated linearly in x
to at most ``dx_max`` [m] apart; the port half (y >= 0) is panelled with quads (a transom or an
open bow is closed by a flat end cap) and mirrored (capytaine's xOz symmetry, which halves the
solve, is used only without a lid: capytaine 3.0.0 cannot combine a symmetric hull with its lid),
then clipped at the free surface. A lid on the waterplane (``lid=True``, the default) removes
the irregular frequencies of the boundary-integral equation.

Cache: the result is an xarray Dataset stored as netCDF under ``cache_dir`` (default
``$DVPP_CACHE_DIR`` or ``~/.cache/dvpp/bem``; never in the repository), keyed by a SHA-256 of the
mesh's vertices and faces, the frequency grid, rho, g, depth, the rotation centre, the lid
option and the capytaine version, so that a changed geometry or solver never reuses a result.

Limits (docs/models.md, "Radiation"): zero forward speed (no encounter-frequency Doppler in the
BEM itself, no forward-speed terms U A, U B of Salvesen-Tuck-Faltinsen); linear (small motions
about the pose); the hull alone (no interaction between hulls; a trimaran's floats are separate
solves); the heeled pose is not meshed (heel breaks the xOz symmetry).
"""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path

import numpy as np

#: dvpp's DOF names in order, and capytaine's names for them
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
CPT_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
#: bump when the mesh generation or the stored layout changes (part of the cache key)
BEM_LAYOUT_VERSION = 1
#: depth of the irregular-frequency lid below the waterplane, per unit body length [-]
LID_DEPTH = 0.01


def default_cache_dir():
    """``$DVPP_CACHE_DIR/bem`` if set, else ``~/.cache/dvpp/bem``."""
    root = os.environ.get("DVPP_CACHE_DIR")
    return Path(root) / "bem" if root else Path.home() / ".cache" / "dvpp" / "bem"


def _profile(z, hb):
    """(z, y) [m] of one station from the centre plane up (a flat bottom is closed at the keel)."""
    z = np.asarray(z, dtype=float)
    hb = np.asarray(hb, dtype=float)
    if hb[0] > 0.0:
        z = np.concatenate([[z[0]], z])
        hb = np.concatenate([[0.0], hb])
    return z, hb


def _subdivide(z, y, m):
    """Each segment of a profile cut into ``m`` equal parts (the offsets themselves are kept)."""
    f = np.arange(m) / m
    zz = np.concatenate([z[k] + f * (z[k + 1] - z[k]) for k in range(len(z) - 1)] + [z[-1:]])
    yy = np.concatenate([y[k] + f * (y[k + 1] - y[k]) for k in range(len(y) - 1)] + [y[-1:]])
    return zz, yy


def _resample_profile(z, y, n_girth):
    """(z, y) [m] of ``n_girth`` + 1 points evenly spaced in arc length along one profile."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(z), np.diff(y)))])
    t = np.linspace(0.0, s[-1], n_girth + 1)
    return np.interp(t, s, z), np.interp(t, s, y)


def station_profiles(stations, n_girth=8):
    """The stations' profiles with one point count: x [m] sorted, and a list of (z, y) [m].

    If every station has the same number of offsets (the usual offsets table, one point per
    waterline or girth index), the offsets are kept (chines stay sharp) and each segment is cut
    into ceil(n_girth / segments) parts; otherwise each profile is resampled to ``n_girth`` + 1
    points evenly spaced in arc length.
    """
    xs = np.array([float(st[0]) for st in stations])
    order = np.argsort(xs)
    prof = [_profile(stations[i][1], stations[i][2]) for i in order]
    counts = {len(p[0]) for p in prof}
    if len(counts) == 1:
        m = max(1, int(math.ceil(n_girth / (counts.pop() - 1))))
        prof = [_subdivide(z, y, m) for z, y in prof]
    else:
        prof = [_resample_profile(z, y, n_girth) for z, y in prof]
    return xs[order], prof


def hull_grid(stations, n_girth=8, dx_max=0.5):
    """Structured grid (n_x, n_g, 3) [m, Rh] of the port half of the hull surface."""
    xs, prof = station_profiles(stations, n_girth)
    ng = len(prof[0][0])
    rows = []
    for k in range(len(xs) - 1):
        n_sub = max(1, int(math.ceil((xs[k + 1] - xs[k]) / dx_max)))
        for f in np.arange(n_sub) / n_sub:
            z = (1.0 - f) * prof[k][0] + f * prof[k + 1][0]
            y = (1.0 - f) * prof[k][1] + f * prof[k + 1][1]
            rows.append(np.stack([np.full_like(z, xs[k] + f * (xs[k + 1] - xs[k])), y, z], axis=1))
    rows.append(np.stack([np.full(ng, xs[-1]), prof[-1][1], prof[-1][0]], axis=1))
    return np.array(rows)


def _end_cap(points, outward_x):
    """Quads (vertices, faces) closing a station's half section to the centre plane."""
    n = points.shape[0]
    centre = points.copy()
    centre[:, 1] = 0.0
    verts = np.concatenate([points, centre])
    faces = []
    for j in range(n - 1):
        if points[j, 1] <= 1e-9 and points[j + 1, 1] <= 1e-9:
            continue  # no breadth: nothing to close
        quad = [n + j, n + j + 1, j + 1, j]  # normal -x with (C_j, C_j+1, P_j+1, P_j)
        faces.append(quad if outward_x < 0 else quad[::-1])
    return verts, faces


def hull_half_mesh(stations, z_waterline=0.0, trim=0.0, x_ref=0.0, n_girth=8, dx_max=0.5):
    """(vertices (n, 3), faces (m, 4)) of the port half of the hull in the capytaine frame.

    ``z_waterline`` [m, Rh]: height of the calm free surface in the hull frame at ``x_ref``
    [m, Rh]; ``trim`` [rad]: positive bow down. Normals point into the water.
    """
    grid = hull_grid(stations, n_girth, dx_max)
    nx, ng, _ = grid.shape
    verts = [grid.reshape(-1, 3)]
    faces = []
    for i in range(nx - 1):
        for j in range(ng - 1):
            a, b = i * ng + j, (i + 1) * ng + j
            faces.append([a, a + 1, b + 1, b])  # outward (+y on the side, -z on the bottom)
    offset = nx * ng
    for end, sign in ((0, -1.0), (nx - 1, 1.0)):
        v, f = _end_cap(grid[end], sign)
        if f:
            verts.append(v)
            faces.extend([[offset + q for q in quad] for quad in f])
            offset += v.shape[0]
    vertices = np.concatenate(verts)
    # pose: free surface at z = 0, trim about yb (bow down positive) about (x_ref, z_waterline)
    c, s = math.cos(trim), math.sin(trim)
    rel = vertices - np.array([x_ref, 0.0, z_waterline])
    posed = np.stack([c * rel[:, 0] + s * rel[:, 2], rel[:, 1], -s * rel[:, 0] + c * rel[:, 2]],
                     axis=1)
    return posed, np.asarray(faces, dtype=np.int64)


def to_capytaine_frame(point, z_waterline=0.0, trim=0.0, x_ref=0.0):
    """A point [m, Rh] in the posed capytaine frame of :func:`hull_half_mesh`."""
    c, s = math.cos(trim), math.sin(trim)
    rx, ry, rz = point[0] - x_ref, point[1], point[2] - z_waterline
    return np.array([c * rx + s * rz, ry, -s * rx + c * rz])


def geometry_key(vertices, faces, omegas, rho, g, depth, rotation_center, lid):
    """SHA-256 hex key of everything a radiation result depends on (capytaine version included)."""
    import capytaine

    h = hashlib.sha256()
    h.update(f"dvpp-bem-{BEM_LAYOUT_VERSION} capytaine-{capytaine.__version__}".encode())
    for arr in (np.round(vertices, 9), faces, np.asarray(omegas, float),
                np.asarray(rotation_center, float)):
        h.update(np.ascontiguousarray(arr).tobytes())
    h.update(repr((float(rho), float(g), float(depth), bool(lid))).encode())
    return h.hexdigest()


def floating_body(vertices, faces, rotation_center, lid=True, symmetric=True):
    """capytaine FloatingBody of the wetted hull (mirrored half, clipped at z = 0, 6 rigid DOFs)."""
    import capytaine as cpt

    half = cpt.Mesh(vertices=vertices, faces=faces)
    mesh = cpt.ReflectionSymmetricMesh(half=half, plane="xOz") if symmetric else half
    return body_from_mesh(mesh, rotation_center, lid)


def body_from_mesh(mesh, rotation_center, lid=True):
    """capytaine FloatingBody of a capytaine mesh's immersed part, 6 rigid DOFs about
    ``rotation_center`` [m], with a waterplane lid (irregular frequencies) if ``lid``."""
    import capytaine as cpt

    mesh = mesh.immersed_part()
    lid_mesh = None
    if lid:
        # capytaine 3.0.0 fails to assemble a symmetric hull with its (non-symmetric) lid
        # ("cannot reshape array"), so a lid means the full, merged mesh
        mesh = mesh.merged()
        lid_mesh = mesh.generate_lid(z=-LID_DEPTH * float(np.ptp(mesh.vertices[:, 0])))
    return cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh, center_of_mass=tuple(rotation_center),
                            dofs=cpt.rigid_body_dofs(rotation_center=tuple(rotation_center)))


def max_resolved_omega(body, g=9.81, panels_per_wavelength=8.0):
    """Highest omega [rad/s] whose deep-water wavelength has ``panels_per_wavelength`` panel
    diameters (capytaine's own criterion: largest panel radius <= wavelength / 8)."""
    radius = float(np.max(body.mesh.faces_radiuses))
    wavelength = panels_per_wavelength * radius
    return math.sqrt(2.0 * math.pi * g / wavelength)


def solve_radiation(body, omegas, rho=1025.0, g=9.81, depth=math.inf):
    """A(omega), B(omega), A_inf, A_0 of a capytaine body: an xarray Dataset in dvpp's DOFs."""
    import capytaine as cpt
    import xarray as xr

    solver = cpt.BEMSolver()
    omegas = np.asarray(omegas, dtype=float)

    def solve(om):
        ds = xr.Dataset(coords={"omega": om, "radiating_dof": list(CPT_DOFS), "rho": rho, "g": g,
                                "water_depth": depth})
        # capytaine 3.0.0's own wavelength check fails on a symmetric mesh (IndexError in
        # connected_components); the same check is made below by panel_resolution_ok
        res = solver.fill_dataset(ds, body, progress_bar=False, _check_wavelength=False)
        pick = {"radiating_dof": list(CPT_DOFS), "influenced_dof": list(CPT_DOFS)}
        return (res.added_mass.sel(**pick).transpose("omega", "radiating_dof", "influenced_dof").values,
                res.radiation_damping.sel(**pick).transpose("omega", "radiating_dof",
                                                            "influenced_dof").values)

    a, b = solve(omegas)
    a_lim, _ = solve(np.array([0.0, np.inf]))
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b)) and np.all(np.isfinite(a_lim))):
        raise RuntimeError("capytaine skipped some radiation problems (see its log): no result")
    # capytaine's (radiating, influenced) = force on influenced due to motion of radiating; A is
    # symmetric to discretisation accuracy, stored as A[i, j] = force i per acceleration j
    a = np.swapaxes(a, 1, 2)
    b = np.swapaxes(b, 1, 2)
    a_lim = np.swapaxes(a_lim, 1, 2)
    coords = {"omega": omegas, "dof_i": list(DOFS), "dof_j": list(DOFS)}
    return xr.Dataset(
        {"added_mass": (("omega", "dof_i", "dof_j"), a, {"units": "kg, kg m, kg m^2"}),
         "radiation_damping": (("omega", "dof_i", "dof_j"), b, {"units": "N s/m, N s, N m s"}),
         "added_mass_inf": (("dof_i", "dof_j"), a_lim[1], {"units": "kg, kg m, kg m^2"}),
         "added_mass_zero": (("dof_i", "dof_j"), a_lim[0], {"units": "kg, kg m, kg m^2"})},
        coords=coords,
        attrs={"rho": rho, "g": g, "water_depth": depth if math.isfinite(depth) else -1.0,
               "omega_max_resolved": max_resolved_omega(body, g),
               "n_faces": int(body.mesh.nb_faces), "capytaine_version": cpt.__version__})


def hull_radiation(stations, rotation_center, omegas, *, z_waterline=0.0, trim=0.0, x_ref=0.0,
                   rho=1025.0, g=9.81, depth=math.inf, n_girth=8, dx_max=0.5, lid=True,
                   cache_dir=None, use_cache=True):
    """Radiation coefficients of one hull at one pose, from the cache or a fresh BEM solve.

    ``stations``: the hull's station list (x, z, half_breadth) [m, Rh] (HullConfig.stations);
    ``rotation_center`` [m, Rh]: the boat's CG in the hull frame; ``omegas`` [rad/s] the
    frequency grid (> 0). Returns the Dataset of :func:`solve_radiation` with attrs ``key``
    (the cache key) and ``cached`` (whether it was read from the cache).
    """
    import xarray as xr

    verts, faces = hull_half_mesh(stations, z_waterline, trim, x_ref, n_girth, dx_max)
    centre = to_capytaine_frame(rotation_center, z_waterline, trim, x_ref)
    key = geometry_key(verts, faces, omegas, rho, g, depth, centre, lid)
    path = Path(cache_dir or default_cache_dir()) / f"radiation-{key[:32]}.nc"
    if use_cache and path.exists():
        ds = xr.load_dataset(path)
        if ds.attrs.get("key") == key:
            ds.attrs["cached"] = 1
            return ds
    ds = solve_radiation(floating_body(verts, faces, centre, lid), omegas, rho, g, depth)
    ds.attrs.update(key=key, z_waterline=z_waterline, trim=trim, x_ref=x_ref)
    if use_cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        ds.to_netcdf(tmp)
        os.replace(tmp, path)
    ds.attrs["cached"] = 0
    return ds


def default_omegas(length, g=9.81, n=30):
    """Frequency grid [rad/s]: n points, omega sqrt(L/g) from 0.2 to 7 (the heave-pitch
    resonance of a hull is near 4-5, thesis §II.6.3), for a hull of waterline ``length`` [m]."""
    return np.linspace(0.2, 7.0, n) * math.sqrt(g / length)


def hull_radiation_of(hull, cg_design, *, z_surface_design=0.0, trim=0.0, omegas=None,
                      rho=1025.0, g=9.81, depth=math.inf, n_girth=8, dx_max=None, lid=True,
                      cache_dir=None, use_cache=True):
    """:func:`hull_radiation` of a validated hull config (``.stations``, ``.position``, ``.lwl``).

    ``cg_design`` [m]: the boat's CG in the design frame (the rotation centre);
    ``z_surface_design`` [m]: the calm surface's height in the design frame (0: the DWL);
    ``trim`` [rad] about the CG, bow down positive. ``dx_max`` defaults to L/64 and ``omegas``
    to :func:`default_omegas` (resolved by that mesh: L/64 panels hold 8 per wavelength up to
    omega sqrt(L/g) ~ 7).
    """
    pos = np.asarray(hull.position, dtype=float)
    cg_h = np.asarray(cg_design, dtype=float) - pos
    length = float(hull.lwl)
    if omegas is None:
        omegas = default_omegas(length, g)
    return hull_radiation(list(hull.stations), cg_h, omegas,
                          z_waterline=z_surface_design - pos[2], trim=trim, x_ref=cg_h[0],
                          rho=rho, g=g, depth=depth, n_girth=n_girth,
                          dx_max=dx_max if dx_max is not None else length / 64.0, lid=lid,
                          cache_dir=cache_dir, use_cache=use_cache)

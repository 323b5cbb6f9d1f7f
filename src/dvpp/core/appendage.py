"""Load kernel of an appendage cut into spanwise strips (thesis §II.4.1-4.2).

Two load models, chosen per appendage (``A_MODEL``; each its own compiled kernel, compiled
only when a boat has an appendage on it): the coupled lifting line (dvpp.core.lifting_line,
the default) and the independent-strip model below (:func:`strip_appendage_loads`), kept as
the fast reference and for closed-form checks.

Every strip carries a 2-D section of chord c and span ds at a point r (quarter chord) with
chord direction x_e (aft), section normal z_e and span direction s, all in Rb. Controls move the
strips rigidly: the rudder angle rotates them about the rudder axis through the root, the rake
about yb through the root, and the extension slides them along the first panel; the part of the
first panel still inside the hull (along-span position < retracted length) carries nothing.

Per strip and evaluation (steps 1-2 in dvpp.core.wetting, shared with the lifting line):

1. A strip of the first panel still partly inside the hull (retraction) keeps its outer part.
   The immersed fraction f of the strip is found from the earth heights of its two ends (calm
   surface z0 = 0) and the load point moves to the centre of the immersed part. Strips above the
   surface carry nothing (the partly emerged appendage of §II.4.1).
2. The relative water velocity at that point includes the rotation of the boat:
   V = -(v + omega ^ r). Its components along x_e and z_e give the section speed q and the
   angle of attack alpha = atan2(V.z_e, V.x_e) (cross-flow principle: the spanwise component
   is ignored).
3. Coefficients: C_L = a alpha (1 - sigma) + sigma sin(2 alpha) and
   C_D = cd0 + cd2 alpha^2 (1 - sigma) + sigma 2 sin^2(alpha) + k_i C_L^2, with a the
   finite-span lift slope, k_i = 1/(pi e AR) the induced-drag factor and sigma a smoothstep
   blend (0 below stall - w, 1 above stall + w, C1 in between) towards flat-plate coefficients.
4. dF = 1/2 rho q^2 f c ds (C_L l + C_D d) with d along the in-plane flow and l normal to it
   towards z_e; a strip cut by the surface adds the spray drag 1/2 rho q^2 C_spray t^2
   (Hoerner, Fluid-Dynamic Drag, ch. 10) with t its thickness.
"""

import math

from numba import njit

from .frames import effective_angles
from .internal import lag_corrections
from .jit import hot_kernel, runtime_value
from .layout import (A_ACTIVE, A_CD0, A_CD2, A_CEXT, A_CFLAP, A_CRAKE, A_CRUD, A_DSX, A_DSY, A_DSZ, A_L1,
                     A_MODEL, A_NSTRIP, A_PX, A_PY, A_PZ, A_RAX, A_RAY, A_RAZ, A_REF, A_SPRAY,
                     A_STALL, A_STALL_W, A_STRIP0, DG_APP_AOA, DG_APP_AOA_EFF,
                     DG_APP_IMMERSION, DG_APP_SIDESLIP, DG_APP_WETTED_AREA, G_CX, G_CY, G_CZ,
                     G_NX, G_NY, G_NZ, G_RX, G_SX, G_SY, G_SZ, LD_ALPHA, LD_CCN,
                     LD_GAMMA, LD_WET, LS_ALPHA, LS_DALPHA, LS_SPEED, LS_WEIGHT,
                     MODEL_LIFTING_LINE, MODEL_TABLE, N_DIAG, N_STRIP_LOAD, S_AREA, S_CHORD, S_CX, S_CY,
                     S_CZ, S_DS, S_FLAP, S_KI, S_NX, S_NY, S_NZ, S_SLOPE, S_SX, S_SY, S_SZ, S_THICK,
                     S_X, S_Y, S_Z, SW_ALPHA, SW_AREA, SW_DEPTH, SW_FX, SW_FY, SW_FZ,
                     SW_PIERCE, SW_RX, SW_RY, SW_RZ, SW_SPEED, SW_VC, SW_VN, SW_VX, SW_VY,
                     SW_VZ, SW_WIX, SW_WIY, SW_WIZ)
from .lifting_line import lifting_line_forces
from .wetting import (chained_elevation, section_coefficients, section_flow, strips_proved_dry,
                      water_motion_b, wave_inertia_force, wetted_part)


@njit(cache=True, error_model="numpy", inline="always")
def control_rotation(app_par, a, ctrl, rot):
    """Rotation (3x3, Rb) of the appendage by its rudder angle then its rake [rad] controls.

    The rudder axis is the first panel's span direction (root -> tip, downward for a rudder), so
    a positive rudder angle moves the trailing edge to port and yaws the boat to port.
    """
    i_rud = int(app_par[a, A_CRUD])
    i_rake = int(app_par[a, A_CRAKE])
    delta = ctrl[i_rud] if i_rud >= 0 else 0.0
    rake = ctrl[i_rake] if i_rake >= 0 else 0.0
    # rudder: Rodrigues about the unit axis a
    ax, ay, az = app_par[a, A_RAX], app_par[a, A_RAY], app_par[a, A_RAZ]
    c, s = math.cos(delta), math.sin(delta)
    t = 1.0 - c
    r00, r01, r02 = ax * ax * t + c, ax * ay * t - az * s, ax * az * t + ay * s
    r10, r11, r12 = ax * ay * t + az * s, ay * ay * t + c, ay * az * t - ax * s
    r20, r21, r22 = ax * az * t - ay * s, ay * az * t + ax * s, az * az * t + c
    # rake: rotation Ry(-rake) about yb; positive rake brings the tip forward and the leading
    # edge of a horizontal surface up (more angle of attack)
    cr, sr = math.cos(rake), math.sin(rake)
    rot[0, 0] = cr * r00 - sr * r20
    rot[0, 1] = cr * r01 - sr * r21
    rot[0, 2] = cr * r02 - sr * r22
    rot[1, 0] = r10
    rot[1, 1] = r11
    rot[1, 2] = r12
    rot[2, 0] = sr * r00 + cr * r20
    rot[2, 1] = sr * r01 + cr * r21
    rot[2, 2] = sr * r02 + cr * r22


@njit(cache=True, error_model="numpy", inline="always")
def place_strips(a, app_par, strips, ctrl, rot, geo, geo_ctrl):
    """Controlled geometry of the strips of appendage ``a`` in Rb, cached in ``geo``.

    ``geo[i]`` = (r (3) [m], x_e (3), z_e (3), span (3)) of strip i (layout.G_*) after the
    rudder angle, rake and retraction; recomputed only when those controls differ from
    ``geo_ctrl[a]``. Called, not inlined: it does its work once per control setting.
    """
    i_rud = int(app_par[a, A_CRUD])
    i_rake = int(app_par[a, A_CRAKE])
    i_ext = int(app_par[a, A_CEXT])
    delta = ctrl[i_rud] if i_rud >= 0 else 0.0
    rake = ctrl[i_rake] if i_rake >= 0 else 0.0
    extension = ctrl[i_ext] if i_ext >= 0 else 1.0
    if geo_ctrl[a, 0] == delta and geo_ctrl[a, 1] == rake and geo_ctrl[a, 2] == extension:
        return
    geo_ctrl[a, 0], geo_ctrl[a, 1], geo_ctrl[a, 2] = delta, rake, extension
    control_rotation(app_par, a, ctrl, rot)
    retracted = (1.0 - extension) * app_par[a, A_L1]
    px, py, pz = app_par[a, A_PX], app_par[a, A_PY], app_par[a, A_PZ]
    # retraction slides the appendage up along its first panel
    dsx, dsy, dsz = app_par[a, A_DSX], app_par[a, A_DSY], app_par[a, A_DSZ]
    tx = -retracted * (rot[0, 0] * dsx + rot[0, 1] * dsy + rot[0, 2] * dsz)
    ty = -retracted * (rot[1, 0] * dsx + rot[1, 1] * dsy + rot[1, 2] * dsz)
    tz = -retracted * (rot[2, 0] * dsx + rot[2, 1] * dsy + rot[2, 2] * dsz)
    s0 = int(app_par[a, A_STRIP0])
    for i in range(s0, s0 + int(app_par[a, A_NSTRIP])):
        dx, dy, dz = strips[i, S_X] - px, strips[i, S_Y] - py, strips[i, S_Z] - pz
        for k in range(3):
            geo[i, G_RX + k] = ((px, py, pz)[k] + rot[k, 0] * dx + rot[k, 1] * dy
                                + rot[k, 2] * dz + (tx, ty, tz)[k])
            geo[i, G_CX + k] = (rot[k, 0] * strips[i, S_CX] + rot[k, 1] * strips[i, S_CY]
                                + rot[k, 2] * strips[i, S_CZ])
            geo[i, G_NX + k] = (rot[k, 0] * strips[i, S_NX] + rot[k, 1] * strips[i, S_NY]
                                + rot[k, 2] * strips[i, S_NZ])
            geo[i, G_SX + k] = (rot[k, 0] * strips[i, S_SX] + rot[k, 1] * strips[i, S_SY]
                                + rot[k, 2] * strips[i, S_SZ])


@hot_kernel
def reference_angles(vx, vy, vz, cx, cy, cz, nx, ny, nz, work, diag, e):
    """Eq. 53-57 sideslip psi and angle of attack -theta [rad] of the water velocity v [m/s]
    in the element axes (x_e chord c, y_e = z_e ^ x_e, z_e normal n), into diag[e] (layout
    DG_APP_SIDESLIP, DG_APP_AOA_EFF). Called once per appendage and diagnostic evaluation."""
    sxe = vx * cx + vy * cy + vz * cz
    yx, yy, yz = ny * cz - nz * cy, nz * cx - nx * cz, nx * cy - ny * cx
    sye = vx * yx + vy * yy + vz * yz
    sze = vx * nx + vy * ny + vz * nz
    _, psi_e, theta_e, _ = effective_angles(sxe, sye, sze, work)
    diag[e, DG_APP_SIDESLIP] = psi_e
    diag[e, DG_APP_AOA_EFF] = -theta_e


@njit(cache=True, error_model="numpy", inline="always")
def clear_outputs(a, app_par, want_diag, elem, diag, e, strip_load):
    """Zero the loads of appendage ``a`` (element ``e``) and, with ``want_diag``, its
    diagnostics and per-strip load shape."""
    for k in range(6):
        elem[e, k] = 0.0
    if want_diag:
        for k in range(N_DIAG):
            diag[e, k] = 0.0
        s0 = int(app_par[a, A_STRIP0])
        for i in range(s0, s0 + int(app_par[a, A_NSTRIP])):
            for k in range(N_STRIP_LOAD):
                strip_load[i, k] = 0.0


@hot_kernel(python=False)
def strip_appendage_loads(a, x, r_0b, app, work, ctrl, rho, want_diag, tau, elem, diag, e, t,
                          wave, sea):
    """Add the loads of appendage ``a`` on the independent-strip model (module doc) to ``tau``
    (Rb, about the CG) and write them to ``elem[e]``.

    ``app`` (dvpp.core.model.AppendageData) holds the packed appendages, strips and lag table,
    ``work`` (AppendageWork) the scratch arrays; ``wave`` is the sea's component table or None
    in calm water (then none of the sea's code is compiled into this kernel) and ``sea``
    (dvpp.core.model.SeaData) its parameters, phase scratch and the strips' probes. In waves:
    each strip's immersion below the local surface and the orbital velocity in its flow
    (eq. 60-62), and the wave inertia force of dvpp.core.wetting.wave_inertia_force; when the
    probes prove every strip dry (dvpp.core.wetting.strips_proved_dry) the sea is not
    evaluated. ``diag[e]`` (layout DG_APP_*) receives the wetted area [m^2], the area-weighted
    angle of attack [rad], at the reference strip the eq. 53-57 sideslip psi and angle of attack
    -theta [rad], and the immersion [m]; ``work.strip_load`` (when ``want_diag``) the per-strip
    load shape (layout.LD_*). The circulation lag of the panels (dvpp.core.internal) applies
    when ``app.lag_par`` has rows.

    A first pass finds every strip's wetting and flow (into ``work.strip_work``, rows
    layout.SW_*), the lag correction of each panel is formed from those angles, and a second
    pass computes the coefficients and forces.
    """
    app_par, strips, lag_par = app.app_par, app.strip, app.lag_par
    geo, sw, strip_lag, strip_load = work.geo, work.strip_work, work.strip_lag, work.strip_load
    clear_outputs(a, app_par, want_diag, elem, diag, e, strip_load)
    if app_par[a, A_ACTIVE] == 0.0:
        return
    s0 = int(app_par[a, A_STRIP0])
    i_ext = int(app_par[a, A_CEXT])
    extension = ctrl[i_ext] if i_ext >= 0 else 1.0
    i_flap = int(app_par[a, A_CFLAP])
    flap = ctrl[i_flap] if i_flap >= 0 else 0.0  # adds S_FLAP * flap to a strip's angle
    l_first = app_par[a, A_L1]
    retracted = (1.0 - extension) * l_first
    place_strips(a, app_par, strips, ctrl, work.rot, geo, work.geo_ctrl)
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]  # earth-z row
    # the stall blend spans the stall angle -/+ its half-width
    stall_lo = app_par[a, A_STALL] - app_par[a, A_STALL_W]
    inv_width = 0.5 / app_par[a, A_STALL_W]
    cd0, cd2, c_spray = app_par[a, A_CD0], app_par[a, A_CD2], app_par[a, A_SPRAY]
    wet_area = 0.0
    aoa_area = 0.0
    fx_t = fy_t = fz_t = mx_t = my_t = mz_t = 0.0
    i_ref = int(app_par[a, A_REF])
    waves = wave is not None
    n_strip = int(app_par[a, A_NSTRIP])
    clear = False
    if waves:
        clear = strips_proved_dry(s0, n_strip, x, r_0b, geo, strips, t, sea.wave_par,
                                  sea.strip_probe)
    depth_max = 0.0
    chain = (runtime_value(-1), 0.0, 0.0, 0.0, 0.0)  # -1: no strip evaluated yet
    lagging = lag_par.shape[0] > 0
    # pass 1: wetting, flow and quasi-steady angle of every strip (no load where SW_AREA = 0)
    for i in range(s0, s0 + n_strip):
        sw[SW_AREA, i] = 0.0
        if lagging:
            strip_lag[i, LS_WEIGHT] = 0.0
        if clear:
            continue  # proved dry
        eta = 0.0
        if waves:
            eta, chain = chained_elevation(i, x, r_0b, geo, strips, t, wave, sea.wave_par,
                                           sea.cs, chain, sea.strip_probe)
        wet, rx, ry, rz, outside, frac, piercing, z_rel = wetted_part(
            i, x, geo, strips, e0, e1, e2, retracted, l_first, eta)
        if not wet:
            continue
        wu = wv = ww = wax = way = waz = 0.0
        if waves:
            wu, wv, ww, wax, way, waz = water_motion_b(x, r_0b, rx, ry, rz, eta, t, wave,
                                                       sea.wave_par, sea.cs)
        vx, vy, vz, vc, vn = section_flow(i, x, geo, rx, ry, rz, waves, wu, wv, ww)
        if want_diag:
            half = abs(0.5 * strips[i, S_DS] * (e0 * geo[i, G_SX] + e1 * geo[i, G_SY]
                                                + e2 * geo[i, G_SZ]))
            depth_max = max(depth_max, half - z_rel)
        q2 = vc * vc + vn * vn
        if q2 < 1e-12:
            continue
        sw[SW_RX, i], sw[SW_RY, i], sw[SW_RZ, i] = rx, ry, rz
        sw[SW_AREA, i] = strips[i, S_AREA] * outside * frac
        sw[SW_ALPHA, i] = math.atan2(vn, vc)
        sw[SW_VX, i], sw[SW_VY, i], sw[SW_VZ, i] = vx, vy, vz
        sw[SW_PIERCE, i] = 1.0 if piercing else 0.0
        sw[SW_SPEED, i] = math.sqrt(q2)
        sw[SW_VC, i] = vc
        sw[SW_VN, i] = vn
        sw[SW_WIX, i], sw[SW_WIY, i], sw[SW_WIZ, i] = wax, way, waz
        if lagging:  # the circulatory angle, the flap's included
            strip_lag[i, LS_ALPHA] = sw[SW_ALPHA, i] + strips[i, S_FLAP] * flap
            strip_lag[i, LS_SPEED] = sw[SW_SPEED, i]
            strip_lag[i, LS_WEIGHT] = strips[i, S_SLOPE] * sw[SW_AREA, i] * q2
    lagged = False
    if lagging:
        lagged = lag_corrections(a, x, lag_par, strip_lag, work.lag_qs)
    # pass 2: coefficients at the (lagged) circulatory angle, forces
    for i in range(s0, s0 + n_strip):
        area = sw[SW_AREA, i]
        if area == 0.0:
            continue
        rx, ry, rz = sw[SW_RX, i], sw[SW_RY, i], sw[SW_RZ, i]
        cx, cy, cz = geo[i, G_CX], geo[i, G_CY], geo[i, G_CZ]
        nx, ny, nz = geo[i, G_NX], geo[i, G_NY], geo[i, G_NZ]
        vc, vn = sw[SW_VC, i], sw[SW_VN, i]
        alpha = sw[SW_ALPHA, i] + strips[i, S_FLAP] * flap
        if lagged:
            alpha += strip_lag[i, LS_DALPHA]
        cl, cd = section_coefficients(alpha, strips[i, S_SLOPE], cd0, cd2, stall_lo, inv_width)
        cd += strips[i, S_KI] * cl * cl
        speed = sw[SW_SPEED, i]
        # 1/2 rho q^2 A (C_D d + C_L l) with d = (vc, vn)/speed and l = (-vn, vc)/speed
        k = 0.5 * rho * area * speed
        fc = k * (cd * vc - cl * vn)
        fn = k * (cd * vn + cl * vc)
        if sw[SW_PIERCE, i] != 0.0:
            thick = strips[i, S_THICK]
            k_spray = 0.5 * rho * speed * c_spray * thick * thick
            fc += k_spray * vc
            fn += k_spray * vn
        fx = fc * cx + fn * nx
        fy = fc * cy + fn * ny
        fz = fc * cz + fn * nz
        if waves:
            fix, fiy, fiz = wave_inertia_force(i, geo, strips, rho, area, sw[SW_WIX, i],
                                               sw[SW_WIY, i], sw[SW_WIZ, i])
            fx += fix
            fy += fiy
            fz += fiz
        fx_t += fx
        fy_t += fy
        fz_t += fz
        mx_t += ry * fz - rz * fy
        my_t += rz * fx - rx * fz
        mz_t += rx * fy - ry * fx
        if want_diag:
            wet_area += area
            aoa_area += alpha * area
            wet = area / strips[i, S_AREA]
            strip_load[i, LD_CCN] = strips[i, S_CHORD] * cl * wet
            strip_load[i, LD_ALPHA] = alpha
            strip_load[i, LD_WET] = wet
            strip_load[i, LD_GAMMA] = 0.5 * strips[i, S_CHORD] * speed * cl * wet
            if i == i_ref:
                reference_angles(sw[SW_VX, i], sw[SW_VY, i], sw[SW_VZ, i], cx, cy, cz, nx, ny,
                                 nz, work.angle_work, diag, e)
    elem[e, 0], elem[e, 1], elem[e, 2] = fx_t, fy_t, fz_t
    elem[e, 3], elem[e, 4], elem[e, 5] = mx_t, my_t, mz_t
    for k in range(6):
        tau[k] += elem[e, k]
    if want_diag:
        diag[e, DG_APP_WETTED_AREA] = wet_area
        diag[e, DG_APP_AOA] = aoa_area / wet_area if wet_area > 0.0 else 0.0
        diag[e, DG_APP_IMMERSION] = depth_max


@njit(cache=True, error_model="numpy", inline="always")
def immersion(a, app_par, sw):
    """Depth [m] of the deepest wet point of appendage ``a`` below the local surface (0 if dry),
    from the lifting-line work rows (SW_AREA wet area, SW_DEPTH lowest-point depth)."""
    s0 = int(app_par[a, A_STRIP0])
    d = 0.0
    for i in range(s0, s0 + int(app_par[a, A_NSTRIP])):
        if sw[SW_AREA, i] > 0.0 and sw[SW_DEPTH, i] > d:
            d = sw[SW_DEPTH, i]
    return d


@hot_kernel(python=False)
def lifting_lines(x, r_0b, app, work, ctrl, rho, g, want_diag, t, wave, sea):
    """The strip loads of every active lifting-line appendage into ``work.strip_work``: its
    controlled geometry (:func:`place_strips`) then its lattice
    (dvpp.core.lifting_line.lifting_line_forces), both inlined. The lattice was a called
    kernel for a while, when numba's inliner copied a callee's whole scope once per block
    (its inlined IR cost more compile time than its code); with one scope copy per inlining
    (dvpp.core.inline_scope) inlining it costs no measurable compile time and saves the call:
    the loads evaluation 2.75 against 2.87 us, the demo's 300 s 0.368 against 0.412 s
    (docs/performance.md, "One level, and the lattice")."""
    app_par, strips = app.app_par, app.strip
    for a in range(app_par.shape[0]):
        if app_par[a, A_ACTIVE] == 0.0 or app_par[a, A_MODEL] != MODEL_LIFTING_LINE:
            continue
        i_ext = int(app_par[a, A_CEXT])
        extension = ctrl[i_ext] if i_ext >= 0 else 1.0
        i_flap = int(app_par[a, A_CFLAP])
        flap = ctrl[i_flap] if i_flap >= 0 else 0.0
        l_first = app_par[a, A_L1]
        retracted = (1.0 - extension) * l_first
        place_strips(a, app_par, strips, ctrl, work.rot, work.geo, work.geo_ctrl)
        lifting_line_forces(a, x, r_0b, app, work, rho, g, retracted, l_first, flap, want_diag,
                            t, wave, sea)


@njit(cache=True, error_model="numpy", inline="always")
def lifting_line_appendage(a, app, work, want_diag, tau, elem, diag, e):
    """The lifting-line loads of appendage ``a``, summed from its strips' (computed for every
    lifting-line appendage by :func:`lifting_lines`) into ``tau`` and ``elem[e]``, with its
    diagnostics (layout DG_APP_*). The per-element body of :func:`all_appendage_loads`."""
    app_par, geo, sw = app.app_par, work.geo, work.strip_work
    for k in range(6):
        elem[e, k] = 0.0
    if want_diag:
        for k in range(N_DIAG):
            diag[e, k] = 0.0
    if app_par[a, A_ACTIVE] == 0.0:
        if want_diag:  # a raised appendage: no load shape (the lattice did not run)
            s0 = int(app_par[a, A_STRIP0])
            for i in range(s0, s0 + int(app_par[a, A_NSTRIP])):
                for k in range(N_STRIP_LOAD):
                    work.strip_load[i, k] = 0.0
        return
    fx_t = fy_t = fz_t = mx_t = my_t = mz_t = 0.0
    wet_area = 0.0
    aoa_area = 0.0
    i_ref = int(app_par[a, A_REF])
    s0 = int(app_par[a, A_STRIP0])
    for i in range(s0, s0 + int(app_par[a, A_NSTRIP])):
        area = sw[SW_AREA, i]
        if area == 0.0:
            continue
        rx, ry, rz = sw[SW_RX, i], sw[SW_RY, i], sw[SW_RZ, i]
        fx, fy, fz = sw[SW_FX, i], sw[SW_FY, i], sw[SW_FZ, i]
        fx_t += fx
        fy_t += fy
        fz_t += fz
        mx_t += ry * fz - rz * fy
        my_t += rz * fx - rx * fz
        mz_t += rx * fy - ry * fx
        if want_diag:
            wet_area += area
            aoa_area += sw[SW_ALPHA, i] * area
            if i == i_ref:
                reference_angles(sw[SW_VX, i], sw[SW_VY, i], sw[SW_VZ, i], geo[i, G_CX],
                                 geo[i, G_CY], geo[i, G_CZ], geo[i, G_NX], geo[i, G_NY],
                                 geo[i, G_NZ], work.angle_work, diag, e)
    elem[e, 0], elem[e, 1], elem[e, 2] = fx_t, fy_t, fz_t
    elem[e, 3], elem[e, 4], elem[e, 5] = mx_t, my_t, mz_t
    for k in range(6):
        tau[k] += elem[e, k]
    if want_diag:
        diag[e, DG_APP_WETTED_AREA] = wet_area
        diag[e, DG_APP_AOA] = aoa_area / wet_area if wet_area > 0.0 else 0.0
        diag[e, DG_APP_IMMERSION] = immersion(a, app_par, sw)


@hot_kernel(python=False)
def all_appendage_loads(x, r_0b, app, work, ctrl, rho, g, want_diag, tau, elem, diag, e0, t,
                        wave, sea, strip_model):
    """The loads of every appendage (element ``e0 + a`` for appendage ``a``), in their order.

    One compiled function, called (not inlined) from ``total_loads``: the lifting lines' strip
    loads in one call (:func:`lifting_lines`), then per appendage its summed loads (the lifting
    line's per-element body, inlined) or the strip model (a called kernel). ``strip_model`` is
    None when no appendage of the boat is on the strip model, and then the strip model's
    kernel is not compiled into the build (numba prunes the branch on the None argument);
    likewise the sea's code when ``wave`` is None.
    """
    app_par = app.app_par
    lifting_lines(x, r_0b, app, work, ctrl, rho, g, want_diag, t, wave, sea)
    for a in range(app_par.shape[0]):
        if app_par[a, A_MODEL] == MODEL_TABLE:
            continue  # its loads come from dvpp.core.table
        if strip_model is not None and app_par[a, A_MODEL] != MODEL_LIFTING_LINE:
            strip_appendage_loads(a, x, r_0b, app, work, ctrl, rho, want_diag, tau, elem, diag,
                                  e0 + a, t, wave, sea)
        else:
            lifting_line_appendage(a, app, work, want_diag, tau, elem, diag, e0 + a)

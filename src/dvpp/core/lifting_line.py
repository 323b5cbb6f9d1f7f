"""Coupled lifting-line loads of one appendage (numba; called from dvpp.core.appendage).

The appendage is one lifting surface: the circulation of its strips is Gamma = K vn, with K
[m] the inverse influence matrix of its horseshoe lattice (dvpp.preprocess.lifting_line),
tabulated over the start of the wetted part s_start [m] and the image factor k [-] and
interpolated bilinearly here (``model.ll_s``, ``model.ll_k``). All vectors are in Rb.

Per evaluation:

1. **Wetted part.** The earth height of the first panel's quarter-chord line above the local
   surface (calm: z0 = 0; waves: eta at its first strip, eq. 60-61) gives the along-span position s_cut where it crosses the surface;
   s_start = max(s_cut, retracted length), clamped to the first panel.
2. **Image factor.** Fixed for ``free_surface`` negative (-1), wall (+1), none (0). For auto,
   the free-surface image follows the chord Froude number F = U / sqrt(g c_root) (U the boat's
   speed through the water [m/s]) from the rigid wall at low F to the negative image at high F
   (Faltinsen 2005, ch. 6: dphi/dz = 0 for F -> 0, phi = 0 for F -> infinity):
   k_fs = 1 - 2 S((F - F_LO) / (F_HI - F_LO)), S the C1 smoothstep. When the wetted part starts
   at the hull exit below the surface (hull bottom in the water, board retracted into the hull)
   the hull is a wall: k = k_fs + (1 - k_fs) S(d_exit / c_root), d_exit the depth of the exit.
3. **Per strip**, as in the strip model: the immersed fraction from the earth heights, the
   relative water velocity V = -(v + omega ^ r) at the centre of the wet part, its in-plane
   speed q and geometric angle alpha_g = atan2(V.z_e, V.x_e). The lattice is driven by
   vn* = q alpha_g (the linear normal velocity; equal to V.z_e to O(alpha^3), and it keeps the
   2-D limit alpha_eff = alpha_g at any angle).
4. **Circulation** Gamma = sum_w w K_node vn* over the wet strips, then the effective angle
   alpha_e = f_s Gamma / (1/2 a0 c q), f_s the tip/surface factor below; in the same pass the
   wake normal wash at the bound vortices w = sum_w w (D K)_node vn* (trailing legs and
   images, not the bound vortices: the Trefftz-plane induced drag).
5. **Section curves** at alpha_e (smoothstep stall blend to flat plate, cd0 + cd2 alpha^2; no
   induced-drag factor: the induced drag comes from the tilt of the force); lift normal to and
   drag along the local flow (V.x_e, V.z_e + w), i.e. the in-plane flow turned by the induced
   angle: dF = 1/2 rho q^2 (A_D C_D d + A_L C_L l). A_D = wet area; A_L = the strip area on
   the first panel (the wetting of the first panel is in K), wet area elsewhere. Spray drag of
   the piercing strip as in the strip model.
6. **Tip near the surface** (auto only): f_s = 1 + w (R(k_loc) / R(k_K) - 1), w = (z_e . z0)^2
   (1 for a horizontal strip), R(k) = 1 / (1 - k r), r = 1 / (1 + 16 (h/c)^2), h the strip
   depth: the 2-D lift ratio of a foil with the image of factor k at submergence h (one vortex at
   c/4, tangency at 3c/4; with k = -1 this is the high-Froude result
   (1 + 16 (h/c)^2) / (2 + 16 (h/c)^2) of Faltinsen 2005 ch. 6). k_loc = min(k_fs(U/sqrt(g h)), 0)
   is the local free-surface image, k_K = min(k, 0) the one already in K (no double count);
   faded to 1 (C1) between 4 and 5 chords of depth, where the correction is below 3e-3.

Simplifications: linear lattice, no iteration on the nonlinear section curve (post-stall the
lift is not consistent with Gamma); the image plane is the plane through the cut point normal
to z_b at zero controls (its heel and trim are neglected); partial wetting of panels other than
the first only scales their loads.
"""

import math

from numba import njit

from .internal import lag_corrections
from .jit import hot_kernel, runtime_value
from .layout import (A_A0, A_CD0, A_CD2, A_CREF, A_FS, A_NPS, A_NSNODE, A_NSTRIP, A_SPRAY,
                     A_STALL, A_STALL_W, A_STRIP0, FS_AUTO, FS_NEGATIVE, FS_NONE, FS_WALL, G_CX,
                     G_CY, G_CZ, G_NX, G_NY, G_NZ, G_RX, G_RY, G_RZ, G_SX, G_SY, G_SZ, LD_ALPHA,
                     LD_CCN, LD_GAMMA, LD_WET, LS_ALPHA, LS_DALPHA, LS_SPEED, LS_WEIGHT, N_LL_K,
                     S_ALONG, S_AREA, S_CHORD, S_DS, S_FLAP, S_THICK, SW_ALPHA, SW_AREA, SW_DEPTH,
                     SW_FX, SW_FY, SW_FZ, SW_GAMMA, SW_LIFT_AREA, SW_PIERCE, SW_RX, SW_RY,
                     SW_RZ, SW_SPEED, SW_TIP, SW_VC, SW_VN, SW_VN_LATTICE, SW_VX, SW_VY, SW_VZ,
                     SW_WASH, SW_WIX, SW_WIY, SW_WIZ, U, V, W, Z0)
from .wetting import (chained_elevation, section_coefficients, section_flow, strips_proved_dry,
                      water_motion_b, wave_inertia_force, wetted_part)

F_LO = 0.5  # chord Froude number below which the free surface is a rigid wall [-]
F_HI = 3.0  # chord Froude number above which it is a negative image [-]
K_STEP = 2.0 / (N_LL_K - 1)
TIP_DEPTH_MAX = 5.0  # depth / chord beyond which the tip/surface factor is 1 [-]


@njit(cache=True, error_model="numpy", inline="always")
def smoothstep(t):
    """C1 smoothstep: 0 for t <= 0, 1 for t >= 1, t^2 (3 - 2 t) in between."""
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    return t * t * (3.0 - 2.0 * t)


@njit(cache=True, error_model="numpy", inline="always")
def surface_image_factor(froude):
    """Image factor [-] of the free surface at Froude number ``froude``: +1 wall .. -1."""
    return 1.0 - 2.0 * smoothstep((froude - F_LO) / (F_HI - F_LO))


@njit(cache=True, error_model="numpy", inline="always")
def image_factor(mode, froude, d_exit, h_wall):
    """Image factor k [-] of the plane at s_start; ``d_exit`` [m] depth of the hull exit."""
    if mode == FS_NEGATIVE:
        return -1.0
    if mode == FS_WALL:
        return 1.0
    if mode == FS_NONE:
        return 0.0
    k_fs = surface_image_factor(froude)
    return k_fs + (1.0 - k_fs) * smoothstep(d_exit / h_wall)


@njit(cache=True, error_model="numpy", inline="always")
def tip_surface_factor(k_app, depth, chord, speed, g, horizontal):
    """Lift factor [-] of a strip at ``depth`` [m] below the surface (module doc, item 6)."""
    x = depth / chord
    r = 1.0 / (1.0 + 16.0 * x * x)
    k_loc = surface_image_factor(speed / math.sqrt(g * max(depth, 1e-3 * chord)))
    k_loc = min(k_loc, 0.0)
    k_in = min(k_app, 0.0)
    return 1.0 + horizontal * ((1.0 - k_in * r) / (1.0 - k_loc * r) - 1.0)


@hot_kernel(inline=True)
def lifting_line_forces(a, x, r_0b, app, work, rho, g, retracted, l_first, flap, want_diag, t,
                        wave, sea):
    """Per-strip loads of appendage ``a`` (module doc) into ``work.strip_work`` (rows
    layout.SW_*).

    ``app`` (dvpp.core.model.AppendageData: app_par, strip, ll_s, ll_k, lag_par) and ``work``
    (AppendageWork) as in dvpp.core.appendage; ``work.geo`` is the controlled strip geometry
    (dvpp.core.appendage.place_strips). On return, for every strip i: SW_RX..SW_RZ the load
    point [m], SW_FX..SW_FZ the force [N] in Rb, SW_AREA the wet area [m^2], SW_ALPHA the
    geometric angle of attack [rad], SW_VX..SW_VZ the relative water velocity [m/s]; a dry
    strip has SW_AREA = 0 and zero force. Work rows: SW_TIP tip factor, SW_GAMMA Gamma,
    SW_PIERCE the piercing flag, SW_VN_LATTICE the lattice input vn* [m/s], SW_LIFT_AREA the
    lift area [m^2], SW_SPEED the section speed q [m/s], SW_WASH the wake normal wash [m/s],
    SW_VC, SW_VN the in-plane velocity (V.x_e, V.z_e) [m/s], SW_WIX..SW_WIZ the wave inertia
    force [N, Rb] (dvpp.core.wetting.wave_inertia_force), SW_DEPTH the depth of the strip's
    lowest wet point below the local surface [m]. ``wave`` is the sea's component table or None
    in calm water (the sea's code is then not compiled into this kernel); ``sea``
    (dvpp.core.model.SeaData) its parameters, phase scratch and the strips' probes. In waves
    the surface crossing of the first panel is taken under the local surface at its first
    strip, each strip's wetting under its own local surface, and the orbital velocity enters V
    (eq. 60-62); an appendage its probes prove dry is not evaluated in the sea
    (dvpp.core.wetting.strips_proved_dry). ``app.ll_k[a]`` is the appendage's table
    (dvpp.preprocess.lifting_line.circulation_table) with each matrix transposed, flattened in
    C order. ``flap`` [rad] is the deflection of the appendage's flap: a strip's lattice input is
    q (alpha_g + tau delta), tau its flap effectiveness (S_FLAP; 0 on strips without a flap,
    dvpp.elements.appendage.flap_effectiveness), so the flap shifts the zero-lift angle of the
    flapped strips and the lattice spreads its load over the span.

    Circulation lag (dvpp.core.internal; only when ``app.lag_par`` has rows): after step 3
    each wet strip's geometric angle, speed and lift per unit angle a0 A_L q^2 go to
    ``work.strip_lag``, the panel's correction dalpha is formed and the lattice input becomes
    q (alpha_g + dalpha) (the circulatory angle is lagged; the geometric angle is kept).
    """
    app_par, strips, ll_s, ll_k, lag_par = app.app_par, app.strip, app.ll_s, app.ll_k, app.lag_par
    geo, sw, strip_lag, strip_load = work.geo, work.strip_work, work.strip_lag, work.strip_load
    s0 = int(app_par[a, A_STRIP0])
    n = int(app_par[a, A_NSTRIP])
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    u, v, w = x[U], x[V], x[W]
    mode = int(app_par[a, A_FS])
    c_ref = app_par[a, A_CREF]
    waves = wave is not None
    # every strip proved dry by its probe: no load, and nothing below reads the surface
    clear = False
    if waves:
        clear = strips_proved_dry(s0, n, x, r_0b, geo, strips, t, sea.wave_par, sea.strip_probe)
    chain = (runtime_value(-1), 0.0, 0.0, 0.0, 0.0)  # -1: no strip evaluated yet
    # 1. start of the wetted part along the first panel
    z_c = x[Z0] + e0 * geo[s0, G_RX] + e1 * geo[s0, G_RY] + e2 * geo[s0, G_RZ]
    if waves and not clear:
        eta0, chain = chained_elevation(s0, x, r_0b, geo, strips, t, wave, sea.wave_par, sea.cs,
                                        chain, sea.strip_probe)
        z_c -= eta0
    dz_ds = e0 * geo[s0, G_SX] + e1 * geo[s0, G_SY] + e2 * geo[s0, G_SZ]
    along0 = strips[s0, S_ALONG]
    if dz_ds < -1e-9:
        s_cut = along0 - z_c / dz_ds
    else:
        s_cut = 0.0 if z_c < 0.0 else l_first
    z_exit = z_c + (retracted - along0) * dz_ds
    s_start = min(max(max(s_cut, retracted), 0.0), l_first)
    # 2. image factor
    speed_b = math.sqrt(u * u + v * v + w * w)
    k_app = image_factor(mode, speed_b / math.sqrt(g * c_ref), -z_exit, c_ref)
    # 3. wetting and velocities; the lattice input vn* goes to SW_VN_LATTICE
    for i in range(s0, s0 + n):
        sw[SW_GAMMA, i] = 0.0  # Gamma and wake normal wash, accumulated below
        sw[SW_WASH, i] = 0.0
        sw[SW_AREA, i] = 0.0  # wet area: 0 marks a dry strip
        sw[SW_VN_LATTICE, i] = 0.0  # lattice input
        if clear:
            continue
        eta = 0.0
        if waves:
            eta, chain = chained_elevation(i, x, r_0b, geo, strips, t, wave, sea.wave_par,
                                           sea.cs, chain, sea.strip_probe)
        wet, rx, ry, rz, outside, frac, piercing, z_mid = wetted_part(
            i, x, geo, strips, e0, e1, e2, retracted, l_first, eta)
        if not wet:
            continue
        first = strips[i, S_ALONG] < l_first
        wu = wv = ww = wax = way = waz = 0.0
        if waves:
            wu, wv, ww, wax, way, waz = water_motion_b(x, r_0b, rx, ry, rz, eta, t, wave,
                                                       sea.wave_par, sea.cs)
        vx, vy, vz, vc, vn = section_flow(i, x, geo, rx, ry, rz, waves, wu, wv, ww)
        if want_diag:
            sw[SW_DEPTH, i] = abs(0.5 * strips[i, S_DS] * (e0 * geo[i, G_SX] + e1 * geo[i, G_SY]
                                                           + e2 * geo[i, G_SZ])) - z_mid
        q2 = vc * vc + vn * vn
        if q2 < 1e-12:
            continue
        alpha = math.atan2(vn, vc)
        sw[SW_RX, i], sw[SW_RY, i], sw[SW_RZ, i] = rx, ry, rz
        sw[SW_AREA, i] = strips[i, S_AREA] * outside * frac
        if waves:
            sw[SW_WIX, i], sw[SW_WIY, i], sw[SW_WIZ, i] = wave_inertia_force(
                i, geo, strips, rho, sw[SW_AREA, i], wax, way, waz)
        sw[SW_ALPHA, i] = alpha
        sw[SW_VX, i], sw[SW_VY, i], sw[SW_VZ, i] = vx, vy, vz
        sw[SW_PIERCE, i] = 1.0 if piercing else 0.0  # carries the spray drag
        sw[SW_SPEED, i] = math.sqrt(q2)
        sw[SW_VN_LATTICE, i] = sw[SW_SPEED, i] * (alpha + strips[i, S_FLAP] * flap)
        sw[SW_LIFT_AREA, i] = strips[i, S_AREA] * (1.0 if first else frac)
        sw[SW_VC, i] = vc
        sw[SW_VN, i] = vn
        sw[SW_TIP, i] = 1.0
        if mode == FS_AUTO:
            nz = e0 * geo[i, G_NX] + e1 * geo[i, G_NY] + e2 * geo[i, G_NZ]
            depth = max(-z_mid, 0.0)
            # skipped for a vertical strip and below TIP_DEPTH_MAX chords, where the correction
            # (< 3e-3) is faded out over the last chord so that the loads stay C1 in depth
            c_i = strips[i, S_CHORD]
            if nz * nz > 0.0 and depth < TIP_DEPTH_MAX * c_i:
                fade = smoothstep(TIP_DEPTH_MAX - depth / c_i)
                sw[SW_TIP, i] = 1.0 + fade * (tip_surface_factor(k_app, depth, c_i, speed_b, g,
                                                                 nz * nz) - 1.0)
    if lag_par.shape[0] > 0:
        a0_lag = app_par[a, A_A0]
        for i in range(s0, s0 + n):
            strip_lag[i, LS_WEIGHT] = 0.0
            if sw[SW_AREA, i] > 0.0:  # the circulatory angle, the flap's included
                strip_lag[i, LS_ALPHA] = sw[SW_ALPHA, i] + strips[i, S_FLAP] * flap
                strip_lag[i, LS_SPEED] = sw[SW_SPEED, i]
                strip_lag[i, LS_WEIGHT] = (a0_lag * sw[SW_LIFT_AREA, i] * sw[SW_SPEED, i]
                                           * sw[SW_SPEED, i])
        if lag_corrections(a, x, lag_par, strip_lag, work.lag_qs):
            for i in range(s0, s0 + n):
                if sw[SW_AREA, i] > 0.0:
                    sw[SW_VN_LATTICE, i] += sw[SW_SPEED, i] * strip_lag[i, LS_DALPHA]
    # 4. circulation: bilinear weights in (s_start, k) over the table nodes
    n_s = int(app_par[a, A_NSNODE])
    per_strip = int(app_par[a, A_NPS])
    js = 0  # the strip's first node, then the node within it (start_nodes' layout)
    while js + per_strip < n_s - 1 and ll_s[a, js + per_strip] <= s_start:
        js += per_strip
    while js < n_s - 2 and ll_s[a, js + 1] <= s_start:
        js += 1
    ws = (s_start - ll_s[a, js]) / (ll_s[a, js + 1] - ll_s[a, js])
    ws = min(max(ws, 0.0), 1.0)
    tk = (k_app + 1.0) / K_STEP
    jk = min(max(int(tk), 0), N_LL_K - 2)
    wk = min(max(tk - jk, 0.0), 1.0)
    # the strips before the one node js lies in (first panel, root side) are dry at both
    # s nodes (dvpp.preprocess.lifting_line.start_nodes)
    i0 = js // per_strip
    n2 = n * n
    for corner in range(4):
        dj, dk = corner // 2, corner % 2
        wt = (ws if dj == 1 else 1.0 - ws) * (wk if dk == 1 else 1.0 - wk)
        if wt == 0.0:
            continue
        base = ((js + dj) * N_LL_K + jk + dk) * 2 * n2
        # column sweep (the tables are stored transposed): no reduction chain, contiguous
        for j in range(i0, n):
            vj = wt * sw[SW_VN_LATTICE, s0 + j]
            if vj == 0.0:
                continue
            col_k = base + j * n
            col_d = col_k + n2
            for i in range(i0, n):
                sw[SW_GAMMA, s0 + i] += ll_k[a, col_k + i] * vj
                sw[SW_WASH, s0 + i] += ll_k[a, col_d + i] * vj
    # 5. section curves at the effective angle, forces along / normal to the effective flow
    a0 = app_par[a, A_A0]
    stall_lo = app_par[a, A_STALL] - app_par[a, A_STALL_W]
    inv_width = 0.5 / app_par[a, A_STALL_W]
    cd0, cd2, c_spray = app_par[a, A_CD0], app_par[a, A_CD2], app_par[a, A_SPRAY]
    for i in range(s0, s0 + n):
        area_d = sw[SW_AREA, i]
        if want_diag:
            for k in range(4):
                strip_load[i, k] = 0.0
        if area_d == 0.0:
            sw[SW_FX, i] = sw[SW_FY, i] = sw[SW_FZ, i] = 0.0
            continue
        speed = sw[SW_SPEED, i]
        chord = strips[i, S_CHORD]
        gamma = sw[SW_TIP, i] * sw[SW_GAMMA, i]
        alpha_e = gamma / (0.5 * a0 * chord * speed)
        cl, cd = section_coefficients(alpha_e, a0, cd0, cd2, stall_lo, inv_width)
        # local flow at the bound vortex: the in-plane velocity plus the wake's normal wash
        vc, vn = sw[SW_VC, i], sw[SW_VN, i]
        vn_f = vn + sw[SW_WASH, i]
        inv_f = 1.0 / math.sqrt(vc * vc + vn_f * vn_f)
        area_l = sw[SW_LIFT_AREA, i]
        # 1/2 rho q^2 (A_D C_D d + A_L C_L l), d = (vc, vn_f) / |.|, l = (-vn_f, vc) / |.|
        kq = 0.5 * rho * speed * speed * inv_f
        fc = kq * (area_d * cd * vc - area_l * cl * vn_f)
        fn = kq * (area_d * cd * vn_f + area_l * cl * vc)
        if sw[SW_PIERCE, i] != 0.0:
            thick = strips[i, S_THICK]
            k_spray = 0.5 * rho * speed * c_spray * thick * thick
            fc += k_spray * vc
            fn += k_spray * vn
        sw[SW_FX, i] = fc * geo[i, G_CX] + fn * geo[i, G_NX]
        sw[SW_FY, i] = fc * geo[i, G_CY] + fn * geo[i, G_NY]
        sw[SW_FZ, i] = fc * geo[i, G_CZ] + fn * geo[i, G_NZ]
        if waves:
            sw[SW_FX, i] += sw[SW_WIX, i]
            sw[SW_FY, i] += sw[SW_WIY, i]
            sw[SW_FZ, i] += sw[SW_WIZ, i]
        if want_diag:
            strip_load[i, LD_CCN] = chord * cl * area_l / strips[i, S_AREA]
            strip_load[i, LD_ALPHA] = alpha_e
            strip_load[i, LD_WET] = area_d / strips[i, S_AREA]
            strip_load[i, LD_GAMMA] = gamma

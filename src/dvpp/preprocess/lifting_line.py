"""Influence matrices of the coupled lifting-line appendage model (built once, numpy).

Each appendage is one lifting surface: a discrete Weissinger-type lifting line with one
horseshoe vortex per strip, solved over all its panels together, so that the circulation is
continuous round an L-foil's elbow or a T-rudder's junction (Katz & Plotkin, *Low-Speed
Aerodynamics*, 2nd ed. 2001, §12.2-12.3 "lifting-line / Weissinger" lattice with one chordwise
panel). Geometry is read from the packed strip table (Rb, zero controls), so it does not depend
on how the appendage was implanted.

Per strip i (all vectors Rb, lengths [m]):

* bound segment on the quarter-chord span segment r_i -/+ ds_i/2 s_i, oriented along
  z_e x x_e so that a positive circulation lifts towards the section normal z_e;
* trailing legs from its two ends to infinity downstream, along -x_b;
* control point at d_i = (a0 / 2 pi) c_i / 2 behind the bound vortex (along x_e). In 2-D a
  vortex Gamma with tangency at distance d gives Gamma = 2 pi d V alpha, C_L = 4 pi d alpha / c,
  so this d reproduces the section slope a0 exactly (a0 = 2 pi: the classical 3/4-chord point).

Flow tangency at the control points, A Gamma = -V.n (A_ij the normal velocity at control point
i of a unit horseshoe j), gives Gamma = K vn with K = -A^-1 [m] and vn [m/s].

Immersion and images: the wetted part starts at the along-span position s_start on the first
panel (shaft, blade). At s_start the free surface or the hull is replaced by a plane through
the point of the first panel's quarter-chord line at s_start, normal to z_b (the calm surface at
zero heel and trim; heel and trim of the plane are neglected) with an image of factor k: the
reflected horseshoes with strength -k Gamma (k = +1 rigid wall, the appendage and its mirror
form one wing; k = -1 the negative image of a free surface at high Froude number, phi = 0 on
the plane; k = 0 no image). K is tabulated on the nodes s_start of :func:`start_nodes` (the
edges of the first-panel strips and ``immersion_nodes_per_strip`` - 1 points
inside each, the lattice of the wetted part solved at each, the strip the surface cuts
re-meshed over its wet part) times the image factors :data:`K_NODES`; the run-time kernel
(dvpp.core.lifting_line) interpolates bilinearly.

Induced drag: the force of each strip is tilted by the normal wash of the wake alone (trailing
legs and images) at its bound vortex, w = D Gamma, as in the Kutta-Joukowski / Trefftz-plane
reading of lifting-line theory; the table also holds D K so that w = (D K) vn.
"""

import math

import numpy as np

from dvpp.core.layout import (N_LL_K, N_STRIP_PAR, S_ALONG, S_AREA, S_CHORD, S_CX, S_DS, S_NX,
                              S_SX, S_X)

#: Image-factor nodes of the K table [-] (uniform, -1 .. +1).
K_NODES = np.linspace(-1.0, 1.0, N_LL_K)
#: Sub-strips per strip of the lattice solved at build time (:func:`circulation_table`).
SUBDIVISION = 3
#: Regularisation of the Biot-Savart kernel, as a fraction of the segment length [-].
CORE = 1e-6


def _segment(p, a, b):
    """Velocity (m, n, 3) at points p (m, 3) of unit vortex segments a -> b (n, 3) [1/m]."""
    r1 = p[:, None, :] - a[None, :, :]
    r2 = p[:, None, :] - b[None, :, :]
    r0 = (b - a)[None, :, :]
    cr = np.cross(r1, r2)
    den = np.einsum("ijk,ijk->ij", cr, cr) + (CORE * np.einsum("ijk,ijk->ij", r0, r0)) ** 2
    n1 = np.linalg.norm(r1, axis=2)
    n2 = np.linalg.norm(r2, axis=2)
    proj = np.einsum("ijk,ijk->ij", r0, r1 / n1[..., None] - r2 / n2[..., None])
    return cr * (proj / den / (4.0 * math.pi))[..., None]


def _semi_infinite(p, a, u, scale):
    """Velocity (m, n, 3) at p (m, 3) of unit semi-infinite vortices from a (n, 3) along the
    unit vector u (3) to infinity [1/m]; ``scale`` [m] sets the regularisation."""
    r = p[:, None, :] - a[None, :, :]
    cr = np.cross(u[None, None, :], r)
    den = np.einsum("ijk,ijk->ij", cr, cr) + (CORE * scale) ** 2
    proj = 1.0 + (r @ u) / np.linalg.norm(r, axis=2)
    return cr * (proj / den / (4.0 * math.pi))[..., None]


def horseshoes(strips, a0):
    """Bound-segment ends (n, 3) x 2, control points (n, 3) and normals (n, 3) [m, Rb]."""
    centre = strips[:, S_X:S_X + 3]
    chord_dir = strips[:, S_CX:S_CX + 3]
    normal = strips[:, S_NX:S_NX + 3]
    span = strips[:, S_SX:S_SX + 3]
    half = 0.5 * strips[:, S_DS, None] * span
    p1, p2 = centre - half, centre + half
    # positive circulation lifts towards the normal: bound vortex along z_e x x_e
    flip = np.einsum("ij,ij->i", span, np.cross(normal, chord_dir)) < 0.0
    p1[flip], p2[flip] = p2[flip].copy(), p1[flip].copy()
    cp = centre + ((a0 / (2.0 * math.pi)) * 0.5 * strips[:, S_CHORD])[:, None] * chord_dir
    return p1, p2, cp, normal


def horseshoe_velocity(points, p1, p2, trail):
    """Velocity (m, n, 3) at ``points`` of unit horseshoes p1 -> p2 with legs along ``trail``."""
    scale = float(np.max(np.linalg.norm(p2 - p1, axis=1)))
    return (_segment(points, p1, p2) + _semi_infinite(points, p2, trail, scale)
            - _semi_infinite(points, p1, trail, scale))


def _evaluation_points(strips, a0, at_bound):
    """(bound-segment ends p1, p2 (n, 3), points where the velocity is taken (n, 3), normals
    (n, 3)) [m, Rb]: the control points, or with ``at_bound`` the bound-vortex midpoints."""
    p1, p2, cp, normal = horseshoes(strips, a0)
    if at_bound:
        cp = 0.5 * (p1 + p2)
    return p1, p2, cp, normal


def _real_velocity(p1, p2, cp, at_bound):
    """Velocity (n, n, 3) [1/m] at ``cp`` of the unit horseshoes p1 -> p2, without their bound
    segments when ``at_bound`` (the wake's wash at the bound vortices)."""
    trail = np.array([-1.0, 0.0, 0.0])
    if at_bound:
        scale = float(np.max(np.linalg.norm(p2 - p1, axis=1)))
        return _semi_infinite(cp, p2, trail, scale) - _semi_infinite(cp, p1, trail, scale)
    return horseshoe_velocity(cp, p1, p2, trail)


def _image_velocity(strips, p1, p2, cp, plane_point, positive):
    """Velocity (n, n, 3) [1/m] at ``cp`` of the mirrors of the unit horseshoes p1 -> p2 in the
    plane through ``plane_point`` normal to z_b, for an image factor of the sign of
    ``positive``."""
    m = np.array([0.0, 0.0, 1.0])
    h1 = (p1 - plane_point) @ m
    h2 = (p2 - plane_point) @ m
    if positive:
        # a positive image of a horizontal strip lying in the plane would cancel it (singular
        # A); its depth is taken as at least c/4 times how horizontal the strip is
        # (1 - (s.z_b)^2), which leaves the exact mirror of a vertical panel untouched
        sz = (p2 - p1) @ m / np.linalg.norm(p2 - p1, axis=1)
        h_min = (1.0 - sz ** 2) * 0.25 * strips[:, S_CHORD]
        h1 = np.minimum(h1, -h_min)
        h2 = np.minimum(h2, -h_min)
    return horseshoe_velocity(cp, p1 - 2.0 * h1[:, None] * m, p2 - 2.0 * h2[:, None] * m,
                              np.array([-1.0, 0.0, 0.0]))


def influence_velocities(strips, a0, plane_point=None, at_bound=False, positive=False):
    """(velocity of the real horseshoes (n, n, 3), of their mirrors or None, normals (n, 3)):
    the velocity at control point i (or with ``at_bound`` at bound-vortex midpoint i, without
    the real bound segments) of unit horseshoe j of ``strips`` and of its image in the plane
    through ``plane_point`` normal to z_b, for an image factor of the sign of ``positive``
    (:func:`influence_matrix`: A = (V_real - k V_image) . n)."""
    p1, p2, cp, normal = _evaluation_points(strips, a0, at_bound)
    vel = _real_velocity(p1, p2, cp, at_bound)
    if plane_point is None:
        return vel, None, normal
    return vel, _image_velocity(strips, p1, p2, cp, plane_point, positive), normal


def _normal_wash(velocities, k_image, n, wet):
    """A (n, n) of :func:`influence_velocities`' output at image factor ``k_image``, the wet
    rows and columns filled."""
    vel, image, normal = velocities
    if k_image != 0.0 and image is not None:
        vel = vel - k_image * image
    out = np.zeros((n, n))
    out[np.ix_(wet, wet)] = np.einsum("ijk,ik->ij", vel, normal)
    return out


def influence_matrix(strips, a0, plane_point=None, k_image=0.0, wet=None, at_bound=False):
    """A (n, n) [1/m]: normal velocity at control point i of a unit horseshoe j, with the image
    of factor ``k_image`` in the plane through ``plane_point`` normal to z_b; dry strips
    (``wet`` False) are left out (zero rows and columns).

    With ``at_bound`` the velocity is taken at the bound-vortex midpoints instead, without the
    bound segments of the real horseshoes: the wake (trailing-leg and image) normal wash D that
    tilts the Kutta-Joukowski force, i.e. the Trefftz-plane induced drag."""
    n = strips.shape[0]
    wet = np.ones(n, bool) if wet is None else np.asarray(wet, bool)
    if not wet.any():
        return np.zeros((n, n))
    plane = plane_point if k_image != 0.0 else None
    return _normal_wash(influence_velocities(strips[wet], a0, plane, at_bound, k_image > 0.0),
                        k_image, n, wet)


def circulation_matrix(strips, a0, plane_point=None, k_image=0.0, wet=None):
    """K = -A^-1 (n, n) [m] on the wet strips, zero rows and columns for dry ones."""
    a = influence_matrix(strips, a0, plane_point, k_image, wet)
    n = strips.shape[0]
    wet = np.ones(n, bool) if wet is None else np.asarray(wet, bool)
    out = np.zeros((n, n))
    if wet.any():
        out[np.ix_(wet, wet)] = -np.linalg.inv(a[np.ix_(wet, wet)])
    return out


def first_panel(strips, l_first):
    """Mask of the first-panel strips (along-span centre < first panel length)."""
    return strips[:, S_ALONG] < l_first


def start_nodes(strips, l_first, per_strip):
    """Along-span nodes [m] of s_start, root to end: the edges of the first-panel strips and
    ``per_strip - 1`` more inside each strip, uniformly (node j lies in strip j // per_strip,
    which the run-time kernel uses to skip the strips dry at both ends of an interval)."""
    first = first_panel(strips, l_first)
    inner = strips[first, S_ALONG] - 0.5 * strips[first, S_DS]
    outer = strips[first, S_ALONG] + 0.5 * strips[first, S_DS]
    edges = np.unique(np.round(np.concatenate([inner, outer, [0.0, l_first]]), 12))
    if edges.size != int(first.sum()) + 1:
        raise ValueError("the first panel's strips must tile [0, l_first] end to end")
    frac = np.arange(per_strip) / per_strip
    inside = (edges[:-1, None] + frac[None, :] * np.diff(edges)[:, None]).ravel()
    return np.append(inside, edges[-1])


def point_on_first_panel(strips, l_first, s):
    """Point [m, Rb] of the first panel's quarter-chord line at along-span position s."""
    first = np.flatnonzero(first_panel(strips, l_first))[0]
    return (strips[first, S_X:S_X + 3]
            + (s - strips[first, S_ALONG]) * strips[first, S_SX:S_SX + 3])


def refine(strips, m):
    """Each strip cut into ``m`` equal sub-strips along its span (same chord, normal and
    directions): rows (n m, N_STRIP_PAR), sub-strip j of strip i at row i m + j."""
    if m == 1:
        return strips.copy()
    frac = (np.arange(m) + 0.5) / m - 0.5
    fine = np.repeat(strips, m, axis=0)
    offset = np.tile(frac, strips.shape[0]) * fine[:, S_DS]
    fine[:, S_X:S_X + 3] += offset[:, None] * fine[:, S_SX:S_SX + 3]
    # along-span distance from the root: exact on the first panel (the only place it is read,
    # for the wetted part); beyond it the sub-strips stay past the first panel's end
    fine[:, S_ALONG] += offset
    fine[:, S_DS] /= m
    fine[:, S_AREA] /= m
    return fine


def wet_lattice(strips, l_first, s_start, m):
    """The lattice solved when the wetted part starts at ``s_start`` [m] on the first panel:
    every strip cut into ``m`` sub-strips (:func:`refine`), those of the first-panel strips
    wholly before ``s_start`` dry; the strip the surface cuts (``s_start`` strictly inside it)
    re-meshed: its ``m`` sub-strips, equal, over its wet part beyond ``s_start``. Returns
    (sub-strip rows (n m, N_STRIP_PAR), wet mask (n m,), the cut strip's index or -1, its wet
    fraction of span)."""
    fine = refine(strips, m)
    first = first_panel(fine, l_first)
    wet = ~(first & (fine[:, S_ALONG] + 0.5 * fine[:, S_DS] <= s_start + 1e-9))
    inner = strips[:, S_ALONG] - 0.5 * strips[:, S_DS]
    outer = strips[:, S_ALONG] + 0.5 * strips[:, S_DS]
    cut = np.flatnonzero(first_panel(strips, l_first) & (inner + 1e-9 < s_start)
                         & (s_start < outer - 1e-9))
    if cut.size == 0:
        return fine, wet, -1, 1.0
    i = int(cut[0])
    wet_len = outer[i] - s_start
    along = s_start + (np.arange(m) + 0.5) / m * wet_len  # the wet part's sub-strip centres
    rows = slice(i * m, (i + 1) * m)
    fine[rows, S_X:S_X + 3] = (strips[i, S_X:S_X + 3]
                               + (along - strips[i, S_ALONG])[:, None] * strips[i, S_SX:S_SX + 3])
    fine[rows, S_ALONG] = along
    fine[rows, S_DS] = wet_len / m
    fine[rows, S_AREA] = wet_len / m * strips[i, S_CHORD]
    wet[rows] = True
    return fine, wet, i, wet_len / strips[i, S_DS]


def circulation_table(strips, a0, l_first, per_strip, subdivision=None):
    """(s nodes (n_s,) [m], table (n_s, N_LL_K, 2, n, n)) of one appendage's strips: [..., 0]
    K [m] (Gamma = K vn) and [..., 1] D K [-] (wake normal wash at the bound vortices = D K vn,
    see :func:`influence_matrix`).

    At each node (:func:`start_nodes`: ``per_strip`` per first-panel strip) the lattice is the
    wetted part's (:func:`wet_lattice`), ``subdivision`` sub-strips per strip
    (:data:`SUBDIVISION`), the strip the surface cuts re-meshed over its wet part, and it is
    brought back to the strips: the normal velocity is taken uniform over a strip
    (prolongation P); a strip's circulation and wake wash are the means over its sub-strips
    (restriction R), for the cut strip its circulation times its wet fraction (the sum of
    Gamma ds over the wet part, per unit of the strip's span: the run-time kernel gives the
    first panel's strips their whole area, dvpp.core.lifting_line, so its Kutta-Joukowski lift
    is the wet part's); K = R K_fine P. Between nodes the kernel interpolates linearly: the
    heave stiffness of a cut strip follows the lattice's in steps of 1/``per_strip`` of the
    strip; with ``per_strip`` 1 (nodes at the strip edges alone) it is one constant across
    the strip (docs/models.md §4b).

    A uniform lattice over-predicts lift by about 1/n (the tip singularity of few horseshoes:
    5-11 % on ultime32's appendages at 4-6 strips a panel against a converged AVL lattice,
    0-3 % with 3 sub-strips; more sub-strips move the cant couplings away from AVL again,
    below it by 10-12 % at 8, the single chordwise panel at the elbow then dominating), and
    the run-time cost stays that of the coarse strips. Within a strip the variation of vn
    (roll or yaw rate across it) and the correlation of circulation and wash (in the induced
    drag) are neglected. The velocities of the horseshoes and of their images are computed
    once per node (the image factor enters linearly).
    """
    m = SUBDIVISION if subdivision is None else int(subdivision)
    n = strips.shape[0]
    prolong = np.kron(np.eye(n), np.ones((m, 1)))
    restrict = prolong.T / m
    nodes = start_nodes(strips, l_first, per_strip)
    table = np.zeros((nodes.size, N_LL_K, 2, n, n))
    for js, s in enumerate(nodes):
        fine, wet, cut, frac = wet_lattice(strips, l_first, s, m)
        if not wet.any():
            continue
        restrict_k = restrict
        if cut >= 0:
            restrict_k = restrict.copy()
            restrict_k[cut] *= frac
        plane = point_on_first_panel(strips, l_first, s)
        fw = fine[wet]
        n_f = fine.shape[0]
        # the real horseshoes' velocities once, their images' once per sign of the image
        # factor (it enters linearly): {(at_bound, positive): (V_real, V_image, normals)}
        velocities = {}
        for at_bound in (False, True):
            p1, p2, cp, normal = _evaluation_points(fw, a0, at_bound)
            vel = _real_velocity(p1, p2, cp, at_bound)
            for positive in (False, True):
                velocities[at_bound, positive] = (
                    vel, _image_velocity(fw, p1, p2, cp, plane, positive), normal)
        for jk, k in enumerate(K_NODES):
            a = _normal_wash(velocities[False, k > 0.0], k, n_f, wet)
            kk = np.zeros((n_f, n_f))
            kk[np.ix_(wet, wet)] = -np.linalg.inv(a[np.ix_(wet, wet)])
            dk = _normal_wash(velocities[True, k > 0.0], k, n_f, wet) @ kk
            table[js, jk, 0] = restrict_k @ kk @ prolong
            table[js, jk, 1] = restrict @ dk @ prolong
    return nodes, table


def straight_wing(span, chord, n, cosine=False):
    """Strip rows (n, N_STRIP_PAR) of a straight wing along +yb centred on the origin: chord
    aft, normal up, ``chord`` [m] a number or a function of y [m]; uniform or cosine-spaced
    strips. For checks against wing theory (tests) and studies."""
    th = np.linspace(0.0, math.pi, n + 1)
    edges = -0.5 * span * np.cos(th) if cosine else np.linspace(-0.5 * span, 0.5 * span, n + 1)
    yc = 0.5 * (edges[1:] + edges[:-1])
    rows = np.zeros((n, N_STRIP_PAR))
    rows[:, S_X + 1] = yc
    rows[:, S_CX] = -1.0
    rows[:, S_NX + 2] = 1.0
    rows[:, S_SX + 1] = 1.0
    rows[:, S_DS] = np.diff(edges)
    rows[:, S_CHORD] = chord(yc) if callable(chord) else chord
    rows[:, S_AREA] = rows[:, S_DS] * rows[:, S_CHORD]
    rows[:, S_ALONG] = np.abs(yc)
    return rows

"""Hull radiation in the loads loop: Cummins' equation or constant coefficients (numba).

Per radiating hull (a row r of ``model.rad_hull``, docs/models.md §12.2) the radiation force is

    F_rad = -f A nu_p_dot - f B nu_p - f sum_n C_n z_n,      dz_n/dt = A_n z_n + B_n f nu_p,j

* ``A`` (``model.rad_mass[r]``, 6x6): A_inf (model ``memory``) or A(omega_e) (``constant``),
  joined to the generalised mass through ``scr.hull_a`` (the state-dependent added mass that
  ``accelerations`` inverts with the 2D+t one);
* ``B`` (``model.rad_damp[r]``): B(omega_e) for ``constant``, zero for ``memory``;
* each fitted DOF pair n = (i, j) (``model.rad_pair``, layout.RP_*) has ``order`` memory states
  z at ``x[RP_STATE ...]``, the state-space realisation (A_n, B_n, C_n) of its retardation
  function K_ij(t) (dvpp.preprocess.retardation; rows ``RP_ROW ...`` of ``rad_a``, ``rad_b``,
  ``rad_c``), driven by the faded velocity of DOF j and loading DOF i.

``nu_p`` is the perturbation velocity the zero-speed BEM was solved for: (0, 0, dz0/dt, p, q, r)
with dz0/dt the CG's earth-frame vertical velocity and (p, q, r) the body rates. All four are
zero in steady flight, so the memory has no steady input (surge and sway have one, the speed and
the leeway drift, and are not radiating DOFs). The force is taken in Rb about the CG: the BEM
axes at the rest pose, to first order in the motions (linear radiation).

``f`` = min(1, V / V_fade) fades the hull's radiation with its immersed volume V (the
hydrostatic table's, at the current state) below ``V_fade`` = half its volume at rest on the
DWL (``RH_VFADE``): unchanged for the small motions the BEM stands for, zero for a hull that
has left the water, so that a foiler taking off loses its hull's added mass and wave damping
smoothly. The memory input is faded too, so a flying hull's states only decay.

A state vector of exactly N_STATE entries (the equilibrium solver, the linearisation) carries no
memory states: z = 0, which is their value at an equilibrium (no steady input).
"""

from .jit import hot_kernel
from .layout import N_STATE, RH_VFADE, RP_HULL, RP_I, RP_J, RP_ORDER, RP_ROW, RP_STATE, U


@hot_kernel(inline=True)
def radiation_derivative(x, rad_in, rad_pair, a, b, dx):
    """dz/dt of every memory state into ``dx`` (same indices as in ``x``); ``rad_in[r, j]`` is
    the faded input velocity of DOF j of radiating hull r [m/s or rad/s]."""
    for n in range(rad_pair.shape[0]):
        r = int(rad_pair[n, RP_HULL])
        j = int(rad_pair[n, RP_J])
        k = int(rad_pair[n, RP_STATE])
        row = int(rad_pair[n, RP_ROW])
        order = int(rad_pair[n, RP_ORDER])
        u = rad_in[r, j]
        for m in range(order):
            s = b[row + m] * u
            for q in range(order):
                s += a[row + m, q] * x[k + q]
            dx[k + m] = s


@hot_kernel(inline=True)
def radiation_memory_force(x, r, rad_pair, c, scale, force):
    """Add ``scale`` times the memory force of radiating hull ``r``, -sum_n C_n z_n, into
    ``force`` (6,) [N, N m]."""
    for n in range(rad_pair.shape[0]):
        if int(rad_pair[n, RP_HULL]) != r:
            continue
        i = int(rad_pair[n, RP_I])
        k = int(rad_pair[n, RP_STATE])
        row = int(rad_pair[n, RP_ROW])
        mu = 0.0
        for m in range(int(rad_pair[n, RP_ORDER])):
            mu += c[row + m] * x[k + m]
        force[i] -= scale * mu


@hot_kernel(inline=True)
def hull_radiation(r, x, r_0b, volume, rad_hull, rad_pair, rad_c, rad_mass, rad_damp, rad_in,
                   hull_a, load):
    """Radiation load of radiating hull ``r`` into ``load`` (6,) [N, N m, Rb about the CG] at
    immersed volume ``volume`` [m^3]; its faded input velocities into ``rad_in[r]`` and its
    faded added mass added to ``hull_a``. Returns True if the hull is wet (f > 0)."""
    f = volume / rad_hull[r, RH_VFADE]
    if f > 1.0:
        f = 1.0
    elif not f > 0.0:
        f = 0.0
    z_dot = r_0b[2, 0] * x[U] + r_0b[2, 1] * x[U + 1] + r_0b[2, 2] * x[U + 2]
    nu_p0 = 0.0
    nu_p1 = 0.0
    nu_p2 = z_dot
    nu_p3 = x[U + 3]
    nu_p4 = x[U + 4]
    nu_p5 = x[U + 5]
    rad_in[r, 0] = f * nu_p0
    rad_in[r, 1] = f * nu_p1
    rad_in[r, 2] = f * nu_p2
    rad_in[r, 3] = f * nu_p3
    rad_in[r, 4] = f * nu_p4
    rad_in[r, 5] = f * nu_p5
    for i in range(6):
        load[i] = 0.0
    if f == 0.0:
        return False
    for i in range(6):
        s = (rad_damp[r, i, 0] * nu_p0 + rad_damp[r, i, 1] * nu_p1 + rad_damp[r, i, 2] * nu_p2
             + rad_damp[r, i, 3] * nu_p3 + rad_damp[r, i, 4] * nu_p4 + rad_damp[r, i, 5] * nu_p5)
        load[i] = -f * s
        for j in range(6):
            hull_a[i, j] += f * rad_mass[r, i, j]
    if x.shape[0] > N_STATE:
        radiation_memory_force(x, r, rad_pair, rad_c, f, load)
    return True

"""Radiation memory of Cummins' equation as linear state-space systems (numba kernels).

Each fitted DOF pair n = (i, j) (dvpp.preprocess.retardation.RetardationFit.packed) has
``order`` states z (in a block of the state vector) with

    dz/dt = A_n z + B_n nu_j,     F_i -= C_n . z

so that the radiation force is F_rad = -A_inf nu_dot - sum_n C_n z_n (the A_inf part joins the
generalised mass, not these kernels). ``nu`` is the body velocity (u, v, w, p, q, r) [m/s, rad/s]
in Rb (the BEM axes at the pose; small motions), the force [N, N m] is in the same axes about
the BEM rotation centre (the CG). ``pair_idx[n] = (i, j, start, order)``; ``a[start + r, q]``
row r of A_n; ``b``, ``c`` the stacked B_n, C_n. Scalar loops, no allocation.
"""

from .jit import hot_kernel


@hot_kernel(inline=True)
def radiation_derivative(z, nu, pair_idx, a, b, dz):
    """dz/dt of every radiation state into ``dz`` (same length as ``z``)."""
    for n in range(pair_idx.shape[0]):
        j = pair_idx[n, 1]
        start = pair_idx[n, 2]
        order = pair_idx[n, 3]
        for r in range(order):
            s = b[start + r] * nu[j]
            for q in range(order):
                s += a[start + r, q] * z[start + q]
            dz[start + r] = s


@hot_kernel(inline=True)
def radiation_memory_force(z, pair_idx, c, force):
    """Add the memory part of the radiation force, -sum C_n z_n, into ``force`` (6,) [N, N m]."""
    for n in range(pair_idx.shape[0]):
        i = pair_idx[n, 0]
        start = pair_idx[n, 2]
        order = pair_idx[n, 3]
        mu = 0.0
        for r in range(order):
            mu += c[start + r] * z[start + r]
        force[i] -= mu

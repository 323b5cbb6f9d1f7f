"""The simulated heave Dirac of the demo decays at the rate of the least-damped heave mode.

Reference: linear systems theory. After a small perturbation from a stable equilibrium the
response of x_dot = A x is a sum of modes, x(t) = sum_k q_k(0) exp(lambda_k t) v_k with
q_k = w_k^H x the modal coordinates (v_k, w_k the right and left eigenvectors of A); once the
faster ones have died out *relative to the slowest*, every state decays like the least-damped
mode it contains, |x(t)| ~ exp(sigma t) with sigma its real part (e.g. Franklin, Powell &
Emami-Naeini, *Feedback Control of Dynamic Systems*, §3.3). The test reads the decay rate of
the heave excursion of the full non-linear simulation (``scenarios/heave_dirac.yaml``: the
thesis's 20 cm heave Dirac, Part III §2.3) from the slope of log|z0 - z0_eq| over its late
envelope, and compares it with the real part of the least-damped mode that has a heave
component (at least ``HEAVE_SHARE`` of its largest DOF weight, dvpp.stability.modes; on
ultime32 that is a sway mode with 11 % of heave: the leeway settles last, and the ride height
with it).

The late window is set by the modal decomposition, not by a fixed delay. A mode k decays
relative to the slowest one like exp(-(sigma_1 - sigma_k) t): with the sails' added mass the
next heave-carrying mode (-0.38 +- 0.22 i 1/s) is only 0.13 1/s faster than the slowest
(-0.25 1/s), and the Dirac puts 0.28 m of heave into each member of that pair against 0.019 m
into the slowest mode (projection of the Dirac on the eigenvectors), so the slowest mode dominates the heave only
some 40 s after the Dirac, when the excursion is below 1e-6 m. The window therefore starts when
the heave parts of all other modes in the linear response to the same Dirac add up to at most
``OTHERS_SHARE`` of the slowest mode's, and it ends two decades above the settled residual
excursion of the record (the equilibrium's residual offset, read on the last 30 s; at 100 times
it the offset biases log|z| by 1 %), not at a fixed fraction of the Dirac. Tolerance 10 %:
a 20 cm Dirac is not infinitesimal (the loads are piecewise smooth at this trim,
docs/stability.md), and the fit runs over a window where the other modes still carry up to
``OTHERS_SHARE`` of the heave.

The same window also gives the decay of the slowest mode's own modal coordinate in the
non-linear run (the run's reduced state projected on the left eigenvector), which by the
same theory decays at sigma whatever the other modes do.
"""

import math

import numpy as np
import pytest

from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.simulation.results import STATES
from dvpp.simulation.simulate import simulate
from dvpp.stability.linearize import ReducedSystem, linearize

#: A mode carries heave when its heave weight is at least this share of its largest one.
HEAVE_SHARE = 0.05
#: The slowest mode dominates once the others' heave adds up to at most this share of its own.
OTHERS_SHARE = 0.1
#: The window ends when |z| falls to this multiple of the settled residual excursion.
FLOOR_FACTOR = 100.0

REPO = __import__("pathlib").Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def demo():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "heave_dirac.yaml")
    built = build_model(boat, scenario)
    return built, simulate(built)


def _envelope_rate(t, z):
    """Decay rate [1/s] of |z| from the local maxima of |z| (or all samples if monotone)."""
    a = np.abs(z)
    peaks = np.nonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:]))[0] + 1
    if peaks.size < 4:
        peaks = np.arange(a.size)
    return np.polyfit(t[peaks], np.log(a[peaks]), 1)[0]


def _dominance_delay(lam, vec, c, i_z, k_slow):
    """Time [s] after the Dirac from which the other modes' heave parts (|c_k v_zk| e^{sigma_k t})
    add up to at most OTHERS_SHARE of the slowest mode's, in the linear response."""
    part = np.abs(c * vec[i_z])
    others = [k for k in range(lam.size) if k != k_slow and part[k] > 0.0]
    for tau in np.arange(0.0, 600.0, 0.05):
        rest = sum(part[k] * math.exp((lam[k].real - lam[k_slow].real) * tau) for k in others)
        if rest <= OTHERS_SHARE * part[k_slow]:
            return tau
    return math.inf


@pytest.mark.slow
def test_demo_trim_is_fully_flying_and_stable(demo):
    """Issue deliverable: the demo starts from a fully flying equilibrium (no hull in the
    water) that is stable with fixed controls."""
    _, res = demo
    eq = res.equilibrium
    assert eq.branch == "flying" and eq.hulls_in_water == []
    assert eq.stable and np.max(eq.eigenvalues.real) < 0.0
    assert res.status == "completed" and res.convergence_time is not None


@pytest.mark.slow
def test_heave_dirac_decays_at_the_least_damped_heave_mode(demo):
    built, res = demo
    eq = res.equilibrium
    heave_modes = [m for m in eq.modes if m["shape"].get("heave", 0.0) >= HEAVE_SHARE]
    slowest = max(heave_modes, key=lambda m: m["real_1_s"])
    sigma = slowest["real_1_s"]
    # the linearisation of the equilibrium (the one eq.modes comes from) and the Dirac's
    # modal amplitudes
    lin = linearize(built, eq.state, eq.controls, controls=False)
    lam, vec = np.linalg.eig(lin.a)
    k_slow = int(np.argmin(np.abs(lam - slowest["eigenvalue"])))
    assert abs(lam[k_slow] - slowest["eigenvalue"]) < 1e-9
    system = ReducedSystem(built, eq.state)
    r_eq = system.reduce(eq.state)
    i_z = lin.state_names.index("heave")
    dirac = built.model.dirac
    assert dirac.shape[0] == 1 and int(dirac[0, 1]) == 2
    t_dirac, amount = float(dirac[0, 0]), float(dirac[0, 2])
    x_d = eq.state.copy()
    x_d[2] += amount
    c = np.linalg.solve(vec, system.reduce(x_d) - r_eq)
    ds = res.dataset
    t = ds["time"].values
    z = ds["z0"].values - eq.state[2]
    floor = np.max(np.abs(z[t > t[-1] - 30.0]))
    t_start = t_dirac + _dominance_delay(lam, vec, c, i_z, k_slow)
    late = (t > t_start) & (np.abs(z) > FLOOR_FACTOR * floor)
    late &= t < (t[late][-1] if late.any() else t[-1])
    # at least two time constants of the slowest mode between the start and the floor
    assert late.sum() > 20 and t[late][-1] - t[late][0] > 2.0 / abs(sigma), (t_start, floor)
    rate = _envelope_rate(t[late], z[late])
    assert math.isfinite(rate) and rate < 0.0
    assert rate == pytest.approx(sigma, rel=0.10), (rate, sigma, slowest["name"], t_start)
    # the slowest mode's modal coordinate in the non-linear run, on the same window
    x_run = np.column_stack([ds[name].values for name, *_ in STATES])[late]
    q = np.array([np.linalg.solve(vec, system.reduce(x) - r_eq)[k_slow] for x in x_run])
    q_rate = np.polyfit(t[late], np.log(np.abs(q)), 1)[0]
    assert q_rate == pytest.approx(sigma, rel=0.10), (q_rate, sigma)

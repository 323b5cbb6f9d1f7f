"""The simulated heave Dirac of the demo decays at the rate of the least-damped heave mode.

Reference: linear systems theory. After a small perturbation from a stable equilibrium the
response of x_dot = A x is a sum of modes, x(t) = sum_k q_k(0) exp(lambda_k t) v_k with
q_k = w_k^H x the modal coordinates (v_k, w_k the right and left eigenvectors of A); once the
faster ones have died out *relative to the slowest*, every state decays like the least-damped
mode it contains, |x(t)| ~ exp(sigma t) with sigma its real part (e.g. Franklin, Powell &
Emami-Naeini, *Feedback Control of Dynamic Systems*, §3.3). The test reads the decay rate of
the heave excursion of the full non-linear simulation (``scenarios/heave_dirac.yaml``: the
thesis's 20 cm heave Dirac, Part III §2.3) from the slope of log|z0 - z0_eq| over its late
envelope, and compares it with the real part of the least-damped mode in the heave response
(a mode into which the Dirac puts at least ``HEAVE_PRESENT`` of the largest modal heave
amplitude; on ultime32 that is a sway-surge mode with 5 % of heave in its shape: the leeway
and the speed settle last, and the ride height with them).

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

The same theory gives the decay of the slowest mode's own modal coordinate in the non-linear
run (the run's reduced state projected on the left eigenvector), which decays at sigma
whatever the other modes do: it is checked from 10 s after the Dirac to the floor.

Since issue 19's redesign the demo trim (TWA 140, 3.0 m) has heave-carrying modes too close
for one to dominate the heave before the floor (on the partial-immersion table of the lifting
line, 2026-12-22: -0.123 +- 0.343 i, sway-surge, and -0.249 +- 1.17 i, sway-roll-heave). The
envelope of the non-linear run is then compared with that of the linear superposition of the
modes, sum c_k v_zk exp(lambda_k t) (same window, same 10 %; measured -0.1228 against
-0.1252 1/s, 2 %), and the slowest mode's own coordinate decays at -0.1231 1/s against its
eigenvalue's -0.1231; the description above applies when a mode dominates (the previous
design's trim at TWA 120).
"""

import math

import numpy as np
import pytest

from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.simulation.results import STATES
from dvpp.simulation.simulate import simulate
from dvpp.stability.linearize import ReducedSystem, linearize

#: A mode is in the heave response when the Dirac puts at least this share of the largest
#: modal heave amplitude into it (as tests/validation/test_lqr_ride_height.py).
HEAVE_PRESENT = 1e-3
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


def _dominance_window(lam, vec, c, i_z, k_mode):
    """(first, last) time [s] after the Dirac of the first stretch where the other modes' heave
    parts (|c_k v_zk| e^{sigma_k t}) add up to at most OTHERS_SHARE of mode ``k_mode``'s, in
    the linear response; (inf, inf) when there is none within 600 s. A slower mode with a
    small share ends the stretch when it has grown back to OTHERS_SHARE."""
    part = np.abs(c * vec[i_z])
    others = [k for k in range(lam.size) if k != k_mode and part[k] > 0.0]
    first = math.inf
    for tau in np.arange(0.0, 600.0, 0.05):
        rest = sum(part[k] * math.exp(min((lam[k].real - lam[k_mode].real) * tau, 700.0))
                   for k in others)
        if rest <= OTHERS_SHARE * part[k_mode]:
            first = min(first, tau)
        elif math.isfinite(first):
            return first, tau
    return (first, 600.0) if math.isfinite(first) else (math.inf, math.inf)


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
    # the linearisation of the equilibrium (the one eq.modes comes from) and the Dirac's
    # modal amplitudes
    lin = linearize(built, eq.state, eq.controls, controls=False)
    lam, vec = np.linalg.eig(lin.a)
    system = ReducedSystem(built, eq.state)
    r_eq = system.reduce(eq.state)
    i_z = lin.state_names.index("heave")
    dirac = built.model.dirac
    assert dirac.shape[0] == 1 and int(dirac[0, 1]) == 2
    t_dirac, amount = float(dirac[0, 0]), float(dirac[0, 2])
    x_d = eq.state.copy()
    x_d[2] += amount
    c = np.linalg.solve(vec, system.reduce(x_d) - r_eq)
    part = np.abs(c * vec[i_z])  # the heave amplitude the Dirac puts into each mode

    def in_heave(mode):
        k = int(np.argmin(np.abs(lam - mode["eigenvalue"])))
        return part[k] >= HEAVE_PRESENT * part.max()

    heave_modes = sorted((m for m in eq.modes if in_heave(m)), key=lambda m: -m["real_1_s"])
    ds = res.dataset
    t = ds["time"].values
    z = ds["z0"].values - eq.state[2]
    floor = np.max(np.abs(z[t > t[-1] - 30.0]))
    above = np.abs(z) > FLOOR_FACTOR * floor
    t_floor = t[above][-1]
    # the least-damped heave-carrying mode, if one dominates the heave over a stretch of the
    # record (two time constants): the excursion's envelope decays at its rate
    dominated = None
    for mode in heave_modes:
        k = int(np.argmin(np.abs(lam - mode["eigenvalue"])))
        assert abs(lam[k] - mode["eigenvalue"]) < 1e-9
        first, last = _dominance_window(lam, vec, c, i_z, k)
        late = (t > t_dirac + first) & (t < min(t_dirac + last, t_floor))
        if late.sum() > 20 and t[late][-1] - t[late][0] > 2.0 / abs(mode["real_1_s"]):
            dominated = (mode, late)
            break
    if dominated is not None:
        mode, late = dominated
        rate = _envelope_rate(t[late], z[late])
        assert math.isfinite(rate) and rate < 0.0
        assert rate == pytest.approx(mode["real_1_s"], rel=0.10), (rate, mode["name"])
    else:
        # no single mode dominates before the floor (at the demo trim the heave-carrying pairs
        # -0.123 and -0.249 1/s): the envelope then decays as the linear superposition of the
        # modes does, sum c_k v_zk exp(lambda_k t)
        late = (t > t_dirac + 10.0) & (t < t_floor)
        assert late.sum() > 20
        z_lin = np.real(vec[i_z] @ (c[:, None] * np.exp(np.outer(lam, t[late] - t_dirac))))
        rate_lin = _envelope_rate(t[late], z_lin)
        rate = _envelope_rate(t[late], z[late])
        assert rate_lin < 0.0 and rate == pytest.approx(rate_lin, rel=0.10), (rate, rate_lin)
    # the slowest heave mode's modal coordinate (the state projected on its left eigenvector:
    # no dominance needed) in the non-linear run decays at its eigenvalue's rate
    slowest = heave_modes[0]
    sigma = slowest["real_1_s"]
    k_slow = int(np.argmin(np.abs(lam - slowest["eigenvalue"])))
    window = (t > t_dirac + 10.0) & (t < t_floor)
    x_run = np.column_stack([ds[name].values for name, *_ in STATES])[window]
    q = np.array([np.linalg.solve(vec, system.reduce(x) - r_eq)[k_slow] for x in x_run])
    q_rate = np.polyfit(t[window], np.log(np.abs(q)), 1)[0]
    assert q_rate == pytest.approx(sigma, rel=0.10), (q_rate, sigma)

"""The LQR ride-height law (dvpp.stability.lqr, ``dvpp tune``) and its closed loop.

1. **Gains on known systems.** The double integrator x'' = u with Q = I, R = 1 has the
   analytic LQR gain K = [1, sqrt(3)] (k1 = sqrt(q1 / r), k2 = sqrt(q2 / r + 2 k1): Anderson &
   Moore, *Optimal Control: Linear Quadratic Methods*, 1990, §3.3; Franklin, Powell &
   Emami-Naeini §7.6 work the same example). On a 4-state, 2-input system the gain of
   python-control (which dvpp calls) must equal R^-1 B' S with S from scipy's
   ``solve_continuous_are``, computed here independently of dvpp. Tolerance 1e-9 relative:
   both are backward-stable Schur solvers of a well-conditioned Riccati equation.
2. **The law as packed is the law designed.** At the demo's trim (scenarios/heave_dirac.yaml)
   the designed gains are written as a scenario snippet, read back through the schema and
   packed into the controller; the closed-loop linearisation of the simulator's right-hand
   side with that controller (dvpp.stability.closed_loop, ``dvpp modes --scenario``) must have
   the eigenvalues of A - B K of the design (tolerance 1e-4 relative: the snippet's 10
   significant digits and central differences of the loads, whose noise is about 1e-6 of
   the entries of A).
3. **Closed-loop eigenvalues against the time domain, on the demo.** With the scheduled LQR of
   scenarios/heave_dirac_lqr.yaml, the heave after a small (2 cm: the issue's "small Dirac",
   the scenario's 20 cm scaled down to stay linear) heave Dirac decays at the real part of the
   least-damped closed-loop mode in the heave response (the modes the Dirac puts at least
   PRESENT of the largest modal heave amplitude into; the method and its reference are those
   of tests/validation/test_dirac_vs_modes.py: the window starts when the slowest mode
   dominates the heave 10:1 in the linear response to the same Dirac, and ends two decades
   above the settled residual). On this trim (unstable with fixed controls: a sway-surge pair
   at +0.0065 +- 0.144i 1/s) that mode is the sway-surge pair moved to -0.0325 +- 0.147i 1/s:
   the ride height follows the leeway and the speed. Tolerance 10 %; measured (2026-12-22)
   -0.0323 1/s from the envelope's peaks (0.4 %), -0.0324 1/s from the mode's own coordinate
   (0.2 %); with the 20 cm Dirac the envelope gives -0.036 1/s (11 %), the non-linear share.
"""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.linalg import solve_continuous_are

from dvpp.simulation.results import STATES
from dvpp.run import load_case, scenario_from_dict, solve_case_equilibrium
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate
from dvpp.stability.closed_loop import ClosedLoopSystem, linearize_closed_loop
from dvpp.stability.linearize import linearize
from dvpp.stability.lqr import (MAX_CONTROL, MAX_EXCURSION, design_ride_height, lqr_gain,
                               scenario_snippet)

REPO = Path(__file__).resolve().parents[2]


def test_lqr_gain_of_the_double_integrator_is_the_analytic_one():
    a = np.array([[0.0, 1.0], [0.0, 0.0]])
    b = np.array([[0.0], [1.0]])
    k, e = lqr_gain(a, b, np.eye(2), np.eye(1))
    np.testing.assert_allclose(k, [[1.0, math.sqrt(3.0)]], rtol=1e-12)
    np.testing.assert_allclose(np.sort_complex(e), np.sort_complex(np.linalg.eigvals(a - b @ k)),
                               rtol=1e-10)


def test_lqr_gain_equals_the_riccati_solution_of_scipy():
    a = np.array([[0.0, 1.0, 0.0, 0.0], [-4.0, -0.5, 2.0, 0.0],
                  [0.0, 0.0, 0.0, 1.0], [1.0, 0.0, -3.0, -0.2]])
    b = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.3, 2.0]])
    q = np.diag([10.0, 1.0, 5.0, 0.5])
    r = np.diag([0.2, 1.5])
    k, _ = lqr_gain(a, b, q, r)
    s = solve_continuous_are(a, b, q, r)
    np.testing.assert_allclose(k, np.linalg.solve(r, b.T @ s), rtol=1e-9)
    assert np.all(np.linalg.eigvals(a - b @ k).real < 0)


@pytest.fixture(scope="module")
def demo_trim():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "heave_dirac.yaml")
    built = build_model(boat, scenario)
    return boat, scenario, built, solve_case_equilibrium(built)


@pytest.mark.slow
def test_the_packed_lqr_law_has_the_designed_closed_loop(demo_trim):
    boat, scenario, built, eq = demo_trim
    design = design_ride_height(built, eq.state, eq.controls)
    assert design.channels and all(c.endswith(".rake") for c in design.channels)
    assert np.all(design.design_eigenvalues.real < 0)
    snippet = yaml.safe_load(yaml.safe_dump(scenario_snippet([design])))
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text()) | snippet
    controlled = build_model(boat, scenario_from_dict(data))
    lin = linearize_closed_loop(controlled, eq.state, eq.controls)
    assert lin.state_names == design.coordinates  # an LQR law has no state of its own
    np.testing.assert_allclose(np.sort_complex(lin.eigenvalues),
                               np.sort_complex(design.design_eigenvalues), rtol=1e-4)


@pytest.mark.slow
def test_a_coordinate_left_out_of_the_design_has_no_gain(demo_trim):
    """``without`` (``dvpp tune --without``): the Riccati design on the subsystem of the other
    coordinates; the law's coordinates lack the left-out one, its gains are the subsystem's
    LQR (python-control on A, B with its row and column removed), and the design eigenvalues
    are the whole A - B K's, as the packed law's closed loop has them (1e-4, as above)."""
    boat, scenario, built, eq = demo_trim
    design = design_ride_height(built, eq.state, eq.controls, without=("trim",))
    assert "trim" not in design.coordinates and "heave" in design.coordinates
    lin = linearize(built, eq.state, eq.controls)
    kept = [lin.state_names.index(c) for c in design.coordinates]
    cols = [lin.control_names.index(c) for c in design.channels]
    q = np.diag([1.0 / MAX_EXCURSION[c] ** 2 for c in design.coordinates])
    r = np.diag([1.0 / MAX_CONTROL["rake"] ** 2] * len(cols))
    k, _ = lqr_gain(lin.a[np.ix_(kept, kept)], lin.b[np.ix_(kept, cols)], q, r)
    np.testing.assert_allclose(design.gain, k, rtol=1e-9)
    snippet = yaml.safe_load(yaml.safe_dump(scenario_snippet([design])))
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text()) | snippet
    controlled = build_model(boat, scenario_from_dict(data))
    closed = linearize_closed_loop(controlled, eq.state, eq.controls)
    np.testing.assert_allclose(np.sort_complex(closed.eigenvalues),
                               np.sort_complex(design.design_eigenvalues), rtol=1e-4)
    with pytest.raises(ValueError, match="not among the reduced coordinates"):
        design_ride_height(built, eq.state, eq.controls, without=("heading",))  # yaw locked


#: the heave Dirac of the time-domain check [m]: the scenario's 20 cm, scaled down to stay in
#: the linear range (the slow closed-loop mode is damped at only ~0.03 1/s, where a 20 cm
#: displacement's non-linear share of the loads biases the fitted rate by ~10 %)
SMALL_DIRAC_M = 0.02

#: a mode is in the heave response when the Dirac puts at least this share of the largest
#: modal heave amplitude into it
PRESENT = 1e-3


@pytest.mark.slow
def test_closed_loop_eigenvalues_give_the_decay_of_the_demo_dirac():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "heave_dirac_lqr.yaml")
    (dirac,) = scenario.perturbations  # a small Dirac: the linear response is compared
    scenario = scenario.model_copy(update={"perturbations": [
        dirac.model_copy(update={"amount": SMALL_DIRAC_M})]})
    built = build_model(boat, scenario)
    res = simulate(built)
    assert res.status == "completed"
    eq = res.equilibrium
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    lam, vec = np.linalg.eig(lin.a)
    assert np.all(lam.real < 0)
    system = ClosedLoopSystem(built, eq.state, eq.controls)
    r_eq, z_eq = system.state()
    dirac = built.model.dirac
    t_dirac, amount = float(dirac[0, 0]), float(dirac[0, 2])
    x_d = eq.state.copy()
    x_d[2] += amount
    y_d = np.concatenate([system.body.reduce(x_d) - r_eq, np.zeros(z_eq.size)])
    c = np.linalg.solve(vec, y_d)
    i_z = lin.state_names.index("heave")
    part = np.abs(c * vec[i_z])  # the heave amplitude of each mode in the linear response
    k_slow = max((k for k in range(lam.size) if part[k] >= PRESENT * part.max()),
                 key=lambda k: lam[k].real)
    others = [k for k in range(lam.size) if abs(lam[k] - lam[k_slow]) > 1e-9
              and abs(lam[k] - np.conj(lam[k_slow])) > 1e-9]
    delay = next(tau for tau in np.arange(0.0, 300.0, 0.05)
                 if sum(part[k] * math.exp((lam[k].real - lam[k_slow].real) * tau)
                        for k in others) <= 0.1 * part[k_slow])
    ds = res.dataset
    t = ds["time"].values
    z = ds["z0"].values - eq.state[2]
    floor = 100.0 * max(np.max(np.abs(z[t > t[-1] - 30.0])), 1e-12)
    window = (t > t_dirac + delay) & (np.abs(z) > floor)
    assert window.sum() > 20, (delay, lam[k_slow])
    a = np.abs(z[window])
    tw = t[window]
    peaks = None
    if abs(lam[k_slow].imag) > 1e-9:
        peaks = np.nonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:]))[0] + 1
        tw, a = tw[peaks], a[peaks]

    if peaks is None or peaks.size >= 4:
        rate = np.polyfit(tw, np.log(a), 1)[0]
        assert rate == pytest.approx(lam[k_slow].real, rel=0.10), (rate, lam[k_slow], delay)
    # the slow mode's own modal coordinate (the run's reduced state projected on its left
    # eigenvector: no dominance or envelope needed, and a slow oscillation, a 161 s period on
    # the redesigned boat, has too few peaks in the record for an envelope) decays at Re(lambda)
    if z_eq.size == 0:
        ys = np.array([system.body.reduce(x) - r_eq for x in
                       np.column_stack([ds[n].values for n, *_ in STATES])[window]])
        q = np.linalg.solve(vec, ys.T)[k_slow]
        q_rate = np.polyfit(t[window], np.log(np.abs(q)), 1)[0]
        assert q_rate == pytest.approx(lam[k_slow].real, rel=0.10), (q_rate, lam[k_slow])

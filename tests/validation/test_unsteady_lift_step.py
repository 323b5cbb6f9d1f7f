"""Unsteady lift in the loads loop: a step in angle of attack gives Wagner's lift growth.

Set-up: the toy foiler (tests/data/toy_foiler, strip model, constant-chord elevators c = 0.25 m,
no profile drag) with ``hydrodynamics.unsteady_lift: on``, every DOF locked, trimmed level at
10 m/s with the lag states at their quasi-steady angles. At t = 0 the heave velocity jumps to
w = -0.2 m/s (the boat sinks steadily: a step of about +1.15 deg in every elevator's angle,
the flow being uniform over the span), the lag states keep their old values and the run is
integrated by the RK4 kernel (dvpp.core.integrate) through the one state derivative.

Reference: Wagner's indicial function (Wagner 1925) in R. T. Jones's approximation
phi(s) = 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s} (NACA Report 667, 1938; Bisplinghoff,
Ashley & Halfman 1955 eq. 5-323), s = 2 U t / c: the circulatory lift after a step is
L(t) = L_before + (L_qs,after - L_before) phi(s). The kernel's phi is within 0.01 of the exact
Wagner function over s = 0.5-50 (tests/validation/test_unsteady_lift_theodorsen.py). Here the
ratio (Fz(t) - Fz_before) / (Fz_qs,after - Fz_before) of each elevator's vertical force is
compared with phi(s): tolerance 2e-3, the sum of the RK4 error (dt = 1 ms, 2U/c dt = 0.08,
error < 1e-6), the induced drag's quadratic share of the force change (2 k_i C_L dC_L vn/vc
~ 1e-4 of it) and the change of U = |(u, w)| by the step (w/u = 0.02: 2e-4 in s); a model
without the lag gives a ratio of 1 at once, 0.5 off at s = 0.
"""

from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.core import layout as L
from dvpp.core.integrate import integrate
from dvpp.core.loads import total_loads
from dvpp.core.unsteady_lift import wagner_jones
from dvpp.run import scenario_from_dict
from dvpp.simulation.internal import with_internal_states
from dvpp.simulation.model import build_model

TOY = Path(__file__).resolve().parents[1] / "data" / "toy_foiler" / "toy_foiler.yaml"
SPEED = 10.0
W_STEP = -0.2
CHORD = 0.25
DT = 1e-3
N_STEPS = 400


def element_loads(built, x, ctrl):
    """Per-element loads (n_elem, 6) at a 12-entry (quasi-steady) state."""
    scr = built.scratch()
    total_loads(0.0, x, ctrl, built.model, scr, False, scr.tau)
    return scr.elem[:len(built.element_names)].copy()


@pytest.fixture(scope="module")
def step_run():
    boat = load_boat(TOY)
    scenario = scenario_from_dict({"name": "step", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                   "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
                                   "hydrodynamics": {"unsteady_lift": "on"}})
    built = build_model(boat, scenario)
    model = built.model._replace(locked=np.ones(6))  # heave too: the flow is held fixed
    x_before = np.zeros(L.N_STATE)
    x_before[L.Z0], x_before[L.U] = -1.5, SPEED
    x_after = x_before.copy()
    x_after[L.W] = W_STEP
    x0 = with_internal_states(model, x_before)  # lag states at the angles before the step
    x0[:L.N_STATE] = x_after
    ctrl = built.control_base.copy()
    ne = len(built.element_names)
    n_rec = N_STEPS + 1
    rec = (np.zeros(n_rec), np.zeros((n_rec, x0.shape[0])), np.zeros((n_rec, 6)),
           np.zeros((n_rec, ne, 6)), np.zeros((n_rec, ne, L.N_DIAG)),
           np.zeros((n_rec, len(built.control_names))))
    scr = built.scratch()
    scr.lock_value[:] = x_after[L.U:]  # level: the locked rates are the body velocities
    rows, status, _ = integrate(x0, 0.0, N_STEPS, DT, 1, model, scr, *rec)
    assert status == L.ST_OK and rows == n_rec
    before = element_loads(built, x_before, ctrl)
    after_qs = element_loads(built, x_after, ctrl)
    return built, rec, before, after_qs


def test_lift_follows_wagner(step_run):
    built, rec, before, after_qs = step_run
    t, elem = rec[0], rec[3]
    u = np.hypot(SPEED, W_STEP)
    s = 2.0 * u * t / CHORD
    for name in ("front", "rear"):
        e = built.element_names.index(name)
        jump = after_qs[e, 2] - before[e, 2]
        assert abs(jump) > 1e-3 * abs(before[e, 2])  # a real step in lift
        ratio = (elem[:, e, 2] - before[e, 2]) / jump
        expected = np.array([wagner_jones(si) for si in s])
        assert ratio[0] == pytest.approx(0.5, abs=2e-3)  # phi(0) = 1 - A1 - A2
        np.testing.assert_allclose(ratio, expected, atol=2e-3)
        assert ratio[-1] > 0.85  # s = 32 semichords: well on the way to 1


def test_lag_states_relax_to_the_new_angle(step_run):
    built, rec, before, after_qs = step_run
    x = rec[1]
    x1 = x[:, L.N_STATE::2]
    x2 = x[:, L.N_STATE + 1::2]
    # the slow state (b1 = 0.0455) moves less than the fast one (b2 = 0.3) over the run
    d1 = np.abs(x1[-1] - x1[0])
    d2 = np.abs(x2[-1] - x2[0])
    elevators = [built.lag_names.index("front.panel1"), built.lag_names.index("rear.panel1")]
    assert np.all(d2[elevators] > d1[elevators]) and np.all(d1[elevators] > 0.0)

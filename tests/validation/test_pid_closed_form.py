"""The controller's laws (dvpp.core.controllers) on textbook plants against closed forms.

The law under test is the packed one: a scenario ``control:`` entry validated by the schema
(dvpp.config.control_schema), packed (dvpp.elements.controllers) and evaluated by the numba
kernel ``control_vector``, which returns the control and the derivatives of the law's own
states. The plant is a linear ODE written here whose output is put in the heave entry of the
state (the law's sensor); plant and law states are integrated together by classical RK4 at
dt = 1 ms, as the simulator does (dvpp.core.integrate).

References:

* first-order plant tau y' = -y + b u under proportional control: a first-order lag of time
  constant tau / (1 + b K_p) to b K_p / (1 + b K_p) of the reference; under PI control the
  error obeys the damped oscillator tau e'' + (1 + b K_p) e' + b K_i e = 0 (Astrom & Murray,
  *Feedback Systems*, 2008, §10.1-10.3; the oscillator's solution: Meirovitch,
  *Fundamentals of Vibrations*, 2001, §2.5);
* mass-spring-damper m x'' + c x' + k x = u under PD (the PID's derivative through its
  first-order filter, T_f small) and full PID: the closed loop is linear, x(t) = expm(A t)
  x(0) is its exact solution (the variation-of-constants formula, e.g. Astrom & Murray §6.1),
  evaluated by scipy.linalg.expm;
* anti-windup by back-calculation (Astrom & Hagglund, *Advanced PID Control*, 2006, §3.5):
  while the law saturates at u_max the plant is y = b u_max (1 - exp(-t / tau)) and the
  integral state obeys z' = -z / T_t + alpha + beta exp(-t / tau) (closed form below); without
  anti-windup z is the integral of the error, which grows without bound.

Tolerances: RK4's global error at dt = 1 ms is O((dt / tau_min)^4) ~ 1e-10 of the response
for the fastest time constant here (0.05 s); 1e-7 absolute (of responses of order 1) leaves
room for the round-off of 10^4 steps and is still far below any error of the law (a wrong
sign, gain or missing term changes the responses by order 1).
"""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from dvpp.config.control_schema import ActuatorConfig, ControlLawConfig
from dvpp.core import layout as L
from dvpp.core.controllers import control_vector
from dvpp.elements.controllers import pack_control_laws

DT = 1e-3
WIND_PAR, ZERO = np.zeros(L.N_WIND_PAR), np.zeros(1)  # no wind (no TWA sensor here)
LAWS_ON = np.ones(1)  # model.ctrl_model of a build with control laws (None: the schedule alone)
#: the reference step [m]: small enough that the controls stay inside the rake's range
#: (+/- 90 deg, dvpp.elements.controllers.CONTROL_RANGE) where the law is linear
REF = 0.1
CHANNELS = ["foil.rake"]


def _law(ref=None, **fields):
    ref = REF if ref is None else ref
    base = {"name": "law", "control": "foil.rake", "sensor": "heave", "reference": f"{ref} m"}
    return ControlLawConfig.model_validate(base | fields)


def _pack(law, actuators=()):
    rows, tab = pack_control_laws([law], CHANNELS, 1.0, L.N_STATE, actuators, 10.0, DT)
    return rows, tab


def _run(rows, tab, plant, n_plant, t_end, y0=0.0):
    """Integrate plant + law by RK4; ``plant(xp, u) -> xp_dot`` with xp[0] the sensed output.
    Returns (t, output, controller states, u)."""
    n_ctrl = int(sum(1 for r in rows for c in (L.CL_STATE, L.CL_FSTATE, L.CL_DSTATE)
                     if r[c] >= 0))
    n_x = L.N_STATE + n_ctrl
    ctrl_t, ctrl_v, ctrl_n = np.zeros((1, 1)), np.zeros((1, 1)), np.ones(1)
    xp = np.zeros(n_plant)
    xp[0] = y0
    xc = np.zeros(n_ctrl)
    x = np.zeros(n_x)
    u = np.zeros(1)
    dz = np.zeros(n_x)

    def f(xp, xc):
        x[:] = 0.0
        x[L.Z0] = xp[0]
        x[L.N_STATE:] = xc
        dz[:] = 0.0
        control_vector(0.0, x, ctrl_t, ctrl_v, ctrl_n, rows, tab, WIND_PAR, ZERO, ZERO, ZERO,
                       True, u, dz, LAWS_ON)
        return plant(xp, u[0]), dz[L.N_STATE:].copy(), u[0]

    # the derivative filter starts at its measurement (dvpp.simulation.internal)
    for r in rows:
        if r[L.CL_FSTATE] >= 0:
            xc[int(r[L.CL_FSTATE]) - L.N_STATE] = y0
    n = int(round(t_end / DT))
    out_t, out_y, out_z, out_u = [0.0], [xp[0]], [xc.copy()], [f(xp, xc)[2]]
    for i in range(n):
        k1p, k1c, _ = f(xp, xc)
        k2p, k2c, _ = f(xp + 0.5 * DT * k1p, xc + 0.5 * DT * k1c)
        k3p, k3c, _ = f(xp + 0.5 * DT * k2p, xc + 0.5 * DT * k2c)
        k4p, k4c, _ = f(xp + DT * k3p, xc + DT * k3c)
        xp = xp + DT / 6 * (k1p + 2 * k2p + 2 * k3p + k4p)
        xc = xc + DT / 6 * (k1c + 2 * k2c + 2 * k3c + k4c)
        out_t.append((i + 1) * DT)
        out_y.append(xp[0])
        out_z.append(xc.copy())
        out_u.append(f(xp, xc)[2])
    return np.array(out_t), np.array(out_y), np.array(out_z), np.array(out_u)


TAU, B = 0.5, 2.0  # first-order plant: time constant [s], gain [m per rad]


def _first_order(xp, u):
    return np.array([(-xp[0] + B * u) / TAU])


def test_proportional_law_on_a_first_order_plant_is_a_first_order_lag():
    kp = 4.0
    rows, tab = _pack(_law(law="proportional", gain=f"{kp} rad/m"))
    t, y, _, u = _run(rows, tab, _first_order, 1, 1.0)
    gain = B * kp
    expected = REF * gain / (1 + gain) * (1.0 - np.exp(-t * (1 + gain) / TAU))
    np.testing.assert_allclose(y, expected, atol=1e-7)
    np.testing.assert_allclose(u, -kp * (y - REF), atol=1e-12)  # the law's sign: u0 - K_p e


def test_pi_law_on_a_first_order_plant_is_the_damped_oscillator():
    kp, ki = 1.0, 20.0
    rows, tab = _pack(_law(law="pi", gain=f"{kp} rad/m", integral_gain=f"{ki} rad/m/s"))
    t, y, z, _ = _run(rows, tab, _first_order, 1, 2.0)
    # tau e'' + (1 + b K_p) e' + b K_i e = 0, e(0) = -r, e'(0) = b K_p r / tau
    wn = math.sqrt(B * ki / TAU)
    zeta = (1 + B * kp) / (2 * TAU * wn)
    assert 0.05 < zeta < 0.9  # an oscillation: gains and signs both tested
    wd = wn * math.sqrt(1 - zeta ** 2)
    e0, de0 = -REF, B * kp * REF / TAU
    e = np.exp(-zeta * wn * t) * (e0 * np.cos(wd * t) + (de0 + zeta * wn * e0) / wd
                                  * np.sin(wd * t))
    np.testing.assert_allclose(y - REF, e, atol=1e-7)
    assert abs(y[-1] - REF) < 1e-4  # the integral removes the offset


M, C, K = 2.0, 1.0, 8.0  # mass-spring-damper [kg-like, per rad of control]
REF_MSD = 0.02  # [m]: K_p r = 0.6 rad, within the rake's range


def _msd(xp, u):
    return np.array([xp[1], (-C * xp[1] - K * xp[0] + u) / M])


def _pid_closed_loop(kp, ki, kd, tf):
    """A of [x, x', z, f] for the mass-spring-damper under the PID law of
    dvpp.core.controllers (reference r: e = x - r; z' = e; f' = (x - f) / T_f;
    u = -K_p e - K_i z - K_d (x - f) / T_f), and its constant input vector."""
    a = np.array([[0.0, 1.0, 0.0, 0.0],
                  [(-K - kp - kd / tf) / M, -C / M, -ki / M, kd / tf / M],
                  [1.0, 0.0, 0.0, 0.0],
                  [1.0 / tf, 0.0, 0.0, -1.0 / tf]])
    b = REF_MSD * np.array([0.0, kp / M, -1.0, 0.0])
    return a, b


@pytest.mark.parametrize("ki", [0.0, 15.0], ids=["pd", "pid"])
def test_pid_law_on_a_mass_spring_damper_is_its_linear_closed_form(ki):
    kp, kd, tf = 30.0, 6.0, 0.02
    law = _law(law="pid", gain=f"{kp} rad/m", integral_gain=f"{ki} rad/m/s",
               derivative_gain=f"{kd} rad s/m", derivative_filter=f"{tf} s",
               anti_windup="none", ref=REF_MSD)
    rows, tab = _pack(law)
    t, y, _, _ = _run(rows, tab, _msd, 2, 3.0)
    a, b = _pid_closed_loop(kp, ki, kd, tf)
    # x' = A x + b from x0 = 0 (f(0) = 0, its measurement): x(t) is the last column of
    # expm([[A, b], [0, 0]] t) (Van Loan 1978, IEEE TAC 23, for the forced response)
    big = np.zeros((5, 5))
    big[:4, :4], big[:4, 4] = a, b
    expected = np.array([expm(big * ti)[0, 4] for ti in t])
    assert np.max(np.abs(expected - expected[-1])) > 0.1 * REF_MSD  # a real transient
    np.testing.assert_allclose(y, expected, atol=1e-7 * REF_MSD / 0.1)
    if ki:
        # integral action: the PD's steady offset r K / (K + K_p) is being removed
        assert abs(y[-1] - REF_MSD) < 0.5 * REF_MSD * K / (K + kp)


def test_pid_default_filter_and_tracking_time_follow_astrom_hagglund():
    law = _law(law="pid", gain="2 rad/m", integral_gain="4 rad/m/s",
               derivative_gain="0.5 rad s/m")
    rows, _ = _pack(law)
    td, ti = 0.5 / 2.0, 2.0 / 4.0
    assert rows[0, L.CL_TF] == pytest.approx(td / 10.0)
    assert rows[0, L.CL_TT] == pytest.approx(math.sqrt(ti * td))


U_MAX = math.radians(10.0)


def _saturated_case(anti_windup):
    act = ActuatorConfig.model_validate({"name": "servo", "controls": ["foil.rake"],
                                         "range": ["-10 deg", "10 deg"], "rate": "100 deg/s",
                                         "lag": "0.01 s"})
    law = _law(law="pid", gain="2 rad/m", integral_gain="4 rad/m/s",
               derivative_gain="0.0 rad s/m", reference="1 m", anti_windup=anti_windup,
               **({"tracking_time": "0.2 s"} if anti_windup != "none" else {}))
    rows, tab = pack_control_laws([law], CHANNELS, 1.0, L.N_STATE, [act], 10.0, DT)
    rows = rows[rows[:, L.CL_KIND] != L.LAW_ACTUATOR]  # the law's clamp alone (its range)
    return rows, tab


def test_back_calculation_bounds_the_integral_under_saturation():
    """Reference 1 m beyond the plant's reach b u_max = 0.35 m: the law saturates for good."""
    rows, tab = _saturated_case("back_calculation")
    assert rows[0, L.CL_HI] == pytest.approx(U_MAX)  # the actuator's range narrows the law's
    t, y, z, u = _run(rows, tab, _first_order, 1, 3.0)
    np.testing.assert_allclose(u, U_MAX, rtol=0, atol=1e-15)  # saturated throughout
    big_y = B * U_MAX
    np.testing.assert_allclose(y, big_y * (1 - np.exp(-t / TAU)), atol=1e-7)
    kp, ki, tt = 2.0, 4.0, 0.2
    # z' = e + (v - u_max) / (K_i T_t), v = -K_p e - K_i z, e = (Y - r) - Y exp(-t / tau)
    alpha = (big_y - 1.0) * (1 - kp / (ki * tt)) - U_MAX / (ki * tt)
    beta = -big_y * (1 - kp / (ki * tt))
    expected = alpha * tt * (1 - np.exp(-t / tt)) + beta * (np.exp(-t / TAU) - np.exp(-t / tt)) / (
        1 / tt - 1 / TAU)
    np.testing.assert_allclose(z[:, 0], expected, atol=1e-7)
    assert abs(z[-1, 0] - alpha * tt) < 1e-3  # bounded: it settles at alpha T_t


def test_without_anti_windup_the_integral_winds_up():
    rows, tab = _saturated_case("none")
    t, y, z, u = _run(rows, tab, _first_order, 1, 3.0)
    np.testing.assert_allclose(u, U_MAX, rtol=0, atol=1e-15)
    big_y = B * U_MAX
    wound = (big_y - 1.0) * t - big_y * TAU * (1 - np.exp(-t / TAU))  # integral of the error
    np.testing.assert_allclose(z[:, 0], wound, atol=1e-7)
    assert abs(z[-1, 0]) > 5 * abs(_run(*_saturated_case("back_calculation"), _first_order, 1,
                                        3.0)[2][-1, 0])


def test_anti_windup_shortens_the_recovery_after_saturation():
    """A reachable reference (0.3 m < b u_max) from far below it, with a plant start of
    -1 m: the law saturates, then recovers; the wound-up integral overshoots more."""
    def overshoot(aw):
        rows, tab = _saturated_case(aw)
        rows[0, L.CL_REF] = 0.3
        _, y, _, _ = _run(rows, tab, _first_order, 1, 4.0, y0=-1.0)
        return y.max() - 0.3

    assert overshoot("back_calculation") < 0.5 * overshoot("none")

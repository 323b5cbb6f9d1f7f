"""The time-loop kernels: compiled without reference counting, and RK4 as the textbook scheme.

The hot entry points are compiled with ``_nrt=False`` (dvpp.core.jit, docs/performance.md); a
change that drops the option would silently bring back the atomic reference counts that cost as
much as the physics. The check parses the options the way numba's CPU target does, so an option
that numba stopped recognising fails here too.

The RK4 step runs its four stages through one call site of the state derivative; it is checked
against the classical scheme written out stage by stage (Hairer, Norsett & Wanner, *Solving
Ordinary Differential Equations I*, 2nd ed., 1993, §II.1) from the same derivative. The state
is the demo boat's trimmed equilibrium displaced 20 cm in heave, and the central rudder ramps
during the step, so that the derivative depends on time and wrong stage times are caught as
well as wrong weights or stage states.
"""

from pathlib import Path

import numpy as np
import pytest
from numba.core.compiler import Flags

from dvpp.core import entry as core_entry
from dvpp.core import appendage as core_appendage
from dvpp.core import controllers as core_controllers
from dvpp.core import planing_hull as core_planing_hull
from dvpp.core import rigid_body as core_rigid_body
from dvpp.core import sail as core_sail
from dvpp.core import strip_limits as core_strip_limits
from dvpp.core import frames as core_frames
from dvpp.core import integrate as core_integrate
from dvpp.core import loads as core_loads
from dvpp.core.layout import N_STATE, Z0
from dvpp.equilibrium import solve_equilibrium
from dvpp.simulation.state import lock_values
from dvpp.run import load_case
from dvpp.simulation.model import build_model

REPO = Path(__file__).resolve().parents[2]

HOT_ENTRY_POINTS = [
    core_entry.entry, core_loads.loads_kernel, core_loads.total_loads,
    core_loads.constrained_accelerations, core_loads.state_derivative,
    core_appendage.all_appendage_loads, core_appendage.lifting_lines,
    core_appendage.strip_appendage_loads, core_sail.all_sail_loads,
    core_rigid_body.body_accelerations, core_controllers.control_vector,
    core_planing_hull.hull_planing, core_loads.is_finite, core_integrate.record,
    core_integrate.integrate_steps, core_integrate.rk4_step, core_integrate.apply_dirac,
    core_frames.effective_angles, core_frames.axis_angle_rotation,
    core_frames.angles_from_rotation, core_strip_limits.appendage_limits,
    core_strip_limits.strip_limits,
]


@pytest.mark.parametrize("kernel", HOT_ENTRY_POINTS, ids=lambda k: k.py_func.__name__)
def test_hot_kernels_compile_without_reference_counting(kernel):
    flags = Flags()
    kernel.targetdescr.options.parse_as_flags(flags, kernel.targetoptions)
    assert flags.nrt is False
    assert flags.error_model == "numpy"


@pytest.fixture(scope="module")
def demo_displaced():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "heave_dirac.yaml")
    built = build_model(boat, scenario)
    eq = solve_equilibrium(built)
    # the leeward L-foil's rake ramps by 0.1 rad over 0-10 s: the derivative depends on time
    # (the foil is the surface that stays wet after the 20 cm Dirac: at the demo trim the
    # rudders' elevators are near the surface, and this displaced state lifts them out)
    n_ctrl = len(built.control_names)
    ctrl_t = np.zeros((n_ctrl, 2))
    ctrl_v = np.repeat(np.asarray(eq.controls, dtype=float)[:, None], 2, axis=1)
    ctrl_n = np.ones(n_ctrl)
    c = built.control_names.index("foil_starboard.rake")
    ctrl_t[c] = 0.0, 10.0
    ctrl_v[c] = eq.controls[c] - 0.05, eq.controls[c] + 0.05
    ctrl_n[c] = 2
    model = built.model._replace(ctrl_t=ctrl_t, ctrl_v=ctrl_v, ctrl_n=ctrl_n)
    x = eq.state.copy()
    x[Z0] += 0.2  # the demo's heave Dirac
    scr = built.scratch()
    scr.lock_value[:] = lock_values(eq.state, model.locked)
    return model, scr, x


def test_rk4_step_is_the_classical_scheme(demo_displaced):
    model, scr, x = demo_displaced
    t, dt = 5.0, 0.01

    def slope(ts, xs):
        dx = np.zeros(N_STATE)
        u = np.zeros(model.ctrl_t.shape[0])
        core_loads.evaluate_controls(ts, model.ctrl_t, model.ctrl_v, model.ctrl_n, u)
        core_loads.state_derivative(ts, xs, u, model, scr, dx)
        return dx

    k1 = slope(t, x)
    k2 = slope(t + 0.5 * dt, x + 0.5 * dt * k1)
    k3 = slope(t + 0.5 * dt, x + 0.5 * dt * k2)
    k4 = slope(t + dt, x + dt * k3)
    expected = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    stepped = x.copy()
    core_integrate.rk4_step(t, dt, stepped, model, scr, np.zeros(N_STATE), np.zeros(N_STATE),
                            np.zeros(N_STATE))
    # the same operations in the same order: equal to the last bit
    np.testing.assert_array_equal(stepped, expected)
    assert np.max(np.abs(stepped - x)) > 1e-4  # the step moved the state


def test_the_check_sees_the_stage_times(demo_displaced):
    """The derivative changes within the step, so a scheme with wrong stage times would differ."""
    model, scr, x = demo_displaced
    dx_start, dx_end = np.zeros(N_STATE), np.zeros(N_STATE)
    for t, dx in ((5.0, dx_start), (5.01, dx_end)):
        core_loads.evaluate_controls(t, model.ctrl_t, model.ctrl_v, model.ctrl_n, scr.ctrl)
        core_loads.state_derivative(t, x, scr.ctrl, model, scr, dx)
    assert np.max(np.abs(dx_end - dx_start)) > 1e-4


def test_loads_compiled_once_whatever_the_callers_flag(demo_displaced):
    """Compiled callers pass ``want_diag`` (and ``record`` its row) through
    dvpp.core.jit.runtime_value, so that numba does not compile ``total_loads`` once per
    literal value (two to three minutes each on a cold start in 2026-12, docs/performance-history.md,
    "Cold compile: found and cut"): after
    calls with the literals True and False from compiled code, no signature of
    ``total_loads`` holds a literal."""
    from numba import njit, types

    from dvpp.core.jit import HOT_KERNEL_OPTIONS

    model, scr, x = demo_displaced

    @njit(**dict(HOT_KERNEL_OPTIONS, cache=False))
    def with_literal_flags(x, u, model, scr, dx):
        core_loads.state_derivative(0.0, x, u, model, scr, dx)  # want_diag False inside
        core_loads.constrained_accelerations(0.0, x, u, model, scr, True)

    with_literal_flags(x, scr.ctrl, model, scr, np.zeros(N_STATE))
    signatures = core_loads.loads_kernel.signatures
    assert signatures
    for sig in signatures:
        assert not isinstance(sig[5], types.Literal), sig[5]

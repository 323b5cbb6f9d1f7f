"""The seaway kernels the time loop will call are compiled like the other hot kernels
(dvpp.core.jit: no reference counting, numpy's error model), so that inlining them into the
loads loop keeps its speed (the check parses the options as tests/unit/test_hot_kernels.py)."""

import pytest
from numba.core.compiler import Flags

from dvpp.core import planing, radiation, unsteady_lift

KERNELS = [unsteady_lift.lag_rate, unsteady_lift.lag_derivative, unsteady_lift.lag_output,
           unsteady_lift.lag_deficit,
           radiation.radiation_derivative, radiation.radiation_memory_force,
           planing.section_added_mass, planing.section_immersion, planing.planing_loads]


@pytest.mark.parametrize("kernel", KERNELS, ids=lambda k: k.py_func.__name__)
def test_compiled_without_reference_counting(kernel):
    flags = Flags()
    kernel.targetdescr.options.parse_as_flags(flags, kernel.targetoptions)
    assert flags.nrt is False
    assert flags.error_model == "numpy"

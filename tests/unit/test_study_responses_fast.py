"""The study's fast Dirac run (dvpp.studies.responses.run_record: one kernel call, metrics on the
raw record arrays) gives the metrics of the full simulation driver (dvpp.simulation.simulate and
its xarray Dataset) on the demo boat (boats/ultime32.yaml, scenarios/heave_dirac.yaml).

A regression check of two code paths, not a validation. Tolerance: the driver integrates in
chunks whose length follows the measured wall time, and a chunk's step times are
``t0 + step * dt`` with ``t0 = done * dt``, so its times and states can differ from one call's
``step * dt`` in the last bits; strings, counts and flags must be identical, floats equal to
1e-9 relative (round-off carried through 30 s of RK4 steps stays many orders below it).
"""

import math
from pathlib import Path

import pytest

from dvpp.equilibrium import solve_case_equilibrium
from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.studies.responses import dynamic_responses

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def trimmed():
    boat, scenario = load_case(ROOT / "boats" / "ultime32.yaml",
                               ROOT / "scenarios" / "heave_dirac.yaml")
    built = build_model(boat, scenario)
    return built, solve_case_equilibrium(built)


def _same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        va, vb = a[k], b[k]
        if isinstance(va, float) and isinstance(vb, float):
            assert math.isclose(va, vb, rel_tol=1e-9, abs_tol=1e-12), (k, va, vb)
        else:
            assert va == vb, (k, va, vb)


def test_fast_run_metrics_equal_the_simulation_driver(trimmed):
    built, eq = trimmed
    perts = [("heave", None, 5.0), ("heel_pos", None, 5.0)]
    fast = dynamic_responses(built, eq, perts, duration=30.0, fast=True)
    full = dynamic_responses(built, eq, perts, duration=30.0, fast=False)
    assert fast["heave_status"] == "completed"
    assert fast["heave_peak_heave_m"] > 0.1  # the 0.20 m Dirac was applied
    _same(fast, full)

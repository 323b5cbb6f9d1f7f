"""dvpp.core.inline_scope: numba's inliner makes one scope copy per inlining, same code.

The workaround for numba#8989 replaces how an ``ir.Scope`` is deep-copied while numba's
``InlineWorker.inline_ir`` runs. These tests check, on the pinned numba, that the hooks it
relies on are still numba's, that a function with inlined multi-block callees gives the same
results with and without it, and that it creates one scope copy per copy of the callee's IR
where numba creates one per block. The demo's trajectories bit for bit with and without it
were checked when it was introduced (docs/performance.md, "Compile time is part of the
user's time"); tests/validation/test_calm_loads_reference.py guards the loads bit for bit.
"""

import contextlib

import numba
import pytest
from numba.core import ir
from numba.core.inline_closurecall import InlineWorker

from dvpp.core import inline_scope, jit  # noqa: F401  (jit installs the workaround)


@contextlib.contextmanager
def numba_own_copy():
    """numba's inliner as shipped, for the duration of the block."""
    del ir.Scope.__deepcopy__
    InlineWorker.inline_ir = inline_scope._numba_inline_ir
    try:
        yield
    finally:
        inline_scope.install()


@contextlib.contextmanager
def counting_variables():
    """Count the ir.Var instances created (a scope's deep copy creates one per variable)."""
    count = [0]
    original = ir.Var.__init__

    def init(self, *args, **kwargs):
        count[0] += 1
        original(self, *args, **kwargs)

    ir.Var.__init__ = init
    try:
        yield count
    finally:
        ir.Var.__init__ = original


def _build():
    """A caller with two inlined callees of several blocks each (branches and a loop)."""

    @numba.njit(inline="always")
    def leaf(a, n):
        s = 0.0
        for i in range(n):
            if i % 3 == 0:
                s += a * i
            elif i % 3 == 1:
                s -= a / (i + 1.0)
            else:
                s *= 0.5
        return s

    @numba.njit(inline="always")
    def middle(a, n):
        t = leaf(a, n)
        if t > 0.0:
            t += leaf(-a, n + 1)
        else:
            t -= leaf(a * 2.0, n + 2)
        return t

    @numba.njit
    def caller(a, n):
        return middle(a, n) + middle(a + 1.0, n)

    return caller


def test_the_workaround_is_installed_on_the_pinned_numba():
    assert numba.__version__ == "0.68.1"  # pyproject.toml pins it; re-check the hooks on upgrade
    assert inline_scope.installed()
    assert inline_scope._numba_inline_ir.__qualname__ == "InlineWorker.inline_ir"


def test_same_results_with_and_without_the_workaround():
    with numba_own_copy():
        assert not inline_scope.installed()
        expected = [_build()(a, n) for a, n in ((0.3, 7), (-1.2, 11), (2.0, 0))]
    assert inline_scope.installed()
    got = [_build()(a, n) for a, n in ((0.3, 7), (-1.2, 11), (2.0, 0))]
    assert got == expected  # bit for bit


def test_one_scope_copy_per_ir_copy_instead_of_one_per_block():
    with numba_own_copy(), counting_variables() as numba_count:
        _build()(0.3, 7)
    with counting_variables() as shared_count:
        _build()(0.3, 7)
    # numba copies the scope, every variable of the callee, once per block of every inlined
    # callee (leaf has about ten blocks, inlined six times with middle's); shared, once per
    # copy of the callee's IR
    assert shared_count[0] < numba_count[0] / 2, (shared_count[0], numba_count[0])


def test_outside_the_inliner_a_scope_is_deep_copied_as_before():
    import copy

    scope = ir.Scope(None, ir.Loc("f.py", 1))
    var = scope.define("x", ir.Loc("f.py", 2))
    clone = copy.deepcopy(scope)
    assert clone is not scope and clone.localvars.get("x") is not var
    assert clone.localvars.get("x").scope is clone
    assert copy.deepcopy(scope) is not clone  # no sharing between separate copies


@pytest.mark.parametrize("value", ["numba"])
def test_the_environment_switch_leaves_numba_alone(monkeypatch, value):
    with numba_own_copy():
        monkeypatch.setenv("DVPP_NUMBA_SCOPE_COPY", value)
        inline_scope.install()
        assert not inline_scope.installed()
        monkeypatch.delenv("DVPP_NUMBA_SCOPE_COPY")
    assert inline_scope.installed()

"""One copy of an inlined function's variable scope per inlining, not one per block (numba#8989).

numba's untyped inliner (``InlineWorker.inline_ir``, numba 0.68.1) copies the callee's IR
block by block, each block with ``copy.deepcopy`` and a memo of its own. Every block refers to
the function's one ``ir.Scope``, which holds every variable of the function, so each block's
copy deep-copies the whole scope again: the work grows with blocks x variables, and the
inliner does it twice per call site (a working copy and an unmutated one). The copies are
equal, and the inliner keeps only the first (``_get_all_scopes``, which then asserts a single
scope). On dvpp's cold demo path that was 2.4 million variable copies (cProfile), most of
them for the hull loop inlined into ``loads_kernel``, whose compile took 11.5 s of CPU instead
of 6.1 s with this module; the whole cold path 15 % more (issue 18; docs/performance.md,
"Compile time is part of the user's time"). numba's own fix of the variables' locations
(numba#9245) did not touch the scope, and numba#8989 is still open.

:func:`install` makes the copies of one inlining share one deep copy of each scope: during an
``inline_ir`` call, the first deep copy of a scope is made as ``copy.deepcopy`` would make it
and every later block of that call gets that same copy. The IR that results is the one numba
builds (one scope, the same variables and statements; tested on the demo's trajectories bit
for bit), built once per scope instead of once per block. Outside ``inline_ir`` a scope is
deep-copied exactly as before. ``DVPP_NUMBA_SCOPE_COPY=numba`` leaves numba untouched (to
compare, or should a numba upgrade change the inliner: ``tests/unit/test_inline_scope.py``
checks the hooks this relies on against the pinned version).

Only the standard library and numba are used (the core's import contract).
"""

import copy
import os
import threading

from numba.core import ir
from numba.core.inline_closurecall import InlineWorker

_local = threading.local()
_numba_inline_ir = InlineWorker.inline_ir


def _inline_ir(self, *args, **kwargs):
    """numba's ``InlineWorker.inline_ir`` with one shared copy per scope during the call."""
    outer = getattr(_local, "scopes", None)
    _local.scopes = {}
    try:
        return _numba_inline_ir(self, *args, **kwargs)
    finally:
        _local.scopes = outer


def _scope_deepcopy(self, memo):
    """``copy.deepcopy`` of an ``ir.Scope`` (what it does for a plain object: a new instance,
    registered in the memo, with its ``__dict__`` deep-copied), made once per inlining."""
    shared = getattr(_local, "scopes", None)
    if shared is not None and id(self) in shared:
        return shared[id(self)][1]
    new = ir.Scope.__new__(ir.Scope)
    memo[id(self)] = new
    new.__dict__.update(copy.deepcopy(self.__dict__, memo))
    if shared is not None:
        shared[id(self)] = (self, new)  # the original is kept so that its id is not reused
    return new


def installed():
    """True if the shared scope copy is in place."""
    return InlineWorker.inline_ir is _inline_ir and ir.Scope.__dict__.get(
        "__deepcopy__") is _scope_deepcopy


def install():
    """Put the shared scope copy in place (idempotent) unless ``DVPP_NUMBA_SCOPE_COPY=numba``
    or numba's ``ir.Scope`` defines its own ``__deepcopy__`` (then numba's is kept)."""
    if os.environ.get("DVPP_NUMBA_SCOPE_COPY") == "numba" or installed():
        return
    if "__deepcopy__" in ir.Scope.__dict__:
        return
    InlineWorker.inline_ir = _inline_ir
    ir.Scope.__deepcopy__ = _scope_deepcopy

"""Compilation options of the time-loop kernels.

``hot_kernel`` compiles a function that the time loop or the equilibrium solver calls very
many times: cached on disk, numpy's floating-point error model (a division by
zero gives inf or NaN, which the events then catch, instead of raising) and **no reference
counting** (numba's ``_nrt=False``).

Why no reference counting: numba's runtime increments and decrements an atomic reference count
every time an array is bound to a new variable, which happens for every array taken from the
Model and Scratch tuples and for every array argument of an inlined kernel. In the loads
evaluation those atomic operations cost about as much as the physics (measured: 3.2 us against
1.95 us per state derivative, docs/performance.md). The kernels compiled this way never allocate
and never keep an array beyond the call; every array they touch is owned by the Python caller,
which keeps it alive for the duration of the call, so the counts are not needed. A kernel
compiled with ``hot_kernel`` that tried to allocate (``np.empty``, ``x.copy()``) would fail
to compile, which keeps the rule enforced.

Functions inlined into a hot kernel (``inline="always"``) are lowered with the caller's options
and need no decoration of their own beyond ``njit``. A function a hot kernel *calls* without
inlining must be a hot kernel itself: numba reuses a compiled version by signature, so a plain
``njit`` callee first compiled from Python would keep its reference counts.
"""

from numba import njit, types
from numba.extending import intrinsic

from .inline_scope import install as _install_inline_scope

_install_inline_scope()  # before any kernel compiles: numba#8989 (dvpp.core.inline_scope)

HOT_KERNEL_OPTIONS = {"cache": True, "error_model": "numpy", "_nrt": False}


def hot_kernel(fn=None, *, inline=False, fastmath=False, python=True):
    """Decorator: ``njit`` with :data:`HOT_KERNEL_OPTIONS` (``inline=True`` inlines it;
    ``fastmath``, numba's option, a set of LLVM fast-math flags, for loops whose sums may be
    reassociated: dvpp.core.waves, "Component loops"; ``python=False`` for a kernel only
    compiled code calls: numba then builds no CPython wrapper for it, the unboxing of every
    argument from Python objects, which for the loads' Model and Scratch tuples is a third of
    the kernel's machine code; calling it from Python fails)."""
    options = dict(HOT_KERNEL_OPTIONS, inline="always" if inline else "never",
                   fastmath=fastmath)
    if not python:
        options["no_cpython_wrapper"] = True

    def wrap(f):
        return njit(**options)(f)

    return wrap(fn) if fn is not None else wrap


@intrinsic
def runtime_value(typingctx, value):
    """``value`` typed as a plain run-time value, never as a literal.

    numba types a constant argument (``total_loads(..., True, ...)``) as a literal
    (``Literal[bool](True)``) and compiles the callee once per literal value. For
    ``total_loads``, two to three minutes of compilation each, that doubled the cold start
    (docs/performance.md, "Cold compile"); callers in compiled code pass their flags through
    this, so that every caller shares one compiled version. The branch it keeps costs nothing
    measurable."""
    plain = types.unliteral(value)

    def codegen(context, builder, signature, args):
        return context.cast(builder, args[0], signature.args[0], plain)

    return plain(value), codegen

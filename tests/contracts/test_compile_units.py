"""The core's compile units stay small: the one-level inlining rule, enforced on the sources.

numba's untyped inliner copies a callee's IR at every call site, so nested ``inline="always"``
functions grow a compile unit's IR (and its compile time) with the product of their sizes
(numba#8989, #9204; docs/performance.md, "Cold compile"). The rule of DESIGN.md: inline only the
per-element bodies, the tuple glue and small leaves; everything else is a called kernel. This
test measures, from the sources of dvpp.core, each compile unit (a jitted function that is
not inlined) as numba expands it: its own AST nodes plus, at every call site, the expanded
size of each inlined callee. It fails when a unit or an inlined function grows past the bounds
below: a kernel that has grown that much should be split into called kernels.

The bounds were set at the change that introduced the rule, about 20 % above the largest
unit and inlined function then (lifting_lines 7019, with the lattice lifting_line_forces 5409
inlined, and loads_kernel 6280 AST nodes). The lattice was a called kernel for a while (its
inlined IR cost more compile time than its calls cost at run time, until dvpp.core.inline_scope
made the inliner copy a scope once per inlining); it is inlined again. Where a call costs more
than the work (a call per
element or per appendage passes its arrays flattened: it was measured to cost as much as the
lattice), the body is inlined and the unit grows; the bounds say how far.
"""

import ast
from pathlib import Path

CORE = Path(__file__).resolve().parents[2] / "src" / "dvpp" / "core"
#: largest expanded size of a compile unit [AST nodes]
MAX_UNIT = 8500
#: largest expanded size of an inlined function [AST nodes]
MAX_INLINED = 6500
#: inlined functions up to this expanded size are "small leaves" and do not count in the depth
SMALL_LEAF = 300
#: deepest chain of larger inlined calls inside a unit: the integrator's glue is
#: entry -> integrate_steps -> rk4_step -> state_derivative -> constrained_accelerations
MAX_DEPTH = 4


def _core_functions():
    funcs = {}
    for path in sorted(CORE.glob("*.py")):
        for node in ast.parse(path.read_text()).body:
            if not isinstance(node, ast.FunctionDef):
                continue
            deco = [ast.unparse(d) for d in node.decorator_list]
            if not any(("njit" in d) or ("hot_kernel" in d) or ("component_loop" in d)
                       for d in deco):
                continue
            calls = [n.func.id for n in ast.walk(node)
                     if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
            funcs[node.name] = {
                "file": path.name,
                "inline": any("always" in d or "inline=True" in d for d in deco),
                "calls": calls,
                "size": sum(1 for _ in ast.walk(node)),
            }
    for f in funcs.values():
        f["calls"] = [c for c in f["calls"] if c in funcs]
    return funcs


FUNCS = _core_functions()


def _expanded(name, seen=()):
    f = FUNCS[name]
    return f["size"] + sum(_expanded(c, seen + (name,)) for c in f["calls"]
                           if FUNCS[c]["inline"] and c not in seen)


def _depth(name, seen=()):
    return max([1 + _depth(c, seen + (name,)) for c in FUNCS[name]["calls"]
                if FUNCS[c]["inline"] and c not in seen and _expanded(c) > SMALL_LEAF] or [0])


def test_the_core_has_compile_units():
    units = [n for n, f in FUNCS.items() if not f["inline"]]
    assert {"loads_kernel", "entry", "all_appendage_loads", "lifting_lines",
            "strip_appendage_loads", "all_sail_loads", "hull_planing"} <= set(units)


def test_every_compile_unit_is_bounded():
    too_big = {n: _expanded(n) for n, f in FUNCS.items()
               if not f["inline"] and _expanded(n) > MAX_UNIT}
    assert not too_big, f"compile units over {MAX_UNIT} expanded AST nodes: {too_big}"


def test_every_inlined_function_is_bounded():
    too_big = {n: _expanded(n) for n, f in FUNCS.items()
               if f["inline"] and _expanded(n) > MAX_INLINED}
    assert not too_big, f"inlined functions over {MAX_INLINED} expanded AST nodes: {too_big}"


def test_inlining_is_shallow():
    deep = {n: _depth(n) for n, f in FUNCS.items() if not f["inline"] and _depth(n) > MAX_DEPTH}
    assert not deep, f"units inlining deeper than {MAX_DEPTH} levels: {deep}"

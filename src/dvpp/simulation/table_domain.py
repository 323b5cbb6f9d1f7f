"""The domains of the response-surface tables of a built model (dvpp.core.table): the trim
inside every table's domain (else one line naming the file and the axis), and the counters of
evaluations outside it, per element and axis, for summary.json and the warnings.

Counts are per loads evaluation (dvpp.core.table counts each); a fixed-step RK4 run makes
four per time step, so ``time_steps`` is the evaluations divided by 4, rounded up.
"""

import math

import numpy as np

from dvpp.core import layout as L
from dvpp.core.loads import loads
from dvpp.elements.registry import KINDS


class TableDomainError(ValueError):
    """A table whose domain does not contain the boat's trim (one line)."""


def table_axes(built):
    """[(element name, table file name, [axis names], [(lo, hi)])] in the order of
    ``model.tab_par``."""
    out = []
    names = built.element_names
    for row in built.model.tab_par:
        e = int(row[L.TP_ELEM])
        kind = built.elements.kinds[e]
        cfg = _config(built, kind, int(row[L.TP_ROW]))
        tab = cfg.response_table
        out.append((names[e], str(cfg.table).rsplit("/", 1)[-1], tab.axis_names,
                    list(tab.domain().values())))
    return out


def _config(built, kind, row):
    """The config of row ``row`` of kind ``kind`` (its list in the boat, the sails the set's)."""
    sails = built.boat.sails_in_set(built.scenario.sail_set)
    lists = {k.name: (sails if "apparent_wind" in k.roles else getattr(built.boat, k.config_key))
             for k in KINDS}
    return lists[kind][row]


def check_trim_in_domain(built, state, controls):
    """Raise :class:`TableDomainError` when the inputs of a table at the trim (``state``,
    ``controls``) lie outside its domain, whatever its out-of-domain policy."""
    if built.model.table_model is None:
        return
    scr = built.scratch()
    loads(0.0, np.asarray(state, float)[:L.N_STATE], np.asarray(controls, float), built.model,
          scr, False, np.zeros(6))
    for t, (element, fname, axes, domain) in enumerate(table_axes(built)):
        for k, axis in enumerate(axes):
            if scr.tab_oob[t, k] > 0:
                lo, hi = domain[k]
                raise TableDomainError(
                    f"{fname}: the domain of element '{element}' does not contain the trim: "
                    f"axis '{axis}' = {scr.tab_qlog[t, k]:.6g} (SI), domain [{lo:.6g}, "
                    f"{hi:.6g}]")


def out_of_domain_report(built, oob):
    """{element: {axis: {'evaluations': n, 'time_steps': ceil(n / 4)}}} of the non-zero
    counters ``oob`` (Scratch.tab_oob), and one warning line per element and axis; (None, [])
    for a model without tables."""
    report, warnings = {}, []
    if built.model.table_model is None:
        return None, warnings
    for t, (element, fname, axes, domain) in enumerate(table_axes(built)):
        for k, axis in enumerate(axes):
            n = int(oob[t, k])
            if n == 0:
                continue
            steps = int(math.ceil(n / 4))
            report.setdefault(element, {})[axis] = {"evaluations": n, "time_steps": steps}
            lo, hi = domain[k]
            warnings.append(f"{fname}: element '{element}' spent about {steps} time steps "
                            f"({n} load evaluations) outside the table's '{axis}' domain "
                            f"[{lo:.6g}, {hi:.6g}] (SI)")
    return report, warnings


def calm_water_warnings(built):
    """One warning per hull or appendage on a table in a run with waves: a table element does
    not see the sea (docs/surfaces.md §11), so its loads are those of calm water at the calm
    surface's immersion; [] in calm water or without such elements. A sail's table is not
    concerned (the wind is the same)."""
    if built.model.wave is None or built.model.table_model is None:
        return []
    return [f"{fname}: element '{element}' is on a table, which does not see the waves: its "
            f"loads are calm water's (docs/surfaces.md §11)"
            for element, fname, axes, _ in table_axes(built)
            if built.elements.kinds[built.element_names.index(element)] != "sail"]

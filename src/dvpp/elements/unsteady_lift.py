"""Which lifting surfaces carry a circulation lag (dvpp.core.unsteady_lift), and their chords.

Every panel of every appendage (an L-foil's shaft and tip, a rudder's blade and elevator, a
board's blade) is one lifting surface with its own two lag states: the panels of one appendage
have different chords and meet the flow at different angles, but their strips share one lag
(the lag's time scale 2U/c uses the panel's mean aerodynamic chord, int c^2 ds / int c ds, the
chord-weighted chord). A per-strip lag would multiply the states by the strip
count (8-16 per panel) for a time-scale difference of the order of the taper.

The table returned here is what the loads loop needs to plug the lag in (docs/models.md §12.1):
for surface j, states x[n_body + 2j] and x[n_body + 2j + 1], driven by the panel's quasi-steady
angle alpha_qs (the lift-weighted mean of its strips' angles: the system is linear, so this is
the exact input for the panel's total circulatory lift). Every strip of the panel then gets the
same correction dalpha = lag_deficit(x1, x2, alpha_qs) = alpha_eff - alpha_qs added to its own
angle in the circulatory lift (a correction rather than a ratio alpha_eff / alpha_qs, which
would be singular for a panel at zero mean angle).
"""

from dataclasses import dataclass

import numpy as np

from dvpp.core.unsteady_lift import N_LAG_STATES
from dvpp.elements.appendage import panels


@dataclass(frozen=True)
class LagSurface:
    """One lifting surface with a circulation lag."""

    appendage: str  # appendage name
    panel: int  # panel index within the appendage (0: shaft/blade, 1: tip/elevator)
    chord: float  # mean aerodynamic chord [m] (time scale 2U/c)
    strip0: int  # first strip of the panel in the appendage's strip table
    n_strips: int
    state0: int  # first lag state, counted from the start of the lag block


def mean_aerodynamic_chord(panel):
    """int c^2 ds / int c ds [m] of a linearly tapered panel: 2/3 (cr^2 + cr ct + ct^2) / (cr + ct)."""
    cr, ct = panel.chord_root, panel.chord_tip
    return 2.0 / 3.0 * (cr * cr + cr * ct + ct * ct) / (cr + ct)


def lag_surfaces(appendages):
    """The lagged surfaces of a list of validated appendage configs, in packing order."""
    out = []
    for app in appendages:
        strip0 = 0
        for j, panel in enumerate(panels(app)):
            out.append(LagSurface(app.name, j, mean_aerodynamic_chord(panel), strip0,
                                  panel.n_strips, N_LAG_STATES * len(out)))
            strip0 += panel.n_strips
    return out


def lag_chords(appendages):
    """The chords [m] of :func:`lag_surfaces` as a float64 array (the kernel's parameter block)."""
    return np.array([s.chord for s in lag_surfaces(appendages)], dtype=float)


def lag_table(appendages, app_strip0, n_body_states):
    """The kernel's parameter block ``model.lag_par`` (n_surfaces, layout.N_LAG_PAR).

    ``app_strip0[k]`` is the first strip of appendage k in the model's strip table and
    ``n_body_states`` the index of the first internal state (layout.N_STATE).
    """
    from dvpp.core import layout as L

    index = {app.name: k for k, app in enumerate(appendages)}
    surfaces = lag_surfaces(appendages)
    par = np.zeros((len(surfaces), L.N_LAG_PAR))
    for j, s in enumerate(surfaces):
        k = index[s.appendage]
        par[j, L.LG_APP] = k
        par[j, L.LG_STRIP0] = app_strip0[k] + s.strip0
        par[j, L.LG_NSTRIP] = s.n_strips
        par[j, L.LG_CHORD] = s.chord
        par[j, L.LG_STATE] = n_body_states + s.state0
    return par


def lag_state_names(appendages):
    """'appendage.panelJ' of every lagged surface, in state order."""
    return [f"{s.appendage}.panel{s.panel}" for s in lag_surfaces(appendages)]

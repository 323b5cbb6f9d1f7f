"""Sails and windage -> packed rows and coefficient tables for dvpp.core.sail."""

import numpy as np

from dvpp.core.layout import (KIND_SAIL, KIND_WINDAGE, N_SAIL_PAR, SL_AREA, SL_CDA, SL_CFLAT,
                              SL_CREEF, SL_FRAC, SL_HEFF, SL_KIND, SL_NTAB, SL_X, SL_ZFOOT)


def pack_sail(sail, cg_design, controls):
    """Parameter row and (awa [rad], cl, cd) table of a validated sail.

    ``controls`` maps 'flat' and 'reef' to control channel indices.
    """
    table = sail.coefficient_table
    if table is None:  # a sail on a table (dvpp.elements.table): no lift/drag table
        table = type("NoCoefficients", (), {"awa": [0.0, np.pi], "cl": [0.0, 0.0],
                                            "cd": [0.0, 0.0]})
    row = np.zeros(N_SAIL_PAR)
    row[SL_X:SL_X + 3] = np.asarray(sail.ce, dtype=float) - cg_design
    row[SL_AREA] = sail.area
    row[SL_HEFF] = sail.effective_height
    row[SL_FRAC] = sail.fractionality
    row[SL_CFLAT] = controls["flat"]
    row[SL_CREEF] = controls["reef"]
    row[SL_NTAB] = len(table.awa)
    row[SL_KIND] = KIND_SAIL
    row[SL_ZFOOT] = -cg_design[2]  # design waterline in Rb
    return row, (np.asarray(table.awa), np.asarray(table.cl), np.asarray(table.cd))


def pack_windage(item, cg_design):
    """Parameter row of a windage element (drag area Cd*A at a point)."""
    row = np.zeros(N_SAIL_PAR)
    row[SL_X:SL_X + 3] = np.asarray(item.position, dtype=float) - cg_design
    row[SL_AREA] = item.area
    row[SL_CDA] = item.cd * item.area
    row[SL_CFLAT] = -1
    row[SL_CREEF] = -1
    row[SL_NTAB] = 0
    row[SL_KIND] = KIND_WINDAGE
    row[SL_ZFOOT] = -cg_design[2]
    return row


def sail_controls(sail):
    """Run-time controls of a sail and their defaults."""
    return {"flat": sail.flat, "reef": sail.reef}

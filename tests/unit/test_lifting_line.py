"""Unit checks of the coupled lifting line (dvpp.preprocess.lifting_line, dvpp.core.lifting_line).

Synthetic strip tables (a straight wing along yb, chord aft, normal up, or a vertical panel
below a plane) are fed to the influence-matrix builder directly; the run-time laws of the image
factor and of the tip near the surface are called as compiled functions.
"""

import math

import numpy as np
import pytest

from dvpp.config.schema import AppendageConfig
from dvpp.core.layout import (N_STRIP_PAR, S_ALONG, S_AREA, S_CHORD, S_CX, S_DS, S_NY, S_SZ,
                              S_Z)
from dvpp.core.lifting_line import (F_HI, F_LO, image_factor, surface_image_factor,
                                    tip_surface_factor)
from dvpp.elements.appendage import helmbold_slope
from dvpp.preprocess.lifting_line import (K_NODES, circulation_matrix, circulation_table,
                                          start_nodes)
from dvpp.preprocess.lifting_line import straight_wing as wing

#: the table's nodes a strip by default (dvpp.config.schema.AppendageConfig)
NODES_PER_STRIP = AppendageConfig.model_fields["immersion_nodes_per_strip"].default


def vertical_panel(span, chord, n, z_root=0.0):
    """Strip rows of a board hanging from z_root down to z_root - span (normal +yb)."""
    edges = np.linspace(0.0, span, n + 1)
    centres = 0.5 * (edges[1:] + edges[:-1])
    rows = np.zeros((n, N_STRIP_PAR))
    rows[:, S_Z] = z_root - centres
    rows[:, S_CX] = -1.0
    rows[:, S_NY] = 1.0
    rows[:, S_SZ] = -1.0
    rows[:, S_DS] = np.diff(edges)
    rows[:, S_CHORD] = chord
    rows[:, S_AREA] = rows[:, S_DS] * chord
    rows[:, S_ALONG] = centres
    return rows


def wing_slope(rows, a0):
    """Lift slope [1/rad]: C_L = 2 sum(Gamma ds) / (U S) for vn = U alpha on every strip."""
    gamma = circulation_matrix(rows, a0) @ np.ones(len(rows))  # U alpha = 1
    return 2.0 * np.sum(gamma * rows[:, S_DS]) / np.sum(rows[:, S_AREA])


@pytest.mark.parametrize("a0", [6.0, 2.0 * math.pi, 5.0])
def test_two_dimensional_limit_recovers_the_section_slope(a0):
    """Aspect ratio 10^4: the lattice with its control point (a0/2pi) c/2 behind the bound vortex
    gives the finite-span slope of Helmbold's equation (a0 (1 - a0/(pi A)) to first order) within
    0.05 %, i.e. a0 itself within 0.1 %. With the classical 3/4-chord point and a0 = 6 it would
    be 4.7 % high."""
    rows = wing(1.0, 1e-4, 200)
    slope = wing_slope(rows, a0)
    assert slope == pytest.approx(helmbold_slope(a0, 1e4), rel=5e-4)
    assert slope == pytest.approx(a0, rel=1e-3)


@pytest.mark.parametrize("k", [1.0, -1.0])
def test_image_equals_the_mirrored_wing(k):
    """A vertical panel below the plane through its root with the image factor k = +1 (wall)
    is the lower half of a wing of doubled span loaded symmetrically; with k = -1 (negative
    image) the half of one loaded antisymmetrically (the circulation vanishes at the plane).
    The horseshoes of the mirrored half are the images, so both agree to round-off."""
    span, chord, n = 2.0, 0.5, 10
    half = vertical_panel(span, chord, n)
    gamma_half = circulation_matrix(half, 6.0, np.zeros(3), k) @ np.ones(n)
    upper = vertical_panel(span, chord, n)
    upper[:, S_Z] *= -1.0
    upper[:, S_SZ] = 1.0
    full = np.vstack([half, upper])
    vn = np.concatenate([np.ones(n), k * np.ones(n)])
    gamma_full = circulation_matrix(full, 6.0) @ vn
    assert np.allclose(gamma_half, gamma_full[:n], rtol=1e-10, atol=1e-13)
    if k < 0:
        assert abs(gamma_half[0]) < 0.5 * gamma_half[n // 2]  # unloaded at the surface


def test_table_nodes_and_dry_strips():
    """Nodes at the first-panel strip edges and NODES_PER_STRIP - 1 more inside each strip;
    at a node in strip i the strips before it are dry (zero rows and columns), strip i is cut
    (its row carries the wet part's circulation) and the others carry the K of the wet part."""
    m = NODES_PER_STRIP
    rows = vertical_panel(3.0, 0.6, 6)
    nodes, table = circulation_table(rows, 6.0, 3.0, m)
    assert np.allclose(nodes, np.linspace(0.0, 3.0, 6 * m + 1))
    assert np.allclose(start_nodes(rows, 3.0, m), nodes)
    assert table.shape == (6 * m + 1, K_NODES.size, 2, 6, 6)
    for j in range(6 * m + 1):
        kk = table[j, 0, 0]
        dry = j // m
        assert np.all(kk[:dry] == 0.0) and np.all(kk[:, :dry] == 0.0)
        if j < 6 * m:
            assert np.all(np.diag(kk)[dry:] > 0.0)
    assert np.all(table[-1] == 0.0)  # the whole panel dry
    # one node a strip: the strip-edge table, whose nodes are every m-th node of the finer one
    edges, coarse = circulation_table(rows, 6.0, 3.0, 1)
    assert np.array_equal(edges, nodes[::m]) and np.array_equal(coarse, table[::m])


def test_cut_strip_remeshed_lift_falls_smoothly_to_dry():
    """Negative image (k = -1), uniform normal velocity: the total circulation sum_i Gamma_i
    ds_i (the lift over rho q) falls monotonically from the fully wet panel to zero as the
    wetted start moves down the panel, with no jump at the strip edges (a cut strip is
    re-meshed over its wet part, so at its inner edge it is the whole strip's lattice); and
    inside a strip it is not linear in s_start, as the lattice's is not: the lift of a wet
    span b under the negative image goes roughly as b^2 near the surface (slender wing)."""
    m = NODES_PER_STRIP
    rows = vertical_panel(3.0, 0.6, 6)
    nodes, table = circulation_table(rows, 6.0, 3.0, m)
    lift = np.array([rows[:, S_DS] @ (table[j, 0, 0] @ np.ones(6)) for j in range(nodes.size)])
    assert np.all(np.diff(lift) < 0.0) and lift[-1] == 0.0
    steps = -np.diff(lift)
    assert steps.max() < 2.5 * np.median(steps)  # no step at a strip edge
    last = lift[-m - 1:]  # across the last wet strip: convex, not a straight line
    assert np.all(np.diff(last, 2) > 0.0)


def test_surface_image_factor_limits_and_smoothness():
    """Rigid wall (+1) below F_LO, negative image (-1) above F_HI, monotonic and C1 between."""
    assert surface_image_factor(0.0) == 1.0
    assert surface_image_factor(F_LO) == 1.0
    assert surface_image_factor(F_HI) == -1.0
    assert surface_image_factor(10.0) == -1.0
    f = np.linspace(F_LO, F_HI, 401)
    k = np.array([surface_image_factor(v) for v in f])
    assert np.all(np.diff(k) <= 0.0)
    slope = np.diff(k) / np.diff(f)
    assert abs(slope[0]) < 0.02 and abs(slope[-1]) < 0.02  # zero slope at both ends
    # a hull exit one root chord deep is a wall, at the surface the free-surface law holds
    assert image_factor(0, 5.0, 1.0, 1.0) == 1.0
    assert image_factor(0, 5.0, 0.0, 1.0) == -1.0
    assert image_factor(0, 5.0, 0.5, 1.0) == pytest.approx(0.0)
    assert (image_factor(1, 0.1, 1.0, 1.0), image_factor(2, 9.0, 0.0, 1.0),
            image_factor(3, 9.0, 0.0, 1.0)) == (-1.0, 1.0, 0.0)


def test_tip_surface_factor_is_the_high_froude_two_dimensional_ratio():
    """A horizontal strip (weight 1) at high Froude number with no image in K: the lift ratio of
    a 2-D foil and its negative image, (1 + 16 (h/c)^2) / (2 + 16 (h/c)^2) (Faltinsen 2005,
    ch. 6): 1/2 at the surface, 5/6 at h = c/2, -> 1 deep. No correction when K already holds
    the negative image (k = -1), none for a vertical strip (weight 0)."""
    g, c, speed = 9.81, 0.5, 40.0  # depth Froude number > F_HI at every depth here
    for h in (0.0, 0.25, 0.5, 1.0, 3.0):
        x = h / c
        expected = (1.0 + 16.0 * x * x) / (2.0 + 16.0 * x * x)
        assert tip_surface_factor(0.0, h, c, speed, g, 1.0) == pytest.approx(expected, rel=1e-12)
        assert tip_surface_factor(-1.0, h, c, speed, g, 1.0) == pytest.approx(1.0, rel=1e-12)
        assert tip_surface_factor(0.0, h, c, speed, g, 0.0) == 1.0


def test_config_keys_default_and_reject_unknown_values(box_boat):
    """``model`` defaults to lifting_line and ``free_surface`` to auto; a wrong value is one
    line naming the key path and the allowed values."""
    from dvpp.config.errors import ConfigError

    board = {"name": "board", "kind": "board", "root": ["5 m", "0 m", "0 m"],
             "blade": {"span": "1 m", "chord_root": "0.3 m", "chord_tip": "0.3 m"}}
    boat = box_boat(appendages=[board])
    assert (boat.appendages[0].model, boat.appendages[0].free_surface) == ("lifting_line",
                                                                           "auto")
    with pytest.raises(ConfigError) as err:
        box_boat(appendages=[dict(board, model="panel", free_surface="mirror")])
    lines = err.value.lines
    assert len(lines) == 2
    assert any("appendages[0].model" in ln and "lifting_line" in ln and "strip" in ln
               for ln in lines)
    assert any("appendages[0].free_surface" in ln and "negative" in ln for ln in lines)

"""The four PNG figures of a polar (dvpp.polar.dataset), matplotlib with the Agg backend.

``write_polar_plots(ds, prefix)`` writes, beside a polar file ``<stem>.<ext>``
(``prefix = <dir>/<stem>``):

* ``<stem>_polar.png``: boat speed against TWA (course angle), one curve per TWS, on a half
  polar diagram; invalid points are gaps, never joined;
* ``<stem>_vmg.png``: best VMG up- and downwind against TWS, and the TWA at which each is
  reached;
* ``<stem>_sails.png``: the sail crossover chart, which sail set is fastest at each (TWS, TWA);
* ``<stem>_branches.png``: the branch regions (displacement, hybrid, flying) over TWS x TWA,
  points unstable with fixed controls hatched with a dot.

Invalid points are left blank (white) in the two charts.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["write_polar_plots", "PLOT_NAMES"]

PLOT_NAMES = ("polar", "vmg", "sails", "branches")
BRANCH_ORDER = ("displacement", "hybrid", "flying")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _title(ds, what):
    return f"{ds.attrs.get('boat', 'polar')}: {what} (rule {ds.attrs.get('rule', '?')})"


def _polar_plot(ds, path, plt):
    fig = plt.figure(figsize=(7.5, 8.0))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    ax.set_thetamin(0)
    ax.set_thetamax(180)
    twa = np.radians(ds["twa_deg"].values)
    cmap = plt.get_cmap("viridis")
    tws = ds["tws_kn"].values
    for i, t in enumerate(tws):
        v = np.where(ds["valid"].values[i], ds["boat_speed_kn"].values[i], np.nan)
        ax.plot(twa, v, "-", color=cmap(i / max(len(tws) - 1, 1)), lw=1.4, label=f"{t:g} kn")
    ax.set_title(_title(ds, "boat speed [kn] against TWA (course)"), fontsize=10)
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=7, title="TWS")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def _vmg_plot(ds, path, plt):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 6.5), sharex=True)
    tws = ds["tws_kn"].values
    a1.plot(tws, ds["best_vmg_upwind_vmg_kn"].values, "o-", label="upwind")
    a1.plot(tws, -ds["best_vmg_downwind_vmg_kn"].values, "s-", label="downwind (|VMG|)")
    a1.set_ylabel("best VMG [kn]")
    a1.legend()
    a1.grid(alpha=0.3)
    a2.plot(tws, ds["best_vmg_upwind_twa_deg"].values, "o-", label="upwind")
    a2.plot(tws, ds["best_vmg_downwind_twa_deg"].values, "s-", label="downwind")
    a2.set_ylabel("TWA of the best VMG [deg]")
    a2.set_xlabel("TWS [kn]")
    a2.grid(alpha=0.3)
    a1.set_title(_title(ds, "best VMG"), fontsize=10)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def _category_chart(ds, var, order, path, plt, what, mark_unstable=False):
    vals = ds[var].values
    names = list(order) + sorted({str(v) for v in vals.ravel() if v and v not in order})
    names = [n for n in names if (vals == n).any()] or ["(none)"]
    code = np.full(vals.shape, np.nan)
    for k, n in enumerate(names):
        code[vals == n] = k
    fig, ax = plt.subplots(figsize=(8.0, 4.8))
    from matplotlib.colors import ListedColormap

    palette = plt.get_cmap("tab10").colors
    cmap = ListedColormap([palette[k % len(palette)] for k in range(max(len(names), 1))])
    twa, tws = ds["twa_deg"].values, ds["tws_kn"].values
    mesh = ax.pcolormesh(_edges(twa), _edges(tws), np.ma.masked_invalid(code), cmap=cmap,
                         vmin=-0.5, vmax=len(names) - 0.5, shading="flat")
    cb = fig.colorbar(mesh, ax=ax, ticks=range(len(names)))
    cb.ax.set_yticklabels(names)
    if mark_unstable:
        ii, jj = np.nonzero(ds["stable_fixed_controls"].values == 0)
        if ii.size:
            ax.plot(twa[jj], tws[ii], "k.", ms=3, label="unstable with fixed controls")
            ax.legend(loc="upper left", fontsize=7)
    ax.set_xlabel("TWA (course) [deg]")
    ax.set_ylabel("TWS [kn]")
    ax.set_title(_title(ds, what) + "; blank: no valid state", fontsize=10)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def _edges(c):
    c = np.asarray(c, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


def write_polar_plots(ds, prefix):
    """Write the four figures (module docstring) as ``<prefix>_<name>.png``; their paths."""
    plt = _plt()
    prefix = Path(prefix)
    paths = [prefix.parent / f"{prefix.name}_{n}.png" for n in PLOT_NAMES]
    _polar_plot(ds, paths[0], plt)
    _vmg_plot(ds, paths[1], plt)
    _category_chart(ds, "sail_set", (), paths[2], plt, "fastest sail set (crossover chart)")
    _category_chart(ds, "branch", BRANCH_ORDER, paths[3], plt, "branch regions",
                    mark_unstable=True)
    return paths

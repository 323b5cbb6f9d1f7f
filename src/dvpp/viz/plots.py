"""Time-series plots of a simulation result (PNG), in the designer's units."""

import math

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KN = 1852.0 / 3600.0
DEG = 180.0 / math.pi

PANELS = [
    ("motions", [("boat_speed", KN, "boat speed [kn]", False), ("heel", 1 / DEG, "heel [deg]", False),
                 ("trim", 1 / DEG, "trim [deg]", False), ("leeway", 1 / DEG, "leeway [deg]", False),
                 ("ride_height", 1.0, "ride height [m]", False), ("z0", 1.0, "heave z0 [m]", False)]),
    ("wind", [("awa", 1 / DEG, "AWA [deg]", False), ("aws", KN, "AWS [kn]", False)]),
]


def plot_motions(ds, path, title=None):
    """Boat speed, heel, trim, leeway, ride height, heave and apparent wind vs time."""
    names = [v for _, group in PANELS for v in group if v[0] in ds]
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 1.7 * len(names)), sharex=True)
    t = ds["time"].values
    for ax, (var, scale, label, _) in zip(axes, names):
        ax.plot(t, ds[var].values / scale, lw=1.0)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title or ds.attrs.get("title", ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_element_loads(ds, path):
    """Vertical and side force of every element vs time [kN]."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = ds["time"].values
    for e, name in enumerate(ds["element"].values):
        fz = ds["element_force"].values[:, e, 2] / 1e3
        fy = ds["element_force"].values[:, e, 1] / 1e3
        if np.nanmax(abs(fz), initial=0.0) > 1e-3 or np.nanmax(abs(fy), initial=0.0) > 1e-3:
            axes[0].plot(t, fz, lw=1.0, label=str(name))
            axes[1].plot(t, fy, lw=1.0, label=str(name))
    axes[0].set_ylabel("Fz (Rb) [kN]")
    axes[1].set_ylabel("Fy (Rb) [kN]")
    axes[1].set_xlabel("time [s]")
    axes[0].legend(fontsize=7, ncol=3)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def in_waves(ds):
    """True if the run had waves (a non-zero surface elevation at the CG)."""
    return "wave_elevation_cg" in ds and bool(np.nanmax(np.abs(ds["wave_elevation_cg"].values),
                                                        initial=0.0) > 0.0)


def plot_waves(ds, path):
    """Surface elevation at the CG, the boat's heave and each appendage's immersion [m]."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = ds["time"].values
    axes[0].plot(t, ds["wave_elevation_cg"].values, lw=1.0, label="surface elevation at the CG")
    axes[0].plot(t, ds["z0"].values - ds["z0"].values[0], lw=1.0,
                 label="heave z0 - z0(0)")
    axes[0].set_ylabel("[m]")
    axes[0].legend(fontsize=7)
    if "appendage_immersion" in ds:
        for a, name in enumerate(ds["appendage"].values):
            axes[1].plot(t, ds["appendage_immersion"].values[:, a], lw=1.0, label=str(name))
        axes[1].legend(fontsize=7, ncol=3)
    axes[1].set_ylabel("immersion below the local surface [m]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_plots(ds, out_dir):
    """Write motions.png and element_loads.png (and waves.png for a run in waves) into
    ``out_dir``; return the paths."""
    paths = [out_dir / "motions.png", out_dir / "element_loads.png"]
    plot_motions(ds, paths[0])
    plot_element_loads(ds, paths[1])
    if in_waves(ds):
        paths.append(out_dir / "waves.png")
        plot_waves(ds, paths[-1])
    return paths

"""Study figures (PNG) from a study Dataset (dvpp.studies.dataset): thesis Part III Fig. 29-37.

* **Convergence time against each stability index** (Fig. 29-34): for each perturbation, its
  convergence time [s] against the static index that predicts it (:data:`INDEX_OF`: Vstab and
  dM_y/d eta5 for pitch, Istab for heave, the heel indices for the heel Diracs), one marker per
  case; cases that did not converge within the run (the thesis's infinity) are drawn as
  triangles on the top edge, labelled "not converged"; a product sweep of several
  parameters gives one line per level of the others (:func:`series`). Without static indices in the
  Dataset the convergence time is drawn against each swept parameter instead.
* **Radar diagrams** (Fig. 35-37), one polygon per case: the static one with the leeway
  indices on the left half and the stability indices on the right; the dynamic one with the
  leeway variation amplitudes on the left and the convergence times on the right, for the
  heave, positive heel and negative heel perturbations. As in the thesis the data are
  adimensionalised for comparison between the cases drawn, and outside is better on every
  spoke: a leeway change x is drawn at 1 - |x| / max|x| (the centre is the largest change of
  the cases compared, the outer ring no change); a convergence time t at min t / t (the
  fastest case on the outer ring, a case that did not converge, t infinite, at the centre);
  a stability index I at (I - lo) / (max I - lo), lo = min(0, min I) (the centre is zero or
  the least stable case, the outer ring the most stable). Failed cases (no trim) are not
  drawn.
"""

import math

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

#: perturbation -> static indices whose convergence-time plot is drawn
INDEX_OF = {"pitch": ["vstab", "dmy_deta5"], "heave": ["istab_heave"],
            "heel_pos": ["istab_heel_pos"], "heel_neg": ["istab_heel_neg"]}
RADAR_PERTURBATIONS = ("heave", "heel_pos", "heel_neg")
RADAR_LABELS = {"heave": "heave", "heel_pos": "heel +", "heel_neg": "heel -"}
MAX_RADAR_CASES = 8


def _flat(ds, name):
    return np.asarray(ds[name].values, dtype=float).ravel()


def _case_labels(ds):
    """One text per case: 'param=level, ...' over the sweep coordinates."""
    params = [c for c in ds.coords if not c.endswith("_si") and c != "mode"]
    dims = [d for d in ds["case_id"].dims]
    labels = []
    for idx in np.ndindex(*ds["case_id"].shape):
        sel = dict(zip(dims, idx))
        parts = []
        for p in params:
            if set(ds[p].dims) <= set(dims):
                v = ds[p].isel({d: sel[d] for d in ds[p].dims}).values.item()
                parts.append(f"{p}={v:g}" if isinstance(v, float) else f"{p}={v}")
        labels.append(", ".join(parts) or str(ds["case_id"].values.ravel()[len(labels)]))
    return labels


def series(ds):
    """[(label, mask)] over the flattened cases: one series per level combination of every
    sweep dimension but the longest (the one a line runs along; ties: the last), so that a
    product sweep such as shaft length x cant gives one line per shaft length (Fig. 33-34)
    instead of one line zig-zagging through every case. A single dimension: one series."""
    dims = list(ds["case_id"].dims)
    shape = ds["case_id"].shape
    n = int(np.prod(shape)) if shape else 1
    if len(dims) < 2:
        return [("", np.ones(n, dtype=bool))]
    along = max(range(len(dims)), key=lambda i: (shape[i], i))
    others = [i for i in range(len(dims)) if i != along]
    out = []
    for combo in np.ndindex(*[shape[i] for i in others]):
        mask = np.zeros(shape, dtype=bool)
        index = [slice(None)] * len(dims)
        parts = []
        for i, k in zip(others, combo):
            index[i] = k
            d = dims[i]
            v = ds[d].values[k] if d in ds.coords else k
            v = v.item() if hasattr(v, "item") else v
            parts.append(f"{d}={v:g}" if isinstance(v, float) else f"{d}={v}")
        mask[tuple(index)] = True
        out.append((", ".join(parts), mask.ravel()))
    return out


def _convergence_plot(ds, pert, x_name, x_label, path, x_scale=1.0):
    t = _flat(ds, f"{pert}_convergence_time_s")
    x = _flat(ds, x_name) * x_scale
    conv = _flat(ds, f"{pert}_converged") if f"{pert}_converged" in ds else np.isfinite(t) * 1.0
    done = np.asarray(ds["status"].values).ravel() == "done"
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ok = done & np.isfinite(x) & np.isfinite(t)
    top = max(np.nanmax(t[ok]) if ok.any() else 1.0, 1.0) * 1.15
    groups = series(ds)
    for k, (label, mask) in enumerate(groups):
        sel = ok & mask
        order = np.argsort(x[sel])
        name = f"{label}: converged" if label else "converged"
        ax.plot(x[sel][order], t[sel][order], "o-", color=f"C{k}", label=name)
        div = done & np.isfinite(x) & (conv == 0) & mask
        if div.any():
            name = f"{label}: not converged (infinity)" if label else "not converged (infinity)"
            ax.plot(x[div], np.full(div.sum(), top), "^", color=f"C{k}" if len(groups) > 1
                    else "C3", mfc="none" if len(groups) > 1 else None, ms=8, label=name)
    ax.set_ylim(0, top * 1.05)
    ax.set_xlabel(x_label)
    ax.set_ylabel(f"convergence time after the {pert} Dirac [s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(ds.attrs.get("title", ""), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def convergence_figures(ds, out_dir):
    """Convergence time against each index (or each swept parameter); the PNG paths."""
    paths = []
    perts = [p for p in INDEX_OF if f"{p}_convergence_time_s" in ds]
    for pert in perts:
        indices = [k for k in INDEX_OF[pert] if k in ds and np.isfinite(_flat(ds, k)).any()]
        if indices:
            for k in indices:
                unit = ds[k].attrs.get("units", "1")
                paths.append(_convergence_plot(ds, pert, k, f"{k} [{unit}]",
                                               out_dir / f"convergence_{pert}_vs_{k}.png"))
            continue
        for c in ds.coords:
            if c.endswith("_si") and np.isfinite(_flat_coord(ds, c)).any():
                name = c[:-3]
                tmp = ds.assign({c + "_var": ds[c].broadcast_like(ds["case_id"])})
                unit = ds[c].attrs.get("units", "1")
                scale = 180.0 / math.pi if unit == "rad" else 1.0  # degrees at the edge
                paths.append(_convergence_plot(tmp, pert, c + "_var",
                                               f"{name} [{'deg' if unit == 'rad' else unit}]",
                                               out_dir / f"convergence_{pert}_vs_{name}.png",
                                               x_scale=scale))
    return paths


def _flat_coord(ds, c):
    return np.asarray(ds[c].values, dtype=float).ravel()


def adimensional(values, kind):
    """Radar radius in [0, 1] of the cases' values (module docstring); NaN stays NaN."""
    v = np.asarray(values, dtype=float)
    fin = np.isfinite(v)
    out = np.full(v.shape, np.nan)
    if not fin.any():
        return out
    if kind == "leeway":
        worst = np.max(np.abs(v[fin]))
        out[fin] = 1.0 - np.abs(v[fin]) / worst if worst > 0 else 1.0
    elif kind == "time":
        best = np.min(v[fin])
        out[fin] = np.where(v[fin] > 0, best / np.maximum(v[fin], 1e-300), 1.0) if best > 0 else \
            np.where(v[fin] > 0, 0.0, 1.0)
    else:
        lo, hi = min(0.0, float(np.min(v[fin]))), float(np.max(v[fin]))
        out[fin] = (v[fin] - lo) / (hi - lo) if hi > lo else 1.0
    return out


def _radar(ds, left, right, left_title, right_title, path, title, not_converged=()):
    """Spokes: right half (stability / time) at 60, 0, -60 deg; left half (leeway) at 120,
    180, 240 deg, for heave, heel +, heel - from top to bottom. ``left``/``right``: lists of
    (label, variable, kind)."""
    spokes = [(math.radians(a), item) for a, item in zip((60, 0, 300), right)]
    spokes += [(math.radians(a), item) for a, item in zip((120, 180, 240), left)]
    spokes.sort(key=lambda s: s[0])  # the polygon goes round the circle in order
    labels = _case_labels(ds)
    radii = {}
    for _, (label, var, kind) in spokes:
        r = adimensional(_flat(ds, var), kind)
        if var in not_converged:
            r = np.where(not_converged[var], 0.0, r)
        radii[var] = r
    fig = plt.figure(figsize=(7.5, 7.5))
    ax = fig.add_axes([0.17, 0.22, 0.66, 0.62], projection="polar")
    ax.set_thetalim(0.0, 2.0 * math.pi)
    angles = [a for a, _ in spokes] + [spokes[0][0]]
    done = np.asarray(ds["status"].values).ravel() == "done"
    for c in range(len(labels)):
        if not done[c]:
            continue
        r = [radii[var][c] for _, (_, var, _) in spokes]
        r = [0.0 if not np.isfinite(x) else x for x in r] + [0.0]
        r[-1] = r[0]
        ax.plot(angles, r, "-o", ms=3, label=labels[c])
        ax.fill(angles, r, alpha=0.08)
    ax.set_xticks([a for a, _ in spokes])
    ax.set_xticklabels([label for _, (label, _, _) in spokes], fontsize=8)
    ax.set_ylim(0, 1.05)
    ax.set_yticks([0.25, 0.5, 0.75, 1.0])
    ax.set_yticklabels([])
    fig.suptitle(f"{title}\nleft: {left_title}; right: {right_title} (outside = better)",
                 fontsize=9)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), fontsize=7, ncol=2)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def radar_figures(ds, out_dir):
    """Static and dynamic radar diagrams when the Dataset has their variables; PNG paths."""
    if ds["case_id"].size > MAX_RADAR_CASES:
        return []
    paths = []
    static_right = [(f"Istab {RADAR_LABELS[p]}", f"istab_{p}", "index") for p in RADAR_PERTURBATIONS]
    static_left = [(f"leeway index {RADAR_LABELS[p]}", f"leeway_index_{p}", "leeway")
                   for p in RADAR_PERTURBATIONS]
    if all(v in ds for _, v, _ in static_right + static_left):
        paths.append(_radar(ds, static_left, static_right, "static leeway indices",
                            "static stability indices", out_dir / "radar_static.png",
                            "Static stability and leeway indices (Part III Fig. 35)"))
    dyn_right = [(f"t_conv {RADAR_LABELS[p]}", f"{p}_convergence_time_s", "time")
                 for p in RADAR_PERTURBATIONS]
    dyn_left = [(f"leeway amplitude {RADAR_LABELS[p]}", f"{p}_leeway_amplitude_rad", "leeway")
                for p in RADAR_PERTURBATIONS]
    if all(v in ds for _, v, _ in dyn_right + dyn_left):
        nc = {f"{p}_convergence_time_s": _flat(ds, f"{p}_converged") == 0
              for p in RADAR_PERTURBATIONS if f"{p}_converged" in ds}
        paths.append(_radar(ds, dyn_left, dyn_right, "leeway variation amplitudes",
                            "convergence times", out_dir / "radar_dynamic.png",
                            "Dynamic responses (Part III Fig. 36-37)", nc))
    return paths


def write_study_figures(ds, out_dir):
    """Every study figure that the Dataset's variables allow; the PNG paths."""
    from pathlib import Path

    out = Path(out_dir)
    return convergence_figures(ds, out) + radar_figures(ds, out)

"""``dvpp surfaces avl``: AVL tables of a boat file's appendages, cached, on dask workers.

For each appendage named (default: every L-foil, T-rudder and board of the boat), the axes
(:func:`default_axes`, or given) are swept by dvpp.surfaces.avl (one AVL lattice per
immersion node and control-axis node, :func:`dvpp.surfaces.avl.solve_geometry`), and the table written as
``OUT/<element>.nc`` (netCDF, ``model: table`` reads it) with its provenance: dvpp and optvl
versions, the geometry hash, the cache key, the discretisation (vortex densities, AVL runs per
lattice, the largest vortex count), the method.

Cache: ``CACHE/<key>.nc`` (:func:`dvpp.surfaces.avl.default_cache_dir`), the key a SHA-256 of
the geometry hash, the axes' nodes, the discretisation, optvl's version and the method's
version. An output whose ``avl_cache_key`` attribute is the key is left as it is; otherwise
the cached table is copied to it; only a key in neither is computed. So an unchanged
appendage is never recomputed, and a changed one (any strip, control setting or polar value)
always is.

Workers: ``workers`` 1 solves in this process; N > 1 starts a dask LocalCluster of N
single-threaded worker processes, ``scheduler`` connects to a running one (both through
dvpp.studies.runner.open_client, as ``dvpp study`` does); one task per lattice.
"""

import hashlib
import json
import os
import shutil
import time
from pathlib import Path

import numpy as np

from dvpp.surfaces import avl
from dvpp.surfaces.avl_geometry import N_CHORD, SPAN_DENSITY

#: default (aoa, sideslip) nodes [deg]: within +-8 deg, below the sections' stall
AOA_DEG = np.arange(-8.0, 8.001, 1.0)
SIDESLIP_DEG = np.arange(-8.0, 8.001, 1.0)


def default_axes(geom):
    """{aoa, sideslip, immersion} nodes [rad, m] of an appendage: angles every degree within
    +-8 deg; immersion from 0 (dry) every 5 cm to 1 m (the tip and elevator near the
    surface, where the loads change fastest), every 10 cm to 2 m, every 25 cm to fully wet
    (root at the surface) and 10 cm beyond."""
    full = geom.depth_extent()
    imm = np.concatenate([np.arange(0.0, min(1.0, full), 0.05),
                          np.arange(1.0, min(2.0, full), 0.1),
                          np.arange(2.0, full, 0.25), [full, full + 0.1]])
    imm = np.unique(np.round(imm, 9))
    return {"aoa": np.radians(AOA_DEG), "sideslip": np.radians(SIDESLIP_DEG), "immersion": imm}


def geometry_hash(geom):
    """SHA-256 (hex) of everything of the appendage that its AVL loads depend on."""
    h = hashlib.sha256()
    for arr in (geom.strips, geom.rudder_axis,
                np.array([geom.l_first, geom.a0, geom.cd0, geom.cd2, geom.spray,
                          geom.ref_strip]),
                np.array([geom.controls[k] for k in sorted(geom.controls)])):
        h.update(np.round(np.asarray(arr, float), 10).tobytes())
    h.update(json.dumps([geom.kind, sorted(geom.controls)]).encode())
    return h.hexdigest()


def cache_key(geom, axes, span_density=SPAN_DENSITY, n_chord=N_CHORD):
    h = hashlib.sha256()
    h.update(json.dumps({"geometry": geometry_hash(geom), "format": avl.AVL_TABLE_FORMAT,
                         "optvl": avl.optvl_version(), "span_density": span_density,
                         "n_chord": n_chord, "directions": avl.DIRECTIONS,
                         "min_wet": avl.MIN_WET}).encode())
    for name in sorted(axes):
        h.update(name.encode())
        h.update(np.round(np.asarray(axes[name], float), 12).tobytes())
    return h.hexdigest()


def select_appendages(boat, names, where):
    """The AppendageConfigs named in ``names`` (default every appendage of a table kind);
    AvlInputError naming ``--element`` for an unknown name or one that is not an appendage."""
    apps = {a.name: a for a in boat.appendages}
    if not names:
        return [a for a in boat.appendages if a.kind in avl.KINDS]
    others = {h.name: "a hull" for h in boat.hulls}
    others.update({s.name: "a sail" for s in boat.sails})
    others.update({w.name: "a windage element" for w in getattr(boat, "windage", []) or []})
    out = []
    for n in dict.fromkeys(names):  # each once, in the order given
        if n in apps:
            out.append(apps[n])
        elif n in others:
            raise AvlInputError(f"{where}: --element: '{n}' is {others[n]}, not an appendage "
                                f"(AVL tables are built for appendages: "
                                f"{', '.join(apps) or 'none'})")
        else:
            raise AvlInputError(f"{where}: --element: no element named '{n}' (appendages: "
                                f"{', '.join(apps) or 'none'})")
    return out


AvlInputError = avl.AvlInputError


def _stored_key(path):
    try:
        import netCDF4

        with netCDF4.Dataset(path) as ds:
            return ds.getncattr("avl_cache_key")
    except (OSError, AttributeError, KeyError, RuntimeError):
        return None


#: axes a table may have besides aoa, sideslip and immersion, one lattice per node: the
#: controls, then the heel (the boat's, phi [rad]: the lattice heeled, dvpp.surfaces.avl), in
#: their order after the immersion
CONTROL_AXES = ("rake", "rudder_angle", "extension", "flap", "heel")


def _control_axes(axes):
    return [n for n in CONTROL_AXES if axes.get(n) is not None]


def _tasks(geom, axes):
    """One GeometryTask per immersion node and combination of control nodes (index: the
    immersion's, then each control axis's)."""
    import itertools

    settings = {k: float(v) for k, v in geom.controls.items()}
    ctrl = _control_axes(axes)
    out = []
    grids = [range(len(axes[n])) for n in ctrl]
    for i, imm in enumerate(axes["immersion"]):
        for combo in itertools.product(*grids):
            s = dict(settings)
            for n, j in zip(ctrl, combo):
                s[n] = float(axes[n][j])
            out.append(avl.GeometryTask(geom.name, (i, *combo), geom, float(imm), s,
                                        np.asarray(axes["aoa"], float),
                                        np.asarray(axes["sideslip"], float),
                                        n_chord=avl.chordwise_vortices(geom)))
    return out


def _assemble(geom, axes, results, key, seconds):
    """The ResponseTable of one appendage from its tasks' results {index: (values, info)}."""
    from dvpp import __version__
    from dvpp.config.table_file import ResponseTable

    names = ["aoa", "sideslip", "immersion"] + _control_axes(axes)
    vals = np.zeros(tuple(len(axes[n]) for n in names) + (6,))
    for idx, (v, _) in results.items():
        vals[(slice(None), slice(None)) + tuple(idx)] = v
    infos = [inf for _, inf in results.values()]
    runs = sum(i["runs"] for i in infos)
    attrs = {
        "source": f"AVL (optvl {avl.optvl_version()}) vortex lattice of appendage '{geom.name}' "
                  f"(dvpp surfaces avl; dvpp.surfaces.avl): inviscid loads with the negative "
                  f"free-surface image, plus the section polar's profile drag and the spray "
                  f"drag",
        "dvpp_version": __version__, "optvl_version": avl.optvl_version(),
        "geometry_hash": geometry_hash(geom), "avl_cache_key": key,
        "discretisation": f"{SPAN_DENSITY:g} spanwise vortices per m (cosine per section "
                          f"interval), {avl.chordwise_vortices(geom)} chordwise (cosine), {len(results)} lattices, "
                          f"{runs} AVL runs ({len(avl.DIRECTIONS)} per lattice, quadratic "
                          f"forms of the freestream direction), up to "
                          f"{max((i['n_vortex'] for i in infos), default=0)} vortices",
        "image": "negative (iZsym -1) at the calm surface", "profile_drag":
            f"cd0 {geom.cd0:g} + cd2 {geom.cd2:g} alpha_e^2, alpha_e = c_n / {geom.a0:g}; "
            f"spray {geom.spray:g} t^2",
        "controls": ", ".join(f"{k} {v:.6g}" for k, v in sorted(geom.controls.items())),
        "build_seconds": f"{seconds:.2f}",
        "linearity_residual": f"{max((i['residual'] for i in infos), default=0.0):.2e}",
    }
    return ResponseTable("appendage", [(n, np.asarray(axes[n], float)) for n in names], vals,
                         "body", geom.root, load_type="coefficients",
                         reference_area=geom.s_ref, reference_length=geom.l_ref, attrs=attrs)


def _run_tasks(tasks, workers, scheduler, progress):
    """{(name, index): result} of every task, in process or on dask."""
    out = {}
    if not tasks:
        return out
    if scheduler is None and int(workers) <= 1:
        if progress:
            progress(0, len(tasks))
        for t in tasks:
            out[(t.name, t.index)] = avl.solve_geometry(t)
            if progress:
                progress(len(out), len(tasks))
        return out
    from dask.distributed import as_completed

    from dvpp.studies.runner import open_client

    client, cluster, _ = open_client(workers, scheduler)  # a bad scheduler fails here, first
    try:
        if progress:
            progress(0, len(tasks))
        futures = {client.submit(avl.solve_geometry, t, pure=False): t for t in tasks}
        for fut in as_completed(futures):
            t = futures[fut]
            out[(t.name, t.index)] = fut.result()
            fut.release()
            if progress:
                progress(len(out), len(tasks))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return out


def build_avl_tables(boat_path, elements=None, out_dir=None, workers=1, scheduler=None,
                     cache_dir=None, axes=None, rake=None, progress=None, rudder_angle=None,
                     extension=None, heel=None, flap=None):
    """Build (or find) the AVL tables of the appendages ``elements`` (names; default all) of
    the boat file ``boat_path`` into ``out_dir`` (default ``<boat dir>/tables/<boat name>``).

    ``axes`` {aoa, sideslip, immersion} [SI] replaces :func:`default_axes`; ``rake``,
    ``rudder_angle``, ``flap`` (nodes [rad]) and ``extension`` (nodes [-]) add control axes
    (one lattice per combination), each only for elements that have that control (else
    AvlInputError naming the option; a flapped appendage's lattices have N_CHORD_FLAP
    chordwise vortices, and its flap is at the boat file's setting without a flap axis); ``heel`` (nodes [rad], within +-90 deg) a heel axis. ``progress(done, total)`` is called per finished
    lattice.
    Returns one dict per element: name, path, status ('built', 'cached' or 'current'),
    key, lattices, runs, seconds. Raises ConfigError (bad boat file), AvlInputError (bad
    element), dvpp.studies.runner.SchedulerError (``scheduler`` unreachable).
    """
    from dvpp.config import load_boat

    t0 = time.perf_counter()
    boat_path = Path(boat_path)
    if int(workers) < 1:
        raise AvlInputError(f"<command line>: --workers: expected at least 1, got {workers}")
    if scheduler is not None:
        from dvpp.studies.runner import check_scheduler_address

        check_scheduler_address(scheduler)
    boat = load_boat(boat_path)
    apps = select_appendages(boat, elements, str(boat_path))
    out_dir = Path(out_dir) if out_dir else boat_path.resolve().parent / "tables" / boat.name
    cache = Path(cache_dir) if cache_dir else avl.default_cache_dir()
    jobs, tasks = [], []
    for app in apps:
        geom = avl.appendage_geometry(app)
        ax = dict(axes) if axes else default_axes(geom)
        for name, nodes in (("rake", rake), ("rudder_angle", rudder_angle),
                            ("extension", extension), ("flap", flap)):
            if nodes is None:
                continue
            if name not in geom.controls:
                option = "--" + name.replace("_", "-")
                raise AvlInputError(f"<command line>: {option}: appendage '{app.name}' (a "
                                    f"{app.kind}) has no {name.replace('_', ' ')} control "
                                    f"(give --element for the ones that have it)")
            ax[name] = np.asarray(nodes, float)
        if heel is not None:
            nodes = np.asarray(heel, float)
            if np.any(np.abs(nodes) > 0.5 * np.pi) or np.any(np.diff(nodes) <= 0.0):
                raise AvlInputError("<command line>: --heel: nodes must increase within "
                                    "+-90 deg")
            ax["heel"] = nodes
        if 3 + len(_control_axes(ax)) > 6:
            raise AvlInputError(f"<command line>: appendage '{app.name}': "
                                f"{3 + len(_control_axes(ax))} axes, a table has at most 6")
        key = cache_key(geom, ax, n_chord=avl.chordwise_vortices(geom))
        target = out_dir / f"{app.name}.nc"
        cached = cache / f"{key}.nc"
        job = {"name": app.name, "path": target, "key": key, "geom": geom, "axes": ax,
               "cached": cached, "lattices": 0, "runs": 0, "seconds": 0.0}
        if target.exists() and _stored_key(target) == key:
            job["status"] = "current"
        elif cached.exists() and _stored_key(cached) == key:
            job["status"] = "cached"
        else:
            job["status"] = "built"
            mine = _tasks(geom, ax)
            job["lattices"] = len(mine)
            tasks.extend(mine)
        jobs.append(job)
    results = _run_tasks(tasks, workers, scheduler, progress)
    from dvpp.config.table_file import write_table

    for job in jobs:
        if job["status"] == "built":
            mine = {idx: r for (name, idx), r in results.items() if name == job["name"]}
            job["runs"] = sum(r[1]["runs"] for r in mine.values())
            job["seconds"] = sum(r[1]["seconds"] for r in mine.values())
            table = _assemble(job["geom"], job["axes"], mine, job["key"], job["seconds"])
            job["cached"].parent.mkdir(parents=True, exist_ok=True)
            part = job["cached"].with_suffix(f".part{os.getpid()}.nc")
            write_table(table, part)
            os.replace(part, job["cached"])
        if job["status"] != "current":
            job["path"].parent.mkdir(parents=True, exist_ok=True)
            part = job["path"].with_suffix(f".part{os.getpid()}.nc")
            shutil.copyfile(job["cached"], part)
            os.replace(part, job["path"])
    for job in jobs:
        for k in ("geom", "cached"):
            job.pop(k)
        job["axes"] = {k: len(v) for k, v in job["axes"].items()}
    if jobs:
        jobs[0]["wall_s"] = time.perf_counter() - t0
    return jobs


def progress_bar(console=None):
    """(rich Progress, callback(done, total)) of the AVL lattices."""
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn, TimeRemainingColumn)

    bar = Progress(TextColumn("AVL lattices"), BarColumn(), MofNCompleteColumn(),
                   TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                   console=console, transient=False)
    task = bar.add_task("avl", total=1)

    def callback(done, total):
        bar.update(task, completed=done, total=max(total, 1))

    return bar, callback


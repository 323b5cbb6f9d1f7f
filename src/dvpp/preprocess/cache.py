"""Cache of the expensive build steps, keyed by a hash of the geometry they use: in the process,
and on disk so that a second process (a later CLI call, a dask worker) does not tabulate again.

``build_model`` tabulates each hull's hydrostatics (dvpp.preprocess.hull_geometry) and solves
each lifting-line appendage's influence matrices (dvpp.preprocess.lifting_line). In a study
most cases change one appendage or a mass property, so these are cached here by a SHA-256 of
their inputs (the hull's stations and table grid; the appendage's packed strips, section
slope and first-panel length): a case rebuilds only what its parameters touch. The cache is
per process (each dask worker has its own), bounded to :data:`MAX_ENTRIES` entries per kind
(least recently used dropped), and its values are read-only arrays shared by the models
built from them (nothing downstream writes into them: the packers copy).

On disk: each computed value is also pickled to ``<root>/<code>/<kind>/<key>.pkl``, written
to a temporary file and renamed into place (a reader never sees half a file; two processes
computing the same table both write the same bytes). ``<code>`` is a hash of the sources that
compute the tables (dvpp.preprocess and dvpp.core.hydrostatics), so that a change of the
method starts afresh. The root is ``DVPP_TABLE_CACHE`` (default ``~/.cache/dvpp/tables``);
``DVPP_TABLE_CACHE=off`` keeps the cache in the process only. An unreadable file is
recomputed and rewritten.
"""

import hashlib
import os
import pickle
import tempfile
from collections import OrderedDict
from pathlib import Path

import numpy as np

#: Entries kept per kind (a hull table of ultime32 is about 2 MB).
MAX_ENTRIES = 64
_CACHES = {}
STATS = {}
#: values read from disk instead of computed, per kind (a subset of the misses)
DISK_STATS = {}


def _code_fingerprint():
    digest = hashlib.sha256()
    src = Path(__file__).resolve().parents[1]
    for path in sorted(list((src / "preprocess").glob("*.py")) + [src / "core" / "hydrostatics.py"]):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def disk_root():
    """Directory of the on-disk cache (None when ``DVPP_TABLE_CACHE=off``)."""
    root = os.environ.get("DVPP_TABLE_CACHE")
    if root == "off":
        return None
    root = Path(root) if root else Path.home() / ".cache" / "dvpp" / "tables"
    return root / _code_fingerprint()


def _disk_load(kind, key):
    root = disk_root()
    if root is None:
        return None
    path = root / kind / f"{key}.pkl"
    try:
        with open(path, "rb") as f:
            return pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ValueError):
        return None


def _disk_store(kind, key, value):
    root = disk_root()
    if root is None:
        return
    folder = root / kind
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{key[:12]}.", suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, folder / f"{key}.pkl")
    except OSError:
        pass  # a read-only or full disk: the in-process cache still serves


def geometry_key(*parts):
    """SHA-256 hex digest of numbers, strings, tuples and numpy arrays (by value)."""
    h = hashlib.sha256()

    def feed(p):
        if isinstance(p, np.ndarray):
            a = np.ascontiguousarray(p)
            h.update(f"a{a.dtype.str}{a.shape}".encode())
            h.update(a.tobytes())
        elif isinstance(p, (list, tuple)):
            h.update(f"t{len(p)}(".encode())
            for x in p:
                feed(x)
            h.update(b")")
        else:
            h.update(f"{type(p).__name__}:{p!r};".encode())

    for p in parts:
        feed(p)
    return h.hexdigest()


def cached(kind, key, compute):
    """``compute()`` once per (kind, key); later calls with the same key return the result."""
    cache = _CACHES.setdefault(kind, OrderedDict())
    stats = STATS.setdefault(kind, {"hits": 0, "misses": 0})
    if key in cache:
        cache.move_to_end(key)
        stats["hits"] += 1
        return cache[key]
    stats["misses"] += 1
    value = _disk_load(kind, key)
    if value is None:
        value = compute()
        _disk_store(kind, key, value)
    else:
        DISK_STATS[kind] = DISK_STATS.get(kind, 0) + 1
    cache[key] = value
    while len(cache) > MAX_ENTRIES:
        cache.popitem(last=False)
    return value


def clear():
    """Empty the in-process caches and reset the hit counters (the disk cache stays)."""
    _CACHES.clear()
    STATS.clear()
    DISK_STATS.clear()

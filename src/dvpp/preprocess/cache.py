"""In-process cache of the expensive build steps, keyed by a hash of the geometry they use.

``build_model`` tabulates each hull's hydrostatics (dvpp.preprocess.hull_geometry) and solves
each lifting-line appendage's influence matrices (dvpp.preprocess.lifting_line). In a study
most cases change one appendage or a mass property, so these are cached here by a SHA-256 of
their inputs (the hull's stations and table grid; the appendage's packed strips, section
slope and first-panel length): a case rebuilds only what its parameters touch. The cache is
per process (each dask worker has its own), bounded to :data:`MAX_ENTRIES` entries per kind
(least recently used dropped), and its values are read-only arrays shared by the models
built from them (nothing downstream writes into them: the packers copy).
"""

import hashlib
from collections import OrderedDict

import numpy as np

#: Entries kept per kind (a hull table of ultime32 is about 2 MB).
MAX_ENTRIES = 64
_CACHES = {}
STATS = {}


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
    value = compute()
    cache[key] = value
    while len(cache) > MAX_ENTRIES:
        cache.popitem(last=False)
    return value


def clear():
    """Empty every cache and reset the hit counters."""
    _CACHES.clear()
    STATS.clear()

"""dvpp.core: the numba hot path (kernels on packed float64 arrays).

numba's on-disk cache (``cache=True``) is keyed on each function's own source file, so a kernel
that inlines or calls a function from another core module keeps stale machine code when only
that other module changes. The cache directory is therefore keyed on a hash of every core
source file: editing any of them starts a fresh cache. Set ``DVPP_NUMBA_CACHE`` to move the
cache root (default ``~/.cache/dvpp/numba``); an explicit ``NUMBA_CACHE_DIR`` is respected.
"""

import hashlib
import os
from pathlib import Path

import numba


def _cache_dir():
    digest = hashlib.sha256()
    for path in sorted(Path(__file__).parent.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    root = os.environ.get("DVPP_NUMBA_CACHE") or os.path.join(
        os.path.expanduser("~"), ".cache", "dvpp", "numba")
    return os.path.join(root, digest.hexdigest()[:16])


if not os.environ.get("NUMBA_CACHE_DIR"):
    numba.config.CACHE_DIR = _cache_dir()

"""dvpp.core: the numba hot path (kernels on packed float64 arrays).

numba's on-disk cache (``cache=True``) is keyed on each function's own source file, so a kernel
that inlines or calls a function from another core module keeps stale machine code when only
that other module changes. The cache directory is therefore keyed on a hash of every core
source file: editing any of them starts a fresh cache. Set ``DVPP_NUMBA_CACHE`` to move the
cache root (default ``~/.cache/dvpp/numba``); an explicit ``NUMBA_CACHE_DIR`` is respected.

Importing this package does not import numba (``import dvpp.core.layout``, a constants module,
stays cheap for the command line, issue 18): when numba is not imported yet the directory is
handed to it through ``NUMBA_CACHE_DIR``, which numba reads when it is imported (and which
the processes started from this one, such as a study's workers, inherit: same sources, same
directory); when it is, ``numba.config.CACHE_DIR`` is set as before. The LLVM optimisation
level is handed over the same way (:data:`LLVM_OPT_LEVEL`).
"""

import hashlib
import os
import sys
from pathlib import Path


def _cache_dir():
    digest = hashlib.sha256()
    for path in sorted(Path(__file__).parent.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    root = os.environ.get("DVPP_NUMBA_CACHE") or os.path.join(
        os.path.expanduser("~"), ".cache", "dvpp", "numba")
    return os.path.join(root, digest.hexdigest()[:16])


if not os.environ.get("NUMBA_CACHE_DIR"):
    if "numba" in sys.modules:
        sys.modules["numba"].config.CACHE_DIR = _cache_dir()
    else:
        os.environ["NUMBA_CACHE_DIR"] = _cache_dir()

#: LLVM optimisation level of the kernels (numba's NUMBA_OPT, default 3). Level 2 was measured
#: to compile the cold demo path 16 % faster (62.6 -> 52.4 s of CPU) for the same hot path
#: (loads 2.61 against 2.53-2.74 us, the demo 0.360 against 0.365 s; bench/hot_path.py,
#: 2026-12-22). An explicit NUMBA_OPT is respected.
LLVM_OPT_LEVEL = 2
if not os.environ.get("NUMBA_OPT"):
    if "numba" in sys.modules:  # numba read its environment already: its own parsed type
        from numba.core import config as _numba_config
        _numba_config.OPT = _numba_config._process_opt_level(str(LLVM_OPT_LEVEL))
    else:
        os.environ["NUMBA_OPT"] = str(LLVM_OPT_LEVEL)

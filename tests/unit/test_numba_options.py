"""dvpp.core hands its numba options over whether numba was imported first or not.

``bench/hot_path.py`` imports numba before dvpp; numba then has already parsed NUMBA_OPT into
its own type, and dvpp must set that type (an int there broke numba's code generator at the
first compilation: ``'int' object has no attribute 'is_opt_max'``).
"""

import os
import subprocess
import sys

CODE = """
import numba
import dvpp.core
from dvpp.core import LLVM_OPT_LEVEL
from numba.core import config
assert int(config.OPT) == LLVM_OPT_LEVEL, config.OPT

@numba.njit
def one(x):
    return x + 1

assert one(1) == 2
print("ok")
"""


def test_numba_imported_before_dvpp_compiles_at_dvpps_level():
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_OPT"}
    out = subprocess.run([sys.executable, "-c", CODE], env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip() == "ok"

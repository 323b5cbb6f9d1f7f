"""Time this tree against another commit in one run: ``python bench/compare.py --against REV``.

The other commit is checked out in a temporary git worktree and timed with this
interpreter, its ``src`` first on ``PYTHONPATH`` (both trees need the same dependencies);
the two trees are measured alternately, ``--rounds`` times, so that the noise of a shared
machine falls on both (bench/hot_path.py: cold start CPU and wall time, one loads evaluation,
the demo's 300 s run). Prints and writes (``--out``, default bench/compare.json) the medians of
each tree and their ratios (this tree / the other).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
KEYS = ("compile_cold_s", "compile_cold_wall_s", "loads_eval_us", "sim_300s_wall_s")


def measure(tree, cold, repeat):
    env = dict(os.environ, PYTHONPATH=str(Path(tree) / "src"))
    # each tree is timed on its own boat and scenario files (a boat file of one tree may use
    # keys the other's schema does not know): by its own bench/hot_path.py, or by this one
    # pointed at the tree (--root) when the tree predates it
    script = Path(tree) / "bench" / "hot_path.py"
    extra = []
    if not script.exists():
        script = ROOT / "bench" / "hot_path.py"
        extra = ["--root", str(tree)]
    args = [sys.executable, str(script), "--repeat", str(repeat)] + extra
    if cold:
        args.append("--cold")
    out = subprocess.run(args, env=env, cwd=tree, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", required=True, help="git revision to compare with")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--no-cold", action="store_true")
    parser.add_argument("--out", default=str(ROOT / "bench" / "compare.json"))
    args = parser.parse_args()
    runs = {"this": [], "other": []}
    with tempfile.TemporaryDirectory() as tmp:
        other = Path(tmp) / "other"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(other),
                        args.against], check=True, capture_output=True)
        try:
            for tree in (ROOT, other):  # warm the numba caches of both trees
                measure(tree, False, 1)
            for _ in range(args.rounds):
                for name, tree in (("this", ROOT), ("other", other)):
                    runs[name].append(measure(tree, not args.no_cold, args.repeat))
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(other)],
                           check=False, capture_output=True)
    result = {"against": args.against, "rounds": args.rounds}
    for name in runs:
        result[name] = {k: statistics.median(r[k] for r in runs[name])
                        for k in KEYS if all(k in r for r in runs[name])}
        result[name + "_runs"] = runs[name]
    result["ratio"] = {k: result["this"][k] / result["other"][k]
                       for k in result["this"] if k in result["other"]}
    Path(args.out).write_text(json.dumps(result, indent=2))
    print(json.dumps({k: result[k] for k in ("against", "this", "other", "ratio")}, indent=2))


if __name__ == "__main__":
    main()

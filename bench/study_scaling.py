"""1- vs 2-worker scaling of a small study (the first N cases of bench/run_bench.py's study).

Usage: ``PYTHONPATH=src python bench/study_scaling.py [N]`` (default 20). Prints, per worker
count, the wall time of the cases (cluster start-up apart), the median per-case phase times,
the busy fraction of the workers (sum of the cases' own times / (workers x wall)) and the load
average before and after, then the parallel efficiency wall(1) / (2 wall(2)). The machine may be
shared: compare the ratio of one run, not figures of different runs.
"""

import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import run_bench as rb  # noqa: E402


def main(n=20):
    from dvpp.studies.runner import run_study_cases
    from dvpp.studies.spec import load_study, validate_all
    from dvpp.studies.store import Store

    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_small.yaml"
        path.write_text(rb.STUDY_100.format(boat=rb.BOAT, scenario=rb.SCENARIO))
        study = load_study(path)
        validate_all(study)
        study.cases = study.cases[:n]
        for workers in (1, 2):
            load0 = os.getloadavg()
            s = run_study_cases(study, Path(tmp) / f"w{workers}", workers=workers)
            load1 = os.getloadavg()
            with Store(Path(tmp) / f"w{workers}") as store:
                rows = store.rows()
            fig = {"wall_s": s["wall_s"], "startup_s": s["startup_s"],
                   "warm_up_workers_s": s["warm_up"].get("workers_s"),
                   "failed": s["failed"],
                   "base_trim_s": [w.get("base_trim_s") for w in s["warm_up"]["workers"]],
                   "threads_env": s["warm_up"]["workers"][0].get("threads_env"), "load_before": load0, "load_after": load1,
                   "busy_fraction": sum(r["timings"].get("total_s", 0.0) for r in rows)
                   / (workers * s["wall_s"])}
            for phase in ("validate_s", "build_s", "trim_s", "responses_s", "total_s"):
                vals = [r["timings"][phase] for r in rows if phase in (r["timings"] or {})]
                if vals:
                    fig[f"median_{phase}"] = statistics.median(vals)
            out[workers] = fig
    out["parallel_efficiency"] = out[1]["wall_s"] / (2.0 * out[2]["wall_s"])
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)

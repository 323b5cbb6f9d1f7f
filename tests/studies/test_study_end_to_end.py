"""End-to-end study runs (dvpp study CLI) on tests/studies/data/tiny.yaml (4 cases, 20 s runs).

* 1 and 2 workers give identical stores and Datasets (every output of every case equal);
* a study killed with SIGKILL mid-way (the CLI and its worker processes) and resumed gives the
  same store and Dataset as an uninterrupted run, with no case lost or duplicated;
* the diverging case (22.5 deg in: a flying trim with a positive real part, dvpp.stability)
  is recorded 'done' with its convergence time null and ``heave_converged`` false (NaN and 0
  in the Dataset: the thesis's "infinity"), and the case without a flying trim (the leeward
  foil raised) is recorded 'failed' with its message; neither stops the study.

The runs share the numba cache of the source tree (compiled by earlier tests or the first run).
"""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

REPO = Path(__file__).resolve().parents[2]
STUDY = Path(__file__).parent / "data" / "tiny.yaml"
#: row columns that legitimately differ between runs (who, when, how long)
VOLATILE = {"timings", "worker", "finished_at", "cache_hits", "attempts"}

pytestmark = pytest.mark.slow


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "src") + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _cmd(out, workers, resume=False):
    cmd = [sys.executable, "-m", "dvpp", "study", str(STUDY), "--out", str(out),
           "--workers", str(workers)]
    return cmd + (["--resume"] if resume else [])


def run_cli(out, workers, resume=False):
    proc = subprocess.run(_cmd(out, workers, resume), env=_env(), capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def stable_rows(out):
    conn = sqlite3.connect(Path(out) / "study.sqlite")
    cur = conn.execute("SELECT * FROM cases ORDER BY case_id")
    names = [d[0] for d in cur.description]
    rows = [{k: v for k, v in zip(names, r) if k not in VOLATILE} for r in cur.fetchall()]
    conn.close()
    return rows


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("studies")
    run_cli(base / "w2", workers=2)
    run_cli(base / "w1", workers=1)
    return base


def test_one_and_two_workers_give_identical_results(runs):
    rows1, rows2 = stable_rows(runs / "w1"), stable_rows(runs / "w2")
    assert [r["case_id"] for r in rows1] == ["0000", "0001", "0002", "0003"]
    assert rows1 == rows2
    ds1, ds2 = xr.open_dataset(runs / "w1" / "study.nc"), xr.open_dataset(runs / "w2" / "study.nc")
    xr.testing.assert_identical(ds1, ds2)
    assert (runs / "w1" / "study.csv").read_text() == (runs / "w2" / "study.csv").read_text()
    summary = json.loads((runs / "w2" / "study_summary.json").read_text())
    # the workers load the numba kernels from the on-disk cache, they do not compile
    assert summary["warm_up"]["workers"] and not any(w["compiled"]
                                                      for w in summary["warm_up"]["workers"])
    # one thread per library in each worker; the base trim is solved in the warm-up
    for w in summary["warm_up"]["workers"]:
        assert set(w["threads_env"].values()) == {"1"} and w["base_trim_s"] >= 0.0


def test_diverging_and_failing_cases_are_recorded_not_fatal(runs):
    rows = {r["case_id"]: r for r in stable_rows(runs / "w2")}
    converged = json.loads(rows["0000"]["outputs"])
    assert rows["0000"]["status"] == "done" and converged["heave_converged"] is True
    assert converged["heave_convergence_time_s"] > 0
    diverging = json.loads(rows["0001"]["outputs"])
    assert rows["0001"]["status"] == "done"
    # the thesis's "infinity": not settled within the run, null time and the flag off; its
    # least-damped mode (at the edge of stability, tiny.yaml) decays, if at all, over minutes
    assert diverging["heave_converged"] is False
    assert diverging["heave_convergence_time_s"] is None
    decay = diverging["least_damped_decay_time_s"]
    assert decay is None or decay > 20.0
    assert rows["0002"]["status"] == "failed" and rows["0002"]["outputs"] is None
    assert rows["0002"]["error"].startswith("EquilibriumNotFound")
    assert rows["0003"]["status"] == "done"
    ds = xr.open_dataset(runs / "w2" / "study.nc")
    assert list(ds["status"].values) == ["done", "done", "failed", "done"]
    assert np.isnan(ds["heave_convergence_time_s"].values[1])
    assert ds["heave_converged"].values[1] == 0.0 and ds["heave_converged"].values[0] == 1.0
    assert np.isnan(ds["heave_convergence_time_s"].values[2])
    assert "EquilibriumNotFound" in str(ds["error"].values[2])
    assert ds["cant_si"].values[0] == pytest.approx(np.radians(25.0))
    assert (runs / "w2" / "convergence_heave_vs_cant.png").stat().st_size > 0


def _kill_after_first_commit(out, workers=1, timeout=300.0):
    """Start the study in its own session; SIGKILL the whole session once >= 1 case is
    committed and before all are; return the number of rows seen at the kill."""
    proc = subprocess.Popen(_cmd(out, workers), env=_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    db = Path(out) / "study.sqlite"
    t0 = time.time()
    n = 0
    try:
        while time.time() - t0 < timeout and proc.poll() is None:
            if db.exists():
                try:
                    conn = sqlite3.connect(db, timeout=1.0)
                    n = conn.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
                    conn.close()
                except sqlite3.OperationalError:
                    n = 0
                if n >= 1:
                    break
            time.sleep(0.05)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the CLI and the cluster it started
        proc.wait()
    return n


def test_sigkill_mid_way_and_resume_gives_the_same_store_and_dataset(runs, tmp_path):
    out = tmp_path / "killed"
    n_at_kill = _kill_after_first_commit(out)
    rows_killed = stable_rows(out)
    assert 1 <= len(rows_killed) < 4, "the kill must happen mid-way"
    assert len({r["case_id"] for r in rows_killed}) == len(rows_killed)
    assert len(rows_killed) >= n_at_kill
    # every committed row is complete and equal to the uninterrupted run's
    reference = {r["case_id"]: r for r in stable_rows(runs / "w1")}
    for r in rows_killed:
        assert r == reference[r["case_id"]]
    proc = run_cli(out, workers=1, resume=True)
    assert f"({len(rows_killed)} already done)" in proc.stdout.replace("\n", " ")
    assert stable_rows(out) == stable_rows(runs / "w1")
    attempts = sqlite3.connect(out / "study.sqlite").execute(
        "SELECT case_id, attempts FROM cases").fetchall()
    assert all(a == 1 for _, a in attempts if _ in reference and reference[_]["status"] == "done")
    xr.testing.assert_identical(xr.open_dataset(out / "study.nc"),
                                xr.open_dataset(runs / "w1" / "study.nc"))


def test_an_existing_scheduler_runs_the_same_study(runs, tmp_path):
    """--scheduler ADDRESS: the same code path on a cluster started elsewhere (here: a
    LocalCluster of this test process) gives the same store as the built-in cluster."""
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        out = tmp_path / "sched"
        proc = subprocess.run(_cmd(out, 1)[:-2] + ["--scheduler", cluster.scheduler_address],
                              env=_env(), capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-3000:]
    assert stable_rows(out) == stable_rows(runs / "w1")

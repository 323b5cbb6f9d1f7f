"""The study store (dvpp.studies.store): one row per case, upserts, resume, kill safety."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap

import pytest

from dvpp.studies.store import Store, StoreMismatch, clean_for_json


def row(case_id, status="done", **outputs):
    return {"case_id": case_id, "status": status, "inputs": {"cant": "25 deg in"},
            "inputs_si": {"cant": 0.436}, "config_hash": "abc", "outputs": outputs or None,
            "error": None if status == "done" else "EquilibriumNotFound: none",
            "timings": {"total_s": 1.0}, "worker": "h:1", "cache_hits": {}}


def test_rows_round_trip_and_nan_becomes_null(tmp_path):
    with Store(tmp_path) as s:
        s.init_study("t", "text", resume=False)
        s.write(row("0000", heave_convergence_time_s=float("nan"), n=3, eig=[complex(-1, 2)]))
        s.write(row("0001", status="failed"))
        rows = s.rows()
        assert s.counts() == {"done": 1, "failed": 1}
        assert s.done_ids() == {"0000"}
    assert rows[0]["outputs"] == {"heave_convergence_time_s": None, "n": 3, "eig": [[-1.0, 2.0]]}
    assert rows[1]["status"] == "failed" and rows[1]["error"].startswith("EquilibriumNotFound")
    mode = sqlite3.connect(tmp_path / "study.sqlite").execute("PRAGMA journal_mode").fetchone()
    assert mode[0] == "wal"


def test_a_rewritten_case_replaces_its_row_never_duplicates(tmp_path):
    with Store(tmp_path) as s:
        s.init_study("t", "text", resume=False)
        s.write(row("0000", status="failed"))
        s.write(row("0000", x=1.0))
        rows = s.rows()
    assert len(rows) == 1 and rows[0]["status"] == "done" and rows[0]["attempts"] == 2


def test_resume_needs_the_same_study_text_and_a_new_run_needs_an_empty_store(tmp_path):
    with Store(tmp_path) as s:
        s.init_study("t", "text", resume=False)
        s.write(row("0000"))
    with Store(tmp_path) as s:
        with pytest.raises(StoreMismatch, match="--resume"):
            s.init_study("t", "text", resume=False)
        with pytest.raises(StoreMismatch, match="changed"):
            s.init_study("t", "other text", resume=True)
        s.init_study("t", "text", resume=True)
        assert s.done_ids() == {"0000"}


def test_clean_for_json_handles_numpy_and_infinities():
    import numpy as np

    out = clean_for_json({"a": np.float64(2.5), "b": [np.inf, -np.inf], "c": np.int64(3),
                          "d": np.array([1.0, np.nan])})
    assert json.dumps(out) == '{"a": 2.5, "b": [null, null], "c": 3, "d": [1.0, null]}'


WRITER = textwrap.dedent("""
    import sys
    from dvpp.studies.store import Store
    s = Store(sys.argv[1])
    s.init_study("t", "text", resume=False)
    n = 0
    while True:
        s.write({"case_id": f"{n:06d}", "status": "done", "inputs": {"n": n},
                 "outputs": {"x": float(n)}, "timings": {}})
        print(n, flush=True)
        n += 1
""")


def test_sigkill_during_writes_leaves_every_committed_case_once(tmp_path):
    """A writer killed with SIGKILL mid-stream: the store opens, holds 0..k-1 exactly once,
    and every case the writer reported committed is there."""
    env = dict(os.environ)
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)], stdout=subprocess.PIPE,
                            env=env, text=True)
    reported = []
    for line in proc.stdout:
        reported.append(int(line))
        if len(reported) >= 200:
            break
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    with Store(tmp_path) as s:
        ids = [r["case_id"] for r in s.rows()]
        ok = s.conn.execute("PRAGMA integrity_check").fetchone()[0]
    assert ok == "ok"
    assert len(ids) == len(set(ids))
    assert ids == [f"{n:06d}" for n in range(len(ids))]
    assert len(ids) >= len(reported)

"""The study's embedded store: DIR/study.sqlite, one row per case, committed as it finishes.

Table ``cases``::

    case_id TEXT PRIMARY KEY   -- '0000', '0001', ... (dvpp.studies.spec.expand_cases)
    status TEXT                -- 'done' | 'failed'
    inputs TEXT                -- JSON: parameter -> raw level (value or scale factor)
    inputs_si TEXT             -- JSON: parameter -> SI value in the validated config
    config_hash TEXT           -- SHA-256 of the validated boat and scenario
    outputs TEXT               -- JSON: flat metrics (dvpp.studies.responses), null if failed
    error TEXT                 -- the failure's message (null when done)
    traceback TEXT             -- the failure's traceback for an unexpected exception
    timings TEXT               -- JSON: validate_s, build_s, trim_s, responses_s, total_s
    worker TEXT                -- host:pid of the process that computed it
    cache_hits TEXT            -- JSON: build-cache hits of the case (dvpp.preprocess.cache)
    finished_at REAL           -- Unix time of the commit
    attempts INTEGER           -- how many times the case was computed (1 unless re-run)

plus a one-row table ``study`` (name, study file text, creation time, dvpp version).

Each case is written by the single writer (the runner's client) in its own transaction
(``INSERT ... ON CONFLICT(case_id) DO UPDATE``: a re-run failed case replaces its row, never
duplicates it). The database is in WAL mode with ``synchronous=FULL``: a commit is durable
once it returns, and a process killed at any moment (SIGKILL) leaves the last committed state,
so an interrupted study loses at most the cases in flight. ``--resume`` skips the ``done``
cases and recomputes the failed and missing ones.

Untrusted stores (issue 23): one process at a time writes a study directory (:class:`StoreLock`,
an exclusive ``flock`` on DIR/.study.lock holding the writer's host and pid: a second process
is refused at once, naming the first); :func:`check_store` refuses, before anything is
written, a store that is empty (0 bytes), not a SQLite file, damaged (``quick_check``) or a
SQLite file of something else, and a resume of a store that holds no study. A refused store is
never overwritten.
"""

import fcntl
import json
import math
import os
import socket
import sqlite3
import time
from pathlib import Path

import numpy as np

import dvpp

SCHEMA = """
CREATE TABLE IF NOT EXISTS cases (
    case_id TEXT PRIMARY KEY,
    status TEXT NOT NULL CHECK (status IN ('done', 'failed')),
    inputs TEXT NOT NULL,
    inputs_si TEXT,
    config_hash TEXT,
    outputs TEXT,
    error TEXT,
    traceback TEXT,
    timings TEXT,
    worker TEXT,
    cache_hits TEXT,
    finished_at REAL NOT NULL,
    attempts INTEGER NOT NULL DEFAULT 1
);
CREATE TABLE IF NOT EXISTS study (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    name TEXT NOT NULL,
    study_file TEXT NOT NULL,
    created_at REAL NOT NULL,
    dvpp_version TEXT NOT NULL
);
"""
JSON_COLUMNS = ("inputs", "inputs_si", "outputs", "timings", "cache_hits")
STORE_NAME = "study.sqlite"


LOCK_NAME = ".study.lock"
SQLITE_HEADER = b"SQLite format 3\x00"


class StoreError(RuntimeError):
    """A study store that cannot be used; ``str(err)`` is a one-line message."""


class StoreMismatch(StoreError):
    """The store in DIR belongs to another study (or another version of its file)."""


class StoreDamaged(StoreError):
    """DIR/study.sqlite is empty, not a SQLite database, damaged, or of something else."""


class StoreLocked(StoreError):
    """Another process holds the study directory's lock."""


class StoreLock:
    """Exclusive lock of a study directory for the life of one run (a context manager).

    ``flock(LOCK_EX | LOCK_NB)`` on DIR/.study.lock: the kernel releases it when the process
    ends, however it ends, so a killed run never leaves a stale lock. The file holds the
    holder's ``host:pid`` for the message of the process refused.
    """

    def __init__(self, out_dir):
        self.path = Path(out_dir) / LOCK_NAME
        self._fd = None

    def acquire(self):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").strip() or "unknown"
            os.close(fd)
            raise StoreLocked(f"{self.path.parent}: in use by another dvpp study (process "
                              f"{holder}); wait for it to finish or choose another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{socket.gethostname()}:{os.getpid()}\n".encode(), 0)
        self._fd = fd
        return self

    @property
    def held(self):
        """True while this object holds the lock."""
        return self._fd is not None

    def release(self):
        if self._fd is not None:
            os.ftruncate(self._fd, 0)
            os.close(self._fd)  # closing the descriptor releases the flock
            self._fd = None

    def __enter__(self):
        return self.acquire()

    def __exit__(self, *exc):
        self.release()


def check_store(out_dir, resume):
    """Refuse (StoreDamaged / StoreMismatch) a store of ``out_dir`` that cannot be used; None
    when there is none yet or it is a readable study store. Reads only, never writes."""
    path = Path(out_dir) / STORE_NAME
    if not path.exists():
        return
    size = path.stat().st_size
    keep = "it is left as it is; remove it or choose another --out"
    if size == 0:
        raise StoreDamaged(f"{path}: the store is empty (0 bytes, not a study store"
                           f"{'; nothing to resume' if resume else ''}); {keep}")
    with open(path, "rb") as f:
        header = f.read(len(SQLITE_HEADER))
    if header != SQLITE_HEADER:
        raise StoreDamaged(f"{path}: not a SQLite database (damaged or foreign file); {keep}")
    try:
        conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=5.0)
        try:
            status = conn.execute("PRAGMA quick_check").fetchone()[0]
            tables = {r[0] for r in conn.execute(
                "SELECT name FROM sqlite_master WHERE type = 'table'")}
            study = (conn.execute("SELECT COUNT(*) FROM study").fetchone()[0]
                     if "study" in tables else 0)
        finally:
            conn.close()
    except sqlite3.DatabaseError as exc:
        raise StoreDamaged(f"{path}: the store is damaged ({' '.join(str(exc).split())}); "
                           f"{keep}") from None
    if status != "ok":
        raise StoreDamaged(f"{path}: the store is damaged (SQLite quick_check: "
                           f"{' '.join(str(status).split())[:120]}); {keep}")
    if tables and not {"cases", "study"} <= tables:
        raise StoreDamaged(f"{path}: a SQLite database of something else (tables "
                           f"{', '.join(sorted(tables)[:5])}), not a study store; {keep}")
    if resume and not study:
        raise StoreMismatch(f"{path}: the store holds no study to resume; run without "
                            f"--resume to start it, or choose another --out")


class Store:
    """The SQLite store of one study directory (module docstring)."""

    def __init__(self, out_dir):
        self.path = Path(out_dir) / STORE_NAME
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.conn = sqlite3.connect(self.path, isolation_level=None, timeout=30.0)
        self.conn.execute("PRAGMA journal_mode=WAL")
        self.conn.execute("PRAGMA synchronous=FULL")
        self.conn.executescript(SCHEMA)

    def close(self):
        self.conn.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def init_study(self, name, study_text, resume):
        """Record the study; with ``resume`` the stored study file must be the same text."""
        cur = self.conn.execute("SELECT name, study_file FROM study WHERE id = 1").fetchone()
        n_cases = self.conn.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
        if cur is not None and n_cases:
            if not resume:
                raise StoreMismatch(f"{self.path} already holds {n_cases} cases of study "
                                    f"{cur[0]!r}: use --resume to continue it or another --out")
            if cur[1] != study_text:
                raise StoreMismatch(f"{self.path}: the study file changed since this store was "
                                    f"written; resume only with the same file, or use another --out")
            return
        self.conn.execute("BEGIN IMMEDIATE")
        self.conn.execute("DELETE FROM study")
        self.conn.execute("INSERT INTO study VALUES (1, ?, ?, ?, ?)",
                          (name, study_text, time.time(), dvpp.__version__))
        self.conn.execute("COMMIT")

    def done_hashes(self):
        """{case_id: config_hash} of the 'done' cases."""
        return dict(self.conn.execute("SELECT case_id, config_hash FROM cases WHERE status='done'"))

    def done_ids(self):
        """case_ids with status 'done'."""
        return {r[0] for r in self.conn.execute("SELECT case_id FROM cases WHERE status='done'")}

    def write(self, row):
        """Commit one case row (dict from dvpp.studies.case.evaluate_case) in its own transaction."""
        values = {k: row.get(k) for k in ("case_id", "status", "config_hash", "error",
                                          "traceback", "worker")}
        for k in JSON_COLUMNS:
            v = row.get(k)
            values[k] = None if v is None else json.dumps(clean_for_json(v), sort_keys=True,
                                                          allow_nan=False)
        values["finished_at"] = time.time()
        cols = list(values)
        sql = (f"INSERT INTO cases ({', '.join(cols)}) VALUES ({', '.join('?' for _ in cols)}) "
               f"ON CONFLICT(case_id) DO UPDATE SET "
               + ", ".join(f"{c}=excluded.{c}" for c in cols if c != "case_id")
               + ", attempts = cases.attempts + 1")
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            self.conn.execute(sql, [values[c] for c in cols])
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise

    def rows(self):
        """Every case row as a dict (JSON columns decoded), ordered by case_id."""
        cur = self.conn.execute("SELECT * FROM cases ORDER BY case_id")
        names = [d[0] for d in cur.description]
        out = []
        for r in cur.fetchall():
            d = dict(zip(names, r))
            for k in JSON_COLUMNS:
                d[k] = json.loads(d[k]) if d[k] is not None else None
            out.append(d)
        return out

    def counts(self):
        """{'done': n, 'failed': m}."""
        out = {"done": 0, "failed": 0}
        for status, n in self.conn.execute("SELECT status, COUNT(*) FROM cases GROUP BY status"):
            out[status] = n
        return out


def clean_for_json(obj):
    """A copy of ``obj`` with numpy scalars as Python numbers, complex numbers as [re, im]
    and NaN or infinities as None (JSON null)."""
    if isinstance(obj, dict):
        return {str(k): clean_for_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [clean_for_json(v) for v in obj]
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, complex):
        return [clean_for_json(obj.real), clean_for_json(obj.imag)]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj

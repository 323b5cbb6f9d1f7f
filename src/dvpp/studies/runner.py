"""Run a study's cases on dask.distributed; the client is the store's single writer.

By default a LocalCluster of N worker processes (``threads_per_worker=1``, ``processes=True``:
the numba kernels hold the GIL-free loop of one case per core); ``scheduler`` connects to an
existing cluster instead through the same code path (``Client(address)``), so a study moves to
many machines without changes (every machine needs dvpp installed and the study's files at
the same paths). Cases are submitted at once and gathered with ``as_completed``; each finished
case is committed to the store (dvpp.studies.store) before the next result is read.

The numba kernels are compiled with ``cache=True`` and their cache sits on disk in
``~/.cache/dvpp/numba/<hash of the core sources>`` (dvpp.core; ``DVPP_NUMBA_CACHE`` or
``NUMBA_CACHE_DIR`` move it), shared by every process that imports the same dvpp. The explicit
warm-up step (:func:`warm_up`) runs first in the client (compiling once if the cache is cold)
and then on every worker, where it must only *load*: it returns the numba cache hits and
misses of the core kernels, and a worker that compiled is reported (``warm_up['compiled']``).

Ctrl-C (KeyboardInterrupt, or dvpp.interrupt.Interrupted under the CLI's handler) cancels the cases in flight and closes the cluster; everything
committed stays in the store, and ``resume`` continues from there. The LocalCluster's worker
processes are started with SIGINT ignored, so that only the client reacts to it.
"""

import re
import signal
import threading
import time

from dvpp.interrupt import Interrupted
from dvpp.studies.case import evaluate_case
from dvpp.studies.store import Store, StoreMismatch

#: Per-case timeout of a worker that never answers is left to dask; a case whose worker died
#: more than this many times is recorded failed (KilledWorker).
ALLOWED_FAILURES = 2
#: thread-count variables set to 1 in a LocalCluster's worker processes before they start
WORKER_THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                      "NUMBA_NUM_THREADS")


def numba_cache_stats():
    """(hits, misses) summed over the compiled dispatchers of dvpp.core's modules."""
    import sys

    hits = misses = 0
    for name, mod in list(sys.modules.items()):
        if not name.startswith("dvpp.core") or mod is None:
            continue
        for obj in vars(mod).values():
            stats = getattr(obj, "stats", None)
            if stats is None or not hasattr(stats, "cache_hits"):
                continue
            hits += sum(stats.cache_hits.values())
            misses += sum(stats.cache_misses.values())
    return hits, misses


def warm_up(study, base_trim=False):
    """Load (or compile) every kernel a case uses, on the first case's model; stats dict.

    Builds the first case, evaluates the loads and integrates zero steps (what the trim and
    the simulation call first), and reports the numba cache hits and misses it caused. With
    ``base_trim`` (on the workers) it also solves the base design's trim that every case of
    this process starts from (dvpp.studies.case.base_trim_start, cached per process), so that
    this once-per-worker cost is start-up (``base_trim_s``), not the first case's.
    """
    import os

    import numpy as np

    from dvpp.core import layout as L
    from dvpp.core.integrate import integrate
    from dvpp.core.loads import loads
    from dvpp.simulation.model import build_model
    from dvpp.studies.spec import validate_case

    t0 = time.perf_counter()
    h0, m0 = numba_cache_stats()
    boat, scenario = validate_case(study, study.cases[0])
    built = build_model(boat, scenario)
    from dvpp.core.model import n_states

    x = np.zeros(n_states(built.model))
    x[L.U] = 10.0
    scr = built.scratch()
    tau = np.zeros(6)
    loads(-1.0, x, built.control_base.copy(), built.model, scr, True, tau)
    n_elem = len(built.element_names)
    rec = (np.zeros(2), np.zeros((2, x.shape[0])), np.zeros((2, 6)), np.zeros((2, n_elem, 6)),
           np.zeros((2, n_elem, L.N_DIAG)), np.zeros((2, len(built.control_names))))
    integrate(x, 0.0, 0, 0.01, 1, built.model, scr, *rec)
    h1, m1 = numba_cache_stats()
    out = {"pid": os.getpid(), "cache_hits": h1 - h0, "cache_misses": m1 - m0,
           "compiled": (m1 - m0) > 0,
           "threads_env": {k: os.environ.get(k) for k in WORKER_THREAD_VARS}}
    if base_trim:
        from dvpp.studies.case import base_trim_start

        t = time.perf_counter()
        base_trim_start(study)
        out["base_trim_s"] = time.perf_counter() - t
    # the first run of the dispatchers above loads the rest lazily; count from here on
    out["seconds"] = time.perf_counter() - t0
    return out


def _failed_row(case, message):
    return {"case_id": case.case_id, "status": "failed", "inputs": dict(case.inputs),
            "inputs_si": {}, "config_hash": None, "outputs": None, "error": message,
            "traceback": None, "timings": {}, "worker": None, "cache_hits": {}}


#: Seconds given to a connection to ``--scheduler`` before the study is refused.
SCHEDULER_TIMEOUT_S = 5.0
_HOST = r"(?:[A-Za-z0-9](?:[A-Za-z0-9-]{0,61}[A-Za-z0-9])?(?:\.[A-Za-z0-9](?:[A-Za-z0-9-]{0,61}" \
        r"[A-Za-z0-9])?)*|\[[0-9A-Fa-f:.]{2,45}\])"
_ADDRESS_RE = re.compile(rf"^(?:(?:tcp|tls|ws|wss|ucx)://)?{_HOST}:(\d{{1,5}})$")


class SchedulerError(OSError):
    """``--scheduler`` is not an address, or no dask scheduler answers there; one-line message."""


def check_scheduler_address(address):
    """``address`` if it reads as a dask scheduler address (``[tcp://]host:port``, also tls,
    ws, wss, ucx; port 1 to 65535); else SchedulerError naming the option."""
    match = _ADDRESS_RE.match(address) if isinstance(address, str) and len(address) <= 300 \
        else None
    if match is None or not 1 <= int(match.group(1)) <= 65535:
        shown = address if len(str(address)) <= 80 else f"{str(address)[:80]}..."
        raise SchedulerError(f"<command line>: --scheduler: expected the address of a dask "
                             f"scheduler such as tcp://host:8786 or host:8786, got {shown!r}")
    return address


def connect_scheduler(address, timeout=SCHEDULER_TIMEOUT_S):
    """A dask Client of the scheduler at ``address``, or SchedulerError within about
    ``timeout`` seconds: nothing listening, something that is not a dask scheduler (whose
    answer dask may misread as a frame of exabytes: MemoryError), a refused handshake."""
    from dask.distributed import Client

    check_scheduler_address(address)
    try:
        return Client(address, timeout=f"{timeout:g}s")
    except MemoryError:
        raise SchedulerError(f"<command line>: --scheduler: {address!r} answered, but not as a "
                             f"dask scheduler (its reply could not be read)") from None
    except Exception as exc:  # noqa: BLE001 (dask raises OSError, TimeoutError, ValueError...)
        reason = " ".join(f"{type(exc).__name__}: {exc}".split())[:160]
        raise SchedulerError(f"<command line>: --scheduler: no dask scheduler answered at "
                             f"{address!r} within {timeout:g} s ({reason})") from None


def open_client(workers=2, scheduler=None):
    """(client, cluster or None, start-up time [s]): a LocalCluster or a given scheduler."""
    import logging

    import dask
    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    if scheduler:
        client = scheduler if not isinstance(scheduler, str) else connect_scheduler(scheduler)
        cluster = None
    else:
        # the worker processes ignore Ctrl-C (SIGINT reaches the whole terminal process
        # group): the client alone handles it and closes the cluster, without a traceback from
        # every worker. An ignored SIGINT is inherited by the spawned interpreters.
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            # one thread per worker process for every library (set before the worker imports
            # numpy; dask's defaults already hold OMP/MKL/OPENBLAS = 1, kept explicit here)
            with dask.config.set({f"distributed.nanny.pre-spawn-environ.{k}": 1
                                  for k in WORKER_THREAD_VARS}):
                cluster = LocalCluster(n_workers=int(workers), threads_per_worker=1,
                                       processes=True, dashboard_address=None,
                                       silence_logs=logging.ERROR)
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        client = Client(cluster)
    client.wait_for_workers(1 if scheduler else int(workers))
    return client, cluster, time.perf_counter() - t0


def run_study_cases(study, out_dir, workers=2, scheduler=None, resume=False, progress=None,
                    expected_hashes=None):
    """Run the cases of ``study`` not yet done into DIR/study.sqlite; a summary dict.

    With ``resume`` and ``expected_hashes`` ({case_id: config hash}, dvpp.studies.spec.
    validate_all), a done case whose stored hash differs (the boat or scenario file changed
    since) raises StoreMismatch instead of mixing two designs in one store.

    ``progress(done, failed, total)`` is called after every committed case (and once at the
    start). Returns keys: total, skipped, done, failed, interrupted, wall_s (cases only),
    startup_s (cluster), warm_up (client and per-worker stats), workers.
    """
    import dask
    from dask.distributed import as_completed

    store = Store(out_dir)
    try:
        store.init_study(study.spec.name, study.text, resume)
        done_before = store.done_ids() if resume else set()
        if resume and expected_hashes:
            stale = sorted(cid for cid, h in store.done_hashes().items()
                           if cid in expected_hashes and expected_hashes[cid] != h)
            if stale:
                raise StoreMismatch(
                    f"{store.path}: {len(stale)} done cases (e.g. case {stale[0]}) were computed "
                    f"from other boat or scenario files (their config hash differs); resume "
                    f"only with the same files, or use another --out")
        todo = [c for c in study.cases if c.case_id not in done_before]
        counts = {"done": 0, "failed": 0}
        total = len(todo)
        summary = {"total": len(study.cases), "skipped": len(done_before), "done": 0,
                   "failed": 0, "interrupted": False, "wall_s": 0.0, "startup_s": 0.0,
                   "warm_up": {}, "workers": 0}
        # a given scheduler is reached first, so that a wrong address fails within seconds
        remote = connect_scheduler(scheduler) if scheduler and todo else None
        if progress:
            progress(0, 0, total)
        if not todo:
            return summary
        summary["warm_up"]["client"] = warm_up(study)
        with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES}):
            client, cluster, startup = open_client(workers, remote)
        summary["startup_s"] = startup
        try:
            summary["workers"] = len(client.scheduler_info()["workers"])
            t_w = time.perf_counter()
            summary["warm_up"]["workers"] = list(client.run(warm_up, study, True).values())
            summary["warm_up"]["workers_s"] = time.perf_counter() - t_w
            t0 = time.perf_counter()
            [study_f] = client.scatter([study], broadcast=True)
            futures = {client.submit(evaluate_case, study_f, c, pure=False): c for c in todo}
            try:
                for fut in as_completed(futures):
                    case = futures[fut]
                    if fut.status == "finished":
                        row = fut.result()
                    else:
                        exc = fut.exception()
                        row = _failed_row(case, f"{type(exc).__name__}: {exc}")
                    store.write(row)
                    counts[row["status"]] += 1
                    fut.release()
                    if progress:
                        progress(counts["done"], counts["failed"], total)
            except (KeyboardInterrupt, Interrupted):  # Ctrl-C, or dvpp's CLI signal handler
                summary["interrupted"] = True
                client.cancel(list(futures))
            summary["wall_s"] = time.perf_counter() - t0
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        summary.update(counts)
        return summary
    finally:
        store.close()


def rich_progress(console=None):
    """(context manager, callback) of a rich progress bar: cases done, failed, ETA."""
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn, TimeRemainingColumn)

    bar = Progress(TextColumn("cases"), BarColumn(), MofNCompleteColumn(),
                   TextColumn("[red]{task.fields[failed]} failed"), TimeElapsedColumn(),
                   TextColumn("ETA"), TimeRemainingColumn(), console=console, transient=False)
    task = bar.add_task("cases", total=1, failed=0)

    def callback(done, failed, total):
        bar.update(task, completed=done + failed, total=max(total, 1), failed=failed)

    return bar, callback

"""Hostile input to ``dvpp study`` (issue 23, item 3): absurd sweeps are counted before they
are expanded and refused above --max-cases; --scheduler is checked as an address and its
connection given a short timeout; one process at a time writes an output directory; an empty,
truncated, garbage or foreign store is refused in one line and left byte for byte as it was;
a resume of a store without a study says so; SIGTERM exits 143. Each refusal: exit 2, one line
naming the option or key, no traceback, within the watchdog's few seconds."""

import os
import signal
import socket
import sqlite3
import threading
import time
from pathlib import Path

import pytest
import yaml
from reliability_helpers import run_cli
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.interrupt import Interrupted
from dvpp.studies.store import STORE_NAME, Store, StoreLock

REPO = Path(__file__).resolve().parents[2]
FAST_S = 60.0  # a refusal answers long before this (the process start included)


def write_study(tmp_path, parameters=None, mode="product"):
    data = {"name": "t", "boat": str(REPO / "boats" / "ultime32.yaml"),
            "scenario": str(REPO / "scenarios" / "heave_dirac.yaml"), "perturbations": ["heave"],
            "duration": "10 s", "sweep": {"mode": mode, "parameters": parameters or [
                {"name": "cant", "path": "appendages[foil_starboard].cant",
                 "values": ["25 deg in"]}]}}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _refused(code, out, err, *needles):
    assert code == 2, (code, out, err)
    assert "Traceback" not in out + err
    lines = [x for x in err.splitlines() if x.strip()]
    assert len(lines) == 1, err
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def test_a_billion_levels_range_is_counted_and_refused(tmp_path):
    study = write_study(tmp_path, [{"path": "mass.cg[0]", "range": {
        "start": 0.0, "stop": 1.0, "step": 1e-9, "unit": "m"}}])
    t = time.perf_counter()
    line = _refused(*run_cli("study", study, "--out", tmp_path / "o", timeout=FAST_S),
                    "sweep", "1000000000 cases", "--max-cases")
    assert time.perf_counter() - t < FAST_S
    assert "allowed at most 200000" in line
    assert not (tmp_path / "o").exists()


def test_a_product_of_1e8_cases_is_refused_with_its_count(tmp_path):
    values = [f"{v} deg in" for v in range(100)]
    params = [{"name": f"p{i}", "path": "appendages[foil_starboard].cant", "values": values}
              for i in range(4)]
    _refused(*run_cli("study", write_study(tmp_path, params), "--out", tmp_path / "o",
                      timeout=FAST_S), "100000000 cases")


def test_max_cases_option_lowers_the_limit(tmp_path):
    values = [f"{v} deg in" for v in (20, 22, 24)]
    study = write_study(tmp_path, [{"path": "appendages[foil_starboard].cant",
                                    "values": values}])
    result = CliRunner().invoke(app, ["study", str(study), "--out", str(tmp_path / "o"),
                                      "--max-cases", "2"])
    assert result.exit_code == 2
    assert "3 cases (allowed at most 2" in result.output


@pytest.mark.parametrize("address", ["not an address", "tcp://", "host:0", "host:99999",
                                     "tcp://a b:1", "x" * 400 + ":1"])
def test_scheduler_must_be_an_address(tmp_path, address):
    result = CliRunner().invoke(app, ["study", str(write_study(tmp_path)), "--out",
                                      str(tmp_path / "o"), "--scheduler", address])
    assert result.exit_code == 2, result.output
    assert result.output.startswith("<command line>: --scheduler: expected the address")
    assert len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_scheduler_with_nothing_listening_fails_fast(tmp_path):
    t = time.perf_counter()
    _refused(*run_cli("study", write_study(tmp_path), "--out", tmp_path / "o", "--scheduler",
                      f"tcp://127.0.0.1:{_free_port()}", timeout=FAST_S),
             "--scheduler", "no dask scheduler answered")
    assert time.perf_counter() - t < FAST_S


def test_scheduler_that_is_not_a_dask_scheduler_fails_in_one_line(tmp_path):
    """A server that answers garbage (here: an HTTP-like reply of 64 bytes of 0xff, which dask
    reads as a frame length of exabytes: MemoryError on main)."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(4)
    stop = threading.Event()

    def serve():
        server.settimeout(0.2)
        while not stop.is_set():
            try:
                conn, _ = server.accept()
            except OSError:
                continue
            try:
                conn.sendall(b"\xff" * 64 + b"HTTP/1.0 200 OK\r\n\r\nhello")
                time.sleep(0.5)
            except OSError:
                pass
            finally:
                conn.close()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    try:
        port = server.getsockname()[1]
        _refused(*run_cli("study", write_study(tmp_path), "--out", tmp_path / "o",
                          "--scheduler", f"tcp://127.0.0.1:{port}", timeout=FAST_S),
                 "--scheduler")
    finally:
        stop.set()
        thread.join(2)
        server.close()


def test_a_second_process_on_the_same_out_exits_2_at_once_naming_the_holder(tmp_path):
    out = tmp_path / "o"
    with StoreLock(out):
        t = time.perf_counter()
        line = _refused(*run_cli("study", write_study(tmp_path), "--out", out,
                                 timeout=FAST_S), "in use by another dvpp study",
                        f":{os.getpid()}")
        assert time.perf_counter() - t < FAST_S
    assert str(out) in line
    assert not (out / STORE_NAME).exists()


def _real_store(out):
    with Store(out) as store:
        store.init_study("t", "name: t\n", resume=False)
        for i in range(200):
            store.write({"case_id": f"{i:04d}", "status": "failed", "inputs": {"i": i},
                         "error": "x" * 200})
    for suffix in ("-wal", "-shm"):
        Path(str(out / STORE_NAME) + suffix).unlink(missing_ok=True)
    return (out / STORE_NAME).read_bytes()


@pytest.mark.parametrize("damage", ["empty", "garbage", "header", "half", "foreign"])
@pytest.mark.parametrize("resume", [False, True])
def test_a_damaged_store_is_refused_in_one_line_and_never_overwritten(tmp_path, damage,
                                                                      resume):
    out = tmp_path / "o"
    out.mkdir()
    path = out / STORE_NAME
    if damage == "empty":
        path.write_bytes(b"")
    elif damage == "garbage":
        path.write_bytes(os.urandom(8192))
    elif damage == "header":
        data = _real_store(out)
        path.write_bytes(b"not a sqlite hdr" + data[16:])
    elif damage == "half":
        data = _real_store(out)
        path.write_bytes(data[:len(data) // 2])
    else:
        conn = sqlite3.connect(path)
        conn.execute("CREATE TABLE photos (id INTEGER, data BLOB)")
        conn.commit()
        conn.close()
    before = path.read_bytes()
    args = ["study", write_study(tmp_path), "--out", out] + (["--resume"] if resume else [])
    _refused(*run_cli(*args, timeout=FAST_S), str(path), "left as it is")
    assert path.read_bytes() == before


def test_resuming_a_store_without_a_study_says_so(tmp_path):
    out = tmp_path / "o"
    Store(out).close()  # the schema, but no study recorded
    before = (out / STORE_NAME).read_bytes()
    _refused(*run_cli("study", write_study(tmp_path), "--out", out, "--resume",
                      timeout=FAST_S), "holds no study to resume")
    assert (out / STORE_NAME).read_bytes() == before


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_during_a_study_exits_128_plus_its_number(monkeypatch, tmp_path, signum,
                                                          code):
    """Before the cases ran (the handler raised) and while they ran (the runner caught it
    and returned an interrupted summary): the exit code is the signal's, not always 130."""
    import dvpp.interrupt as interrupt
    import dvpp.run

    def raising(*args, **kwargs):
        raise Interrupted(signum)

    monkeypatch.setattr(dvpp.run, "run_study", raising)
    result = CliRunner().invoke(app, ["study", str(write_study(tmp_path)), "--out",
                                      str(tmp_path / "o")])
    assert result.exit_code == code, result.output

    def interrupted(*args, **kwargs):
        return {"done": 1, "failed": 0, "skipped": 0, "total": 3, "interrupted": True,
                "store_counts": {"done": 1, "failed": 0}, "wall_s": 1.0, "workers": 2,
                "startup_s": 1.0, "outputs": []}

    monkeypatch.setattr(dvpp.run, "run_study", interrupted)
    monkeypatch.setattr(interrupt, "received", lambda: signum)
    result = CliRunner().invoke(app, ["study", str(write_study(tmp_path)), "--out",
                                      str(tmp_path / "o")])
    assert result.exit_code == code, result.output


def test_sigterm_to_a_study_process_exits_143(tmp_path):
    """A real process: SIGTERM while the study loads and validates its case (main: 130)."""
    from reliability_helpers import finish, start_cli

    proc = start_cli("study", write_study(tmp_path), "--out", tmp_path / "o")
    time.sleep(2.0)
    proc.send_signal(signal.SIGTERM)
    code, out, err = finish(proc, timeout=FAST_S)
    assert code == 143, (code, out, err)
    assert "Traceback" not in out + err
    assert len([x for x in err.splitlines() if x.strip()]) == 1, err

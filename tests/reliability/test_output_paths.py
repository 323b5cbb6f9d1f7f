"""``--out`` is checked before anything is computed (issue 9, item 3): a file, a path below a
file, a directory that cannot be created or written, or one holding files dvpp did not write
give one line and exit code 2, at once (no simulation: the check runs right after the
configuration is loaded)."""

import os

import pytest
from typer.testing import CliRunner

import dvpp.run
from dvpp.cli import app
from dvpp.simulation.output_set import OutputPathError, OutputSet, check_output_dir

from reliability_helpers import BOAT, DEMO

runner = CliRunner()


@pytest.fixture(autouse=True)
def nothing_is_computed(monkeypatch):
    """The --out check comes before the model is built: building it fails these tests."""
    def refuse(*args, **kwargs):
        raise AssertionError("the model was built before --out was checked")
    monkeypatch.setattr(dvpp.run, "simulate_case", refuse)


def _simulate_out(out):
    res = runner.invoke(app, ["simulate", str(BOAT), "--scenario", str(DEMO), "--out", str(out)])
    return res, None


def _assert_one_line_exit_2(res, *words):
    assert res.exit_code == 2, (res.exit_code, res.output, res.stderr)
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith("<command line>: --out: ")
    for w in words:
        assert w in lines[0], lines[0]
    assert "Traceback" not in res.output + res.stderr
    assert res.exception is None or isinstance(res.exception, SystemExit)


def test_out_is_a_file(tmp_path):
    target = tmp_path / "results.txt"
    target.write_text("not a directory")
    res, _ = _simulate_out(target)
    _assert_one_line_exit_2(res, "is a file")
    assert target.read_text() == "not a directory"


def test_out_below_a_file(tmp_path):
    (tmp_path / "f").write_text("x")
    res, _ = _simulate_out(tmp_path / "f" / "sub" / "out")
    _assert_one_line_exit_2(res, "cannot be created", "is a file")


def test_out_that_cannot_be_created(tmp_path):
    """/proc refuses new directories even to root (ENOENT); a real OSError becomes one line."""
    if not os.path.isdir("/proc/self"):
        pytest.skip("no /proc")
    res, _ = _simulate_out("/proc/dvpp_out_test/run")
    _assert_one_line_exit_2(res, "cannot be created")


def test_out_not_writable(tmp_path, monkeypatch):
    """A read-only parent (os.access says no: as root a chmod does not stop writing, so the
    permission answer is patched; the real refusal is test_out_that_cannot_be_created)."""
    parent = tmp_path / "ro"
    parent.mkdir()
    real = os.access
    monkeypatch.setattr(os, "access", lambda p, mode, **kw: False if str(p) == str(parent)
                        else real(p, mode, **kw))
    res, _ = _simulate_out(parent / "out")
    _assert_one_line_exit_2(res, "not writable")
    assert list(parent.iterdir()) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only directories")
def test_out_read_only_directory_really(tmp_path):
    parent = tmp_path / "ro"
    parent.mkdir()
    parent.chmod(0o555)
    try:
        res, _ = _simulate_out(parent / "out")
        _assert_one_line_exit_2(res, "not writable")
    finally:
        parent.chmod(0o755)


def test_out_with_foreign_files_is_refused(tmp_path):
    """The set replaces the directory whole, so files dvpp did not write are never deleted."""
    target = tmp_path / "mine"
    target.mkdir()
    (target / "notes.txt").write_text("keep me")
    res, _ = _simulate_out(target)
    _assert_one_line_exit_2(res, "notes.txt")
    assert (target / "notes.txt").read_text() == "keep me"


def test_out_current_directory_is_refused(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(OutputPathError, match="current directory"):
        check_output_dir(".")


def test_output_set_swaps_whole_and_discards_on_error(tmp_path):
    """Old set -> new set in one swap; an exception before the commit leaves the old set."""
    target = tmp_path / "out"
    with OutputSet(target) as oset:
        oset.path("summary.json").write_text("old")
        oset.path("timeseries.csv").write_text("old")
        oset.commit()
    assert sorted(p.name for p in target.iterdir()) == ["summary.json", "timeseries.csv"]
    with pytest.raises(RuntimeError):
        with OutputSet(target) as oset:
            oset.path("summary.json").write_text("new")
            raise RuntimeError("writer failed")
    assert (target / "summary.json").read_text() == "old"
    with OutputSet(target) as oset:
        oset.path("summary.json").write_text("new")
        oset.commit()
    assert [p.name for p in target.iterdir()] == ["summary.json"]  # no mix with the old set
    assert (target / "summary.json").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no temporary directory left
    assert oct(target.stat().st_mode & 0o777) == oct(0o777 & ~_umask())


def _umask():
    m = os.umask(0)
    os.umask(m)
    return m


def test_stale_temp_dir_of_a_dead_process_is_removed(tmp_path):
    stale = tmp_path / ".out.tmp-999999999-abc"
    stale.mkdir()
    (stale / "timeseries.nc").write_text("half")
    with OutputSet(tmp_path / "out") as oset:
        oset.commit()
    assert not stale.exists()

"""Degenerate configurations are configuration errors naming the key path (issue 9, item 5):
hulls whose sections all have zero area (no displacement), a boat heavier than the water its
hulls can displace (it cannot float at rest), all six DOFs locked; and an unreadable boat,
scenario or offsets file gives the one line ``<file>: cannot be read (permission denied)``.

All through ``dvpp check`` and ``dvpp simulate`` in-process (typer's CliRunner): every refusal
happens while loading the files, before anything is built or computed."""

import pathlib

import pytest
import yaml
from reliability_helpers import BOAT, DEMO, box_offsets_csv, write_box_boat
from typer.testing import CliRunner

from dvpp.cli import app

runner = CliRunner()


def _invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def _error_lines(res):
    return [ln for ln in res.stderr.splitlines() if ln.strip() and not ln.startswith("warning:")]


def _assert_config_error(res, *fragments):
    assert res.exit_code == 2, (res.exit_code, res.stdout, res.stderr)
    assert res.exception is None or isinstance(res.exception, SystemExit)
    assert "Traceback" not in res.stdout + res.stderr
    lines = _error_lines(res)
    assert any(all(f in ln for f in fragments) for ln in lines), lines
    return lines


def test_box_boat_is_valid(tmp_path):
    """The reference: the box boat (10 m x 2 m x 1.5 m = 30 m^3, 2 t) passes check."""
    res = _invoke("check", write_box_boat(tmp_path))
    assert res.exit_code == 0, res.stderr


def test_hull_with_zero_area_sections_is_an_error(tmp_path):
    boat = write_box_boat(tmp_path, offsets_csv=box_offsets_csv(beam=0.0))
    lines = _assert_config_error(_invoke("check", boat), "hulls[0].offsets", "zero area")
    assert all(ln.startswith(str(boat)) for ln in lines)
    _assert_config_error(_invoke("simulate", boat, "--out", tmp_path / "out"),
                         "hulls[0].offsets", "zero area")
    assert not (tmp_path / "out").exists()


def test_boat_that_cannot_float_at_rest_is_an_error(tmp_path):
    """40 t in a 30 m^3 box (30.75 t of sea water fully immersed)."""
    boat = write_box_boat(tmp_path, mass={"lightship": "40 t", "cg": ["5 m", "0 m", "0.3 m"],
                                          "gyradius": ["0.8 m", "2.5 m", "2.6 m"]})
    line = _assert_config_error(_invoke("check", boat), "mass.lightship", "cannot float")[0]
    assert "40 t" in line and "30.75 t" in line


def test_all_dofs_locked_is_an_error(tmp_path):
    data = yaml.safe_load(DEMO.read_text())
    data["dofs"] = {"locked": ["surge", "sway", "heave", "roll", "pitch", "yaw"]}
    scenario = tmp_path / "locked.yaml"
    scenario.write_text(yaml.safe_dump(data))
    _assert_config_error(_invoke("check", BOAT, scenario), str(scenario), "dofs.locked",
                         "nothing can move")
    _assert_config_error(_invoke("simulate", BOAT, "--scenario", scenario, "--out",
                                 tmp_path / "out"), "dofs.locked")
    assert not (tmp_path / "out").exists()


def _deny_reading(monkeypatch, denied):
    """Path.read_text raises PermissionError for ``denied`` (tests run as root, where a
    chmod 000 file stays readable; the error is the one the OS gives a normal user)."""
    real = pathlib.Path.read_text
    denied = {str(p) for p in denied}

    def read_text(self, *args, **kwargs):
        if str(self) in denied:
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, *args, **kwargs)

    monkeypatch.setattr(pathlib.Path, "read_text", read_text)


@pytest.mark.parametrize("which", ["boat", "scenario"])
def test_unreadable_file_is_one_line(tmp_path, monkeypatch, which):
    scenario = tmp_path / "s.yaml"
    scenario.write_text(DEMO.read_text())
    target = BOAT if which == "boat" else scenario
    _deny_reading(monkeypatch, [target])
    for args in (("check", BOAT, scenario),
                 ("simulate", BOAT, "--scenario", scenario, "--out", tmp_path / "out")):
        res = _invoke(*args)
        assert res.exit_code == 2, res.stderr
        assert _error_lines(res) == [f"{target}: cannot be read (permission denied)"]
    assert not (tmp_path / "out").exists()


def test_unreadable_offsets_csv_names_the_key(tmp_path, monkeypatch):
    boat = write_box_boat(tmp_path)
    csv = tmp_path / "data" / "box.csv"
    _deny_reading(monkeypatch, [csv])
    lines = _assert_config_error(_invoke("check", boat), "hulls[0].offsets",
                                 "cannot be read (permission denied)")
    assert len(lines) == 1

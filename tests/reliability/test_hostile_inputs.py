"""Hostile and absurd input (issue 23, item 6): every input the issue lists, through the
command line, answers with exit code 2 and one line naming the key (or the option), without a
traceback, within a few seconds. The file inputs are in hostile_cases.py (shared with the
check/simulate contract); the study and store inputs in test_hostile_studies.py; the
resources in test_hostile_resources.py; the fuzzers in test_fuzz_hostile.py."""

import time

import pytest
from hostile_cases import CASES, write_case
from reliability_helpers import BOAT, run_cli
from typer.testing import CliRunner

from dvpp.cli import app

runner = CliRunner()
FEW_S = 5.0  # in-process answer [s]: the parser and the checks, nothing computed
PROCESS_S = 60.0  # watchdog of a fresh process (interpreter and imports included)


def _one_line(res, *needles):
    assert res.exit_code == 2, (res.exit_code, res.stdout, res.stderr)
    text = res.stdout + res.stderr
    assert "Traceback" not in text and res.exception is None or \
        isinstance(res.exception, SystemExit), repr(res.exception)
    lines = [x for x in res.stderr.splitlines() if x.strip() and not x.startswith("warning:")]
    assert len(lines) == 1, res.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_file_value_is_one_line_naming_its_key(tmp_path, case):
    boat, scenario = write_case(tmp_path / "case", case)
    t = time.perf_counter()
    res = runner.invoke(app, ["check", str(boat), str(scenario)])
    assert time.perf_counter() - t < FEW_S
    line = _one_line(res, case[4])
    assert len(line) < 600, line  # a 5000-digit value is not echoed whole


@pytest.mark.parametrize("case", [c for c in CASES if c[0] in (
    "power_tower_mass", "huge_integer_strips", "nested_10000", "file_name_305_chars")],
    ids=lambda c: c[0])
def test_bad_file_value_in_a_fresh_process(tmp_path, case):
    """The cases that hung or crashed the interpreter on main, in a real process."""
    boat, scenario = write_case(tmp_path / "case", case)
    code, out, err = run_cli("check", boat, scenario, timeout=PROCESS_S)
    assert code == 2 and "Traceback" not in out + err, err
    assert case[4] in err


LOADS = ["loads", str(BOAT), "--element", "foil_starboard"]
SEAKEEPING = ["seakeeping", "--period", "8s"]


@pytest.mark.parametrize(("args", "option"), [
    (LOADS + ["--speed", "9**9**9kn"], "--speed"),
    (LOADS + ["--speed", "-15m/s"], "--speed"),
    (LOADS + ["--speed", "1e300m/s"], "--speed"),
    (LOADS + ["--speed", "15m/s", "--aoa", "400deg"], "--aoa"),
    (LOADS + ["--speed", "15m/s", "--heel", "120deg"], "--heel"),
    (LOADS + ["--speed", "15m/s", "--ride-height", "1e300 m"], "--ride-height"),
    (LOADS + ["--speed", "15 m/s", "--leeway", "nan deg"], "--leeway"),
    (["seakeeping", "--speed", "9**9**9kn", "--period", "8s"], "--speed"),
    (["seakeeping", "--speed", "1e300kn", "--period", "8s"], "--speed"),
    (["seakeeping", "--speed", "30kn", "--period", "1e-300s"], "--period"),
    (["seakeeping", "--speed", "30kn", "--period", "8s", "--heading", "400deg"], "--heading"),
    (["seakeeping", "--speed", "30kn", "--period", "8s", "--amplitude", "-1m"], "--amplitude"),
    (["seakeeping", "--speed", "30kn", "--period", "8s", "--depth", "0m"], "--depth"),
    (["equilibrium", str(BOAT), "--tws", "9**9**9kn", "--twa", "120deg"], "tws"),
    (["equilibrium", str(BOAT), "--tws", "1e300kn", "--twa", "120deg"], "tws"),
])
def test_bad_option_is_one_line_naming_it(args, option):
    t = time.perf_counter()
    res = runner.invoke(app, args)
    assert time.perf_counter() - t < FEW_S
    _one_line(res, option)


def test_seakeeping_plot_into_a_missing_folder_or_a_directory(tmp_path):
    for target, text in ((tmp_path / "missing" / "d.png", "does not exist"),
                         (tmp_path, "is a directory"),
                         (tmp_path / ("p" * 300 + ".png"), "bytes long")):
        res = runner.invoke(app, ["seakeeping", "--speed", "30kn", "--period", "8s",
                                  "--plot", str(target)])
        _one_line(res, "--plot", text)


@pytest.mark.parametrize("command", ["simulate", "check"])
def test_a_305_character_file_or_out_name(tmp_path, command):
    long_name = tmp_path / ("b" * 300 + ".yaml")
    res = runner.invoke(app, [command, str(long_name)])
    _one_line(res, "305 bytes long")
    if command == "simulate":
        res = runner.invoke(app, ["simulate", str(BOAT), "--out",
                                  str(tmp_path / ("o" * 305))])
        _one_line(res, "--out", "305 bytes long")


def test_a_power_tower_on_the_command_line_does_not_hang():
    """``--speed "9**9**9kn"`` kept pint busy for minutes on main: a fresh process answers."""
    t = time.perf_counter()
    code, out, err = run_cli("seakeeping", "--speed", "9**9**9kn", "--period", "8s",
                             timeout=PROCESS_S)
    assert code == 2 and err.startswith("<command line>: --speed: ") and "no arithmetic" in err
    assert time.perf_counter() - t < PROCESS_S

"""Contract: bad controller and actuator configurations (issue 20) give one-line errors that
name the key path: an unknown actuator or channel, gains without units, a controller on a
locked DOF, an actuator that cannot move (zero rate) or has no units. The fixtures are those
of tests/contracts/test_bad_config.py (tests/data/config), edited one key at a time."""

import shutil
from pathlib import Path

import pytest
import yaml

from dvpp.config import check_files

DATA = Path(__file__).resolve().parents[1] / "data" / "config"

PID = {"name": "ride", "law": "pid", "control": "foil_port.rake", "sensor": "heave",
       "gain": "2 deg/m", "integral_gain": "0.5 deg/m/s", "derivative_gain": "1 deg s/m"}
LQR = {"name": "lqr", "law": "lqr",
       "gains": {"foil_port.rake": {"heave": "0.2 rad/m", "heave_velocity": "0.05 rad s/m"}}}
SERVO = {"name": "servo", "controls": ["foil_port.rake", "rudder.rake"],
         "range": ["-2 deg", "6 deg"], "rate": "3 deg/s", "lag": "0.1 s"}


@pytest.fixture
def folder(tmp_path, monkeypatch):
    shutil.copytree(DATA, tmp_path / "cfg")
    monkeypatch.chdir(tmp_path / "cfg")
    return tmp_path / "cfg"


def _write(name, change, out):
    data = yaml.safe_load(Path(name).read_text())
    change(data)
    Path(out).write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def _errors(laws=(), actuators=None, locked=None):
    def scenario(d):
        d["control"] = [dict(x) for x in laws]
        if locked is not None:
            d["dofs"] = {"locked": locked}

    def boat(d):
        if actuators is not None:
            d["actuators"] = [dict(x) for x in actuators]

    return check_files(_write("full_boat.yaml", boat, "bad_boat.yaml"),
                       _write("full_scenario.yaml", scenario, "bad_scenario.yaml"))


def test_valid_pid_lqr_and_actuators_pass(folder):
    assert _errors([PID, LQR], [SERVO]) == []


def test_unknown_actuator_or_channel(folder):
    bad_servo = dict(SERVO, controls=["foil_stbd.rake"])
    bad_pid = dict(PID, control="foil_stbd.rake")
    bad_lqr = {"name": "lqr", "law": "lqr", "gains": {"rudder.flat": {"heave": "1 m^-1"}}}
    assert _errors([bad_pid, bad_lqr], [bad_servo]) == [
        "bad_boat.yaml: actuators[0].controls[0]: unknown element 'foil_stbd' (sails and "
        "appendages: main, jib, foil_port, rudder, board)",
        "bad_scenario.yaml: control[0].control: unknown element 'foil_stbd' (sails: main, jib; "
        "appendages: foil_port, rudder, board)",
        "bad_scenario.yaml: control[1].gains.rudder.flat: 'rudder' has no control 'flat' "
        "(allowed: rake, extension, rudder_angle)",
    ]


def test_gains_without_units(folder):
    bare_pid = dict(PID, gain=2.0)
    bare_lqr = {"name": "lqr", "law": "lqr", "gains": {"foil_port.rake": {"heave": 0.2}}}
    assert _errors([bare_pid, bare_lqr]) == [
        "bad_scenario.yaml: control[0].gain: a gain in rad per m needs a unit, e.g. "
        "'2 deg / m', got 2",
        "bad_scenario.yaml: control[1]: gains.foil_port.rake.heave: a gain in rad per m needs "
        "a unit, e.g. '0.2 deg / m', got 0.2",
    ]


def test_controller_on_a_locked_dof(folder):
    assert _errors([PID, LQR], locked=["heave", "yaw"]) == [
        "bad_scenario.yaml: control[0].sensor: 'heave' measures the locked DOF 'heave' "
        "(dofs.locked); a law on it would act on nothing",
        "bad_scenario.yaml: control[1].gains.foil_port.rake.heave: 'heave' measures the locked "
        "DOF 'heave' (dofs.locked); a law on it would act on nothing",
        "bad_scenario.yaml: control[1].gains.foil_port.rake.heave_velocity: 'heave_velocity' "
        "measures the locked DOF 'heave' (dofs.locked); a law on it would act on nothing",
    ]


def test_actuator_with_zero_rate_or_without_units(folder):
    zero = dict(SERVO, rate="0 deg/s")
    bare = dict(SERVO, name="servo2", controls=["board.rake"], lag=0.1)
    assert _errors(actuators=[zero, bare]) == [
        "bad_boat.yaml: actuators[0]: rate: must be above zero (an actuator that cannot move), "
        "got '0 deg/s'",
        "bad_boat.yaml: actuators[1].lag: a time needs a unit, e.g. '0.1 s', got 0.1",
    ]


def test_pid_fields_and_laws_misused(folder):
    p_with_d = {"name": "p", "law": "proportional", "control": "foil_port.rake",
                "sensor": "heave", "gain": "2 deg/m", "derivative_gain": "1 deg s/m"}
    pid_without_d = {k: v for k, v in PID.items() if k != "derivative_gain"}
    assert _errors([p_with_d, dict(pid_without_d, name="q")]) == [
        "bad_scenario.yaml: control[0].derivative_gain: only for law 'pid'",
        "bad_scenario.yaml: control[1].derivative_gain: required by law 'pid' (e.g. "
        "'0.5 deg s/m')",
    ]

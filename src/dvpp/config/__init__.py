"""Configuration layer of dvpp: boat and scenario YAML files -> validated SI objects.

Public API::

    load_boat(path) -> BoatConfig             # raises ConfigError(.lines)
    load_scenario(path) -> ScenarioConfig     # raises ConfigError(.lines)
    default_scenario() -> ScenarioConfig      # 20 kn, TWA 120 deg, port, yaw locked, 300 s
    check_files(boat_path, scenario_path=None) -> list[str]        # error lines
    collect_issues(boat_path, scenario_path=None) -> (errors, warnings)
    check_scenario_against_boat(boat, scenario) -> list[str]
    run_check(boat_path, scenario_path=None) -> int                # for `dvpp check`

All values are SI (m, kg, s, rad, N).  CSV tables are attached on load:
``hull.stations`` (tuple of ``Station(x, z, half_breadth)``) and
``sail.coefficient_table`` (``SailCoefficients(awa [rad], cl, cd)``).
"""

from .checks import check_scenario_against_boat
from .errors import ConfigError
from .load import check_files, collect_issues, load_boat, load_scenario, run_check
from .schema import BoatConfig, SailCoefficients, ScenarioConfig, Station, default_scenario

__all__ = [
    "load_boat", "load_scenario", "check_files", "collect_issues", "check_scenario_against_boat",
    "run_check", "ConfigError", "BoatConfig", "ScenarioConfig", "default_scenario", "Station",
    "SailCoefficients",
]

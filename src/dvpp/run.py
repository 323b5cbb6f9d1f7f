"""Library entry points behind the CLI: load, build, solve, simulate, write outputs.

Everything the command line does is callable from here::

    from dvpp.run import load_case, run_simulation, write_outputs, equilibrium_case
"""

import json
from pathlib import Path

from pydantic import ValidationError

from dvpp.config import ConfigError, check_scenario_against_boat, default_scenario, load_boat
from dvpp.config import load_scenario
from dvpp.config.checks import check_scenario
from dvpp.config.errors import format_validation_error
from dvpp.config.schema import ScenarioConfig
from dvpp.equilibrium import solve_depowered, solve_equilibrium
from dvpp.simulation.model import build_model
from dvpp.simulation.results import write_csv, write_netcdf
from dvpp.simulation.simulate import simulate


def load_case(boat_path, scenario_path=None):
    """Validated (boat, scenario); the default scenario when none is given. Raises ConfigError."""
    boat = load_boat(boat_path)
    scenario = load_scenario(scenario_path) if scenario_path else default_scenario()
    lines = check_scenario_against_boat(boat, scenario)
    if lines:
        raise ConfigError(lines)
    return boat, scenario


def scenario_from_dict(data, label="<command line>"):
    """A ScenarioConfig from a mapping of unit strings; ConfigError with one line per error.

    Runs the same cross-field checks as a scenario file (dvpp.config.checks.check_scenario).
    """
    try:
        scenario = ScenarioConfig.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(format_validation_error(exc, ScenarioConfig, label)) from None
    lines = check_scenario(scenario).error_lines(label)
    if lines:
        raise ConfigError(lines)
    return scenario


def equilibrium_case(boat_path, tws, twa, tack="port", adjust="none", target=None):
    """Equilibrium of a boat file at a true wind given as unit strings ('20 kn', '120 deg').

    Without an ``adjust`` target, a boat overpowered at full sail is depowered to the largest
    flat that has an equilibrium (dvpp.equilibrium.solve_depowered).
    """
    boat = load_boat(boat_path)
    data = {"name": "equilibrium", "wind": {"tws": tws, "twa": twa, "tack": tack},
            "equilibrium": {"adjust": adjust}}
    if adjust == "none" and target is not None:
        raise ConfigError([f"<command line>: --target: only used with --adjust "
                           f"flat_for_boat_speed or flat_for_ride_height, got {target!r}"])
    if adjust == "flat_for_boat_speed":
        data["equilibrium"]["target_boat_speed"] = target
    elif adjust == "flat_for_ride_height":
        data["equilibrium"]["target_ride_height"] = target
    scenario = scenario_from_dict(data)
    lines = check_scenario_against_boat(boat, scenario)
    if lines:
        raise ConfigError(lines)
    built = build_model(boat, scenario)
    return built, (solve_depowered(built) if adjust == "none" else solve_equilibrium(built))


def run_simulation(boat_path, scenario_path=None, progress=None):
    """Build, trim and simulate; returns (BuiltModel, SimulationResult)."""
    boat, scenario = load_case(boat_path, scenario_path)
    built = build_model(boat, scenario)
    return built, simulate(built, progress=progress)


def summary(result):
    """The summary.json content of a run."""
    eq = result.equilibrium
    return {
        "equilibrium": eq.summary() if eq is not None else None,
        "convergence_time_s": result.convergence_time,
        "events": result.events,
        "status": result.status,
        "simulated_time_s": result.simulated_time,
        "wall_time_s": result.wall_time,
    }


def write_outputs(result, out_dir):
    """Write timeseries.nc, timeseries.csv, summary.json and the PNG plots; return the paths."""
    from dvpp.viz.plots import write_plots

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    ds = result.dataset
    write_netcdf(ds, out / "timeseries.nc")
    write_csv(ds, out / "timeseries.csv")
    with open(out / "summary.json", "w") as f:
        json.dump(summary(result), f, indent=2, default=float)
    pngs = write_plots(ds, out)
    return [out / "timeseries.nc", out / "timeseries.csv", out / "summary.json", *pngs]

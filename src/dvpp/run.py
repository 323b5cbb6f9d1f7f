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
from dvpp.equilibrium import solve_case_equilibrium  # noqa: F401  (re-exported: dvpp.run API)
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


def equilibrium_case(boat_path, tws, twa, tack="port", adjust="none", target=None,
                     branch="fastest", initial_guess=None, sail_set=None, locked=None,
                     allow_windward=False):
    """Equilibrium of a boat file at a true wind given as unit strings ('20 kn', '120 deg').

    Every branch is searched (dvpp.equilibrium.search) and the state chosen by ``branch``
    ('fastest' = the fastest stable state of any branch) is returned, with all the states found
    in its ``branches``. Without an ``adjust`` target the sail's flat and reef are searched too
    (dvpp.equilibrium.solve_depowered). ``initial_guess`` is a mapping of unit strings
    (boat_speed, heel, trim, leeway, ride_height) added as a first start; ``locked`` a list of
    DOF names (default: none locked).
    """
    boat = load_boat(boat_path)
    data = {"name": "equilibrium", "wind": {"tws": tws, "twa": twa, "tack": tack},
            "equilibrium": {"adjust": adjust, "branch": branch,
                            "allow_windward": allow_windward}}
    if initial_guess:
        data["equilibrium"]["initial_guess"] = dict(initial_guess)
    if sail_set is not None:
        data["sail_set"] = sail_set
    if locked is not None:
        data["dofs"] = {"locked": list(locked)}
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
    return built, solve_case_equilibrium(built)


def run_simulation(boat_path, scenario_path=None, progress=None):
    """Build, trim and simulate; returns (BuiltModel, SimulationResult)."""
    boat, scenario = load_case(boat_path, scenario_path)
    built = build_model(boat, scenario)
    return built, simulate(built, progress=progress)


def summary(result):
    """The summary.json content of a run."""
    eq = result.equilibrium
    eq_out = None
    if eq is not None:
        eq_out = dict(eq.summary(), branch=eq.branch, hulls_in_water=list(eq.hulls_in_water),
                      stable=eq.stable)
    return {
        "equilibrium": eq_out,
        "convergence_time_s": result.convergence_time,
        "convergence_time_by_state_s": dict(result.convergence_by_state),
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


# --- studies (issue 7): dvpp study STUDY.yaml --out DIR -----------------------------------------

def run_study(study_path, out_dir, workers=2, scheduler=None, resume=False, progress=None):
    """Run a study file into ``out_dir``: store, Dataset, CSV and figures; a summary dict.

    Every case is validated first (ConfigError with the lines of every failing case, before
    anything runs); the cases then run on dask (dvpp.studies.runner) and each is committed to
    DIR/study.sqlite as it finishes; ``resume`` skips the cases already done. Then
    DIR/study.nc, DIR/study.csv and the PNG figures are written from the store, and the
    summary (also DIR/study_summary.json) lists them.
    """
    from dvpp.studies.dataset import study_dataset, write_study_outputs
    from dvpp.studies.runner import run_study_cases
    from dvpp.studies.spec import load_study, validate_all
    from dvpp.studies.store import Store, clean_for_json
    from dvpp.viz.study_plots import write_study_figures

    study = load_study(study_path)
    hashes = validate_all(study)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summary = run_study_cases(study, out, workers=workers, scheduler=scheduler, resume=resume,
                              progress=progress, expected_hashes=hashes)
    with Store(out) as store:
        rows = store.rows()
        summary["store_counts"] = store.counts()
    paths = write_study_outputs(study, rows, out)
    paths += write_study_figures(study_dataset(study, rows), out)
    summary["outputs"] = [str(p) for p in paths]
    with open(out / "study_summary.json", "w") as f:
        json.dump(clean_for_json(summary), f, indent=2)
    return summary

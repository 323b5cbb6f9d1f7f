"""``dvpp view RESULT_DIR``: load the run and its boat, write the replay page (dvpp.viz.replay)."""

from pathlib import Path

from dvpp.config import load_boat, load_scenario
from dvpp.viz.replay import ViewError, find_sources, read_result, write_page

__all__ = ["ViewError", "build_view", "default_page_path"]


def default_page_path(result_dir):
    """RESULT_DIR.html beside the result directory (the directory itself keeps only what dvpp
    simulate writes, so that a rerun can replace it)."""
    d = Path(result_dir).resolve()
    return d.with_name(d.name + ".html")


def build_view(result_dir, out=None, boat=None, scenario=None):
    """Write the replay page of ``result_dir``; its path (default :func:`default_page_path`).

    ``boat`` / ``scenario`` override the files the run recorded. Raises ViewError (one line)
    or dvpp.config.ConfigError (the boat or scenario file's errors).
    """
    ds, summary = read_result(result_dir)
    study_file = ds.attrs.get("study_file") or summary.get("study_file")
    if study_file and boat is None:  # a study case: its boat and scenario as the study has them
        boat_cfg, scenario_cfg = study_case_configs(study_file, ds.attrs.get("case_id")
                                                    or summary.get("case_id"))
        boat_path, scenario_path = Path(study_file), None
        out = Path(out) if out else default_page_path(result_dir)
        return write_page(ds, summary, boat_cfg, scenario_cfg, out, boat_path, scenario_path)
    boat_path, scenario_path = find_sources(ds, summary, boat, scenario)
    boat_cfg = load_boat(boat_path)
    scenario_cfg = load_scenario(scenario_path) if scenario_path else None
    out = Path(out) if out else default_page_path(result_dir)
    return write_page(ds, summary, boat_cfg, scenario_cfg, out, boat_path, scenario_path)


def study_case_configs(study_path, case_id):
    """(boat, scenario) of case ``case_id`` of a study file, validated as the study runs it
    (dvpp.studies.spec.validate_case), the study's duration replacing the scenario's."""
    from dvpp.studies.spec import expand_cases, load_study, validate_case

    if not Path(study_path).is_file():
        raise ViewError(f"study file {study_path} not found")
    study = load_study(study_path)
    cases = {c.case_id: c for c in expand_cases(study)}
    if case_id not in cases:
        raise ViewError(f"{study_path}: no case {case_id!r} (cases {', '.join(cases)})")
    boat, scenario = validate_case(study, cases[case_id])
    if study.spec.duration:
        sim = scenario.simulation.model_copy(update={"duration": study.spec.duration})
        scenario = scenario.model_copy(update={"simulation": sim})
    return boat, scenario


def simulate_study_case(study_path, case_id, out_dir):
    """Run case ``case_id`` of a study file as ``dvpp simulate`` runs a scenario (trim, the
    scenario's perturbations, the study's duration) into the result directory ``out_dir``,
    which records the study file and case id for :func:`build_view`; the output paths."""
    from dvpp.run import simulate_case, write_outputs

    boat, scenario = study_case_configs(study_path, case_id)
    _, result = simulate_case(boat, scenario)
    where = {"study_file": str(Path(study_path).resolve()), "case_id": str(case_id)}
    result.dataset.attrs.update(where)
    return write_outputs(result, out_dir, warnings=boat.warnings, extra=where)

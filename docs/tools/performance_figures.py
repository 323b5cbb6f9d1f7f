"""Regenerate the "Current figures" table of docs/performance.md from bench/results.json.

    python docs/tools/performance_figures.py [--results bench/results.json]
                                             [--doc docs/performance.md] [--note TEXT] [--check]

The table is written between the lines ``<!-- figures:begin -->`` and ``<!-- figures:end -->``;
the rest of the page is left as it is. Each figure that ``bench/run_bench.py`` writes is listed
with its unit, what it measures and, where an issue set one, its goal and whether this run met
it. A figure missing from the results (a partial run: ``--only-study``, ``--only-waves``, or an
older bench) is named under the table instead of being shown; a key this script does not know
is listed too, so that a new figure is never dropped silently. ``--check`` writes nothing and
exits 1 when the page is not up to date. Standard library only; ``make perf-doc`` runs
``make bench`` and then this script.
"""

import argparse
import datetime
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BEGIN = "<!-- figures:begin -->"
END = "<!-- figures:end -->"


@dataclass(frozen=True)
class Goal:
    """A bound set by an issue: ``value <op> limit`` with op "<=" or ">="."""
    op: str
    limit: float
    source: str

    def met(self, value):
        return value <= self.limit if self.op == "<=" else value >= self.limit

    def text(self, unit):
        sign = "≤" if self.op == "<=" else "≥"
        return f"{sign} {_number(self.limit)}{_unit_suffix(unit)} ({self.source})"


@dataclass(frozen=True)
class Figure:
    key: str
    unit: str
    what: str
    goal: Goal | None = None
    # other keys shown beside the value: (key, label, unit)
    extras: tuple = field(default_factory=tuple)


FIGURES = [
    # the demo and the core
    Figure("sim_300s_wall_s", "s", "300 s of the demo (ultime32, heave Dirac, RK4 dt 0.01 s), "
           "warm cache, median of the runs", Goal("<=", 0.3, "issue 2"),
           (("sim_300s_wall_runs_s", "runs", "s"),)),
    Figure("realtime_factor", "-", "simulated time / wall time of that run",
           Goal(">=", 1000, "issues 2 and 6")),
    Figure("loads_eval_us", "us", "one evaluation of the total loads (every element) at the "
           "demo's trim", None, (("n_strips", "strips", ""),)),
    Figure("loads_eval_us_strip", "us", "the same, every appendage on the strip model"),
    Figure("loads_eval_us_lifting_line", "us", "the same, every appendage on the lifting line"),
    Figure("rhs_eval_us", "us", "one state derivative (loads + constrained dynamics)"),
    Figure("rk4_step_us", "us", "one RK4 step (four state derivatives)"),
    Figure("compile_cold_s", "s", "CPU time (user + system) of the demo path (run_simulation) "
           "in a fresh process with empty numba and table caches",
           Goal("<=", 45, "issue 18")),
    Figure("compile_cold_wall_s", "s", "wall time of that cold demo path"),
    Figure("cli_help_wall_s", "s", "`dvpp --help`, wall time", Goal("<=", 0.5, "issue 18")),
    Figure("build_model_s", "s", "validating and packing the boat, hull and lifting-line "
           "tables included (geometry cache cleared)"),
    # equilibrium and stability
    Figure("equilibrium_wall_s", "s", "trimming the demo scenario (flat for ride height)"),
    Figure("equilibrium_all_branches_wall_s", "s", "every branch from the standard starts, "
           "each state linearised (`find_equilibria`)", Goal("<=", 1.0, "issue 6"),
           (("equilibrium_n_branches", "branches", ""),)),
    Figure("static_indices_ms", "ms", "every static stability index at the demo's trim"),
    # outputs and interruption
    Figure("demo_with_outputs_wall_s", "s", "the demo after its trim: integration with stop "
           "checks + every output file written atomically",
           None, (("demo_with_outputs_over_integration", "over the integration", ""),)),
    Figure("demo_outputs_write_s", "s", "writing the output set atomically (temp dir, fsync, "
           "swap)"),
    Figure("demo_outputs_plain_write_s", "s", "the same files written straight into a "
           "directory"),
    Figure("demo_outputs_atomic_over_plain", "-", "atomic / plain writing",
           Goal("<=", 1.05, "issue 9")),
    Figure("sim_300s_wall_stop_check_s", "s", "the 300 s integration with a stop request "
           "checked between chunks"),
    Figure("sim_300s_wall_no_stop_check_s", "s", "the same without the check (interleaved)"),
    Figure("stop_check_over_none", "-", "with / without the stop checks",
           Goal("<=", 1.05, "issue 9")),
    # waves
    Figure("sim_300s_regular_wave_wall_s", "s", "300 s from the demo's trim in regular head "
           "seas (scenarios/head_seas.yaml)", None,
           (("sim_300s_regular_wave_us_per_eval", "per loads evaluation", "us"),
            ("sim_300s_regular_wave_status", "status", ""))),
    Figure("sim_300s_irregular_100_components_wall_s", "s", "300 s in a 100-component "
           "directional JONSWAP, Hs 2 m (scenarios/jonswap.yaml; the boat comes down onto its "
           "hulls)", Goal("<=", 1.0, "issue 8, blocked"),
           (("sim_300s_irregular_100_components_us_per_eval", "per loads evaluation", "us"),
            ("sim_300s_irregular_100_components_status", "status", ""))),
    Figure("sim_300s_irregular_100_components_flying_wall_s", "s", "the same sea at Hs 1 m, "
           "in which the boat flies the 300 s", None,
           (("sim_300s_irregular_100_components_flying_us_per_eval", "per loads evaluation",
             "us"),
            ("sim_300s_irregular_100_components_flying_min_ride_height_m",
             "lowest ride height", "m"),
            ("sim_300s_irregular_100_components_flying_status", "status", ""))),
    Figure("loads_eval_us_irregular_100", "us", "one full loads evaluation in the Hs 2 m sea "
           "at the trim, probes emptied", None,
           (("loads_eval_us_calm_same_state", "calm water, same state", "us"),)),
    Figure("wave_cost_ns_per_component_point", "ns", "extra cost per wave component per "
           "evaluated point (wet strips and hull stations)", None,
           (("wave_wet_strips_at_trim", "wet strips", ""),
            ("wave_n_appendages", "appendages", ""))),
    # seaway kernels alone
    Figure("lag_eval_us", "us", "circulation lag of the demo boat's 11 lifting surfaces, one "
           "call"),
    Figure("radiation_memory_eval_us", "us", "Cummins memory of one hull (heave/pitch, 4 pairs "
           "x 6 states), one call"),
    Figure("planing_eval_us", "us", "2D+t loads of one 25-section hull, one call"),
    Figure("bem_hull_precompute_wall_s", "s", "capytaine radiation solve of the ultime32 "
           "central hull (6 DOF, default frequency grid, lid) into an empty cache",
           Goal("<=", 120, "issue 8"),
           (("bem_hull_n_faces", "faces", ""), ("bem_hull_n_omegas", "frequencies", ""))),
    Figure("bem_hull_cached_wall_s", "s", "the same read back from the cache"),
    # studies
    Figure("study_100_wall_s", "s", "a 100-case study (10 cants x 10 elevator areas, each a "
           "trim + one 300 s heave Dirac) on 2 workers, cases only", Goal("<=", 60, "issue 7"),
           (("study_failed_cases", "failed cases", ""),)),
    Figure("study_100_wall_1_worker_s", "s", "the same on 1 worker"),
    Figure("study_cases_per_s", "1/s", "cases per second on 2 workers"),
    Figure("study_parallel_efficiency", "-", "wall(1 worker) / (2 wall(2 workers))",
           Goal(">=", 0.8, "issue 7")),
    Figure("study_cluster_startup_s", "s", "LocalCluster start-up + worker warm-up, 2 workers "
           "(reported apart from the cases)", None,
           (("study_cluster_startup_1_worker_s", "1 worker", "s"),
            ("study_workers_compiled", "workers compiled", ""))),
    Figure("study_case_total_median_s", "s", "one case, median over the 2-worker run", None,
           (("study_case_validate_median_s", "validate", "s"),
            ("study_case_build_median_s", "build", "s"),
            ("study_case_trim_median_s", "trim", "s"),
            ("study_case_responses_median_s", "responses", "s"))),
    # polars (issue 19 item 4)
    Figure("polar_yd41_wall_s", "s", "dvpp.polar.compute on boats/yd41.yaml over the python-vpp "
           "grid (TWS 6-20 kn step 2 x TWA 30-180 deg step 5, both sail sets, rule fastest), one "
           "process, models built before the clock", None,
           (("polar_yd41_points", "points", ""), ("polar_yd41_valid", "valid", ""),
            ("polar_yd41_loads_evaluations", "loads evaluations", ""))),
    Figure("polar_yd41_ms_per_point", "ms", "the same per point (python-vpp 1.0.0: about 900 ms)",
           Goal("<=", 18, "issue 19: 50 x faster than python-vpp")),
    Figure("polar_ultime32_wall_s", "s", "the polar of boats/ultime32.yaml, TWS 6-30 kn step 2 x "
           "TWA 45-175 deg step 5 (351 points), 2 dask workers", Goal("<=", 60, "issue 19"),
           (("polar_ultime32_startup_s", "cluster start-up", "s"),
            ("polar_ultime32_points", "points", ""), ("polar_ultime32_valid", "valid", ""),
            ("polar_ultime32_ms_per_point", "per point", "ms"),
            ("polar_ultime32_loads_evaluations", "loads evaluations", ""))),
    Figure("polar_first_output_s", "s", "`dvpp polar`: time to its first byte on a terminal",
           Goal("<=", 1, "issue 19"), (("polar_one_point_cli_total_s", "one-point run", "s"),)),
]

# the visual interface (issue 22; bench/bench_viewer.py)
FIGURES += [
    Figure("view_html_mb", "MB", "the replay page of the demo run (`dvpp view`, 300 s at "
           "20 fps)", Goal("<=", 15, "issue 22"), (("view_page_plotly", "inlines", ""),)),
    Figure("view_html_build_s", "s", "building that page (warm imports)"),
    Figure("view_page_ready_s", "s", "that page until it is interactive (its 3D view drawn "
           "at frame 0 and shown, the slider wired: `window.dvpp.ready`) in headless Chromium, "
           "software WebGL, median of fresh browsers", Goal("<=", 3, "issue 22"),
           (("view_page_ready_runs_s", "runs", "s"),)),
    Figure("view_page_complete_s", "s", "the same until its time-series panels are drawn too "
           "(`window.dvpp.complete`)", None, (("view_page_complete_runs_s", "runs", "s"),)),
    Figure("play_realtime_margin", "-", "`dvpp play`: integration wall time per simulated "
           "second while one page is served", Goal("<=", 0.1, "issue 22")),
]

# keys that are context, not figures (shown elsewhere or not at all)
CONTEXT_KEYS = {"machine", "dt_s", "date", "commit", "study_failed_case_ids"}


def _number(v):
    """A figure to 3 significant digits (integers and large values as they are)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if not isinstance(v, float):
        return str(v)
    if not math.isfinite(v):
        return str(v)
    if v == 0.0:
        return "0"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.3g}"


def _unit_suffix(unit):
    return "" if unit in ("", "-") else f" {unit}"


def _value_text(v, unit=""):
    if isinstance(v, list):
        nums = [x for x in v if isinstance(x, (int, float)) and not isinstance(x, bool)]
        if nums and len(nums) == len(v):
            return f"{_number(min(nums))}-{_number(max(nums))}{_unit_suffix(unit)}"
        return ", ".join(str(x) for x in v) or "none"
    return f"{_number(v)}{_unit_suffix(unit)}"


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def known_keys():
    keys = set(CONTEXT_KEYS)
    for f in FIGURES:
        keys.add(f.key)
        keys.update(k for k, _, _ in f.extras)
    return keys


def _measured_when(results, results_path):
    if "date" in results:
        when = str(results["date"])
    elif results_path is not None and Path(results_path).exists():
        mtime = Path(results_path).stat().st_mtime
        stamp = datetime.datetime.fromtimestamp(mtime, datetime.timezone.utc)
        when = stamp.strftime("%Y-%m-%d %H:%M UTC") + " (the file's modification time)"
    else:
        when = "unknown"
    if "commit" in results:
        when += f", commit {results['commit']}"
    return when


def render_table(results, results_path=None, source_name="bench/results.json", note=None):
    """The Markdown block (without the markers) for ``results`` (the parsed JSON); ``note``, a
    sentence on the run's conditions (e.g. the machine's load), is printed under the header."""
    machine = results.get("machine") or {}
    conditions = ", ".join(f"{k} {machine[k]}" for k in ("python", "processor", "cpus")
                           if k in machine)
    lines = [
        f"Generated by `docs/tools/performance_figures.py` from `{source_name}` "
        "(`make perf-doc`); do not edit by hand.",
        "",
        f"Measured: {_measured_when(results, results_path)}"
        + (f"; machine: {conditions}" if conditions else "")
        + (f"; time step {_number(results['dt_s'])} s" if "dt_s" in results else "")
        + ". Medians of repeated runs, warm numba cache unless named cold. Shared machines "
        "are noisy: compare figures measured in one run.",
        "",
    ]
    if note:
        lines += [f"Conditions: {note.strip()}", ""]
    lines += [
        "| figure | value | what it measures | goal |",
        "|---|---|---|---|",
    ]
    missing = []
    for f in FIGURES:
        if f.key not in results:
            missing.append(f.key)
            continue
        v = results[f.key]
        value = _value_text(v, f.unit)
        extras = [f"{label} {_value_text(results[k], unit)}" for k, label, unit in f.extras
                  if k in results]
        if extras:
            value += " (" + "; ".join(extras) + ")"
        goal = ""
        if f.goal is not None:
            goal = f.goal.text(f.unit)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v):
                goal += ": **met**" if f.goal.met(v) else ": **not met**"
        lines.append(f"| `{f.key}` | {_cell(value)} | {_cell(f.what)} | {_cell(goal)} |")
    if "study_failed_case_ids" in results and results["study_failed_case_ids"]:
        ids = ", ".join(str(i) for i in results["study_failed_case_ids"])
        lines += ["", f"Failed study cases (ids): {ids}."]
    if missing:
        lines += ["", "Not in this results file: " + ", ".join(f"`{k}`" for k in missing) + "."]
    unknown = sorted(set(results) - known_keys())
    if unknown:
        lines += ["", "Other keys in the results file (not described here yet): "
                  + "; ".join(f"`{k}` {_cell(_value_text(results[k]))}" for k in unknown)
                  + "."]
    return "\n".join(lines)


def replace_block(doc_text, block):
    """``doc_text`` with the text between the markers replaced by ``block``."""
    start = doc_text.find(BEGIN)
    end = doc_text.find(END)
    if start < 0 or end < 0 or end < start:
        raise ValueError(f"the page must contain {BEGIN} and then {END}, each on its own line")
    head = doc_text[:start + len(BEGIN)]
    return head + "\n" + block + "\n" + doc_text[end:]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default=str(ROOT / "bench" / "results.json"))
    parser.add_argument("--doc", default=str(ROOT / "docs" / "performance.md"))
    parser.add_argument("--note", default=None,
                        help="a sentence on the run's conditions (machine load, partial run)")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if the page is not up to date")
    args = parser.parse_args(argv)
    results_path = Path(args.results)
    if not results_path.exists():
        print(f"{results_path}: not found (run `make bench` first)", file=sys.stderr)
        return 2
    try:
        results = json.loads(results_path.read_text())
    except json.JSONDecodeError as err:
        print(f"{results_path}: not valid JSON ({err})", file=sys.stderr)
        return 2
    if not isinstance(results, dict):
        print(f"{results_path}: expected a JSON object of figures", file=sys.stderr)
        return 2
    doc_path = Path(args.doc)
    old = doc_path.read_text()
    try:
        rel = results_path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        rel = results_path.name
    try:
        new = replace_block(old, render_table(results, results_path, rel, args.note))
    except ValueError as err:
        print(f"{doc_path}: {err}", file=sys.stderr)
        return 2
    if args.check:
        if new != old:
            print(f"{doc_path}: not up to date with {results_path}", file=sys.stderr)
            return 1
        return 0
    if new != old:
        doc_path.write_text(new)
    print(f"{doc_path}: figures from {results_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

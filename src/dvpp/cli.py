"""dvpp command line: ``dvpp simulate``, ``dvpp equilibrium``, ``dvpp check``.

A thin shell over dvpp.run: configuration errors print one line each and exit with code 2,
a missing equilibrium exits with code 1, never with a traceback.
"""

import json
import math
import sys
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from dvpp.config import ConfigError, run_check
from dvpp.equilibrium import EquilibriumNotFound

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="dvpp: dynamic velocity prediction for high-performance sailing yachts.")
console = Console()
err_console = Console(stderr=True)


def _config_fail(exc):
    for line in exc.lines:
        print(line, file=sys.stderr)  # plain print: one line each, never wrapped
    raise typer.Exit(2)


def _equilibrium_fail(exc):
    print(f"error: {exc}", file=sys.stderr)
    raise typer.Exit(1)


def _equilibrium_table(summary, title):
    table = Table(title=title)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for key, value in summary.items():
        if isinstance(value, bool) or value is None:
            table.add_row(key, {True: "yes", False: "no", None: "-"}[value])
        else:
            table.add_row(key, f"{value:.3f}")
    return table


@app.command()
def check(boat: Path, scenario: Optional[Path] = typer.Argument(None)):
    """Validate a boat file (and a scenario file) without running anything."""
    raise typer.Exit(run_check(boat, scenario))


@app.command()
def equilibrium(boat: Path,
                tws: str = typer.Option(..., help="true wind speed, e.g. 20kn"),
                twa: str = typer.Option(..., help="true wind angle, e.g. 120deg"),
                tack: str = typer.Option("port", help="port or starboard"),
                adjust: str = typer.Option("none", help="none, flat_for_boat_speed or "
                                           "flat_for_ride_height"),
                target: Optional[str] = typer.Option(None, help="target boat speed or ride "
                                                     "height, e.g. 35kn or 1.0m"),
                as_json: bool = typer.Option(False, "--json", help="print JSON")):
    """Solve the steady equilibrium of BOAT in the given true wind."""
    from dvpp.run import equilibrium_case

    try:
        _, eq = equilibrium_case(boat, tws, twa, tack, adjust, target)
    except ConfigError as exc:
        _config_fail(exc)
    except EquilibriumNotFound as exc:
        _equilibrium_fail(exc)
    out = dict(eq.summary(), flat=None if math.isnan(eq.flat) else eq.flat,
               depowered=eq.depowered, residual_force_N=eq.residual_force,
               residual_moment_N_m=eq.residual_moment)
    if as_json:
        print(json.dumps(out, indent=2))
    else:
        console.print(_equilibrium_table(out, f"equilibrium of {boat.name}"))


@app.command()
def simulate(boat: Path,
             scenario: Optional[Path] = typer.Option(None, help="scenario YAML file"),
             out: Path = typer.Option(Path("out"), help="output directory")):
    """Trim BOAT, run the scenario in the time domain and write its outputs to OUT."""
    from dvpp.run import run_simulation, summary, write_outputs

    try:
        with Progress(TextColumn("[progress.description]{task.description}"), BarColumn(),
                      TimeElapsedColumn(), console=err_console, transient=True) as bar:
            task = bar.add_task("simulating", total=1.0)
            built, result = run_simulation(boat, scenario,
                                           progress=lambda f: bar.update(task, completed=f))
    except ConfigError as exc:
        _config_fail(exc)
    except EquilibriumNotFound as exc:
        _equilibrium_fail(exc)
    paths = write_outputs(result, out)
    s = summary(result)
    if s["equilibrium"]:
        console.print(_equilibrium_table(s["equilibrium"], "starting equilibrium"))
    conv = s["convergence_time_s"]
    console.print(f"status: {result.status}; simulated {s['simulated_time_s']:.1f} s in "
                  f"{s['wall_time_s']:.2f} s wall")
    for ev in result.events:
        console.print(f"event: {ev['type']} at t = {ev['time_s']:.2f} s")
    console.print("convergence time: " + (f"{conv:.1f} s" if conv is not None else
                                          "none (the monitored states did not settle within "
                                          "their band before the end of the run)"))
    console.print("outputs: " + ", ".join(str(p) for p in paths))


def main():
    """Entry point of ``python -m dvpp``."""
    app(prog_name="dvpp")


if __name__ == "__main__":
    sys.exit(main())

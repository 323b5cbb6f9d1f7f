"""The AVL-table ultime32 against the lifting-line one at the demo trim (docs/surfaces.md §10).

Three boats on scenarios/heave_dirac.yaml (20 kn, TWA 140, flat for a 3.0 m ride height, a
20 cm heave Dirac, yaw locked):

* ``lifting line``: boats/ultime32.yaml, every appendage on dvpp's lifting line;
* ``LL table``: the same appendages on tables *sampled from that lifting line*
  (dvpp.surfaces.sample) over the AVL tables' own aoa, sideslip and immersion nodes (plus
  speed 20-23 m/s): what the table path itself changes (the inputs at the root, upright, no
  heel or trim axis);
* ``AVL table``: boats/ultime32_tables.yaml, on the AVL tables of ``make avl-tables``.

So ``AVL table - LL table`` is the lattice against the lifting line, ``LL table - lifting
line`` the table path. Prints markdown: the trims, their eigenvalues and the Dirac's
convergence time, then each wet appendage's loads and heave stiffness -dFz/dz (central
difference of +-1 cm of the CG's height, element load only) on the three models at one
state, the lifting-line boat's trim. Run: ``.venv/bin/python docs/tools/avl_comparison.py``
(about 5 min; builds the AVL tables first if they are missing, from the cache if it has them).
"""

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
BOAT = ROOT / "boats" / "ultime32.yaml"
TABLES = ROOT / "boats" / "ultime32_tables.yaml"
SCENARIO = ROOT / "scenarios" / "heave_dirac.yaml"
KN = 1852.0 / 3600.0


def _sampled_boat(tmp):
    """A boat file with ultime32's appendages on tables sampled from its lifting line."""
    from dvpp.config import load_boat
    from dvpp.config.table_file import write_table
    from dvpp.run import load_case
    from dvpp.simulation.model import build_model
    from dvpp.surfaces import avl
    from dvpp.surfaces.avl_build import default_axes
    from dvpp.surfaces.sample import boat_with_tables, sample_appendage_table

    boat, scenario = load_case(BOAT, SCENARIO)
    built = build_model(boat, scenario)
    tables = {}
    for app in load_boat(BOAT).appendages:
        axes = default_axes(avl.appendage_geometry(app))
        axes = {"speed": np.array([20.0, 21.0, 22.0, 23.0]), **axes}
        path = Path(tmp) / f"{app.name}_ll.nc"
        write_table(sample_appendage_table(built, app.name, axes), path)
        tables[app.name] = path
    return boat_with_tables(BOAT, tables, Path(tmp) / "ultime32_ll_tables.yaml")


def _run(boat_path):
    from dvpp.run import run_simulation, summary

    built, result = run_simulation(boat_path, SCENARIO)
    return built, result.equilibrium, summary(result)


def _element_rows(built, x, ctrl):
    """{name: (fx, fy, fz [kN], -dFz/dz [kN/m], immersion [m])} of the appendages at x."""
    from dvpp.core import layout as L
    from dvpp.core.loads import loads

    scr = built.scratch()
    tau = np.zeros(6)
    first = built.elements.span("appendage")[0]
    out = {}
    base = {}
    loads(0.0, x, ctrl, built.model, scr, True, tau)
    for i, app in enumerate(built.boat.appendages):
        base[app.name] = (scr.elem[first + i, :3].copy(), scr.diag[first + i, L.DG_APP_IMMERSION])
    fz = {}
    for sgn in (1.0, -1.0):
        xx = x.copy()
        xx[L.Z0] += sgn * 0.01
        loads(0.0, xx, ctrl, built.model, scr, False, tau)
        fz[sgn] = {app.name: scr.elem[first + i, 2] for i, app in enumerate(built.boat.appendages)}
    for name, (f, imm) in base.items():
        k = -(fz[1.0][name] - fz[-1.0][name]) / 0.02
        out[name] = (*(f / 1e3), k / 1e3, imm)
    return out


def _eig(eq):
    ev = sorted(eq.eigenvalues, key=lambda z: -z.real)
    return ", ".join(f"{z.real:.3f}{'%+.3fi' % z.imag if abs(z.imag) > 1e-9 else ''}"
                     for z in ev if z.imag >= -1e-9)


def main():
    from dvpp.surfaces.avl_build import build_avl_tables

    build_avl_tables(BOAT, out_dir=ROOT / "boats" / "tables" / "ultime32", workers=2)
    with tempfile.TemporaryDirectory() as tmp:
        sampled = _sampled_boat(tmp)
        runs = {"lifting line": _run(BOAT), "LL table": _run(sampled),
                "AVL table": _run(TABLES)}
        print("| boat | speed [kn] | heel [deg] | trim [deg] | leeway [deg] | ride height [m] "
              "| flat | stable | eigenvalues [1/s] (upper half plane) | Dirac convergence [s] |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for label, (built, eq, s) in runs.items():
            e = s["equilibrium"]
            flat = eq.controls[built.control_names.index("main.flat")]
            print(f"| {label} | {e['boat_speed_kn']:.3f} | {e['heel_deg']:.2f} | "
                  f"{e['trim_deg']:.2f} | {e['leeway_deg']:.2f} | {e['ride_height_m']:.3f} | "
                  f"{flat:.3f} | {'yes' if eq.stable else 'no'} | {_eig(eq)} | "
                  f"{s['convergence_time_s']} |")
        built_ll, eq_ll, _ = runs["lifting line"]
        x, ctrl = eq_ll.state, eq_ll.controls
        rows = {label: _element_rows(b, x, ctrl) for label, (b, _, _) in runs.items()}
        print()
        print("At the lifting-line boat's trim (one state, its controls): per appendage "
              "fx fy fz [kN] (Rb), heave stiffness -dFz/dz [kN/m], immersion [m]")
        print()
        print("| appendage | immersion [m] | " + " | ".join(
            f"{lab}: fx, fy, fz; k" for lab in rows) + " |")
        print("|---|---|" + "---|" * len(rows))
        for name in rows["lifting line"]:
            cells = []
            for lab in rows:
                fx, fy, fz, k, imm = rows[lab][name]
                cells.append(f"{fx:.2f}, {fy:.2f}, {fz:.2f}; {k:.1f}")
            imm = rows["lifting line"][name][4]
            if max(abs(rows[lab][name][2]) for lab in rows) < 1e-6:
                continue
            print(f"| {name} | {imm:.3f} | " + " | ".join(cells) + " |")
        # the heel the trims differ by: the roll moment of the appendages at the LL trim
        print()
        for lab, (b, _, _) in runs.items():
            from dvpp.core.loads import loads

            scr = b.scratch()
            tau = np.zeros(6)
            loads(0.0, x, ctrl, b.model, scr, False, tau)
            f0 = b.elements.span("appendage")[0]
            n = len(b.boat.appendages)
            m = scr.elem[f0:f0 + n, 3:].sum(axis=0) / 1e3
            f = scr.elem[f0:f0 + n, :3].sum(axis=0) / 1e3
            print(f"{lab}: appendages' total force {f.round(2)} kN, moment about the CG "
                  f"{m.round(1)} kN m (Rb) at the LL trim")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Flight in waves with and without the ride-height law (docs/control.md, "Flight in waves").

Runs ultime32 in the JONSWAP sea of scenarios/jonswap.yaml (Tp 8 s, 30 deg off the port bow,
100 components, seed 1) at several significant heights, three ways: fixed controls
(scenarios/jonswap.yaml), the LQR ride-height law of scenarios/jonswap_lqr.yaml on ideal
rakes, and the same law through rake actuators limited to the crew's trim range of the boat
file (L-foils -1..9 deg, rudders -2..4 deg, boats/ultime32.yaml ``sailing.trim``) with an
assumed 10 deg/s and 0.1 s servo (no published figure: a sensitivity case, not the boat's).
Prints one Markdown row per run: how long it flew, touchdowns, ride height, heel, vertical
acceleration of the CG, the leeward foil's depth and time dry, the rakes' range.

    .venv/bin/python docs/tools/flight_in_waves.py [--hs 1,2,3] [--json]

About 3 minutes on one core.
"""

import argparse
import json
import shutil
import tempfile
from pathlib import Path

import numpy as np
import yaml

from dvpp.config import load_boat, load_scenario
from dvpp.run import simulate_case

REPO = Path(__file__).resolve().parents[2]
KN = 0.514444
AFTER_RAMP_S = 30.0  # statistics after the sea's 20 s ramp and 10 s of settling
RAKE_ACTUATORS = [  # the crew's trim ranges of boats/ultime32.yaml; rate and lag assumed
    {"name": "foil_rams", "controls": ["foil_port.rake", "foil_starboard.rake"],
     "range": ["-1 deg", "9 deg"], "rate": "10 deg/s", "lag": "0.1 s"},
    {"name": "rudder_rams", "controls": ["rudder_central.rake", "rudder_port.rake",
                                         "rudder_starboard.rake"],
     "range": ["-2 deg", "4 deg"], "rate": "10 deg/s", "lag": "0.1 s"},
]


def boat_with_rake_actuators(folder):
    """boats/ultime32.yaml with RAKE_ACTUATORS, written into ``folder``."""
    data = yaml.safe_load((REPO / "boats" / "ultime32.yaml").read_text())
    data["actuators"] = RAKE_ACTUATORS
    shutil.copytree(REPO / "boats" / "data", Path(folder) / "data")
    path = Path(folder) / "ultime32_rake_actuators.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_boat(path)


def run(boat, scenario_file, hs):
    """Statistics of one run (module doc) as a dict."""
    scenario = load_scenario(REPO / "scenarios" / scenario_file)
    scenario = scenario.model_copy(update={"waves": scenario.waves.model_copy(
        update={"height": float(hs)})})
    built, res = simulate_case(boat, scenario)
    ds = res.dataset
    t = ds["time"].values
    after = t >= AFTER_RAMP_S
    z = ds["z0"].values
    dt = t[1] - t[0]
    a_z = np.gradient(np.gradient(z, dt), dt)  # earth-vertical acceleration of the CG
    wet_hull = ds["hull_volume"].values.sum(axis=1) > 1e-6
    apps = [str(a) for a in ds["appendage"].values]
    leeward = ds["appendage_immersion"].values[:, apps.index("foil_starboard")]
    out = {"scenario": scenario_file, "hs_m": float(hs), "status": res.run_status,
           "flown_s": float(t[-1]),
           "first_touchdown_s": float(t[wet_hull][0]) if wet_hull.any() else None,
           "ride_height_mean_m": float(ds["ride_height"].values[after].mean()),
           "ride_height_std_m": float(ds["ride_height"].values[after].std()),
           "ride_height_min_m": float(ds["ride_height"].values[after].min()),
           "heel_range_deg": [float(np.degrees(ds["heel"].values[after].min())),
                              float(np.degrees(ds["heel"].values[after].max()))],
           "az_rms_ms2": float(a_z[after].std()),
           "az_max_ms2": float(np.abs(a_z[after]).max()),
           "speed_mean_kn": float(ds["boat_speed"].values[after].mean() / KN),
           "leeward_foil_depth_min_m": float(leeward[after].min()),
           "leeward_foil_dry_s": float(dt * np.count_nonzero(leeward[after] <= 0.0))}
    cv = ds["control_value"]
    out["rake_range_deg"] = {str(c): [float(np.degrees(cv.sel(control=c).values[after].min())),
                                      float(np.degrees(cv.sel(control=c).values[after].max()))]
                             for c in cv["control"].values
                             if str(c) in ("foil_starboard.rake", "rudder_central.rake")}
    return out


def row(label, r):
    rk = r["rake_range_deg"]
    touch = (f"{r['first_touchdown_s']:.0f} s" if r["first_touchdown_s"] is not None
             else "none")
    return (f"| {label} | {r['hs_m']:g} | {r['flown_s']:.0f} s ({r['status']}) | {touch} | "
            f"{r['ride_height_mean_m']:.2f} / {r['ride_height_std_m']:.2f} / "
            f"{r['ride_height_min_m']:.2f} | {r['heel_range_deg'][0]:.1f} .. "
            f"{r['heel_range_deg'][1]:.1f} | {r['az_rms_ms2']:.2f} / {r['az_max_ms2']:.1f} | "
            f"{r['leeward_foil_depth_min_m']:.2f} / {r['leeward_foil_dry_s']:.1f} s | "
            f"{rk['foil_starboard.rake'][0]:.1f} .. {rk['foil_starboard.rake'][1]:.1f}; "
            f"{rk['rudder_central.rake'][0]:.1f} .. {rk['rudder_central.rake'][1]:.1f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hs", default="1,2,3", help="significant heights [m], e.g. 1,2,3")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    heights = [float(h) for h in args.hs.split(",")]
    plain = load_boat(REPO / "boats" / "ultime32.yaml")
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        limited = boat_with_rake_actuators(tmp)
        for hs in heights:
            for label, boat, scenario in (("fixed controls", plain, "jonswap.yaml"),
                                          ("LQR, ideal rakes", plain, "jonswap_lqr.yaml"),
                                          ("LQR, rakes in the trim range", limited,
                                           "jonswap_lqr.yaml")):
                r = run(boat, scenario, hs)
                r["case"] = label
                results.append(r)
                if not args.json:
                    print(row(label, r), flush=True)
    if args.json:
        print(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()

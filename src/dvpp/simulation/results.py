"""Simulation results as an xarray Dataset; netCDF and CSV writers.

Variables are SI with their unit in ``attrs['units']`` and their frame in ``attrs['frame']``.
The CSV export converts to the designer's units at the edge (degrees, knots) and says so in
the column names.
"""

import hashlib
import json

import numpy as np
import xarray as xr

import dvpp
from dvpp.core import layout as L
from dvpp.core.waves import WP_N, phase_scratch, sea_at
from dvpp.elements.registry import KINDS
from dvpp.simulation.state import readable_states

STATES = [
    ("x0", L.X0, "m", "R0", "CG position North"),
    ("y0", L.Y0, "m", "R0", "CG position West"),
    ("z0", L.Z0, "m", "R0", "CG height above the calm surface (heave)"),
    ("phi", L.PHI, "rad", "R0->Rb", "roll angle (Tait-Bryan), > 0 starboard down"),
    ("theta", L.THETA, "rad", "R0->Rb", "pitch angle (Tait-Bryan), > 0 bow down"),
    ("psi", L.PSI, "rad", "R0->Rb", "heading (Tait-Bryan), from North towards West"),
    ("u", L.U, "m/s", "Rb", "surge velocity"),
    ("v", L.V, "m/s", "Rb", "sway velocity"),
    ("w", L.W, "m/s", "Rb", "heave velocity"),
    ("p", L.P, "rad/s", "Rb", "roll rate"),
    ("q", L.Q, "rad/s", "Rb", "pitch rate"),
    ("r", L.R, "rad/s", "Rb", "yaw rate"),
]
DERIVED = {
    "boat_speed": ("m/s", "R0", "horizontal speed of the CG"),
    "leeway": ("rad", "R0", "leeway, > 0 to leeward"),
    "heel": ("rad", "R0", "heel, > 0 to leeward"),
    "trim": ("rad", "R0", "trim, > 0 bow down"),
    "ride_height": ("m", "R0", "clearance of the main hull's lowest point above the calm surface"),
}
CONTROL_UNITS = {"rake": "rad", "rudder_angle": "rad", "flap": "rad", "extension": "1", "flat": "1",
                 "reef": "1"}
def config_hash(boat, scenario):
    """SHA-256 of the validated boat and scenario (their SI values)."""
    blob = json.dumps([boat.model_dump(mode="json"), scenario.model_dump(mode="json")],
                      sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def wave_elevation_at_cg(model, t, x):
    """Surface elevation [m] at the CG's horizontal earth position for each recorded row."""
    out = np.zeros(len(t))
    if model.wave_par[WP_N] == 0.0:
        return out
    cs = phase_scratch(model.wave)
    sea = np.zeros(8)
    for i in range(len(t)):
        sea_at(model.wave, model.wave_par, x[i, L.X0], x[i, L.Y0], 0.0, t[i], cs, sea)
        out[i] = sea[0]
    return out


def make_dataset(built, t, x, tau, elem, diag, ctrl, oob):
    """Assemble the Dataset of a run from the raw record arrays."""
    elements = built.elements
    names = list(elements.names)
    kinds = list(elements.kinds)
    data = {}
    for name, col, unit, frame, long in STATES:
        data[name] = ("time", x[:, col], {"units": unit, "frame": frame, "long_name": long})
    readable = readable_states(x, built.tack_sign, built.main_hull_points_b)
    for name, (unit, frame, long) in DERIVED.items():
        data[name] = ("time", readable[name], {"units": unit, "frame": frame, "long_name": long})
    i_wind = elements.with_role("apparent_wind")
    if i_wind:
        e = i_wind[0]
        data["awa"] = ("time", np.abs(diag[:, e, L.DG_SAIL_AWA]),
                       {"units": "rad", "frame": "Rb", "long_name": f"apparent wind angle at "
                        f"the {names[e]} CE (mast-normal plane)"})
        data["aws"] = ("time", diag[:, e, L.DG_SAIL_AWS],
                       {"units": "m/s", "frame": "Rb", "long_name": "apparent wind speed"})
    data["total_force"] = (("time", "axis"), tau[:, :3],
                           {"units": "N", "frame": "Rb", "long_name": "total external force"})
    data["total_moment"] = (("time", "axis"), tau[:, 3:],
                            {"units": "N m", "frame": "Rb about CG",
                             "long_name": "total external moment"})
    data["element_force"] = (("time", "element", "axis"), elem[:, :, :3],
                             {"units": "N", "frame": "Rb", "long_name": "force of each element"})
    data["element_moment"] = (("time", "element", "axis"), elem[:, :, 3:],
                              {"units": "N m", "frame": "Rb about CG",
                               "long_name": "moment of each element about the CG"})
    for kind, d, idx in elements.diagnostics():  # every kind's, from the registry
        data[f"{kind.name}_{d.name}"] = (("time", kind.name), diag[:, idx, d.column],
                                         {"units": d.units, "frame": d.frame,
                                          "long_name": d.long_name})
    data["wave_elevation_cg"] = ("time", wave_elevation_at_cg(built.model, t, x),
                                 {"units": "m", "frame": "R0",
                                  "long_name": "surface elevation above the calm surface at the "
                                               "CG's horizontal position (0 in calm water)"})
    lag_names = getattr(built, "lag_names", [])
    if lag_names and x.shape[1] >= L.N_STATE + 2 * len(lag_names):
        k0 = L.N_STATE  # the lag block: (x1, x2) per surface (dvpp.core.internal)
        for j in range(2):
            data[f"lag_state_{j + 1}"] = (
                ("time", "lag_surface"), x[:, k0 + j:k0 + 2 * len(lag_names):2],
                {"units": "rad", "frame": "Re",
                 "long_name": f"circulation-lag state x{j + 1} of each lifting surface (R. T. "
                              f"Jones, rate b{j + 1} 2U/c; equals the surface's quasi-steady "
                              f"angle of attack in a steady state)"})
    law_states = getattr(built, "controller_state_names", [])
    if law_states and x.shape[1] >= L.N_STATE + len(law_states):
        data["controller_state_value"] = (
            ("time", "controller_state"), x[:, x.shape[1] - len(law_states):],
            {"units": "SI: see the state's name", "frame": "none",
             "long_name": "internal states of the controller (dvpp.core.controllers): a PI or "
                          "PID law's '.integral' of its error [sensed unit s], a PID's "
                          "'.derivative_filter' and a '.sensor_delay' [sensed unit], an "
                          "actuator's '<channel>.actual' value [rad or 1]"})
    data["control_value"] = (("time", "control"), ctrl,
                             {"units": "see control_units", "frame": "none",
                              "long_name": "control values (rake, rudder angle [rad]; "
                                           "extension, flat, reef [1])"})
    coords = {
        "time": ("time", t, {"units": "s"}),
        "axis": ["x", "y", "z"],
        "element": names,
        "element_kind": ("element", kinds),
        "control": built.control_names,
        **({"lag_surface": list(built.lag_names)} if getattr(built, "lag_names", []) else {}),
        **({"controller_state": list(law_states)} if law_states else {}),
        "control_units": ("control", [CONTROL_UNITS[n.split(".")[-1]]
                                      for n in built.control_names]),
        **{kind.name: [names[e] for e in elements.indices(kind.name)] for kind in KINDS},
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({
        "title": f"dvpp simulation of {built.boat.name}, scenario {built.scenario.name}",
        "dvpp_version": dvpp.__version__,
        "config_hash": config_hash(built.boat, built.scenario),
        "frames": "R0 earth: x North, y West, z up, z=0 calm surface; Rb body: origin CG, "
                  "x forward, y port, z up; attitude z-y-x Tait-Bryan (psi, theta, phi)",
        "tack": "port" if built.tack_sign > 0 else "starboard",
        "hull_table_out_of_domain_evaluations": int(np.sum(oob)),
    })
    return ds


def write_netcdf(ds, path):
    """Write the Dataset to netCDF-4 (into the temporary directory of an output set, see
    dvpp.simulation.output_set; the netCDF library is never interrupted by an exception:
    signals only set a flag while it writes, dvpp.interrupt)."""
    ds.to_netcdf(path)


def to_table(ds):
    """Time series in the designer's units (deg, kn) as a pandas DataFrame."""
    import pandas as pd

    kn = 1852.0 / 3600.0
    deg = np.pi / 180.0
    cols = {"time_s": ds["time"].values}
    for name in ("boat_speed", "aws"):
        if name in ds:
            cols[f"{name}_kn"] = ds[name].values / kn
    for name in ("heel", "trim", "leeway", "awa", "phi", "theta", "psi"):
        if name in ds:
            cols[f"{name}_deg"] = ds[name].values / deg
    for name in ("x0", "y0", "z0", "ride_height"):
        cols[f"{name}_m"] = ds[name].values
    for name in ("u", "v", "w"):
        cols[f"{name}_m_s"] = ds[name].values
    for name in ("p", "q", "r"):
        cols[f"{name}_deg_s"] = ds[name].values / deg
    for i, ax in enumerate("xyz"):
        cols[f"total_force_{ax}_N"] = ds["total_force"].values[:, i]
        cols[f"total_moment_{ax}_N_m"] = ds["total_moment"].values[:, i]
    for e, name in enumerate(ds["element"].values):
        for i, ax in enumerate("xyz"):
            cols[f"{name}_force_{ax}_N"] = ds["element_force"].values[:, e, i]
        for i, ax in enumerate("xyz"):
            cols[f"{name}_moment_{ax}_N_m"] = ds["element_moment"].values[:, e, i]
    return pd.DataFrame(cols)


def write_csv(ds, path):
    """Write the time series to CSV in the designer's units."""
    to_table(ds).to_csv(path, index=False, float_format="%.6g")

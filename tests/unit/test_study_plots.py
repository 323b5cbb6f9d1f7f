"""Study figures (dvpp.viz.study_plots) on synthetic Datasets with the static-index names of
issue 7 part 1 (vstab, istab_*, leeway_index_*), and the radar adimensionalisation of
thesis Part III §2.4 (Fig. 35-37: outside is better, the centre the worst case compared)."""

import numpy as np
import pytest
import xarray as xr

from dvpp.viz.study_plots import adimensional, write_study_figures

PERTS = ("heave", "heel_pos", "heel_neg")


def synthetic(n=3):
    rng = np.random.default_rng(1)
    data = {"case_id": ("case", [f"{i:04d}" for i in range(n)]),
            "status": ("case", ["done"] * n)}
    for p in PERTS + ("pitch",):
        t = rng.uniform(5, 50, n)
        t[0] = np.nan  # case 0 did not converge
        data[f"{p}_convergence_time_s"] = ("case", t, {"units": "s"})
        data[f"{p}_converged"] = ("case", np.r_[0.0, np.ones(n - 1)])
        data[f"{p}_leeway_amplitude_rad"] = ("case", rng.uniform(0.005, 0.03, n))
    for p in PERTS:
        data[f"istab_{p}"] = ("case", rng.uniform(-1e5, 5e5, n), {"units": "N/m"})
        data[f"leeway_index_{p}"] = ("case", rng.uniform(0.001, 0.02, n), {"units": "rad"})
    data["vstab"] = ("case", np.linspace(0.6, 1.4, n), {"units": "1"})
    data["dmy_deta5"] = ("case", np.linspace(-1e5, -5e5, n), {"units": "N m/rad"})
    coords = {"cant": ("case", ["20 deg in", "25 deg in", "35 deg in"][:n]),
              "cant_si": ("case", np.radians([20.0, 25.0, 35.0][:n]), {"units": "rad"})}
    return xr.Dataset(data, coords=coords, attrs={"title": "synthetic"})


def test_figures_from_the_index_names(tmp_path):
    paths = write_study_figures(synthetic(), tmp_path)
    names = sorted(p.name for p in paths)
    assert names == sorted([
        "convergence_heave_vs_istab_heave.png", "convergence_heel_pos_vs_istab_heel_pos.png",
        "convergence_heel_neg_vs_istab_heel_neg.png", "convergence_pitch_vs_vstab.png",
        "convergence_pitch_vs_dmy_deta5.png", "radar_static.png", "radar_dynamic.png"])
    assert all(p.stat().st_size > 5000 for p in paths)


def test_without_indices_convergence_is_drawn_against_the_sweep_parameter(tmp_path):
    ds = synthetic().drop_vars([f"istab_{p}" for p in PERTS] + [f"leeway_index_{p}" for p in PERTS]
                               + ["vstab", "dmy_deta5"])
    names = sorted(p.name for p in write_study_figures(ds, tmp_path))
    assert "convergence_heave_vs_cant.png" in names and "radar_dynamic.png" in names
    assert "radar_static.png" not in names


def test_adimensionalisation_outside_is_better():
    # leeway changes: 1 - |x| / max|x| (centre = the largest of the cases)
    assert adimensional([0.01, 0.02, 0.0], "leeway") == pytest.approx([0.5, 0.0, 1.0])
    # times: min t / t (outer ring = the fastest; not converged stays NaN, drawn at the centre)
    r = adimensional([10.0, np.nan, 40.0], "time")
    assert r[0] == pytest.approx(1.0) and np.isnan(r[1]) and r[2] == pytest.approx(0.25)
    # stability indices: (I - lo) / (max - lo), lo = min(0, min I)
    assert adimensional([1.0, 2.0, 4.0], "index") == pytest.approx([0.25, 0.5, 1.0])
    assert adimensional([-1.0, 1.0, 3.0], "index") == pytest.approx([0.0, 0.5, 1.0])


def product_dataset():
    """A 2 x 3 product sweep (shaft_span x cant, as studies/shaft_length.yaml)."""
    shape = (2, 3)
    t = np.array([[40.0, 20.0, 10.0], [np.nan, 25.0, 12.0]])
    data = {"case_id": (("shaft_span", "cant"), np.array([[f"{i * 3 + j:04d}" for j in range(3)]
                                                          for i in range(2)])),
            "status": (("shaft_span", "cant"), np.full(shape, "done")),
            "heave_convergence_time_s": (("shaft_span", "cant"), t, {"units": "s"}),
            "heave_converged": (("shaft_span", "cant"), np.isfinite(t) * 1.0),
            "istab_heave": (("shaft_span", "cant"), np.array([[-1e4, 1e5, 2e5], [-2e4, 9e4, 1.9e5]]),
                            {"units": "N/m"})}
    coords = {"shaft_span": ("shaft_span", ["4.0 m", "3.5 m"]),
              "cant": ("cant", ["22.5 deg in", "27.5 deg in", "32.5 deg in"])}
    return xr.Dataset(data, coords=coords, attrs={"title": "product"})


def test_product_sweep_gives_one_series_per_level_of_the_shorter_dimension(tmp_path):
    from dvpp.viz.study_plots import series

    groups = series(product_dataset())
    # the line runs along cant (3 levels); one series per shaft span, in the Dataset's order
    assert [label for label, _ in groups] == ["shaft_span=4.0 m", "shaft_span=3.5 m"]
    assert groups[0][1].tolist() == [True, True, True, False, False, False]
    assert groups[1][1].tolist() == [False, False, False, True, True, True]
    # a one-dimensional sweep is one unlabelled series
    assert [(label, m.tolist()) for label, m in series(synthetic())] == [("", [True] * 3)]
    paths = write_study_figures(product_dataset(), tmp_path)
    assert [p.name for p in paths] == ["convergence_heave_vs_istab_heave.png"]

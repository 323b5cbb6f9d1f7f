"""Polar formats (dvpp.polar.formats): round trips, invalid points never filled in, and
hrosailing 0.12.0 (an independent polar library) reading what dvpp writes."""

import math

import numpy as np
import pytest

from dvpp import polar
from dvpp.polar.dataset import FLOAT_VARS, GRID_VARS


def _sample():
    tws = np.array([6.0, 8.0, 12.0])
    twa = np.array([30.0, 45.0, 90.0, 135.0, 180.0])
    rng = np.random.default_rng(7)
    bsp = 3.0 + 5.0 * rng.random((3, 5))
    valid = np.ones((3, 5), dtype=bool)
    valid[0, 0] = valid[2, 4] = False  # too close to the wind at 6 kn; dead run at 12 kn
    shape = (3, 5)
    return polar.polar_dataset(
        tws, twa, bsp, valid,
        heel_deg=20.0 * rng.random(shape), leeway_deg=5.0 * rng.random(shape),
        ride_height_m=-0.4 + 0.1 * rng.random(shape),
        branch=np.full(shape, "displacement", dtype=object),
        sail_set=np.where(twa[None, :] < 100.0, "upwind", "downwind") * np.ones(shape, dtype=object),
        reason=np.where(valid, "", "did not converge"),
        active_limits=np.where(rng.random(shape) > 0.5, "max_heel,max_leeway", ""),
        stable_fixed_controls=(rng.random(shape) > 0.3).astype(np.int8),
        attrs={"boat": "test", "dvpp_version": "0.1.0"})


def test_dataset_blanks_invalid_points_and_computes_vmg():
    ds = _sample()
    assert math.isnan(ds["boat_speed_kn"].values[0, 0]) and ds["branch"].values[0, 0] == ""
    assert ds["reason"].values[0, 0] == "did not converge" and ds["reason"].values[1, 1] == ""
    assert ds["stable_fixed_controls"].values[0, 0] == -1
    v = ds["boat_speed_kn"].values[1, 1]
    assert ds["vmg_kn"].values[1, 1] == pytest.approx(v * math.cos(math.radians(45.0)))
    # best VMG upwind at 6 kn ignores the invalid TWA 30 point
    vmg = ds["vmg_kn"].values[0]
    assert ds["best_vmg_upwind_vmg_kn"].values[0] == pytest.approx(np.nanmax(vmg[:2]))
    assert ds["best_vmg_upwind_twa_deg"].values[0] == 45.0
    assert ds["best_vmg_downwind_vmg_kn"].values[2] == pytest.approx(vmg_min := np.nanmin(ds["vmg_kn"].values[2, 3:]))
    assert vmg_min < 0


@pytest.mark.parametrize("fmt", ["csv", "json", "netcdf"])
def test_full_round_trip(tmp_path, fmt):
    ds = _sample()
    path = tmp_path / f"polar.{fmt}"
    polar.write(ds, path, fmt)
    back = polar.read(path, fmt)
    for k in GRID_VARS:
        a, b = ds[k].values, back[k].values
        if k in FLOAT_VARS:
            np.testing.assert_allclose(b, a, rtol=1e-12, equal_nan=True)
        else:
            np.testing.assert_array_equal(b, a, err_msg=k)
    for k in ("best_vmg_upwind_twa_deg", "best_vmg_upwind_vmg_kn",
              "best_vmg_downwind_twa_deg", "best_vmg_downwind_vmg_kn"):
        np.testing.assert_allclose(back[k].values, ds[k].values, rtol=1e-12, equal_nan=True)
    if fmt != "csv":
        assert back.attrs["boat"] == "test"


@pytest.mark.parametrize("fmt", ["opencpn", "qtvlm", "expedition"])
def test_routing_round_trip(tmp_path, fmt):
    ds = _sample()
    path = tmp_path / "polar.pol"
    polar.write(ds, path, fmt)
    back = polar.read(path, fmt)
    np.testing.assert_array_equal(back["tws_kn"].values, ds["tws_kn"].values)
    np.testing.assert_array_equal(back["twa_deg"].values, ds["twa_deg"].values)
    np.testing.assert_array_equal(back["valid"].values, ds["valid"].values)
    # 6 significant digits in the file
    np.testing.assert_allclose(back["boat_speed_kn"].values, ds["boat_speed_kn"].values,
                               rtol=1e-5, equal_nan=True)
    assert back["reason"].values[0, 0] == "not in file"


def test_invalid_points_in_routing_files(tmp_path):
    ds = _sample()
    polar.write(ds, tmp_path / "a.csv", "opencpn")
    lines = (tmp_path / "a.csv").read_text().splitlines()
    assert lines[0] == "TWA\\TWS,6,8,12"
    assert lines[1].split(",")[1] == "0"  # TWA 30, TWS 6: invalid written as 0
    polar.write(ds, tmp_path / "b.txt", "expedition")
    rows = [r.split("\t") for r in (tmp_path / "b.txt").read_text().splitlines()]
    assert rows[0][0].startswith("!")
    assert rows[1][0] == "6" and rows[1][1] == "45"  # the invalid TWA 30 is left out
    assert len(rows[3]) == 1 + 2 * 4  # 12 kn: four valid angles


def test_bad_input(tmp_path):
    ds = _sample()
    with pytest.raises(ValueError, match="unknown polar format"):
        polar.write(ds, tmp_path / "x", "bogus")
    with pytest.raises(ValueError, match="missing"):
        polar.write(ds.drop_vars("valid"), tmp_path / "x", "csv")
    (tmp_path / "bad.pol").write_text("hello\n1 2 3\n")
    with pytest.raises(ValueError, match="header"):
        polar.read(tmp_path / "bad.pol", "qtvlm")


hro = pytest.importorskip("hrosailing.polardiagram")


@pytest.mark.parametrize("fmt,hro_fmt", [("opencpn", "opencpn"), ("qtvlm", "array")])
def test_hrosailing_reads_dvpp_files(tmp_path, fmt, hro_fmt):
    ds = _sample()
    path = tmp_path / "polar.csv"
    polar.write(ds, path, fmt)
    pd = hro.from_csv(path, fmt=hro_fmt)
    np.testing.assert_array_equal(pd.wind_speeds, ds["tws_kn"].values)
    np.testing.assert_array_equal(pd.wind_angles, ds["twa_deg"].values)
    expect = np.where(ds["valid"].values, ds["boat_speed_kn"].values, 0.0).T
    np.testing.assert_allclose(pd.boat_speeds, expect, rtol=1e-5)


@pytest.mark.parametrize("hro_fmt,fmt", [("opencpn", "opencpn"), ("array", "qtvlm")])
def test_dvpp_reads_hrosailing_files(tmp_path, hro_fmt, fmt):
    ds = _sample()
    bsp = np.where(ds["valid"].values, ds["boat_speed_kn"].values, 0.0).T
    pd = hro.PolarDiagramTable(ds["tws_kn"].values, ds["twa_deg"].values, bsp)
    path = tmp_path / "hro.csv"
    pd.to_csv(path, fmt=hro_fmt)
    back = polar.read(path, fmt)
    np.testing.assert_allclose(back["boat_speed_kn"].values, ds["boat_speed_kn"].values,
                               rtol=1e-12, equal_nan=True)
    np.testing.assert_array_equal(back["valid"].values, ds["valid"].values)


def test_reads_opencpn_own_save_layout(tmp_path):
    """OpenCPN weather_routing_pi Polar::Save writes 'twa/tws' and ';' separators (src/Polar.cpp);
    Polar::Open also accepts a description line before the header."""
    p = tmp_path / "boat.pol"
    p.write_text("Example boat, description line\ntwa/tws;6;10\n45;5.1;6.4\n90;6;7.5\n150;0;6.9\n")
    ds = polar.read(p, "opencpn")
    np.testing.assert_array_equal(ds["tws_kn"].values, [6.0, 10.0])
    np.testing.assert_array_equal(ds["twa_deg"].values, [45.0, 90.0, 150.0])
    assert ds["boat_speed_kn"].values[1, 2] == 6.9
    assert not ds["valid"].values[0, 2] and math.isnan(ds["boat_speed_kn"].values[0, 2])
    assert ds["best_vmg_downwind_twa_deg"].values[1] == 150.0


def test_reads_expedition_rows_of_their_own_angles(tmp_path):
    p = tmp_path / "exp.txt"
    p.write_text("!Expedition polar\n6\t40\t4.5\t90\t6.2\n10\t38\t5.9\t90\t7.4\t150\t7.0\n")
    ds = polar.read(p, "expedition")
    np.testing.assert_array_equal(ds["twa_deg"].values, [38.0, 40.0, 90.0, 150.0])
    assert list(ds["valid"].values[0]) == [False, True, True, False]
    assert list(ds["valid"].values[1]) == [True, False, True, True]

"""``dvpp surfaces avl`` (dvpp.surfaces.avl_build): the cache by geometry hash, the bad-input
errors, the dask path, and boats/ultime32_tables.yaml kept equal to boats/ultime32.yaml."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("optvl")

from dvpp.config.table_file import read_table  # noqa: E402
from dvpp.surfaces import avl  # noqa: E402
from dvpp.surfaces.avl_build import build_avl_tables  # noqa: E402
from dvpp.surfaces.sample import boat_with_tables  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
#: a tiny sweep (2 lattices, 28 AVL runs): what is tested here is the bookkeeping
AXES = {"aoa": np.radians([0.0, 2.0]), "sideslip": np.radians([-1.0, 1.0]),
        "immersion": np.array([0.4, 0.6])}


REAL_SOLVE = avl.solve_geometry


def _count_solves(monkeypatch):
    calls = []

    def counting(task):
        calls.append(task.immersion)
        return REAL_SOLVE(task)

    monkeypatch.setattr(avl, "solve_geometry", counting)
    return calls


def _no_avl(monkeypatch):
    def refuse(task):
        raise AssertionError("AVL was called on an unchanged geometry")

    monkeypatch.setattr(avl, "solve_geometry", refuse)


def _boat_copy(tmp_path, name="copy.yaml", **tip):
    data = yaml.safe_load(boat_with_tables(BOAT, {}, tmp_path / name).read_text())
    for a in data["appendages"]:
        if a["name"] == "rudder_central":
            a["elevator"].update(tip)
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_cache_hit_and_rebuild(tmp_path, monkeypatch):
    """A second call on an unchanged geometry returns without any AVL call (the solver is
    replaced by one that raises); with the output deleted it is copied from the cache, still
    without AVL; a changed geometry (the elevator's tip chord) is rebuilt, and its table
    differs."""
    out, cache = tmp_path / "out", tmp_path / "cache"
    boat = _boat_copy(tmp_path)
    calls = _count_solves(monkeypatch)
    first = build_avl_tables(boat, ["rudder_central"], out, cache_dir=cache, axes=AXES)
    # 2 lattices, each with its blade cut at a fractional vortex count: 2 x 2 x 7 runs
    assert first[0]["status"] == "built" and len(calls) == 2 and first[0]["runs"] == 28
    path = Path(first[0]["path"])
    tab = read_table(path, "appendage")
    assert tab.attrs["geometry_hash"] and tab.attrs["optvl_version"] == "2.5.0"
    assert tab.attrs["dvpp_version"] and "chordwise" in tab.attrs["discretisation"]
    assert tab.load_type == "coefficients" and tab.axis_names == ["aoa", "sideslip", "immersion"]
    _no_avl(monkeypatch)
    again = build_avl_tables(boat, ["rudder_central"], out, cache_dir=cache, axes=AXES)
    assert again[0]["status"] == "current"
    path.unlink()
    copied = build_avl_tables(boat, ["rudder_central"], out, cache_dir=cache, axes=AXES)
    assert copied[0]["status"] == "cached" and path.exists()
    calls = _count_solves(monkeypatch)
    changed = _boat_copy(tmp_path, "changed.yaml", chord_tip="0.30 m")
    rebuilt = build_avl_tables(changed, ["rudder_central"], out, cache_dir=cache, axes=AXES)
    assert rebuilt[0]["status"] == "built" and len(calls) == 2
    assert rebuilt[0]["key"] != first[0]["key"]
    assert not np.allclose(read_table(path, "appendage").values, tab.values)
    # other axes are another table too
    calls.clear()
    axes = dict(AXES, immersion=np.array([0.4, 0.7]))
    build_avl_tables(changed, ["rudder_central"], out, cache_dir=cache, axes=axes)
    assert len(calls) == 2


def test_geometry_hash_follows_the_geometry():
    """The hash changes with a control setting, a chord or the section polar, not with the
    appendage's name."""
    from dvpp.config import load_boat
    from dvpp.surfaces.avl_build import geometry_hash

    app = next(a for a in load_boat(BOAT).appendages if a.name == "foil_starboard")
    h = geometry_hash(avl.appendage_geometry(app))
    assert geometry_hash(avl.appendage_geometry(app.model_copy(update={"name": "x"}))) == h
    assert geometry_hash(avl.appendage_geometry(app.model_copy(update={"rake": 0.07}))) != h
    sec = app.section.model_copy(update={"cd0": 0.007})
    assert geometry_hash(avl.appendage_geometry(app.model_copy(update={"section": sec}))) != h


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "dvpp", "surfaces", "avl", *map(str, args)],
                          capture_output=True, text=True, cwd=REPO)


@pytest.mark.parametrize("args,needle", [
    (["--element", "nope"], "--element: no element named 'nope'"),
    (["--element", "main"], "--element: 'main' is a sail, not an appendage"),
    (["--element", "central"], "--element: 'central' is a hull, not an appendage"),
    (["--rake", "3,1"], "--rake: expected at least two increasing angles"),
    (["--workers", "0"], "--workers: expected at least 1"),
    (["--extension", "0.5,1.5"], "--extension: expected at least two increasing values"),
    (["--element", "board", "--rudder-angle", "-4,4"],
     "--rudder-angle: appendage 'board' (a board) has no rudder angle control"),
    (["--scheduler", "not an address"], "--scheduler: expected the address of a dask"),
])
def test_bad_input_is_one_line(args, needle, tmp_path):
    r = _cli(BOAT, *args, "--out", tmp_path, "--cache-dir", tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert "Traceback" not in r.stderr


def test_unreachable_scheduler_is_one_line(tmp_path):
    """Nothing listens on port 1: refused within the studies' 5 s timeout, naming the key."""
    r = _cli(BOAT, "--element", "board", "--scheduler", "tcp://127.0.0.1:1", "--out", tmp_path,
             "--cache-dir", tmp_path)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "--scheduler: no dask scheduler answered" in lines[0], r.stderr


def test_bad_boat_file_is_the_config_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(BOAT.read_text().replace("lightship: \"13.4 t\"", "lightship: \"13.4 m\""))
    r = _cli(bad, "--out", tmp_path)
    assert r.returncode == 2 and "mass.lightship" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.slow
def test_two_workers_give_the_same_table(tmp_path):
    """The dask path (a 2-worker LocalCluster, dvpp.studies.runner.open_client) writes the
    table the in-process path writes, bit for bit in the values."""
    one = build_avl_tables(BOAT, ["rudder_port"], tmp_path / "a", cache_dir=tmp_path / "ca",
                           axes=AXES)
    two = build_avl_tables(BOAT, ["rudder_port"], tmp_path / "b", workers=2,
                           cache_dir=tmp_path / "cb", axes=AXES)
    assert two[0]["status"] == "built"
    np.testing.assert_array_equal(read_table(one[0]["path"], "appendage").values,
                                  read_table(two[0]["path"], "appendage").values)


def test_ultime32_tables_is_ultime32_on_tables():
    """boats/ultime32_tables.yaml is boats/ultime32.yaml with every appendage on `model:
    table` (tables/ultime32/<name>.nc, built by `make avl-tables`) and nothing else changed."""
    base = yaml.safe_load(BOAT.read_text())
    tabs = yaml.safe_load((REPO / "boats" / "ultime32_tables.yaml").read_text())
    assert tabs.pop("name") == "ultime32_tables"
    base.pop("name")
    for a in tabs["appendages"]:
        assert a.pop("model") == "table"
        assert a.pop("table") == f"tables/ultime32/{a['name']}.nc"
    assert tabs == base
    make = (REPO / "Makefile").read_text()
    assert "surfaces avl boats/ultime32.yaml --out boats/tables/ultime32" in make


def test_rake_axis(tmp_path):
    """With a rake axis each rake node is its own lattice (the appendage rotated about yb
    through the root, as dvpp.core.appendage does); the node at the boat file's rake is the
    table without a rake axis, and more rake is more lift on the L-foil's tip."""
    import math

    base = build_avl_tables(BOAT, ["foil_starboard"], tmp_path / "a", cache_dir=tmp_path / "c",
                            axes=AXES)[0]
    rake = np.radians([1.0, 3.5, 6.0])  # 3.5 deg: ultime32's
    raked = build_avl_tables(BOAT, ["foil_starboard"], tmp_path / "b", cache_dir=tmp_path / "c",
                             axes=AXES, rake=rake)[0]
    assert raked["lattices"] == 6 and raked["key"] != base["key"]
    t0 = read_table(base["path"], "appendage")
    t1 = read_table(raked["path"], "appendage")
    assert t1.axis_names == ["aoa", "sideslip", "immersion", "rake"]
    np.testing.assert_allclose(t1.values[..., 1, :], t0.values, rtol=1e-9, atol=1e-12)
    cfz = t1.values[0, 0, 1, :, 2]
    assert cfz[0] < cfz[1] < cfz[2]
    # about a0 * 2.5 deg of tip incidence on the tip's share of the reference area, reduced by
    # the tip's finite span and the surface: between a quarter and the whole of it
    d = (cfz[2] - cfz[1]) / math.radians(2.5)
    assert 0.25 * 6.0 * 0.4 < d < 6.0


def test_rudder_angle_and_extension_axes(tmp_path):
    """Control axes of a T-rudder's rudder angle and a board's extension: one lattice per
    combination; the rudder angle turns the blade's side force (to port for a positive angle:
    the trailing edge to port, dvpp.core.appendage), and a board half raised into the hull has
    its first panel cut at the hull: less side force."""
    rud = build_avl_tables(BOAT, ["rudder_central"], tmp_path / "r", cache_dir=tmp_path / "c",
                           axes=AXES, rudder_angle=np.radians([-4.0, 0.0, 4.0]))[0]
    assert rud["lattices"] == 6
    t = read_table(rud["path"], "appendage")
    assert t.axis_names == ["aoa", "sideslip", "immersion", "rudder_angle"]
    cfy = t.values[0, 0, 1, :, 1]  # aoa 0 (the elevator's), sideslip -1 deg, 0.6 m
    # a positive angle yaws the boat to port: the blade's side force on the stern to starboard
    assert np.all(np.diff(cfy) < 0) and abs(cfy[2] - cfy[0]) > abs(cfy[1])
    axes = dict(AXES, immersion=np.array([3.0, 4.0]))
    board = build_avl_tables(BOAT, ["board"], tmp_path / "b", cache_dir=tmp_path / "c",
                             axes=axes, extension=np.array([0.5, 1.0]))[0]
    t = read_table(board["path"], "appendage")
    side = t.values[1, 0, 1, :, 1]  # the board's aoa (its blade's) 2 deg, 4 m
    assert t.axis_names[-1] == "extension" and 0.0 < side[0] < 0.5 * side[1]


def test_heel_axis(tmp_path):
    """A heel axis: one lattice per heel node, the appendage heeled (R_0b) and cut by the calm
    surface, its loads back in Rb. The upright node is the table without a heel axis; the
    central T-rudder, its own mirror image, gives mirrored loads (fy, mx, mz change sign)
    heeled either way with the sideslip mirrored (the port/starboard mirror of DESIGN.md's
    tests); and heeled 4 deg with its deepest point 12 cm down, its elevator's upper tip
    (1 m off the centreline, 7 cm higher) near the surface, it lifts less than upright."""
    axes = {"aoa": np.radians([0.0, 2.0]), "sideslip": np.radians([-3.0, 0.0, 3.0]),
            "immersion": np.array([0.12, 0.6])}
    base = build_avl_tables(BOAT, ["rudder_central"], tmp_path / "a", cache_dir=tmp_path / "c",
                            axes=axes)[0]
    heel = np.radians([-4.0, 0.0, 4.0])
    heeled = build_avl_tables(BOAT, ["rudder_central"], tmp_path / "b",
                              cache_dir=tmp_path / "c", axes=axes, heel=heel)[0]
    assert heeled["lattices"] == 6 and heeled["key"] != base["key"]
    t0 = read_table(base["path"], "appendage")
    t1 = read_table(heeled["path"], "appendage")
    assert t1.axis_names == ["aoa", "sideslip", "immersion", "heel"]
    assert np.array_equal(t1.values[..., 1, :], t0.values)
    mirror = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
    v = t1.values
    scale = np.abs(v).max(axis=(0, 1, 2, 3))
    np.testing.assert_allclose(v[:, ::-1, :, ::-1, :] * mirror, v, rtol=0.0,
                               atol=1e-6 * scale.max())
    assert np.abs(v[..., 2, :] - v[..., 1, :]).max() > 1e-3 * scale.max()  # heel matters
    assert v[1, 1, 0, 2, 2] < 0.9 * v[1, 1, 0, 1, 2]  # 12 cm deep: less lift heeled
    with pytest.raises(avl.AvlInputError, match="--heel"):
        build_avl_tables(BOAT, ["rudder_central"], tmp_path / "d", cache_dir=tmp_path / "c",
                         axes=axes, heel=np.radians([0.0, 95.0]))


def test_flap_axis(tmp_path):
    """A flapped elevator (30 % chord): a flap axis, one lattice per flap node with AVL's
    control surface deflected (avl.N_CHORD_FLAP chordwise vortices). Fully wet, the lift grows
    linearly with the flap, at tau = 0.661 of the angle of attack's rate (thin-aerofoil
    theory; AVL's own ratio for this T-rudder was 0.654 with 48 chordwise vortices,
    tests/validation/test_flap.py: 3 % covers the lattice); an unflapped appendage refuses
    --flap."""
    from dvpp.elements.appendage import flap_effectiveness

    boat = _boat_copy(tmp_path, flap_chord_ratio=0.3)
    axes = {"aoa": np.radians([0.0, 2.0]), "sideslip": np.radians([0.0, 1.0]),
            "immersion": np.array([0.6, 2.5])}
    flap = np.radians([-4.0, 0.0, 4.0])
    job = build_avl_tables(boat, ["rudder_central"], tmp_path / "a", cache_dir=tmp_path / "c",
                           axes=axes, flap=flap)[0]
    assert job["lattices"] == 6
    table = read_table(job["path"], "appendage")
    assert table.axis_names == ["aoa", "sideslip", "immersion", "flap"]
    cz = table.values[:, 0, 1, :, 2]  # fully wet, no sideslip: (aoa, flap)
    up, down = cz[0, 2] - cz[0, 1], cz[0, 1] - cz[0, 0]
    assert up > 0.0 and up == pytest.approx(down, rel=0.01)
    per_flap = (cz[0, 2] - cz[0, 0]) / (flap[2] - flap[0])
    per_aoa = (cz[1, 1] - cz[0, 1]) / (axes["aoa"][1] - axes["aoa"][0])
    assert per_flap / per_aoa == pytest.approx(flap_effectiveness(0.3), rel=0.03)
    with pytest.raises(avl.AvlInputError, match="--flap"):
        build_avl_tables(BOAT, ["rudder_central"], tmp_path / "b", cache_dir=tmp_path / "c",
                         axes=axes, flap=flap)

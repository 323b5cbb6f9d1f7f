"""Every registered element model and control law passes the same interface checks.

dvpp.elements.registry declares each element kind (its boat-file list, roles and diagnostics)
and each load model (the elements it applies to, the schema fields it reads, its packer, its
kernel, its docs section and its tests). A model registered without one of these, or with a
diagnostic without units or frame, fails here; so does a kind missing from the core's element
spans (layout.K_*), which would otherwise drop that kind's elements from the loads and the
diagnostics silently.
"""

import importlib
from pathlib import Path

import pytest

from dvpp.config import schema as config_schema
from dvpp.config import control_schema
from dvpp.core import layout as L
from dvpp.elements import controllers as element_controllers
from dvpp.elements import registry as R
from dvpp.run import load_case
from dvpp.simulation.model import build_model

REPO = Path(__file__).resolve().parents[2]
UNITS = {"m", "m^2", "m^3", "rad", "m/s", "1", "N", "N m"}
FRAMES = {"none", "R0", "Rb", "Re"}


def _heading_exists(doc):
    path, _, heading = doc.partition("#")
    text = (REPO / path).read_text()
    return any(line.lstrip("#").strip().startswith(heading)
               for line in text.splitlines() if line.startswith("#"))


@pytest.mark.parametrize("kind", R.KINDS, ids=lambda k: k.name)
def test_every_kind_has_its_boat_list_roles_and_diagnostics(kind):
    assert kind.config_key in config_schema.BoatConfig.model_fields
    assert kind.diagnostics, f"{kind.name} declares no diagnostics"
    columns = [d.column for d in kind.diagnostics]
    assert len(set(columns)) == len(columns) and all(0 <= c < L.N_DIAG for c in columns)
    for d in kind.diagnostics:
        assert d.units in UNITS, (kind.name, d.name, d.units)
        assert d.frame in FRAMES, (kind.name, d.name, d.frame)
        assert d.long_name and d.name.isidentifier()
    assert R.models_of(kind.name), f"no load model registered for kind {kind.name}"


def test_kind_order_is_the_cores():
    """The core reads each kind's element span by its layout.K_* row: the same order."""
    assert [k.name for k in R.KINDS] == ["hull", "appendage", "sail", "windage"]
    assert (L.K_HULL, L.K_APPENDAGE, L.K_SAIL, L.K_WINDAGE) == (0, 1, 2, 3)


@pytest.mark.parametrize("model", R.MODELS, ids=lambda m: m.name)
def test_every_model_declares_schema_packer_kernel_docs_and_tests(model):
    assert model.kind in R.KIND_BY_NAME
    assert model.name.startswith(model.kind + ".")
    cls_name, fields = model.schema
    cls = getattr(config_schema, cls_name)
    for f in fields:
        assert f in cls.model_fields, (model.name, cls_name, f)
    assert callable(R.resolve(model.packer))
    kernel = R.resolve(model.kernel)
    assert hasattr(kernel, "py_func"), f"{model.kernel} is not a numba kernel"
    assert _heading_exists(model.docs), model.docs
    assert model.tests
    for test in model.tests:
        assert (REPO / test).is_file(), test


@pytest.mark.parametrize("law", R.CONTROLLERS, ids=lambda c: c.name)
def test_every_control_law_declares_schema_packer_kernel_docs_and_tests(law):
    cls = getattr(control_schema, law.schema[0])
    assert law.name in cls.model_fields["law"].annotation.__args__
    for f in law.schema[1]:
        assert f in cls.model_fields
    assert callable(R.resolve(law.packer))
    assert hasattr(R.resolve(law.kernel), "py_func")
    assert _heading_exists(law.docs), law.docs
    for test in law.tests:
        assert (REPO / test).is_file(), test


def test_sensors_are_declared_in_the_config_and_mapped_to_states():
    assert set(control_schema.SENSORS) == set(element_controllers.SENSOR_STATE)


def test_element_index_gives_every_offset_and_the_core_spans():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "heave_dirac.yaml")
    built = build_model(boat, scenario)
    index = built.elements
    spans = built.model.elem_span
    assert int(spans[:, L.ES_COUNT].sum()) == len(index) == built.scratch().elem.shape[0]
    for k, kind in enumerate(R.KINDS):
        first, count = index.span(kind.name)
        assert (spans[k, L.ES_FIRST], spans[k, L.ES_COUNT]) == (first, count)
        assert index.kinds[first:first + count] == (kind.name,) * count
    assert all(index.models[e] for e in range(len(index))), "an element no model computes"
    assert index.names_with_role("buoyant") == [h.name for h in boat.hulls]
    assert index.names_with_role("lifting") == [a.name for a in boat.appendages]
    planing = [h.name for h in boat.hulls if h.dynamic_lift == "planing"]
    assert [index.names[e] for e in range(len(index)) if "hull.planing" in index.models[e]] == planing


def test_results_carry_every_registered_diagnostic():
    """A kind's diagnostics reach the Dataset named '<kind>_<diagnostic>' with their units."""
    from dvpp.simulation.simulate import simulate

    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "heave_dirac.yaml")
    scenario = scenario.model_copy(update={"simulation": scenario.simulation.model_copy(
        update={"duration": 0.5})})
    built = build_model(boat, scenario)
    ds = simulate(built).dataset
    for kind, d, idx in built.elements.diagnostics():
        var = ds[f"{kind.name}_{d.name}"]
        assert var.attrs["units"] == d.units and var.dims == ("time", kind.name)
        assert var.shape[1] == len(idx)


def test_no_consumer_branches_on_a_kind_name():
    """Outside the registry and the packers, code asks for roles, never for a kind's name."""
    allowed = {"elements/registry.py", "simulation/model.py"}
    offenders = []
    for path in (REPO / "src" / "dvpp").rglob("*.py"):
        rel = path.relative_to(REPO / "src" / "dvpp").as_posix()
        if rel in allowed or rel.startswith("config/") or rel.startswith("core/"):
            continue
        text = path.read_text()
        for kind in ("hull", "appendage", "sail", "windage"):
            for pattern in (f'== "{kind}"', f"== '{kind}'", f'k == "{kind}"'):
                if pattern in text:
                    offenders.append(f"{rel}: {pattern}")
    assert not offenders, offenders


def test_registry_modules_import_without_compiling_kernels():
    """Reading the registry resolves no kernel (they are named by path, resolved lazily)."""
    mod = importlib.reload(R)
    assert all(isinstance(m.kernel, str) for m in mod.MODELS)

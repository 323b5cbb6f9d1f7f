"""The element-model registry: every element kind and every load model of dvpp, declared once.

An **element** is a physical part of the boat named in the boat file (a hull, an appendage, a
sail, a windage item). Its **kind** says where it is listed in the boat file, what its
diagnostics are and what consumers may ask of it (its *roles*: ``buoyant`` for the hulls,
whose immersed volume says whether the boat flies; ``lifting`` for the appendages;
``apparent_wind`` for the sails, whose diagnostics give the AWA and AWS). A **load model**
computes the loads of the elements it applies to: a kind may have several (a hull has its
hydrostatics and resistance, plus its 2D+t dynamic lift and its BEM radiation when the boat
file and the scenario ask for them; an appendage has either the lifting line or the strip
model). Each model declares:

* the element kind it serves and which elements it applies to (``applies``);
* the part of the config schema it reads (``schema``: the element config class and its
  fields), and its packer (``packer``: config -> the packed arrays of dvpp.core.model.Model;
  geometry tables cached by hash, in the process and on disk: dvpp.preprocess.cache);
* its numba kernel (``kernel``), the docs section that states its physics and assumptions,
  and the tests that check it against an independent reference (``tests``).

Everything that iterates over elements reads this module: the element order and offsets
(:class:`ElementIndex`: hulls, then appendages, then sails, then windage, the rows of
``scr.elem`` and ``scr.diag``), the names, units and frames of the per-element diagnostics in
the results (dvpp.simulation.results), and the roles the equilibrium classification, the
study responses and the probe ask for. No consumer branches on a kind's name.

Adding a model is one module (its schema fields, packer and kernel), its docs section, its
tests, and one entry in :data:`MODELS`; a new kind adds one :data:`KINDS` entry too
(docs/architecture.md, "Element models and the registry", has a worked example).
tests/contracts/test_registry.py fails if a registered model lacks its diagnostics, units,
frames, kernel, packer, schema fields, docs section or tests.
"""

import importlib
from dataclasses import dataclass
from typing import Callable

from dvpp.core import layout as L


@dataclass(frozen=True)
class Diagnostic:
    """One per-element diagnostic: its column in ``scr.diag``, its unit (UDUNITS-style, as the
    netCDF attributes), its frame ('none' for a scalar of no frame) and its long name."""

    name: str
    column: int
    units: str
    frame: str
    long_name: str


@dataclass(frozen=True)
class ElementKind:
    """A kind of element: its list in the boat file, its roles and its diagnostics."""

    name: str
    config_key: str  # attribute of the validated BoatConfig that lists these elements
    roles: frozenset
    diagnostics: tuple
    summary: str


@dataclass(frozen=True)
class ElementModel:
    """A load model of one element kind (module docstring)."""

    name: str
    kind: str
    summary: str
    applies: Callable  # (element config, boat config, scenario) -> bool
    schema: tuple  # (config class name in dvpp.config.schema, (field names it reads))
    packer: str  # 'module:function' that packs it
    kernel: str  # 'module:function' of its numba kernel
    docs: str  # 'docs/models.md#<heading text>': the section that states its physics
    tests: tuple  # test files (repository paths) that check it against a reference


def resolve(path):
    """The object a 'module:attribute' path names (kernels are resolved lazily, so that the
    registry can be read without compiling or even importing numba kernels)."""
    module, _, attr = path.partition(":")
    return getattr(importlib.import_module(module), attr)


HULL = ElementKind(
    "hull", "hulls", frozenset({"buoyant"}),
    (Diagnostic("volume", L.DG_HULL_VOLUME, "m^3", "none", "immersed volume"),
     Diagnostic("wetted_area", L.DG_HULL_WETTED_AREA, "m^2", "none", "wetted area"),
     Diagnostic("immersion", L.DG_HULL_IMMERSION, "m", "R0",
                "immersion depth below the calm surface"),
     Diagnostic("froude", L.DG_HULL_FROUDE, "1", "none", "Froude number on the waterline length"),
     Diagnostic("wave_elevation", L.DG_HULL_ETA, "m", "R0",
                "surface elevation above the calm surface at the hull table origin (0 in calm "
                "water)")),
    "a hull: offsets, hydrostatics, resistance")
APPENDAGE = ElementKind(
    "appendage", "appendages", frozenset({"lifting"}),
    (Diagnostic("wetted_area", L.DG_APP_WETTED_AREA, "m^2", "none", "wetted area"),
     Diagnostic("aoa", L.DG_APP_AOA, "rad", "Re", "area-weighted angle of attack of the wet strips"),
     Diagnostic("sideslip_eff", L.DG_APP_SIDESLIP, "rad", "Re", "effective sideslip of the inflow"),
     Diagnostic("aoa_eff", L.DG_APP_AOA_EFF, "rad", "Re", "effective angle of attack of the inflow"),
     Diagnostic("immersion", L.DG_APP_IMMERSION, "m", "R0",
                "depth of the deepest wet point below the local surface (0 when dry)")),
    "a lifting surface: L-foil, T-rudder or board")
SAIL = ElementKind(
    "sail", "sails", frozenset({"apparent_wind"}),
    (Diagnostic("awa", L.DG_SAIL_AWA, "rad", "Rb", "apparent wind angle at the CE (mast-normal plane)"),
     Diagnostic("aws", L.DG_SAIL_AWS, "m/s", "Rb", "apparent wind speed at the CE"),
     Diagnostic("cl", L.DG_SAIL_CL, "1", "none", "lift coefficient"),
     Diagnostic("cd", L.DG_SAIL_CD, "1", "none", "drag coefficient")),
    "a sail of the scenario's sail set")
WINDAGE = ElementKind(
    "windage", "windage", frozenset(),
    (Diagnostic("awa", L.DG_SAIL_AWA, "rad", "Rb", "apparent wind angle at the element (Rb xy plane)"),
     Diagnostic("aws", L.DG_SAIL_AWS, "m/s", "Rb", "apparent wind speed at the element (3-D)"),
     Diagnostic("cd_area", L.DG_SAIL_CD, "m^2", "none", "drag area Cd A")),
    "parasitic aerodynamic drag of a hull, net or crew")

#: The element kinds, in the order of their elements in ``scr.elem`` and ``scr.diag``.
KINDS = (HULL, APPENDAGE, SAIL, WINDAGE)
KIND_BY_NAME = {k.name: k for k in KINDS}


def _always(element, boat, scenario):
    return True


def _planing(hull, boat, scenario):
    return hull.dynamic_lift == "planing"


def _radiating(hull, boat, scenario):
    radiation = scenario.hydrodynamics.radiation
    return radiation.model != "none" and hull.name in radiation.hull_names(boat)


def _lifting_line(app, boat, scenario):
    return app.model == "lifting_line"


def _strip(app, boat, scenario):
    return app.model == "strip"


def _table(element, boat, scenario):
    return getattr(element, "model", None) == "table"


def _sail_coefficients(sail, boat, scenario):
    return sail.model != "table"


_TABLE_FIELDS = ("model", "table", "interpolation", "out_of_domain")
_TABLE_TESTS = ("tests/unit/test_table_interp.py", "tests/unit/test_table_elements.py",
                "tests/validation/test_table_round_trip.py")


MODELS = (
    ElementModel(
        "hull.hydrostatic", "hull",
        "hydrostatics from the offsets (table in z, trim, heel), ITTC-1957 friction with form "
        "factor, residuary table vs Froude, Jones low-aspect-ratio side force and Munk moment; "
        "in waves the Froude-Krylov load (added volume or pressure panels)",
        _always, ("HullConfig", ("position", "offsets", "lwl", "form_factor", "residuary")),
        "dvpp.elements.hull:pack_hull", "dvpp.core.hull:all_hull_loads",
        "docs/models.md#3. Hull",
        ("tests/validation/test_hydrostatics.py", "tests/validation/test_hull_ittc1957_residuary.py",
         "tests/validation/test_hull_jones_munk.py", "tests/validation/test_waves_loads.py")),
    ElementModel(
        "hull.planing", "hull",
        "2D+t dynamic lift (Wagner / von Karman water entry) and its state-dependent added mass",
        _planing, ("HullConfig", ("dynamic_lift", "pile_up")),
        "dvpp.elements.planing_hull:pack_planing", "dvpp.core.planing_hull:hull_planing",
        "docs/models.md#12.3 Planing and skimming hulls",
        ("tests/validation/test_planing_2d_t.py", "tests/unit/test_planing_hull.py")),
    ElementModel(
        "hull.radiation", "hull",
        "BEM radiation (capytaine): infinite-frequency added mass and the Cummins memory as "
        "fitted state-space states",
        _radiating, ("HullConfig", ("name", "dynamic_lift")),
        "dvpp.elements.hull_radiation:pack_radiation", "dvpp.core.radiation:hull_radiation",
        "docs/models.md#12.2 Radiation",
        ("tests/validation/test_bem_hulme_hemisphere.py",
         "tests/validation/test_cummins_box_decay.py")),
    ElementModel(
        "appendage.lifting_line", "appendage",
        "coupled lifting line: horseshoe lattice with the free-surface image, tabulated over "
        "the wetted start and the image factor; stall blend, profile and spray drag",
        _lifting_line, ("AppendageConfig", ("kind", "root", "yaw", "cant", "section", "model",
                                            "free_surface", "shaft", "tip", "blade", "elevator")),
        "dvpp.simulation.model:set_appendage_model", "dvpp.core.appendage:all_appendage_loads",
        "docs/models.md#4b. Appendages: coupled lifting line",
        ("tests/validation/test_avl_appendages.py", "tests/validation/test_lifting_line_wings.py",
         "tests/validation/test_lifting_line_surface.py")),
    ElementModel(
        "appendage.strip", "appendage",
        "independent strips: Helmbold finite-span slope per panel, induced drag 1/(pi e AR), "
        "stall blend, profile and spray drag",
        _strip, ("AppendageConfig", ("kind", "root", "yaw", "cant", "section", "model", "shaft",
                                     "tip", "blade", "elevator")),
        "dvpp.elements.appendage:pack_appendage", "dvpp.core.appendage:strip_appendage_loads",
        "docs/models.md#4. Appendages: strip model",
        ("tests/validation/test_lift_slope.py", "tests/validation/test_appendix_a.py",
         "tests/validation/test_spray_drag_hoerner.py",
         "tests/validation/test_controller_hook_closed_form.py")),
    ElementModel(
        "sail.coefficients", "sail",
        "lift and drag coefficient tables vs AWA (ORC VPP 2013 aero model): flat, reef, "
        "induced drag on the effective height, heel taken in the mast-normal plane",
        _sail_coefficients, ("SailConfig", ("area", "ce", "coefficients", "effective_height",
                                 "fractionality", "flat", "reef")),
        "dvpp.elements.sail:pack_sail", "dvpp.core.sail:sail_loads",
        "docs/models.md#5. Sails",
        ("tests/validation/test_sail_orc_vpp_2013.py",)),
    ElementModel(
        "hull.table", "hull",
        "response surface of the hydrodynamic loads (speed, leeway, heel, trim, height); the "
        "hydrostatics stay the offsets'",
        _table, ("HullConfig", _TABLE_FIELDS),
        "dvpp.elements.table:pack_tables", "dvpp.core.table:all_table_loads",
        "docs/models.md#14. Response-surface tables", _TABLE_TESTS),
    ElementModel(
        "appendage.table", "appendage",
        "response surface of the loads (aoa, sideslip, immersion, speed, controls)",
        _table, ("AppendageConfig", _TABLE_FIELDS),
        "dvpp.elements.table:pack_tables", "dvpp.core.table:all_table_loads",
        "docs/models.md#14. Response-surface tables", _TABLE_TESTS),
    ElementModel(
        "sail.table", "sail",
        "response surface of the loads (AWA, AWS, heel, flat, reef)",
        _table, ("SailConfig", _TABLE_FIELDS),
        "dvpp.elements.table:pack_tables", "dvpp.core.table:all_table_loads",
        "docs/models.md#14. Response-surface tables", _TABLE_TESTS),
    ElementModel(
        "windage.drag_area", "windage",
        "drag 1/2 rho_a |W| W Cd A along the 3-D apparent wind at its position",
        _always, ("WindageConfig", ("area", "cd", "position")),
        "dvpp.elements.sail:pack_windage", "dvpp.core.sail:sail_loads",
        "docs/models.md#6. Windage",
        ("tests/validation/test_windage_hoerner_gradient_dnv_c205.py",)),
)
MODEL_BY_NAME = {m.name: m for m in MODELS}


@dataclass(frozen=True)
class ControllerModel:
    """A control law of the controller element (dvpp.core.controllers): its ``law`` name in
    the scenario's ``control:`` section, its schema, packer, kernel, docs and tests."""

    name: str
    summary: str
    schema: tuple
    packer: str
    kernel: str
    docs: str
    tests: tuple


#: The control laws (the default controller, the schedule, is always there).
CONTROLLERS = (
    ControllerModel(
        "proportional", "u = u_schedule - K_p (s y - y_ref) on one control channel",
        ("ControlLawConfig", ("control", "sensor", "reference", "gain")),
        "dvpp.elements.controllers:pack_control_laws", "dvpp.core.controllers:controls",
        "docs/models.md#9b. Controls and control laws",
        ("tests/validation/test_controller_hook_closed_form.py",)),
    ControllerModel(
        "pi", "the proportional law minus K_i times the integral of the error (a state)",
        ("ControlLawConfig", ("control", "sensor", "reference", "gain", "integral_gain")),
        "dvpp.elements.controllers:pack_control_laws",
        "dvpp.core.controllers:controller_derivative",
        "docs/models.md#9b. Controls and control laws",
        ("tests/validation/test_controller_hook_closed_form.py",)),
    ControllerModel(
        "pid", "PI plus a filtered derivative of the measurement, anti-windup by "
        "back-calculation", ("ControlLawConfig", ("control", "sensor", "gain", "integral_gain",
                                                  "derivative_gain", "derivative_filter",
                                                  "anti_windup", "tracking_time")),
        "dvpp.elements.controllers:pack_control_laws", "dvpp.core.controllers:control_vector",
        "docs/control.md#PID",
        ("tests/validation/test_pid_closed_form.py",)),
    ControllerModel(
        "lqr", "full-state feedback on the reduced coordinates, gains scheduled on the surge "
        "speed (designed by dvpp tune)", ("LqrLawConfig", ("gains", "schedule", "reference")),
        "dvpp.elements.controllers:pack_control_laws", "dvpp.core.controllers:control_vector",
        "docs/control.md#LQR ride height",
        ("tests/validation/test_lqr_ride_height.py",)),
)


def models_of(kind):
    """The registered models of element kind ``kind`` (a name)."""
    return [m for m in MODELS if m.kind == kind]


def element_models(kind, element, boat, scenario):
    """Names of the models that compute the loads of ``element`` (a validated config of kind
    ``kind`` of ``boat``) in ``scenario``."""
    return [m.name for m in models_of(kind) if m.applies(element, boat, scenario)]


@dataclass(frozen=True)
class ElementIndex:
    """The elements of a built model, in ``scr.elem`` order, with their kinds and models.

    ``names[e]``, ``kinds[e]`` and ``models[e]`` (the names of the load models computing
    element e) for every element; :meth:`span` gives a kind's (first element, count).
    """

    names: tuple
    kinds: tuple
    models: tuple

    @classmethod
    def of(cls, boat, scenario, sails):
        """The index of ``boat``'s elements in ``scenario`` with the sail set ``sails``."""
        names, kinds, models = [], [], []
        for kind in KINDS:
            elements = sails if kind is SAIL else getattr(boat, kind.config_key)
            for element in elements:
                names.append(element.name)
                kinds.append(kind.name)
                models.append(tuple(element_models(kind.name, element, boat, scenario)))
        return cls(tuple(names), tuple(kinds), tuple(models))

    def __len__(self):
        return len(self.names)

    def span(self, kind):
        """(index of the first element of kind ``kind``, number of them)."""
        idx = [e for e, k in enumerate(self.kinds) if k == kind]
        return (idx[0], len(idx)) if idx else (len(self.names), 0)

    def indices(self, kind):
        """Element indices of kind ``kind``."""
        return [e for e, k in enumerate(self.kinds) if k == kind]

    def with_role(self, role):
        """Element indices whose kind has the role ``role`` ('buoyant', 'lifting',
        'apparent_wind')."""
        return [e for e, k in enumerate(self.kinds) if role in KIND_BY_NAME[k].roles]

    def names_with_role(self, role):
        """Names of the elements whose kind has the role ``role``."""
        return [self.names[e] for e in self.with_role(role)]

    def kind_of(self, name):
        """Kind of the element called ``name`` (KeyError if none)."""
        if name not in self.names:
            raise KeyError(name)
        return self.kinds[self.names.index(name)]

    def diagnostics(self):
        """(kind, Diagnostic, element indices) for every diagnostic of every kind present."""
        out = []
        for kind in KINDS:
            idx = self.indices(kind.name)
            if idx:
                out.extend((kind, d, idx) for d in kind.diagnostics)
        return out

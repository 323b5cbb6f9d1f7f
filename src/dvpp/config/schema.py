"""Pydantic models of the boat file (:class:`BoatConfig`); scenario models are
re-exported from :mod:`dvpp.config.scenario_schema`.

All values are SI after validation: lengths [m], masses [kg], times [s],
angles [rad], areas [m^2], inertias [kg m^2], forces [N]; vectors are
``tuple[float, float, float]`` in the design frame (x forward from the main
hull's transom, y to port, z up from the design waterline).

Tables read from CSV files are *not* YAML fields; they are attached when the
boat is loaded with :func:`dvpp.config.load_boat` (which also runs the
consistency checks of :mod:`dvpp.config.checks`):

* ``HullConfig.stations`` -> ``tuple[Station, ...]`` sorted by x, each
  ``Station(x: float, z: np.ndarray (n,), half_breadth: np.ndarray (n,))`` in
  metres in the hull's own frame (origin at ``HullConfig.position``),
* ``SailConfig.coefficient_table`` -> ``SailCoefficients(awa: np.ndarray (n,)
  [rad], cl: np.ndarray (n,), cd: np.ndarray (n,))``.

Arrays are read-only float64.  File paths (``offsets``, ``coefficients``) are
``pathlib.Path`` resolved against the YAML file's folder.
"""

import math
from pathlib import Path
from typing import Any, ClassVar, Literal, NamedTuple, Optional

import numpy as np
from pydantic import Field, PrivateAttr, field_validator, model_validator
from pydantic import ValidationInfo

from . import units as u
from .base import DOFS, FileName, LengthVec, Name, StrictModel, dof_matrix_model, resolve_path, vec3
from .control_schema import ActuatorConfig
from .scenario_schema import (  # noqa: F401  (re-exported)
    ControlPerturbation, DiracPerturbation, ImpulsePerturbation, ScenarioConfig, default_scenario,
)


class Station(NamedTuple):
    """One hull section: station ``x`` [m], ``z`` [m] (strictly increasing) and
    ``half_breadth`` [m] (>= 0) arrays of equal length, in the hull frame."""

    x: float
    z: np.ndarray
    half_breadth: np.ndarray


class SailCoefficients(NamedTuple):
    """Sail lift/drag coefficients vs apparent wind angle ``awa`` [rad]."""

    awa: np.ndarray
    cl: np.ndarray
    cd: np.ndarray


# --------------------------------------------------------------------------- environment, mass

class EnvironmentConfig(StrictModel):
    """Fluid properties and gravity (SI)."""

    water_density: u.quantity(u.DENSITY, gt="0 kg/m^3") = 1025.0
    air_density: u.quantity(u.DENSITY, gt="0 kg/m^3") = 1.225
    water_kinematic_viscosity: u.quantity(u.KINEMATIC_VISCOSITY, gt="0 m^2/s") = 1.19e-6
    gravity: u.quantity(u.ACCELERATION, gt="0 m/s^2") = 9.81


_PositiveInertia = u.quantity(u.INERTIA, gt="0 kg m^2")


class InertiaConfig(StrictModel):
    """Principal-axis moments of inertia about the lightship CG [kg m^2]."""

    ixx: _PositiveInertia
    iyy: _PositiveInertia
    izz: _PositiveInertia


class ProductsOfInertia(StrictModel):
    """Products of inertia [kg m^2], I = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]]."""

    ixy: u.Inertia = 0.0
    ixz: u.Inertia = 0.0
    iyz: u.Inertia = 0.0


AddedMassConfig = dof_matrix_model(
    "AddedMassConfig", "Added mass terms: kg, kg m^2, kg m (translation/rotation/cross).",
    u.MASS, u.INERTIA, u.MASS_LENGTH)
LinearDampingConfig = dof_matrix_model(
    "LinearDampingConfig", "Linear damping terms: N s/m, N m s, N s (translation/rotation/cross).",
    u.DAMPING_TRANSLATION, u.DAMPING_ROTATION, u.DAMPING_COUPLING)


class MassConfig(StrictModel):
    """Lightship mass [kg], CG [m] and inertia (exactly one of gyradius / inertia)."""

    lightship: u.PositiveMass
    cg: LengthVec
    gyradius: Optional[vec3(u.PositiveLength, "['6 m', '8 m', '9 m']")] = None
    inertia: Optional[InertiaConfig] = None
    products_of_inertia: ProductsOfInertia = Field(default_factory=ProductsOfInertia)
    added_mass: AddedMassConfig = Field(default_factory=AddedMassConfig)
    linear_damping: LinearDampingConfig = Field(default_factory=LinearDampingConfig)

    def inertia_matrix(self) -> np.ndarray:
        """Lightship inertia tensor about its CG, ``(3, 3)`` [kg m^2] (thesis eq. 7)."""
        if self.inertia is not None:
            ixx, iyy, izz = self.inertia.ixx, self.inertia.iyy, self.inertia.izz
        elif self.gyradius is not None:
            ixx, iyy, izz = (self.lightship * k * k for k in self.gyradius)
        else:
            raise ValueError("mass: neither gyradius nor inertia given")
        p = self.products_of_inertia
        ixy, ixz, iyz = 0.0 - p.ixy, 0.0 - p.ixz, 0.0 - p.iyz  # avoid -0.0
        return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


class PointMassConfig(StrictModel):
    """A point mass [kg] at ``position`` [m] (design frame)."""

    name: Name
    mass: u.PositiveMass
    position: LengthVec


# --------------------------------------------------------------------------- hulls

class TableModelFields(StrictModel):
    """The fields of an element on a response-surface table (``model: table``; the file
    formats: dvpp.config.table_file, docs/surfaces.md): the table file, its interpolation
    and what happens outside its domain."""

    #: table of the element's loads (netCDF written by dvpp, or CSV on a regular grid)
    table: Optional[FileName] = None
    interpolation: Literal["multilinear", "monotone_cubic"] = "multilinear"
    out_of_domain: Literal["clamp", "extrapolate_linear", "error"] = "clamp"

    _response_table: Any = PrivateAttr(default=None)

    @field_validator("table", mode="after")
    @classmethod
    def _resolve_table(cls, value: Optional[Path], info: ValidationInfo) -> Optional[Path]:
        return None if value is None else resolve_path(value, info)

    @property
    def response_table(self):
        """The validated dvpp.config.table_file.ResponseTable (None until loaded)."""
        return self._response_table

    @model_validator(mode="after")
    def _table_given(self):
        on_table = getattr(self, "model", None) == "table"
        if on_table and self.table is None:
            raise ValueError("model 'table' needs 'table: FILE'")
        if not on_table and self.table is not None:
            raise ValueError("'table' is given but model is not 'table'")
        return self


class ResiduaryConfig(StrictModel):
    """Residuary resistance / displaced weight [-] vs Froude number [-]."""

    froude: list[u.NonNegative] = Field(min_length=2)
    rr_over_weight: list[u.NonNegative] = Field(min_length=2)


class HullConfig(TableModelFields):
    """A hull: offsets CSV (x_m,z_m,half_breadth_m) placed at ``position`` [m]; on
    ``model: table`` its hydrodynamic loads come from a table, its hydrostatics still from the
    offsets (docs/surfaces.md)."""

    name: Name
    position: LengthVec
    offsets: FileName
    lwl: u.PositiveLength
    form_factor: u.Fraction = 0.1
    residuary: Optional[ResiduaryConfig] = None
    #: ``physical`` (friction, residuary table, side force) or ``table``
    model: Literal["physical", "table"] = "physical"
    #: 2D+t dynamic lift and its state-dependent added mass when the hull touches the water
    #: (dvpp.core.planing_hull; docs/models.md "Planing"): ``planing`` or ``none``
    dynamic_lift: Literal["planing", "none"] = "planing"
    #: wetted half-beam factor of the 2D+t water entry: ``wagner`` (pi/2, pile-up) or
    #: ``von_karman`` (1, no pile-up: a lower bound)
    pile_up: Literal["wagner", "von_karman"] = "wagner"

    _stations: tuple[Station, ...] = PrivateAttr(default=())

    @field_validator("offsets", mode="after")
    @classmethod
    def _resolve(cls, value: Path, info: ValidationInfo) -> Path:
        return resolve_path(value, info)

    @model_validator(mode="after")
    def _residuary_given(self) -> "HullConfig":
        if self.model == "physical" and self.residuary is None:
            raise ValueError("'residuary' is required (or model: table)")
        return self

    @property
    def stations(self) -> tuple[Station, ...]:
        """Stations read from the offsets CSV (empty until loaded), sorted by x."""
        return self._stations

    def reaches_below_dwl(self) -> bool:
        """True if some offsets point is below the design waterline (design-frame z = 0)."""
        return any(self.position[2] + min(st.z) < 0.0 for st in self.stations)


# --------------------------------------------------------------------------- appendages

class SectionConfig(StrictModel):
    """2D section data: lift slope [1/rad], stall angle [rad], cd0 [-], cd2 [1/rad^2]."""

    lift_slope: u.bounded(gt=0.0) = 6.0
    stall_angle: u.quantity(u.ANGLE, gt="0 deg", lt="45 deg") = math.radians(12.0)
    cd0: u.NonNegative = 0.008
    cd2: u.NonNegative = 0.4


class PanelConfig(StrictModel):
    """A trapezoidal lifting panel: span and chords [m], thickness ratio [-]."""

    span: u.PositiveLength
    chord_root: u.quantity(u.LENGTH, gt="0 m")
    chord_tip: u.quantity(u.LENGTH, gt="0 m")
    thickness_ratio: u.bounded(gt=0.0, le=0.5) = 0.12
    n_strips: u.bounded(ge=1, le=60, integer=True) = 8


#: flap chord / section chord [-] of a trailing-edge flap over a whole panel
FlapChordRatio = u.bounded(gt=0.0, lt=1.0)


class TipPanelConfig(PanelConfig):
    """L-foil tip: ``angle`` = beta, tip-shaft angle [rad] in (0, pi); ``flap_chord_ratio``
    [-] a trailing-edge flap over the whole tip (its deflection is the appendage's ``flap``)."""

    angle: u.quantity(u.ANGLE, gt="0 deg", lt="180 deg")
    direction: Literal["inboard", "outboard"] = "inboard"
    flap_chord_ratio: Optional[FlapChordRatio] = None


class ElevatorConfig(PanelConfig):
    """T-rudder elevator (``span`` tip to tip), ``incidence`` [rad]; ``flap_chord_ratio``
    [-] a trailing-edge flap over the whole elevator (deflection: the appendage's ``flap``)."""

    incidence: u.Angle = 0.0
    flap_chord_ratio: Optional[FlapChordRatio] = None


AppendageKind = Literal["l_foil", "t_rudder", "board"]

#: Panels each appendage kind needs (all others are forbidden).
PANELS_BY_KIND: dict[str, tuple[str, ...]] = {
    "l_foil": ("shaft", "tip"), "t_rudder": ("blade", "elevator"), "board": ("blade",)}
PANELS = ("shaft", "tip", "blade", "elevator")


class AppendageConfig(TableModelFields):
    """A foil, rudder or board; ``root`` [m] design frame, angles [rad]."""

    name: Name
    kind: AppendageKind
    side: Literal["port", "starboard", "centre"] = "centre"
    root: LengthVec
    yaw: u.Angle = 0.0
    rake: u.Angle = 0.0
    cant: u.Cant = 0.0
    extension: u.Fraction = 1.0
    retract_when_windward: Optional[bool] = None
    rudder_angle: u.Angle = 0.0
    #: deflection of the tip's or elevator's flap [rad], positive trailing edge towards the
    #: pressure side (more lift along the panel's lift normal; docs/conventions.md)
    flap: u.Angle = 0.0
    spray_drag_coefficient: u.NonNegative = 0.24
    section: SectionConfig = Field(default_factory=SectionConfig)
    #: load model: the coupled lifting line (default) or independent strips (docs/models.md §4)
    model: Literal["lifting_line", "strip", "table"] = "lifting_line"
    #: image of the free surface in the lifting line: Froude blend, or a fixed choice
    free_surface: Literal["auto", "negative", "wall", "none"] = "auto"
    #: nodes of the lifting line's table over the start of the wetted part, per strip of the
    #: first panel (shaft, blade): 1 = the strip edges alone (the heave stiffness constant
    #: across the strip the surface cuts), more = the lattice also solved with the surface
    #: inside each strip, its wet part re-meshed (docs/models.md §4b)
    immersion_nodes_per_strip: int = Field(8, ge=1, le=32)
    shaft: Optional[PanelConfig] = None
    tip: Optional[TipPanelConfig] = None
    blade: Optional[PanelConfig] = None
    elevator: Optional[ElevatorConfig] = None

    @model_validator(mode="after")
    def _default_retract(self) -> "AppendageConfig":
        if self.retract_when_windward is None:
            self.retract_when_windward = self.kind == "l_foil"
        return self

    @model_validator(mode="after")
    def _flap_needs_a_flapped_panel(self) -> "AppendageConfig":
        if self.flap != 0.0 and self.flap_chord_ratio is None:
            where = {"l_foil": "give its tip a 'flap_chord_ratio'",
                     "t_rudder": "give its elevator a 'flap_chord_ratio'"}.get(
                         self.kind, "a board has none (only an l_foil's tip or a t_rudder's "
                         "elevator can have one)")
            raise ValueError(f"'flap' is set but the appendage has no flap: {where}")
        return self

    @property
    def flap_chord_ratio(self) -> Optional[float]:
        """Chord ratio [-] of the flap on the tip or elevator, None without a flap."""
        panel = self.tip if self.kind == "l_foil" else self.elevator if (
            self.kind == "t_rudder") else None
        return None if panel is None else panel.flap_chord_ratio

    @property
    def controls(self) -> tuple[str, ...]:
        """Controls a perturbation or setting may change on this appendage."""
        names = ("rake", "extension", "rudder_angle") if self.kind == "t_rudder" else (
            "rake", "extension")
        return names + ("flap",) if self.flap_chord_ratio is not None else names


# --------------------------------------------------------------------------- sails, windage

class SailConfig(TableModelFields):
    """A sail: area [m^2], CE [m] at full hoist, coefficient CSV (awa_deg,cl,cd); or on
    ``model: table`` a table of its loads (docs/surfaces.md)."""

    name: Name
    kind: Literal["main", "headsail", "downwind"]
    area: u.PositiveArea
    ce: LengthVec
    coefficients: Optional[FileName] = None
    #: ``coefficients`` (the ORC-style lift/drag table) or ``table``
    model: Literal["coefficients", "table"] = "coefficients"
    effective_height: u.PositiveLength
    fractionality: u.Fraction = 1.0
    flat: u.Fraction = 1.0
    reef: u.bounded(gt=0.0, le=1.0) = 1.0

    _coefficient_table: Optional[SailCoefficients] = PrivateAttr(default=None)

    @field_validator("coefficients", mode="after")
    @classmethod
    def _resolve(cls, value: Optional[Path], info: ValidationInfo) -> Optional[Path]:
        return None if value is None else resolve_path(value, info)

    @model_validator(mode="after")
    def _coefficients_given(self) -> "SailConfig":
        if self.model == "coefficients" and self.coefficients is None:
            raise ValueError("'coefficients: FILE' is required (or model: table)")
        return self

    @property
    def coefficient_table(self) -> Optional[SailCoefficients]:
        """Coefficients read from the CSV (``None`` until loaded)."""
        return self._coefficient_table

    #: Controls a perturbation or setting may change on a sail.
    controls: ClassVar[tuple[str, ...]] = ("flat", "reef")


class WindageConfig(StrictModel):
    """Parasitic aerodynamic drag: area [m^2], cd [-], position [m]."""

    name: Name
    area: u.PositiveArea
    cd: u.NonNegative
    position: LengthVec


class LimitsConfig(StrictModel):
    """Event limits [rad]."""

    capsize_heel: u.quantity(u.ANGLE, gt="0 deg", lt="180 deg") = math.radians(70.0)
    pitchpole_trim: u.quantity(u.ANGLE, gt="0 deg", lt="180 deg") = math.radians(30.0)


class TrimSettingConfig(StrictModel):
    """One setting the crew trims (dvpp.equilibrium.trim): a single value applied to every
    control in ``controls`` (``"<element>.<control>"``, e.g. both L-foils' rake), searched
    within [``min``, ``max``]: angles with a unit ('-1 deg') for rake and rudder_angle, plain
    fractions in [0, 1] for extension, flat and reef. Values SI after validation."""

    name: Name
    controls: list[str] = Field(min_length=1)
    min: float | str
    max: float | str

    @field_validator("controls", mode="after")
    @classmethod
    def _targets(cls, value: list[str]) -> list[str]:
        from .control_schema import check_control_target

        kinds = set()
        for target in value:
            check_control_target(target)
            kinds.add(_control_kind(target))
        if len(kinds) > 1:
            raise ValueError("the controls of one setting must be all angles (rake, flap, "
                             "rudder_angle) or all fractions (extension, flat, reef), got "
                             f"{', '.join(value)}")
        return value

    @model_validator(mode="after")
    def _range(self) -> "TrimSettingConfig":
        from .control_schema import CONTROLS

        control = self.controls[0].partition(".")[2]
        kind, allowed = CONTROLS[control]
        values = []
        for key in ("min", "max"):
            raw = getattr(self, key)
            if kind is not None:
                try:
                    value = u.parse_quantity(raw, kind)
                except u.UnitError as err:
                    raise ValueError(f"{key}: {err}") from None
            else:
                if isinstance(raw, bool) or not isinstance(raw, (int, float)):
                    raise ValueError(f"{key}: expected a plain fraction in [0, 1] for "
                                     f"{control!r}, got {u.describe_input(raw)}")
                value = float(raw)
                lo, lo_incl, hi, hi_incl = allowed
                if not ((value >= lo if lo_incl else value > lo)
                        and (value <= hi if hi_incl else value < hi)):
                    raise ValueError(f"{key}: {control!r} must be in "
                                     f"{'[' if lo_incl else '('}{lo:g}, {hi:g}], got {value:g}")
            if not math.isfinite(value):
                raise ValueError(f"{key}: expected a finite value, got {raw!r}")
            values.append(value)
        if not values[0] < values[1]:
            raise ValueError(f"min must be below max, got {self.min!r} and {self.max!r}")
        self.min, self.max = values
        return self

    @property
    def is_angle(self) -> bool:
        """True when the setting's controls are angles [rad], False for fractions [-]."""
        return _control_kind(self.controls[0]) == "angle"


def _control_kind(target: str) -> str:
    """'angle' or 'fraction': the kind of the control of ``target`` in the one table of the
    controls (dvpp.config.control_schema.CONTROLS)."""
    from .control_schema import CONTROLS

    return "angle" if CONTROLS[target.partition(".")[2]][0] is not None else "fraction"


class SailingConfig(StrictModel):
    """How the boat is sailed: the limits a crew keeps to and the settings it trims
    (dvpp.equilibrium.trim, docs/models.md "Trim like a crew"). Angles [rad], depths in chords
    of the strip concerned; ``None``: not a limit of this boat.

    * ``max_heel``: largest heel a crew sails at (a trimaran is sailed at 5-10 deg);
    * ``max_windward_heel``: heel to windward allowed (a float flying to windward);
    * ``max_leeway``: largest leeway;
    * ``min_tip_depth``: every strip of a deployed L-foil's tip at least this many of its
      chords under the calm surface (a tip nearer the surface ventilates);
    * ``min_elevator_depth``: the same for the elevator of every T-rudder in the water;
    * ``min_ride_height``: in flight, the central hull's lowest point at least this high
      above the calm surface (a state with that hull in the water is not constrained);
    * ``min_cavitation_margin``: every wet strip of every deployed appendage keeps its
      cavitation number at least this far above its inception number (sigma - sigma_i,
      dvpp.equilibrium.cavitation; 0: no strip cavitates);
    * ``trim``: the settings searched (besides the rudder angle, which balances the yaw
      moment whenever yaw is free); the sail set is searched by the polar.
    """

    max_heel: Optional[u.quantity(u.ANGLE, gt="0 deg", lt="90 deg")] = None
    max_windward_heel: u.quantity(u.ANGLE, ge="0 deg", lt="90 deg") = math.radians(1.0)
    max_leeway: Optional[u.quantity(u.ANGLE, gt="0 deg", lt="45 deg")] = None
    min_tip_depth: Optional[u.bounded(ge=0.0, le=20.0)] = None
    min_elevator_depth: Optional[u.bounded(ge=0.0, le=20.0)] = None
    min_ride_height: Optional[u.quantity(u.LENGTH, gt="0 m", lt="20 m")] = None
    min_cavitation_margin: Optional[u.bounded(ge=-1.0, le=10.0)] = None
    trim: list[TrimSettingConfig] = Field(default_factory=list)


# --------------------------------------------------------------------------- boat

class BoatConfig(StrictModel):
    """A complete boat description (see module docstring for units and tables)."""

    name: str
    description: str = ""
    environment: EnvironmentConfig = Field(default_factory=EnvironmentConfig)
    mass: MassConfig
    point_masses: list[PointMassConfig] = Field(default_factory=list)
    hulls: list[HullConfig] = Field(min_length=1)
    appendages: list[AppendageConfig] = Field(default_factory=list)
    sails: list[SailConfig] = Field(min_length=1)
    windage: list[WindageConfig] = Field(default_factory=list)
    sail_sets: dict[Name, list[str]]
    limits: LimitsConfig = Field(default_factory=LimitsConfig)
    sailing: SailingConfig = Field(default_factory=SailingConfig)
    #: the servos of the control channels (dvpp.config.control_schema.ActuatorConfig)
    actuators: list[ActuatorConfig] = Field(default_factory=list)

    _source: Optional[str] = PrivateAttr(default=None)
    _warnings: list[str] = PrivateAttr(default_factory=list)

    @property
    def source(self) -> Optional[str]:
        """The YAML file this boat was loaded from (as given to load_boat)."""
        return self._source

    @property
    def warnings(self) -> list[str]:
        """Physics sanity warnings found when loading (one line each)."""
        return list(self._warnings)

    def total_mass(self) -> float:
        """Lightship plus point masses [kg]."""
        return self.mass.lightship + sum(p.mass for p in self.point_masses)

    def sail(self, name: str) -> SailConfig:
        """The sail called ``name`` (KeyError if none)."""
        for s in self.sails:
            if s.name == name:
                return s
        raise KeyError(name)

    def appendage(self, name: str) -> AppendageConfig:
        """The appendage called ``name`` (KeyError if none)."""
        for a in self.appendages:
            if a.name == name:
                return a
        raise KeyError(name)

    def sails_in_set(self, set_name: str) -> list[SailConfig]:
        """Sails of sail set ``set_name``, in the order listed."""
        return [self.sail(n) for n in self.sail_sets[set_name]]


__all__ = [
    "DOFS", "Station", "SailCoefficients", "EnvironmentConfig", "InertiaConfig", "ProductsOfInertia",
    "AddedMassConfig", "LinearDampingConfig", "MassConfig", "PointMassConfig", "ResiduaryConfig",
    "HullConfig", "SectionConfig", "PanelConfig", "TipPanelConfig", "ElevatorConfig", "AppendageConfig",
    "SailConfig", "WindageConfig", "LimitsConfig", "BoatConfig", "ScenarioConfig", "DiracPerturbation",
    "ImpulsePerturbation", "ControlPerturbation", "default_scenario", "PANELS", "PANELS_BY_KIND",
]

"""The scenario's ``hydrodynamics`` block (:class:`HydrodynamicsConfig`): unsteady options.

```yaml
hydrodynamics:
  unsteady_lift: auto      # auto | on | off: circulation lag of every lifting surface
                           # (R. T. Jones's Wagner function, dvpp.core.unsteady_lift);
                           # auto = on in waves, off in calm water
  radiation:               # hull radiation from a BEM solve (capytaine), docs/models.md §12.2
    model: none            # none | memory (Cummins: A_inf + retardation states) |
                           # constant (A(omega_e), B(omega_e) at one encounter frequency)
    dofs: [heave, pitch]   # the radiating DOFs (heave, roll, pitch, yaw): every pair of them
    hulls: [central]       # default: every hull in the water at rest without 2D+t lift
    order: 6               # memory: states per DOF pair of the retardation fit
    encounter_frequency: "1.25 rad/s"   # constant: omega_e (dvpp seakeeping gives it)
    panel_size: "0.5 m"    # BEM mesh: station spacing (default L/64 of each hull)
    girth_panels: 8        # BEM mesh: panels along each station's girth
    frequencies: {min: "0.2 rad/s", max: "3 rad/s", count: 30}   # BEM grid (default:
                           # omega sqrt(L/g) from 0.2 to 7, 30 points)
```
"""

from typing import Any, Literal, Optional

from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from . import units as u
from .base import StrictModel
from .waves_schema import _circular_frequency

#: DOFs whose radiation can be modelled: their perturbation velocity is zero in steady flight
#: (earth-frame heave rate, roll, pitch and yaw rates). Surge and sway are not: the boat's
#: speed and its leeway drift would feed the memory a steady input.
RADIATING_DOFS = ("heave", "roll", "pitch", "yaw")


class FrequencyGrid(StrictModel):
    """An evenly spaced BEM frequency grid [rad/s]."""

    min: Any
    max: Any
    count: u.bounded(ge=4, le=400, integer=True) = 30

    @field_validator("min", "max")
    @classmethod
    def _omega(cls, value):
        return _circular_frequency(value)

    @model_validator(mode="after")
    def _ordered(self):
        if not self.max > self.min:
            raise PydanticCustomError("dvpp_value", "{message}",
                                      {"message": "max must be above min"})
        return self


class RadiationConfig(StrictModel):
    """Hull radiation (added mass and wave damping) from a zero-speed BEM solve (SI)."""

    model: Literal["none", "memory", "constant"] = "none"
    dofs: list[Literal["heave", "roll", "pitch", "yaw"]] = Field(
        default_factory=lambda: ["heave", "pitch"], min_length=1)
    hulls: Optional[list[str]] = None
    order: u.bounded(ge=1, le=20, integer=True) = 6
    encounter_frequency: Optional[Any] = None
    panel_size: Optional[u.quantity(u.LENGTH, gt="0 m")] = None
    girth_panels: u.bounded(ge=2, le=40, integer=True) = 8
    frequencies: Optional[FrequencyGrid] = None

    @field_validator("encounter_frequency")
    @classmethod
    def _omega_e(cls, value):
        return None if value is None else _circular_frequency(value)

    @field_validator("dofs")
    @classmethod
    def _unique(cls, value):
        if len(set(value)) != len(value):
            raise PydanticCustomError("dvpp_value", "{message}",
                                      {"message": f"a DOF is listed twice in {value}"})
        return value

    def hull_names(self, boat) -> list[str]:
        """The hulls of ``boat`` this block applies to: ``hulls``, or every hull reaching below
        the DWL whose dynamic lift is not 2D+t (the two models would both give its heave added
        mass, docs/models.md §12.2)."""
        if self.hulls is not None:
            return list(self.hulls)
        return [h.name for h in boat.hulls
                if h.dynamic_lift == "none" and h.reaches_below_dwl()]

    @model_validator(mode="after")
    def _consistent(self):
        if self.model == "constant" and self.encounter_frequency is None:
            raise PydanticCustomError(
                "dvpp_value", "{message}",
                {"message": "model constant needs encounter_frequency (e.g. '1.25 rad/s'; "
                            "dvpp seakeeping gives omega_e for a speed, period and heading)"})
        if self.model != "constant" and self.encounter_frequency is not None:
            raise PydanticCustomError(
                "dvpp_value", "{message}",
                {"message": f"encounter_frequency is only for model constant, not "
                            f"{self.model}"})
        return self


class HydrodynamicsConfig(StrictModel):
    """Unsteady hydrodynamic options of a scenario (docs/models.md §12.1-12.2)."""

    unsteady_lift: Literal["auto", "on", "off"] = "auto"
    radiation: RadiationConfig = Field(default_factory=RadiationConfig)

    def lift_lag_on(self, in_waves: bool) -> bool:
        """True if the lifting surfaces carry a circulation lag in this scenario."""
        return self.unsteady_lift == "on" or (self.unsteady_lift == "auto" and in_waves)

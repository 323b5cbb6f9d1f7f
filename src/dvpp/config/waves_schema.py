"""The scenario's ``waves`` block (:class:`WavesConfig`), SI after validation.

```yaml
waves:
  kind: regular            # regular | jonswap | pm | table
  amplitude: "1 m"         # regular: amplitude or height (= 2 amplitude)
  period: "10 s"           # regular: period; spectra: peak period Tp (alias tp)
  direction: "180 deg"     # mu relative to the initial heading: 0 following, 180 head seas,
                           # positive towards port (docs/conventions.md)
  phase: "0 deg"           # regular only: phase eps at t = 0, x0 = y0 = 0
  height: "2 m"            # spectra: significant height Hs
  gamma: 3.3               # jonswap peak enhancement [-], 1 .. 7
  spreading: 0             # cos-2s exponent s [-]; 0 = long-crested
  components: 100          # number of components of a spectrum
  seed: 1                  # random phases, frequencies and directions
  depth: "50 m"            # water depth; omitted = deep water
  ramp: "10 s"             # ramp-in time of the amplitudes (0 s: none)
  table: {omega: ["0.4 rad/s", ...], density: ["0.5 m^2 s", ...]}   # kind table
  froude_krylov: added_volume   # hulls' Froude-Krylov load: added_volume (thesis §II.5.3) |
                                # pressure (incident pressure integrated over hull panels)
```
"""

from typing import Any, Literal, Optional

from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from . import units as u
from .base import StrictModel

CIRCULAR_FREQUENCY = u.CIRCULAR_FREQUENCY
SPECTRAL_DENSITY = u.SPECTRAL_DENSITY


def _err(message: str) -> PydanticCustomError:
    return PydanticCustomError("dvpp_value", "{message}", {"message": message})


def _circular_frequency(value: Any) -> float:
    if isinstance(value, str) and "rad" not in value:
        raise _err(f"expected {CIRCULAR_FREQUENCY.hint} in rad/s (Hz is not accepted, to avoid "
                   f"a factor 2 pi), got {value!r}")
    try:
        si = u.parse_quantity(value, CIRCULAR_FREQUENCY)
    except u.UnitError as err:
        raise _err(str(err)) from None
    if not si > 0.0:
        raise _err(f"{value!r} is out of range (allowed > 0 rad/s)")
    return si


def _density(value: Any) -> float:
    try:
        si = u.parse_quantity(value, SPECTRAL_DENSITY)
    except u.UnitError as err:
        raise _err(str(err)) from None
    if si < 0.0:
        raise _err(f"{value!r} is out of range (allowed >= 0 m^2 s)")
    return si


class SpectrumTable(StrictModel):
    """A user spectrum S(omega): omega [rad/s] strictly increasing, density [m^2 s/rad]."""

    omega: list[Any] = Field(min_length=2)
    density: list[Any] = Field(min_length=2)

    @field_validator("omega")
    @classmethod
    def _omega(cls, value):
        out = [_circular_frequency(v) for v in value]
        if any(b <= a for a, b in zip(out, out[1:])):
            raise _err("must be strictly increasing")
        return out

    @field_validator("density")
    @classmethod
    def _dens(cls, value):
        return [_density(v) for v in value]

    @model_validator(mode="after")
    def _lengths(self):
        if len(self.omega) != len(self.density):
            raise _err(f"omega has {len(self.omega)} entries and density {len(self.density)}: "
                       f"they must match")
        if not any(d > 0.0 for d in self.density):
            raise _err("density is zero everywhere: the spectrum has no energy")
        return self


class WavesConfig(StrictModel):
    """Incident waves: a regular Airy wave or an irregular sea from a spectrum (SI)."""

    kind: Literal["regular", "jonswap", "pm", "table"]
    amplitude: Optional[u.quantity(u.LENGTH, gt="0 m", le="20 m")] = None
    height: Optional[u.quantity(u.LENGTH, gt="0 m", le="30 m")] = None
    period: Optional[u.quantity(u.TIME, ge="1 s", le="300 s")] = None
    tp: Optional[u.quantity(u.TIME, ge="1 s", le="300 s")] = None
    direction: u.quantity(u.ANGLE, ge="-360 deg", le="360 deg") = 3.141592653589793
    phase: u.Angle = 0.0
    gamma: u.bounded(ge=1.0, le=7.0) = 3.3
    spreading: u.bounded(ge=0.0, le=100.0) = 0.0
    components: u.bounded(ge=1, le=2000, integer=True) = 100
    seed: u.bounded(ge=0, integer=True) = 0
    depth: Optional[u.quantity(u.LENGTH, gt="0 m")] = None
    ramp: u.quantity(u.TIME, ge="0 s") = 10.0
    table: Optional[SpectrumTable] = None
    froude_krylov: Literal["added_volume", "pressure"] = "added_volume"

    @model_validator(mode="after")
    def _consistent(self):
        problems = []
        if self.period is not None and self.tp is not None:
            problems.append("give period or tp, not both")
        if self.tp is not None:
            self.period = self.tp
        if self.kind == "regular":
            if (self.amplitude is None) == (self.height is None):
                problems.append("a regular wave needs exactly one of amplitude or height")
            elif self.amplitude is None:
                self.amplitude = 0.5 * self.height
            if self.period is None:
                problems.append("a regular wave needs its period")
        elif self.kind in ("jonswap", "pm"):
            if self.height is None or self.period is None:
                problems.append(f"a {self.kind} sea needs height (Hs) and period or tp (Tp)")
            if self.amplitude is not None:
                problems.append(f"amplitude is for regular waves; a {self.kind} sea takes "
                                f"height (Hs)")
        else:
            if self.table is None:
                problems.append("kind table needs table: {omega: [...], density: [...]}")
        if self.table is not None and self.kind != "table":
            problems.append(f"table is only for kind table, not {self.kind}")
        if problems:
            raise _err("; ".join(problems))
        return self

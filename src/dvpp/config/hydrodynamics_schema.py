"""The scenario's ``hydrodynamics`` block (:class:`HydrodynamicsConfig`): unsteady options.

```yaml
hydrodynamics:
  unsteady_lift: auto      # auto | on | off: circulation lag of every lifting surface
                           # (R. T. Jones's Wagner function, dvpp.core.unsteady_lift);
                           # auto = on in waves, off in calm water
```
"""

from typing import Literal

from .base import StrictModel


class HydrodynamicsConfig(StrictModel):
    """Unsteady hydrodynamic options of a scenario (docs/models.md §12.1)."""

    unsteady_lift: Literal["auto", "on", "off"] = "auto"

    def lift_lag_on(self, in_waves: bool) -> bool:
        """True if the lifting surfaces carry a circulation lag in this scenario."""
        return self.unsteady_lift == "on" or (self.unsteady_lift == "auto" and in_waves)

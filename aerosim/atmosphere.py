"""The standard atmosphere (ISA / US 1976, from the ambiance library) as interpolation tables.

ambiance evaluates the layer formulas exactly but costs microseconds per call; the filters and
sensor models call it for every sigma point and sample, so it is tabulated once on a 5-m grid
(-1 to 40 km) and interpolated: density, speed of sound and static pressure against altitude, and
the pressure altitude of a static pressure.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np


class StandardAtmosphere:
    """Density [kg/m^3], speed of sound [m/s], pressure [Pa] against geometric altitude [m]."""

    def __init__(self, step_m: float = 5.0):
        from ambiance import Atmosphere

        self.h = np.arange(-1000.0, 40000.0 + step_m, step_m)
        atm = Atmosphere(self.h)
        self.rho = atm.density
        self.a = atm.speed_of_sound
        self.p = atm.pressure

    def density(self, h):
        return np.interp(h, self.h, self.rho)

    def sound(self, h):
        return np.interp(h, self.h, self.a)

    def pressure_altitude(self, p_pa):
        """Altitude [m] whose standard pressure is ``p_pa`` (pressure falls with altitude)."""
        return np.interp(p_pa, self.p[::-1], self.h[::-1])


@lru_cache(maxsize=1)
def standard_atmosphere() -> StandardAtmosphere:
    """The shared table (built once per process)."""
    return StandardAtmosphere()

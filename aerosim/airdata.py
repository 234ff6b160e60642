"""Air-data channels derived from others through the standard atmosphere (ISA, US 1976).

What a record lacks but its other channels determine: the pressure altitude of a static pressure,
the ISA altitude of a known density (a test condition), Mach from true airspeed and the static
temperature (ISA at the altitude when no temperature was recorded), true airspeed from Mach.
Each function takes and returns SI arrays; :data:`METHODS` is what a channel map's ``[derived]``
table may ask for.
"""

from __future__ import annotations

import numpy as np

from .atmosphere import standard_atmosphere

GAMMA = 1.4
R_AIR = 287.05287          # J/(kg K), US 1976

#: derived channel -> method name -> (the channels it reads, what it means)
METHODS: dict[str, dict[str, tuple[tuple[str, ...], str]]] = {
    "h_m": {"static_pressure": (("p_static_pa",), "pressure altitude of p_static_pa (ISA)"),
            "density": ((), "ISA altitude of the air density (density_kg_m3 = ..., or a density column)")},
    "mach": {"tas": (("tas_m_s",), "tas_m_s over the speed of sound of the static temperature "
                                   "(temperature = {...}), or of ISA at h_m")},
    "tas_m_s": {"mach": (("mach",), "mach times the speed of sound of the static temperature, or of ISA at h_m")},
    "p_static_pa": {"altitude": (("h_m",), "ISA static pressure at h_m")},
}


def pressure_altitude(p_static_pa):
    """Altitude [m] whose ISA pressure is ``p_static_pa``."""
    return standard_atmosphere().pressure_altitude(np.asarray(p_static_pa, float))


def density_altitude(rho_kg_m3):
    """Altitude [m] whose ISA density is ``rho_kg_m3`` (density falls with altitude)."""
    atm = standard_atmosphere()
    return np.interp(np.asarray(rho_kg_m3, float), atm.rho[::-1], atm.h[::-1])


def static_pressure(h_m):
    """ISA static pressure [Pa] at altitude ``h_m``."""
    atm = standard_atmosphere()
    return np.interp(np.asarray(h_m, float), atm.h, atm.p)


def speed_of_sound(temperature_k=None, h_m=None):
    """Speed of sound [m/s] of a static temperature [K], or of ISA at ``h_m`` when none is given."""
    if temperature_k is not None:
        return np.sqrt(GAMMA * R_AIR * np.asarray(temperature_k, float))
    return standard_atmosphere().sound(np.asarray(h_m, float))

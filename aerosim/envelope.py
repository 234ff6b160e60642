"""The flight envelope a parameter set was identified over, and where a flight leaves it.

A structured model's derivatives are fitted where the identification flight flew: outside those
Mach, alpha, beta, q-hat and elevator ranges they are extrapolated (Eq. 16's Mach law and the
polynomial terms in the direction cosines, Eqs. 14-30). The identification records the ranges in
the parameter file (``envelope``, :data:`aerosim.params.ENVELOPE_QUANTITIES`); the diagnosis
compares the flight it is given with them, so that a gap found outside the identified envelope is
read as the base model being off there before any effect is named.
"""

from __future__ import annotations

import numpy as np

#: The share of the samples ignored at each end of a range (noise spikes, the filter's first steps).
TAIL = 0.005
#: How far beyond an identified range a flight must go to be reported (in the quantity's unit).
MARGIN = {"mach": 0.02, "alpha_deg": 1.0, "beta_deg": 1.0, "q_hat": 0.005, "de_deg": 1.0}


def envelope_of(mach, alpha_rad, beta_rad, q_hat, de_rad) -> dict[str, tuple[float, float]]:
    """The ranges (the 0.5 % and 99.5 % quantiles) of the aerodynamic states of a record."""
    series = {"mach": np.asarray(mach, float), "alpha_deg": np.degrees(np.asarray(alpha_rad, float)),
              "beta_deg": np.degrees(np.asarray(beta_rad, float)), "q_hat": np.asarray(q_hat, float),
              "de_deg": np.degrees(np.asarray(de_rad, float))}
    out = {}
    for k, x in series.items():
        x = x[np.isfinite(x)]
        if x.size:
            lo, hi = np.quantile(x, [TAIL, 1.0 - TAIL])
            out[k] = (float(lo), float(hi))
    return out


def beyond(identified: dict[str, tuple[float, float]], flown: dict[str, tuple[float, float]]) -> list[dict]:
    """The quantities whose flown range leaves the identified one by more than :data:`MARGIN`."""
    out = []
    for k, (lo, hi) in identified.items():
        if k not in flown:
            continue
        f_lo, f_hi = flown[k]
        below, above = lo - f_lo, f_hi - hi
        if max(below, above) > MARGIN.get(k, 0.0):
            out.append({"quantity": k, "identified": [lo, hi], "flown": [f_lo, f_hi],
                        "beyond": float(max(below, above))})
    return out

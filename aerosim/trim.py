"""Pitch trim of the structured model: the elevator that zeroes C_m about the CG (Eq. 21, 31).

For open-loop scenarios a run should start near moment equilibrium, or the first seconds are a
transient of the initial condition rather than a response to the inputs. Only the pitching moment
is trimmed (wings level, beta = 0, rates zero); forces are not balanced.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .aero import StructuredAeroModel, wind_to_body
from .errors import AerosimError
from .vehicle import Vehicle


def pitch_moment_cg(model: StructuredAeroModel, vehicle: Vehicle, mach: float, alpha: float,
                    de: float) -> float:
    """C_m about the CG: C_m(MRP) + (r_MRP x C_F)_y / L, body axes (Eq. 21 moved to the CG)."""
    CD, CS, CL, Cl, Cm, Cn = model.coefficients_one(mach, alpha, de=de)
    CX, CY, CZ = wind_to_body(CD, CS, CL, alpha, 0.0)
    r = vehicle.to_body(vehicle.mrp_m)
    return Cm + (r[2] * CX - r[0] * CZ) / vehicle.length_m


def trim_elevator(model: StructuredAeroModel, vehicle: Vehicle, mach: float, alpha: float,
                  limit_rad: float = np.radians(25.0)) -> float:
    """The elevator deflection de [rad] with C_m(CG) = 0 at (mach, alpha), within +-limit_rad."""
    f = lambda de: pitch_moment_cg(model, vehicle, mach, alpha, de)  # noqa: E731
    lo, hi = -limit_rad, limit_rad
    if f(lo) * f(hi) > 0:
        raise AerosimError(f"no pitch trim within +-{np.degrees(limit_rad):.0f} deg of elevator at "
                           f"Mach {mach:g}, alpha {np.degrees(alpha):.2f} deg")
    return float(brentq(f, lo, hi, xtol=1e-12))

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
                    de: float, tas_m_s: float = float("nan")) -> float:
    """C_m about the CG: C_m(MRP) + (r_MRP x C_F)_y / L, body axes (Eq. 21 moved to the CG);
    ``tas_m_s`` for a model with a speed term."""
    CD, CS, CL, Cl, Cm, Cn = model.coefficients_one(mach, alpha, de=de, tas_m_s=tas_m_s)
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


def trim_level_flight(model: StructuredAeroModel, vehicle: Vehicle, tas_m_s: float, h_m: float,
                      g: float = 9.80665) -> tuple[float, float, float]:
    """(alpha [rad], de [rad], thrust [N]) of wings-level, unaccelerated level flight.

    Solves the body-axis force balance in x and z and the pitching moment about the CG, with the
    thrust along the thrust line of vehicle.toml ([propulsion]); theta = alpha (flight path 0).
    """
    from scipy.optimize import fsolve

    from .atmosphere import standard_atmosphere

    if vehicle.thrust is None:
        raise AerosimError(f"{vehicle.source or vehicle.name}: level-flight trim needs a thrust ([propulsion])")
    atm = standard_atmosphere()
    rho, a = float(atm.density(h_m)), float(atm.sound(h_m))
    qs = 0.5 * rho * tas_m_s ** 2 * vehicle.area_m2
    mach = tas_m_s / a
    W = vehicle.mass_kg * g
    d = vehicle.thrust.direction_body
    m_thrust = np.cross(vehicle.to_body(vehicle.thrust.position_m), d)[1]

    def balance(x):
        alpha, de, T = x
        CD, CS, CL, Cl, Cm, Cn = model.coefficients_one(mach, alpha, de=de, tas_m_s=tas_m_s)
        CX, _, CZ = wind_to_body(CD, CS, CL, alpha, 0.0)
        return [(qs * CX + T * d[0] - W * np.sin(alpha)) / W,
                (qs * CZ + T * d[2] + W * np.cos(alpha)) / W,
                (qs * vehicle.length_m * pitch_moment_cg(model, vehicle, mach, alpha, de, tas_m_s)
                 + T * m_thrust) / (W * vehicle.length_m)]

    x, info, ok, msg = fsolve(balance, [0.05, 0.0, 0.1 * W], full_output=True)
    if ok != 1 or np.max(np.abs(balance(x))) > 1e-8:
        raise AerosimError(f"no level-flight trim at {tas_m_s:g} m/s, {h_m:g} m ({msg.strip()})")
    return float(x[0]), float(x[1]), float(x[2])

"""The synthetic flights' flight-control system: alpha hold, wings level / bank, sideslip hold.

The FCS is designed on the *preflight* model, as a real one is (the preflight set of the world's
making, :func:`aerosim.world.truth.world_base`): a trim table of the elevator that
zeroes C_m about the nominal CG over (Mach, alpha) gives the feed-forward, and feedback on top of it
closes the loops on the truth vehicle. Gains are scheduled on dynamic pressure, with a load-factor
limit on the alpha command:

    de = de_trim(M, a_c) + s (K_a (a - a_c) + K_q q) + integral of K_i (a - a_c)
    da = s (K_phi (phi - phi_c) + K_p p)
    dr = s (-K_b (beta - beta_c) + K_r r)
    s  = clip(sqrt(qbar_ref / qbar), s_min, s_max)

Signs follow the vehicle's conventions: a positive elevator (trailing edge down) pitches nose down
(C_m_de < 0), a positive aileron rolls left (C_l_da < 0), a positive rudder yaws left (C_n_dr < 0).
The FCS reads the true state (its own sensors are not modelled) and commands the elevons through
the mixing of vehicle.toml.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from ..aero import AeroState, StructuredAeroModel, wind_to_body
from ..vehicle import Vehicle


class TrimTable:
    """de_trim(M, alpha) with C_m(CG) = 0 for the FCS designer's model, on a grid, interpolated."""

    def __init__(self, model: StructuredAeroModel, vehicle: Vehicle,
                 mach=np.arange(0.05, 2.01, 0.05), alpha_deg=np.arange(-6.0, 16.1, 1.0),
                 limit_rad: float = math.radians(20.0)):
        M, A = np.meshgrid(mach, np.radians(alpha_deg), indexing="ij")
        m, a = M.ravel(), A.ravel()
        r = vehicle.to_body(vehicle.mrp_m)
        de = np.zeros_like(m)

        def cm_cg(de_):
            c = model.coefficients(AeroState.from_mapping({"mach": m, "alpha": a, "de": de_}))
            CX, _, CZ = wind_to_body(c.CD, c.CS, c.CL, a, 0.0)
            return c.Cm + (r[2] * CX - r[0] * CZ) / vehicle.length_m

        h = 1e-4
        for _ in range(6):  # Newton on the (nearly linear) elevator dependence, vectorised
            f = cm_cg(de)
            slope = (cm_cg(de + h) - f) / h
            de = np.clip(de - f / np.where(np.abs(slope) > 1e-9, slope, -1e-9), -limit_rad, limit_rad)
        self.residual = float(np.max(np.abs(cm_cg(de))))
        self._interp = RegularGridInterpolator((mach, np.radians(alpha_deg)), de.reshape(M.shape),
                                               bounds_error=False, fill_value=None)
        self._mach = (float(mach[0]), float(mach[-1]))
        self._alpha = (math.radians(alpha_deg[0]), math.radians(alpha_deg[-1]))

    def __call__(self, mach: float, alpha: float) -> float:
        m = min(max(mach, self._mach[0]), self._mach[1])
        a = min(max(alpha, self._alpha[0]), self._alpha[1])
        return float(self._interp((m, a)))


@dataclass
class Gains:
    k_alpha: float = 0.6
    k_q: float = 0.08
    k_i: float = 1.5
    k_phi: float = 0.3
    k_p: float = 0.05
    k_beta: float = 1.0
    k_r: float = 1.0
    qbar_ref_pa: float = 15000.0
    scale_min: float = 0.6
    scale_max: float = 3.0
    nz_max: float = 3.0
    k_nz_rad: float = math.radians(2.0)   # alpha command reduction per g above nz_max
    integral_limit_rad: float = math.radians(8.0)


@dataclass
class Commands:
    """What the mission asks of the FCS at one instant."""

    alpha_rad: float
    phi_rad: float = 0.0
    beta_rad: float = 0.0
    engaged: bool = True       # False: surfaces to neutral, loops open (safety mode)
    direct: tuple[float, float, float] | None = None   # open loop: these (de, da, dr) [rad]
    inputs: tuple[tuple[str, float], ...] = ()          # additional inputs' commands (surface, [rad])


class FlightControl:
    """Pitch, roll and yaw loops; :meth:`update` returns pseudo-control commands (de, da, dr)."""

    def __init__(self, trim: TrimTable, gains: Gains | None = None,
                 limits_rad: tuple[float, float, float] = (math.radians(20), math.radians(10), math.radians(15))):
        self.trim = trim
        self.g = gains or Gains()
        self.limits = limits_rad
        self.integral = 0.0

    def update(self, dt: float, cmd: Commands, mach: float, qbar_pa: float, alpha: float, beta: float,
               p: float, q: float, r: float, phi: float, nz: float, theta: float = 0.0) -> tuple[float, float, float]:
        if cmd.direct is not None:
            self.integral = 0.0
            return cmd.direct
        if not cmd.engaged:
            self.integral = 0.0
            return 0.0, 0.0, 0.0
        g = self.g
        s = min(max(math.sqrt(g.qbar_ref_pa / max(qbar_pa, 1.0)), g.scale_min), g.scale_max)
        a_c = cmd.alpha_rad - g.k_nz_rad * max(nz - g.nz_max, 0.0)
        err = alpha - a_c
        self.integral = min(max(self.integral + g.k_i * err * dt, -g.integral_limit_rad), g.integral_limit_rad)
        de = self.trim(mach, a_c) + s * (g.k_alpha * err + g.k_q * q) + self.integral
        # bank is undefined in a vertical dive: fade the bank loop out above 60 deg of pitch
        level = min(max((math.cos(theta) - math.cos(math.radians(80))) /
                        (math.cos(math.radians(60)) - math.cos(math.radians(80))), 0.0), 1.0)
        da = s * (g.k_phi * level * (phi - cmd.phi_rad) + g.k_p * p)
        dr = s * (-g.k_beta * (beta - cmd.beta_rad) + g.k_r * r)
        le, la, lr = self.limits
        return (min(max(de, -le), le), min(max(da, -la), la), min(max(dr, -lr), lr))


def elevon_commands(vehicle: Vehicle, de: float, da: float, dr: float) -> dict[str, float]:
    """Surface commands from pseudo-controls, inverting vehicle.toml's mixing (de, da, dr)."""
    names = [s.name for s in vehicle.surfaces]
    W = np.array([[vehicle.mixing.get(c, {}).get(n, 0.0) for n in names] for c in ("de", "da", "dr")])
    x = np.linalg.lstsq(W, np.array([de, da, dr]), rcond=None)[0]
    return dict(zip(names, x.tolist()))

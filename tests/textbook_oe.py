"""A textbook output-error estimator, written for the tests apart from aerosim.ident and JSBSim.

The method as the textbooks give it (Jategaonkar, *Flight Vehicle System Identification*, 2nd ed.,
Ch. 4; Klein & Morelli, *Aircraft System Identification*, Ch. 6):

* the rigid-body equations of motion in body axes over a flat Earth that rotates (Coriolis term;
  normal gravity of the WGS84 ellipsoid at the flight's latitude, free-air gradient), the ISA
  troposphere, integrated by fixed-step fourth-order Runge-Kutta from the measured surfaces and
  thrust (linear interpolation between samples);
* the outputs where the sensors sit: the flow angles at the air-data boom, the specific force at
  the IMU (lever arm ``w' x r + w x (w x r)``), rates, attitude and true airspeed;
* Gauss-Newton on ``J = 1/2 sum v^T R^-1 v`` with forward-difference sensitivities (all perturbed
  trajectories integrated at once, as one batch), a halving line search, the initial state
  estimated, constant output biases removed in closed form, and the diagonal ``R`` re-estimated
  from the residuals between passes (Jategaonkar's relaxation);
* Cramér-Rao bounds ``sqrt(diag (S^T R^-1 S)^-1)``.

What it shares with aerosim is what the two must share to fit the same model: the vehicle
description (:class:`aerosim.vehicle.Vehicle`, data only) and the gains' Mach functions (Eq. 16,
:func:`aerosim.mach.mach_function`). The basis functions of the terms are written here again;
the tests check them against :class:`aerosim.aero.StructuredAeroModel`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from aerosim.mach import mach_function
from aerosim.params import ParameterSet, split_name
from aerosim.vehicle import Vehicle

COEFFS = ("CD", "CS", "CL", "Cl", "Cm", "Cn")
#: gain symbol -> basis (this reference knows the terms of a conventional aircraft's model)
TERMS = {"F_uu": "uu", "F_uw": "uw", "F_ww": "ww", "F_vv": "vv", "F_uv": "uv", "G_up": "up", "G_ur": "ur",
         "G_uq": "uq", "F_e1": "de", "F_e3": "de2", "F_a1": "da", "F_r1": "dr"}
OUTPUTS = ("alpha_rad", "beta_rad", "tas_m_s", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad",
           "ax_m_s2", "ay_m_s2", "az_m_s2")
BIASED = ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2")
IC = ("alpha_rad", "beta_rad", "tas_m_s", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad")
OMEGA_EARTH = 7.292115e-5


def normal_gravity(lat_rad: float, h_m: float) -> float:
    """WGS84 normal gravity (Somigliana) with the free-air gradient [m/s^2]."""
    s2 = np.sin(lat_rad) ** 2
    return 9.7803253359 * (1 + 0.00193185265241 * s2) / np.sqrt(1 - 0.00669437999013 * s2) - 3.086e-6 * h_m


def isa(h_m):
    """Density [kg/m^3] and speed of sound [m/s] of the ISA troposphere at geometric altitude h."""
    hg = 6356766.0 * h_m / (6356766.0 + h_m)
    T = 288.15 - 0.0065 * hg
    p = 101325.0 * (T / 288.15) ** 5.255877
    return p / (287.05287 * T), np.sqrt(1.4 * 287.05287 * T)


@dataclass
class Fit:
    names: list[str]
    estimate: np.ndarray
    std: np.ndarray
    initial: dict[str, float]
    biases: dict[str, float]
    residual_rms: dict[str, float]
    iterations: int


class TextbookOutputError:
    """Output error of ``names`` (F0 of the gains) over ``flight`` [start, end], at ``rate_hz``.

    ``dt`` is the Runge-Kutta step. With noisy measured inputs it must resolve the record's samples:
    on the c172 3-2-1-1 (100-Hz record) the estimates at 0.02 s differ from those at 0.01 s by up to
    0.65 of aerosim's corrected sigma (the inputs' noise, up to 50 Hz, integrated too coarsely), at
    0.01 s from those at 0.005 s by less than 0.01 (tests/test_textbook_oe.py).

    ``input_lead_s`` reads the inputs that much later than their time stamps: how sensitive the
    estimates are to the input timing (+-2 ms moved them by 5-7 sigma on the c172 multistep)."""

    def __init__(self, flight: pd.DataFrame, vehicle: Vehicle, params: ParameterSet, names: list[str],
                 start: float, end: float, rate_hz: float = 25.0, dt: float = 0.01, input_lead_s: float = 0.0,
                 fitted: tuple[str, ...] = OUTPUTS, initial: tuple[str, ...] = IC):
        self.v, self.names, self.dt = vehicle, list(names), dt
        self.cols = [OUTPUTS.index(c) for c in fitted]          # the outputs fitted, of OUTPUTS
        self.ic_cols = [IC.index(c) for c in initial]            # the initial-state channels estimated
        f = flight[(flight.time_s >= start - 1e-9) & (flight.time_s <= end + 1e-9)].reset_index(drop=True)
        t = f.time_s.to_numpy()
        self.t0 = float(t[0])
        n_steps = int(round((t[-1] - t[0]) / dt))
        every = int(round(1.0 / (rate_hz * dt)))
        self.out_steps = np.arange(0, n_steps + 1, every)
        self.t_out = self.t0 + self.out_steps * dt
        self.measured = np.column_stack([np.interp(self.t_out, t, f[c]) for c in OUTPUTS])
        # inputs at every half step (the Runge-Kutta stages)
        th = self.t0 + np.arange(2 * n_steps + 1) * dt / 2 + input_lead_s
        surf = {s.name: np.interp(th, t, f[f"{s.name}_rad"]) for s in vehicle.surfaces}
        ctrl = vehicle.pseudo_controls(surf)
        self.de, self.da, self.dr = (np.asarray(ctrl[k], float) * np.ones_like(th) for k in ("de", "da", "dr"))
        self.thrust = np.interp(th, t, f["thrust_n"]) if "thrust_n" in f else np.zeros_like(th)
        self.n_steps = n_steps
        self.first = {c: float(f[c].iloc[0]) for c in f.columns}
        self.lat = float(f["lat_rad"].iloc[0]) if "lat_rad" in f else 0.0
        self.g = normal_gravity(self.lat, float(f["h_m"].mean()))
        # the model: every non-zero gain, F0 x shape(M) + the rest (Fsup part), tabulated in Mach
        self.grid = np.linspace(0.0, 0.6, 6001)
        self.gain_names, self.coef_of, self.basis_of, shapes, rests, f0 = [], [], [], [], [], []
        from aerosim.catalog import GAIN_NAMES

        for gi, gname in enumerate(GAIN_NAMES):
            theta = params.values[gi].copy()
            if theta[0] == 0.0 and theta[6] == 0.0:
                continue
            coef, sym = gname.split(".")
            if sym not in TERMS:
                raise ValueError(f"the textbook reference has no term {gname}")
            one = theta.copy()
            one[0], one[6] = 1.0, 0.0
            rest = theta.copy()
            rest[0] = 0.0
            self.gain_names.append(gname)
            self.coef_of.append(COEFFS.index(coef))
            self.basis_of.append(TERMS[sym])
            shapes.append(mach_function(self.grid, one))
            rests.append(mach_function(self.grid, rest))
            f0.append(theta[0])
        self.shapes, self.rests, self.f0 = np.array(shapes), np.array(rests), np.array(f0)
        self.est_index = [self.gain_names.index(n.rsplit(".", 1)[0]) for n in self.names]
        for n in self.names:
            split_name(n)
            assert n.endswith(".F0"), n
        self.A = np.zeros((len(self.gain_names), 6))
        self.A[np.arange(len(self.gain_names)), self.coef_of] = 1.0
        sensors = {s.name: s for s in vehicle.sensors}
        self.x_boom = float(vehicle.to_body(sensors["air_data"].position_m)[0]) if "air_data" in sensors else 0.0
        self.r_imu = vehicle.to_body(sensors["imu"].position_m) if "imu" in sensors else np.zeros(3)
        self.r_mrp = vehicle.to_body(vehicle.mrp_m)
        if vehicle.thrust is not None:
            self.r_thrust = vehicle.to_body(vehicle.thrust.position_m)
            self.d_thrust = vehicle.thrust.direction_body
        else:
            self.r_thrust, self.d_thrust = np.zeros(3), np.zeros(3)
        self.I = vehicle.inertia_kg_m2
        self.I_inv = np.linalg.inv(self.I)
        noise = {}
        for s in vehicle.sensors:
            for c, sd in s.noise.items():
                noise.setdefault(c, sd)
        self.noise = np.array([max(noise.get(c, 0.0), 1e-4) for c in OUTPUTS])
        self.biased = np.array([c in BIASED for c in OUTPUTS])

    # ------------------------------------------------------------------ the model
    def _gains(self, mach, f0):
        """(G, batch) gain values: F0 x shape(M) + rest(M), linear interpolation in the Mach table."""
        x = (mach - self.grid[0]) / (self.grid[1] - self.grid[0])
        i = np.clip(x.astype(int), 0, self.grid.size - 2)
        a = x - i
        s0, s1, r0, r1 = self.shapes[:, i], self.shapes[:, i + 1], self.rests[:, i], self.rests[:, i + 1]
        return f0 * (s0 + a * (s1 - s0)) + r0 + a * (r1 - r0)

    def _loads(self, X, f0, k):
        """Body force [N] and moment about the CG [N m] for states X (B, 10) at half step k."""
        u, v, w, p, q, r = X[0], X[1], X[2], X[3], X[4], X[5]
        V = np.sqrt(u * u + v * v + w * w)
        Vxz = np.sqrt(u * u + w * w)
        ca, sa, cb, sb = u / Vxz, w / Vxz, Vxz / V, v / V             # cos/sin of alpha and beta
        rho, a = isa(X[9])
        qbar = 0.5 * rho * V * V
        L, S = self.v.length_m, self.v.area_m2
        uu, vv, ww = ca * cb, sb, sa * cb                             # direction cosines of the wind
        de, da, dr = self.de[k], self.da[k], self.dr[k]
        ones = np.ones_like(u)
        values = {"uu": uu * uu, "uw": uu * ww, "ww": ww * ww, "vv": vv * vv, "uv": uu * vv,
                  "up": uu * p * L / V, "ur": uu * r * L / V, "uq": uu * q * L / V,
                  "de": de * ones, "de2": de * de * ones, "da": da * ones, "dr": dr * ones}
        B = np.array([values[b] for b in self.basis_of])             # (G, batch)
        C = self.A.T @ (self._gains(V / a, f0) * B)                   # (6, batch): CD CS CL Cl Cm Cn
        D, Y, Lf = -qbar * S * C[0], -qbar * S * C[1], -qbar * S * C[2]   # wind axes (Eq. 9)
        Fx = ca * cb * D - ca * sb * Y - sa * Lf
        Fy = sb * D + cb * Y
        Fz = sa * cb * D - sa * sb * Y + ca * Lf
        T = self.thrust[k]
        (tx, ty, tz), (rx, ry, rz), (mx, my, mz) = T * self.d_thrust, self.r_thrust, self.r_mrp
        Mx = qbar * S * L * C[3] + (my * Fz - mz * Fy) + (ry * tz - rz * ty)
        My = qbar * S * L * C[4] + (mz * Fx - mx * Fz) + (rz * tx - rx * tz)
        Mz = qbar * S * L * C[5] + (mx * Fy - my * Fx) + (rx * ty - ry * tx)
        return Fx + tx, Fy + ty, Fz + tz, Mx, My, Mz

    def _rhs(self, X, f0, k):
        Fx, Fy, Fz, Mx, My, Mz = self._loads(X, f0, k)
        m, I = self.v.mass_kg, self.I
        u, v, w, p, q, r = X[0], X[1], X[2], X[3], X[4], X[5]
        phi, theta, psi = X[6], X[7], X[8]
        sp, cp, st, ct, ss, cs = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta), np.sin(psi), np.cos(psi)
        # Earth rate in body axes (NED: Omega (cos lat, 0, -sin lat)), for the Coriolis term -2 Omega x v
        On, Od = OMEGA_EARTH * np.cos(self.lat), -OMEGA_EARTH * np.sin(self.lat)
        ox = ct * cs * On - st * Od
        oy = (sp * st * cs - cp * ss) * On + sp * ct * Od
        oz = (cp * st * cs + sp * ss) * On + cp * ct * Od
        g = self.g
        du = Fx / m - g * st - (q * w - r * v) - 2 * (oy * w - oz * v)
        dv = Fy / m + g * sp * ct - (r * u - p * w) - 2 * (oz * u - ox * w)
        dw_ = Fz / m + g * cp * ct - (p * v - q * u) - 2 * (ox * v - oy * u)
        Hx = I[0, 0] * p + I[0, 1] * q + I[0, 2] * r                  # I w, then w x I w
        Hy = I[1, 0] * p + I[1, 1] * q + I[1, 2] * r
        Hz = I[2, 0] * p + I[2, 1] * q + I[2, 2] * r
        ex, ey, ez = Mx - (q * Hz - r * Hy), My - (r * Hx - p * Hz), Mz - (p * Hy - q * Hx)
        Ji = self.I_inv
        dp = Ji[0, 0] * ex + Ji[0, 1] * ey + Ji[0, 2] * ez
        dq = Ji[1, 0] * ex + Ji[1, 1] * ey + Ji[1, 2] * ez
        dr = Ji[2, 0] * ex + Ji[2, 1] * ey + Ji[2, 2] * ez
        dphi = p + (q * sp + r * cp) * st / ct
        dtheta = q * cp - r * sp
        dpsi = (q * sp + r * cp) / ct
        dh = u * st - v * sp * ct - w * cp * ct
        rates = np.array([du, dv, dw_, dp, dq, dr, dphi, dtheta, dpsi, dh])
        return rates, (Fx / m, Fy / m, Fz / m), (dp, dq, dr)

    def initial_state(self, d_ic: np.ndarray) -> np.ndarray:
        """States (B, 10) from the measured first sample plus corrections (B, len(IC))."""
        f = self.first
        V = f["tas_m_s"] + d_ic[:, 2]
        q, r = f["q_rad_s"] + d_ic[:, 4], f["r_rad_s"] + d_ic[:, 5]
        alpha = f["alpha_rad"] + q * self.x_boom / V + d_ic[:, 0]     # the vane reads alpha - q x / V
        beta = f["beta_rad"] - r * self.x_boom / V + d_ic[:, 1]
        ones = np.ones(d_ic.shape[0])
        return np.column_stack([V * np.cos(alpha) * np.cos(beta), V * np.sin(beta), V * np.sin(alpha) * np.cos(beta),
                                f["p_rad_s"] + d_ic[:, 3], q, r, f["phi_rad"] + d_ic[:, 6], f["theta_rad"] + d_ic[:, 7],
                                f["psi_rad"] * ones, f["h_m"] * ones])

    def simulate(self, f0: np.ndarray, d_ic: np.ndarray) -> np.ndarray:
        """Outputs (B, N, len(OUTPUTS)) for B parameter vectors (gain F0s, (B, G)) and IC corrections."""
        X = self.initial_state(d_ic).T                                  # (10, B)
        F = np.ascontiguousarray(f0.T)                                  # (G, B)
        h = self.dt
        out = np.empty((X.shape[1], self.out_steps.size, len(OUTPUTS)))
        j = 0
        for n in range(self.n_steps + 1):
            if j < self.out_steps.size and n == self.out_steps[j]:
                out[:, j] = self._outputs(X, F, 2 * n)
                j += 1
            if n == self.n_steps:
                break
            k1 = self._rhs(X, F, 2 * n)[0]
            k2 = self._rhs(X + 0.5 * h * k1, F, 2 * n + 1)[0]
            k3 = self._rhs(X + 0.5 * h * k2, F, 2 * n + 1)[0]
            k4 = self._rhs(X + h * k3, F, 2 * n + 2)[0]
            X = X + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        return out

    def _outputs(self, X, f0, k):
        _, (ax, ay, az), (dp, dq, dr) = self._rhs(X, f0, k)
        u, v, w, p, q, r = X[0], X[1], X[2], X[3], X[4], X[5]
        xb = self.x_boom
        vs, ws = v + r * xb, w - q * xb                                # velocity at the boom
        Vs = np.sqrt(u * u + vs * vs + ws * ws)
        x, y, z = self.r_imu                                           # a + w' x r + w x (w x r)
        cx, cy, cz = q * z - r * y, r * x - p * z, p * y - q * x
        ax = ax + (dq * z - dr * y) + (q * cz - r * cy)
        ay = ay + (dr * x - dp * z) + (r * cx - p * cz)
        az = az + (dp * y - dq * x) + (p * cy - q * cx)
        return np.array([np.arctan2(ws, u), np.arcsin(vs / Vs), np.sqrt(u * u + v * v + w * w),
                         p, q, r, X[6], X[7], ax, ay, az]).T

    # ------------------------------------------------------------------ the estimator
    def _residuals(self, x_batch):
        P = len(self.names)
        f0 = np.tile(self.f0, (x_batch.shape[0], 1))
        f0[:, self.est_index] = x_batch[:, :P]
        d_ic = np.zeros((x_batch.shape[0], len(IC)))
        d_ic[:, self.ic_cols] = x_batch[:, P:]
        y = self.simulate(f0, d_ic)
        v = (self.measured[None] - y)[:, :, self.cols]
        return v - v.mean(axis=1, keepdims=True) * self.biased[self.cols]   # biases in closed form

    def fit(self, passes: int = 4, iterations: int = 12) -> Fit:
        P = len(self.names)
        K = len(self.ic_cols)
        x = np.concatenate([self.f0[self.est_index], np.zeros(K)])
        steps = np.concatenate([1e-4 * np.maximum(np.abs(x[:P]), 0.05), np.full(K, 1e-5)])
        noise = self.noise[self.cols]
        R = noise ** 2
        total = 0

        def with_sensitivities(at):
            """Residuals at ``at`` (row 0) and at each forward-difference step (one batch)."""
            return self._residuals(np.vstack([at, at + np.diag(steps)]))

        V = with_sensitivities(x)          # residuals at x and its perturbations (neither depends on R)
        for _ in range(passes):
            cost = 0.5 * np.sum(V[0] ** 2 / R)
            for _ in range(iterations):
                if V is None:
                    V = with_sensitivities(x)
                S = -(V[1:] - V[0]) / steps[:, None, None]                # d y / d x, (n_x, N, ny)
                Sw = (S / np.sqrt(R)).reshape(len(x), -1).T
                vw = (V[0] / np.sqrt(R)).ravel()
                dx = np.linalg.solve(Sw.T @ Sw, Sw.T @ vw)
                # the full step is tried with its own perturbations in the same batch: accepted (the
                # usual case) it brings the next Jacobian along; else halved, up to 7 times
                lam, V_next = 1.0, with_sensitivities(x + dx)
                new = 0.5 * np.sum(V_next[0] ** 2 / R)
                if new > cost:
                    V_next = None
                    for _ in range(7):
                        lam /= 2
                        trial = self._residuals((x + lam * dx)[None])[0]
                        new = 0.5 * np.sum(trial ** 2 / R)
                        if new <= cost:
                            break
                    else:
                        lam /= 2
                total += 1
                x = x + lam * dx
                V = V_next
                done = abs(cost - new) < 1e-7 * cost
                cost = new
                if done:
                    break
            if V is None:
                V = with_sensitivities(x)
            R_new = np.maximum(np.mean(V[0] ** 2, axis=0), (0.25 * noise) ** 2)
            settled = np.max(np.abs(np.sqrt(R_new / R) - 1)) < 0.01
            R = R_new
            if settled:
                break
        if V is None:
            V = with_sensitivities(x)
        S = -(V[1:] - V[0]) / steps[:, None, None]
        Sw = (S / np.sqrt(R)).reshape(len(x), -1).T
        cov = np.linalg.inv(Sw.T @ Sw)
        v0 = V[0]
        f0 = self.f0.copy()
        f0[self.est_index] = x[:P]
        d_ic = np.zeros((1, len(IC)))
        d_ic[:, self.ic_cols] = x[P:]
        raw = self.measured - self.simulate(f0[None], d_ic)[0]
        fitted = [OUTPUTS[i] for i in self.cols]
        return Fit(self.names, x[:P], np.sqrt(np.diag(cov))[:P], dict(zip([IC[i] for i in self.ic_cols], x[P:])),
                   {c: float(raw[:, OUTPUTS.index(c)].mean()) for c in fitted if c in BIASED},
                   {c: float(np.sqrt(np.mean(v0[:, i] ** 2))) for i, c in enumerate(fitted)}, total)

"""Step 1 of the postflight identification: flight-path reconstruction with the global coefficients.

A :class:`~aerosim.ukf.BatchUKF` estimates, from the measured flight alone, the rigid-body state,
the six global aerodynamic coefficients as random walks, the sensor biases and the wind (a
powered vehicle's measured thrust, ``thrust_n`` along the thrust line of vehicle.toml, is a known
input: its force and moment are added to the aerodynamic ones):

    x = [u v w | p q r | phi theta psi | h | C_X C_Y C_Z C_l C_m C_n | b_p b_q b_r |
         b_ax b_ay b_az | b_alpha b_beta | w_N w_E]

(u, v, w air-relative body velocity; C_X, C_Y, C_Z body-axis force coefficients,
F = qbar S [C_X, C_Y, C_Z]; C_l, C_m, C_n about the moment reference point). The process model is
the 6-DoF rigid body of the vehicle description (mass, inertia with Ixz, CG, MRP) in a steady wind
over a rotating Earth (optionally a wind sheared with altitude: two more states, the wind's
gradients dW_N/dh and dW_E/dh, and the wind then changes as the vehicle climbs or descends, which
the air-relative dynamics feel) — WGS84 gravity with J2, centrifugal and Coriolis accelerations at the
flight's latitude (from GPS), which matter at the accelerometers' resolution — integrated with
Heun's method; the density is the standard atmosphere (ambiance).
Measurements, each at its sensor's rate (vehicle.toml): gyros and accelerometers at the IMU
position (with the lever-arm terms), attitude, the alpha and beta vanes at the air-data boom
(with the rate-induced flow angles), true airspeed and pressure altitude, and GPS altitude and
ground velocity. The forward pass is followed by the unscented RTS smoother; the output is the
reconstructed states and coefficient histories with their standard deviations.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..errors import AerosimError
from ..flightdata import FlightData
from ..aero import body_to_wind_matrix
from ..atmosphere import standard_atmosphere
from ..ukf import BatchUKF, ForwardPass, SmootherLinearisation
from ..vehicle import Vehicle
from ..vectors import cross, dcm_body_to_ned, dcm_from_trig, skew

G0 = 9.80665
GM = 3.986004418e14          # WGS84 gravitational parameter [m^3/s^2]
R_EQ = 6378137.0             # WGS84 equatorial radius [m]
J2 = 1.08262982e-3
OMEGA_E = 7.292115e-5        # Earth rotation [rad/s]
STATE_NAMES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "h", "CX", "CY", "CZ", "Cl", "Cm", "Cn",
               "b_p", "b_q", "b_r", "b_ax", "b_ay", "b_az", "b_alpha", "b_beta", "w_n", "w_e")
IX = {n: i for i, n in enumerate(STATE_NAMES)}
N_STATE = len(STATE_NAMES)
REQUIRED = ("time_s", "p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad",
            "theta_rad", "psi_rad", "alpha_rad", "beta_rad", "tas_m_s", "h_m")


@dataclass
class ReconstructionSettings:
    """Process noise (1 sigma per sqrt(s)) and initial uncertainty of the reconstruction."""

    coefficient_walk: tuple[float, ...] = (0.05, 0.1, 0.3, 0.01, 0.05, 0.01)
    state_noise: tuple[float, ...] = (0.05, 0.05, 0.05, 0.01, 0.01, 0.01)   # u v w [m/s/sqrt(s)], p q r
    bias_walk: float = 1e-5
    wind_walk: float = 0.1
    wind_shear: bool = False          # estimate dW/dh too (states g_n, g_e) [(m/s)/m]
    # (m/s)/m per sqrt(s): a gradient that changes with altitude (a jet layer's shear reverses over
    # a few km, crossed in seconds on a descent) must be followed, or the cross wind it leaves goes
    # into the beta vane's bias (issue 22: 1e-5 left beta 1.8 deg off through the world's jet)
    shear_walk: float = 3e-4
    initial_sigma: dict = field(default_factory=lambda: {
        "u": 2.0, "v": 1.0, "w": 1.0, "p": 0.01, "q": 0.01, "r": 0.01, "phi": 0.01, "theta": 0.01,
        "psi": 0.01, "h": 10.0, "CX": 0.05, "CY": 0.05, "CZ": 0.2, "Cl": 0.01, "Cm": 0.05, "Cn": 0.01,
        "b_p": math.radians(0.05), "b_q": math.radians(0.05), "b_r": math.radians(0.05),
        "b_ax": 0.03, "b_ay": 0.03, "b_az": 0.03, "b_alpha": math.radians(0.2), "b_beta": math.radians(0.2),
        "w_n": 20.0, "w_e": 20.0, "g_n": 5e-3, "g_e": 5e-3})

    @classmethod
    def for_vehicle(cls, vehicle: Vehicle) -> "ReconstructionSettings":
        """The defaults, with the rolling- and yawing-moment walks scaled by max(1, b/L).

        The moment coefficients are normalised with the reference length L (Eq. 9); on a vehicle
        whose span b is several times L (a conventional wing, L the chord) the same rolling moment
        is a b/L times larger C_l, and so must be the walk that lets the filter follow it.
        """
        s = cls()
        k = max(1.0, vehicle.span_m / vehicle.length_m)
        walk = list(s.coefficient_walk)
        walk[3] *= k
        walk[5] *= k
        s.coefficient_walk = tuple(walk)
        return s


@dataclass
class Reconstruction:
    """Smoothed step-1 estimates over a window.

    frame : time_s, the states (alpha_rad, beta_rad, tas_m_s, mach, p/q/r_rad_s, phi/theta/psi_rad,
            h_m), the coefficients CD CS CL Cl Cm Cn (and CX CY CZ), biases, wind, and sigma_<name>
            for each, one row per measurement time
    seconds : wall time of filter + smoother
    repairs : covariance repairs performed
    """

    frame: pd.DataFrame
    seconds: float
    repairs: int
    forward_seconds: float = 0.0
    linear: SmootherLinearisation | None = field(default=None, repr=False)  # with run(linearise=True)


class FlightPathReconstruction:
    """The step-1 filter for one vehicle (its mass, inertia, geometry and sensors)."""

    def __init__(self, vehicle: Vehicle, settings: ReconstructionSettings | None = None):
        self.v = vehicle
        self.s = settings or ReconstructionSettings.for_vehicle(vehicle)
        self.sensors = {s.name: s for s in vehicle.sensors}
        for name in ("imu", "air_data"):
            if name not in self.sensors:
                raise AerosimError(f"{vehicle.source or vehicle.name}: reconstruction needs a sensor {name!r}")
        self.I = vehicle.inertia_kg_m2
        self.Iinv = np.linalg.inv(self.I)
        self.r_mrp = vehicle.to_body(vehicle.mrp_m)
        self._mrp_cross_t = skew(self.r_mrp).T   # rows of forces F -> rows of r_mrp x F
        self.r_imu = vehicle.to_body(self.sensors["imu"].position_m)
        self.x_boom = vehicle.to_body(self.sensors["air_data"].position_m)[0]
        self.atm = standard_atmosphere()
        self.lat = 0.0
        self.names = STATE_NAMES + (("g_n", "g_e") if self.s.wind_shear else ())
        self.n = len(self.names)
        self._thrust_f = np.zeros(3)   # the measured thrust's body force [N] and moment [N m] now
        self._thrust_m = np.zeros(3)

    # ------------------------------------------------------------------ model
    def _derivatives(self, X: np.ndarray):
        """State derivatives of the sigma points X (K, n), the body force F and the angular
        acceleration; written as few array operations as the algebra allows (the filter calls it
        four times per sample on 2n + 1 points, so the per-operation overhead is the cost)."""
        v = self.v
        uvw, omega = X[:, 0:3], X[:, 3:6]
        h = X[:, 9]
        qs = (0.5 * v.area_m2) * self.atm.density(h) * np.einsum("ki,ki->k", uvw, uvw)
        Fa = qs[:, None] * X[:, 10:13]
        F = Fa + self._thrust_f
        M = (qs * v.length_m)[:, None] * X[:, 13:16] + Fa @ self._mrp_cross_t + self._thrust_m
        wdot = (M - cross(omega, omega @ self.I.T)) @ self.Iinv.T
        s, c = np.sin(X[:, 6:9]), np.cos(X[:, 6:9])
        sphi, sth, cphi, cth = s[:, 0], s[:, 1], c[:, 0], c[:, 1]
        Rbn = dcm_from_trig(sphi, cphi, sth, cth, s[:, 2], c[:, 2])
        v_ned = np.einsum("kij,kj->ki", Rbn, uvw)
        hdot = -v_ned[:, 2]
        v_ned[:, 0:2] += X[:, 24:26]
        a_ned = self._earth_acceleration(h, v_ned)
        if self.n > N_STATE:  # the air's own acceleration along a sheared wind: d(v_air)/dt = a - dW/dt
            wind_rate = X[:, 26:28] * hdot[:, None]
            a_ned[:, 0:2] -= wind_rate
        D = np.zeros_like(X)
        D[:, 0:3] = np.einsum("kji,kj->ki", Rbn, a_ned) + F / v.mass_kg - cross(omega, uvw)
        D[:, 3:6] = wdot
        p, q, r = X[:, 3], X[:, 4], X[:, 5]
        qs_rc = q * sphi + r * cphi
        D[:, 6] = p + qs_rc * sth / cth
        D[:, 7] = q * cphi - r * sphi
        D[:, 8] = qs_rc / cth
        D[:, 9] = hdot
        if self.n > N_STATE:
            D[:, 24:26] = wind_rate
        return D, F, wdot

    @staticmethod
    def _wind3(X):
        return np.column_stack([X[:, 24], X[:, 25], np.zeros(X.shape[0])])

    def _earth_acceleration(self, h, v_ned):
        """Gravity (WGS84 + J2) plus centrifugal and Coriolis accelerations, NED [m/s^2]."""
        lat = self.lat
        slat, clat = math.sin(lat), math.cos(lat)
        r = R_EQ + h
        g = GM / r ** 2 * (1.0 + 1.5 * J2 * (R_EQ / r) ** 2 * (1.0 - 3.0 * slat ** 2))
        cent = OMEGA_E ** 2 * r * clat
        a = v_ned @ (-2.0 * skew((OMEGA_E * clat, 0.0, -OMEGA_E * slat))).T
        a[:, 0] += cent * slat
        a[:, 2] += g - cent * clat
        return a

    def fx(self, X: np.ndarray, dt: float) -> np.ndarray:
        k1, _, _ = self._derivatives(X)
        X1 = X + dt * k1
        k2, _, _ = self._derivatives(X1)
        return X + 0.5 * dt * (k1 + k2)

    # measurement groups: each returns (2n+1, m) from sigma points
    def h_imu(self, X):
        _, F, wdot = self._derivatives(X)
        omega = X[:, 3:6]
        a = F / self.v.mass_kg + cross(wdot, self.r_imu) + cross(omega, cross(omega, self.r_imu))
        return np.column_stack([omega + X[:, 16:19], a + X[:, 19:22], X[:, 6:9]])

    def h_air(self, X):
        u, vv, w = X[:, 0], X[:, 1], X[:, 2]
        V = np.sqrt(u * u + vv * vv + w * w)
        alpha = np.arctan2(w, u) - X[:, 4] * self.x_boom / V + X[:, 22]
        beta = np.arcsin(np.clip(vv / V, -1, 1)) + X[:, 5] * self.x_boom / V + X[:, 23]
        return np.column_stack([alpha, beta, V, X[:, 9]])

    def h_gps(self, X):
        v = np.einsum("kij,kj->ki", dcm_body_to_ned(X[:, 6], X[:, 7], X[:, 8]), X[:, 0:3]) + self._wind3(X)
        return np.column_stack([X[:, 9], v])

    # ------------------------------------------------------------------ run
    def run(self, flight: FlightData, t_start: float | None = None, t_end: float | None = None,
            linearise: bool = False) -> Reconstruction:
        """Filter and smooth over [t_start, t_end]. ``linearise``: also keep the filter and smoother
        linearised about the estimate (:class:`~aerosim.ukf.SmootherLinearisation`), which step 2
        uses to pass its regressors through the same smoothing as the coefficients."""
        flight.require(REQUIRED, "reconstruction")
        f = flight.frame
        t = f["time_s"].to_numpy()
        sel = np.ones(t.size, bool)
        if t_start is not None:
            sel &= t >= t_start - 1e-9
        if t_end is not None:
            sel &= t <= t_end + 1e-9
        f = f[sel].reset_index(drop=True)
        if len(f) < 10:
            raise AerosimError(f"reconstruction window [{t_start}, {t_end}] holds {len(f)} samples")
        t = f["time_s"].to_numpy()
        self.lat = float(np.mean(f["lat_rad"])) if "lat_rad" in f.columns else 0.0
        dts = np.diff(t)
        dt = float(np.median(dts))
        gaps = np.flatnonzero(dts > 3.5 * dt)
        if gaps.size:
            raise AerosimError(f"flight data: time gap of {dts[gaps[0]]:.3f} s at t = {t[gaps[0]]:.3f} s "
                               f"(median step {dt:.3f} s); reconstruct each side separately")
        noise = self._noise()
        air_every = max(1, int(round(1.0 / (self.sensors["air_data"].rate_hz * dt))))
        gps = "gps" in self.sensors and all(c in f.columns for c in ("h_gps_m", "vn_m_s", "ve_m_s", "vd_m_s"))
        gps_every = max(1, int(round(1.0 / (self.sensors["gps"].rate_hz * dt)))) if gps else 0
        t0 = time.perf_counter()
        ukf = BatchUKF(self.n, self.fx, self._Q(dt), dt)
        ukf.x, ukf.P = self._initial(f)
        Z_imu = f[["p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad", "theta_rad",
                   "psi_rad"]].to_numpy(copy=True)
        Z_imu[:, 8] = np.unwrap(Z_imu[:, 8])   # a heading recorded in [0, 2 pi) jumps by 2 pi through north
        Z_air = f[["alpha_rad", "beta_rad", "tas_m_s", "h_m"]].to_numpy()
        Z_gps = f[["h_gps_m", "vn_m_s", "ve_m_s", "vd_m_s"]].to_numpy() if gps else None
        R_imu, R_air, R_gps = np.diag(noise["imu"] ** 2), np.diag(noise["air"] ** 2), np.diag(noise["gps"] ** 2)
        N = len(f)
        thrust = None
        if self.v.thrust is not None:
            if "thrust_n" not in f.columns:
                raise AerosimError(f"{flight.meta.get('source', 'flight data')}: {self.v.name} is powered "
                                   "([propulsion]) and the reconstruction needs the thrust channel thrust_n")
            loads = self.v.thrust_loads(f["thrust_n"].to_numpy())
            thrust = (np.column_stack([loads[c] for c in ("fx_n", "fy_n", "fz_n")]),
                      np.column_stack([loads[c] for c in ("mx_nm", "my_nm", "mz_nm")]))

        def inputs(k):
            if thrust is not None:
                self._thrust_f, self._thrust_m = thrust[0][k], thrust[1][k]

        xs = np.zeros((N, self.n))
        Ps = np.zeros((N, self.n, self.n))
        xp, Pp, C = np.zeros_like(xs), np.zeros_like(Ps), np.zeros_like(Ps)
        lin = SmootherLinearisation(np.zeros_like(Ps), np.zeros_like(Ps), np.zeros_like(Ps)) if linearise else None

        def update(z, R, h):
            x_before = ukf.x.copy()
            ukf.update_batch(z, R, h)
            if lin is not None:  # e <- (I - K H) e
                H = self._jacobian(h, x_before)
                lin.W[k] = lin.W[k] - ukf.K @ (H @ lin.W[k])

        for k in range(N):
            if lin is not None:
                lin.W[k] = np.eye(self.n)
            if k == 0:
                ukf.sigmas_f = ukf.points_fn.sigma_points(ukf.x, ukf.P)
                xp[0], Pp[0] = ukf.x, ukf.P
            else:
                inputs(k - 1)
                if lin is not None:
                    step = t[k] - t[k - 1]
                    lin.F[k] = self._jacobian(lambda X: self.fx(X, step), ukf.x)
                C[k] = ukf.predict_batch(t[k] - t[k - 1])
                xp[k], Pp[k] = ukf.x, ukf.P
            inputs(k)
            update(Z_imu[k], R_imu, self.h_imu)
            if k % air_every == 0:
                ukf.sigmas_f = ukf.points_fn.sigma_points(ukf.x, ukf.P)
                update(Z_air[k], R_air, self.h_air)
            if gps and k % gps_every == 0:
                ukf.sigmas_f = ukf.points_fn.sigma_points(ukf.x, ukf.P)
                update(Z_gps[k], R_gps, self.h_gps)
            xs[k], Ps[k] = ukf.x, ukf.P
        forward = time.perf_counter() - t0
        xsm, Psm = BatchUKF.smooth(ForwardPass(xs, Ps, xp, Pp, C), None if lin is None else lin.G)
        seconds = time.perf_counter() - t0
        return Reconstruction(self._frame(t, xsm, Psm), seconds, ukf.repairs, forward, lin)

    @staticmethod
    def _jacobian(fn, x: np.ndarray) -> np.ndarray:
        """Forward-difference Jacobian of a batched function at x: (m, n)."""
        step = 1e-6 * np.maximum(1.0, np.abs(x))
        X = np.vstack([x[None, :], x[None, :] + np.diag(step)])
        Y = np.atleast_2d(fn(X))
        return ((Y[1:] - Y[0]) / step[:, None]).T

    def _noise(self) -> dict[str, np.ndarray]:
        def sig(sensor, ch, default):
            s = self.sensors.get(sensor)
            return float(s.noise.get(ch, default)) if s is not None else default

        imu = np.array([sig("imu", c, d) for c, d in (("p_rad_s", 1e-3), ("q_rad_s", 1e-3), ("r_rad_s", 1e-3),
                                                      ("ax_m_s2", 0.02), ("ay_m_s2", 0.02), ("az_m_s2", 0.02),
                                                      ("phi_rad", 1e-3), ("theta_rad", 1e-3), ("psi_rad", 1e-3))])
        imu = np.sqrt(imu ** 2 + np.array([1e-4] * 3 + [2e-3] * 3 + [1e-4] * 3) ** 2)  # + quantisation
        air = np.array([sig("air_data", "alpha_rad", 3e-3), sig("air_data", "beta_rad", 3e-3),
                        sig("air_data", "tas_m_s", 0.5), sig("air_data", "h_m", 5.0)])
        air = np.sqrt(air ** 2 + np.array([2e-4, 2e-4, 0.0, 0.0]) ** 2)
        gps = np.array([sig("gps", "h_m", 3.0), sig("gps", "vn_m_s", 0.1), sig("gps", "ve_m_s", 0.1),
                        sig("gps", "vd_m_s", 0.15)])
        return {"imu": imu, "air": air, "gps": gps}

    def _Q(self, dt: float) -> np.ndarray:
        s = self.s
        q = np.zeros(self.n)
        q[0:6] = s.state_noise
        q[10:16] = s.coefficient_walk
        q[16:24] = s.bias_walk
        q[24:26] = s.wind_walk
        q[26:28] = s.shear_walk
        return np.diag((q ** 2) * dt)

    def _initial(self, f: pd.DataFrame):
        r0 = f.iloc[0]
        V, a, b = r0["tas_m_s"], r0["alpha_rad"], r0["beta_rad"]
        x = np.zeros(self.n)
        x[0:3] = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
        x[3:6] = r0["p_rad_s"], r0["q_rad_s"], r0["r_rad_s"]
        x[6:9] = r0["phi_rad"], r0["theta_rad"], r0["psi_rad"]
        x[9] = r0["h_m"]
        qs = 0.5 * float(self.atm.density(r0["h_m"])) * V * V * self.v.area_m2
        x[10:13] = self.v.mass_kg * np.array([r0["ax_m_s2"], r0["ay_m_s2"], r0["az_m_s2"]]) / max(qs, 1.0)
        if "vn_m_s" in f.columns:
            vned = self.h_gps(np.concatenate([x[None, :]]))[0, 1:3]
            x[24], x[25] = r0["vn_m_s"] - vned[0], r0["ve_m_s"] - vned[1]
        P = np.diag([self.s.initial_sigma[n] ** 2 for n in self.names])
        return x, P

    def _frame(self, t, X, P) -> pd.DataFrame:
        sd = np.sqrt(np.maximum(np.einsum("kii->ki", P), 0.0))
        u, vv, w = X[:, 0], X[:, 1], X[:, 2]
        V = np.sqrt(u * u + vv * vv + w * w)
        alpha, beta = np.arctan2(w, u), np.arcsin(vv / V)
        out = {"time_s": t, "tas_m_s": V, "alpha_rad": alpha, "beta_rad": beta,
               "mach": V / self.atm.sound(X[:, 9]), "h_m": X[:, 9],
               "p_rad_s": X[:, 3], "q_rad_s": X[:, 4], "r_rad_s": X[:, 5],
               "phi_rad": X[:, 6], "theta_rad": X[:, 7], "psi_rad": X[:, 8]}
        # wind-axis force coefficients from the body ones, and their 1 sigma (the angles' own
        # uncertainty neglected)
        Lwb = body_to_wind_matrix(alpha, beta)
        CD, CS, CL = np.einsum("kij,kj->ik", Lwb, X[:, 10:13])
        out.update(CD=CD, CS=CS, CL=CL, Cl=X[:, 13], Cm=X[:, 14], Cn=X[:, 15],
                   CX=X[:, 10], CY=X[:, 11], CZ=X[:, 12])
        Pw = np.einsum("kij,kjl,kml->kim", Lwb, P[:, 10:13, 10:13], Lwb)
        for i, c in enumerate(("CD", "CS", "CL")):
            out[f"sigma_{c}"] = np.sqrt(np.maximum(Pw[:, i, i], 0.0))
        for i, name in enumerate(self.names[10:], start=10):
            if name not in out:
                out[name] = X[:, i]
            out[f"sigma_{name}"] = sd[:, i]
        return pd.DataFrame(out)

"""Sensors of the synthetic flights: IMU, air data, attitude, GPS, surface positions.

Each sensor samples the clean states (recorded at the simulation rate) at its own rate, with its
own noise, bias and quantisation, from one seeded generator (numpy's PCG64, one stream per sensor
so adding a sensor does not change the others' noise). The outputs share one time base, the
flight's output rate; a channel whose sensor is slower holds its last sample (zero-order hold),
as a flight-test recorder does.

* IMU (``imu`` in vehicle.toml): body rates and specific forces at the IMU's location,
  a = a_CG + w' x r + w x (w x r);
* air data (``air_data``): alpha and beta vanes at the boom (the rate-induced flow angles
  q x / V, -r x / V included), static pressure -> pressure altitude (standard atmosphere, via the
  ambiance library), total pressure -> Mach (Rayleigh pitot formula when supersonic), true airspeed;
  the ``air_data`` effect adds bias, scale factor and delay to the vanes;
* attitude (from the IMU's navigation solution): phi, theta, psi;
* GPS (``gps``): altitude and north/east/down ground velocity, held between fixes;
* surface position sensors: each surface's position;
* the ``structural_mode`` effect adds a bending mode's slope rate and acceleration to the IMU's
  pitch rate and vertical acceleration; ``gyro_saturation`` clips the rate gyros at their range.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..atmosphere import standard_atmosphere
from ..errors import AerosimError
from ..vehicle import Vehicle
from .effects import EffectSet

GAMMA = 1.4

#: 1-sigma noise where vehicle.toml gives none: (sensor, channel) -> sigma in the channel's unit.
_NOISE_DEFAULTS = {("surfaces", "surface_rad"): math.radians(0.05), ("surfaces", "surface_frac"): 0.002, ("engine", "thrust_n"): 20.0, ("gps", "vn_m_s"): 0.1,
                   ("gps", "ve_m_s"): 0.1, ("gps", "vd_m_s"): 0.15}
#: Quantisation steps (resolution of the recorder) and 1-sigma of the constant turn-on biases.
_QUANTUM = {"rate": math.radians(0.005), "accel": 0.002, "vane": math.radians(0.02),
            "surface": math.radians(0.01)}
_BIAS_SIGMA = {"rate": math.radians(0.02), "accel": 0.01, "vane": math.radians(0.05)}


def _mach_from_pressures(pt_over_p: np.ndarray) -> np.ndarray:
    """Mach from pitot total / static pressure: isentropic below 1, Rayleigh pitot above."""
    sub = np.sqrt(np.maximum((pt_over_p ** ((GAMMA - 1) / GAMMA) - 1.0) * 2 / (GAMMA - 1), 0.0))
    out = sub.copy()
    sup = pt_over_p > (1 + 0.5 * (GAMMA - 1)) ** (GAMMA / (GAMMA - 1))
    if np.any(sup):
        from scipy.optimize import brentq

        for i in np.flatnonzero(sup):
            out[i] = brentq(lambda m: _pitot_ratio(m) - pt_over_p[i], 1.0, 6.0, xtol=1e-12)
    return out


def _pitot_ratio(M):
    """p_t2 / p (total pressure behind the normal shock of a pitot, over static) at Mach M >= 1."""
    g = GAMMA
    return (((g + 1) ** 2 * M ** 2 / (4 * g * M ** 2 - 2 * (g - 1))) ** (g / (g - 1))
            * (1 - g + 2 * g * M ** 2) / (g + 1))


def _total_over_static(M: np.ndarray) -> np.ndarray:
    g = GAMMA
    out = (1 + 0.5 * (g - 1) * M ** 2) ** (g / (g - 1))
    sup = M > 1
    out[sup] = _pitot_ratio(M[sup])
    return out


def _bending_mode(clean: pd.DataFrame, vehicle: Vehicle, e: dict) -> tuple[np.ndarray, np.ndarray]:
    """The ``structural_mode`` effect's slope rate and slope acceleration at the IMU on the clean
    time base: eta'' + 2 zeta w eta' + w^2 eta = w^2 k (qbar / qbar_ref) delta_e, delta_e the mean
    effective elevon (or elevator) deflection, integrated exactly for a first-order hold of the
    forcing (scipy.signal.lsim)."""
    from scipy.signal import lsim

    t = clean["time_s"].to_numpy()
    pitch = [s for s in vehicle.surfaces if s.name.startswith(("elevon", "elevator"))]
    if not pitch:
        return np.zeros(t.size), np.zeros(t.size)
    col = lambda s: f"{s.name}_effective{s.channel[len(s.name):]}"  # noqa: E731
    de = np.mean([clean[col(s)] if col(s) in clean else clean[s.channel] for s in pitch], axis=0)
    qbar = 0.5 * GAMMA * clean["p_static_pa"].to_numpy() * clean["mach"].to_numpy() ** 2
    u = e["slope_per_rad"] * qbar / e["qbar_ref_pa"] * de
    w = 2.0 * math.pi * e["freq_hz"]
    # states (eta, eta'): outputs eta' and eta''
    A = np.array([[0.0, 1.0], [-w * w, -2.0 * e["zeta"] * w]])
    B = np.array([[0.0], [w * w]])
    C = np.array([[0.0, 1.0], [-w * w, -2.0 * e["zeta"] * w]])
    D = np.array([[0.0], [w * w]])
    _, y, _ = lsim((A, B, C, D), u, t)
    return y[:, 0], y[:, 1]


class SensorSuite:
    """The sensors of a vehicle, seeded; :meth:`measure` turns clean states into flight data."""

    def __init__(self, vehicle: Vehicle, effects: EffectSet, seed: int, rate_hz: float = 100.0,
                 noise: bool = True):
        self.vehicle = vehicle
        self.effects = effects
        self.seed = int(seed)
        self.rate_hz = float(rate_hz)
        self.noise = noise
        self.sensors = {s.name: s for s in vehicle.sensors}
        for required in ("imu", "air_data", "gps"):
            if required not in self.sensors:
                raise AerosimError(f"{vehicle.source or vehicle.name}: no sensor named {required!r} "
                                   f"(the synthetic flights need imu, air_data and gps)")

    def _sigma(self, sensor: str, channel: str) -> float:
        if not self.noise:
            return 0.0
        if sensor in self.sensors and channel in self.sensors[sensor].noise:
            return float(self.sensors[sensor].noise[channel])
        if (sensor, channel) in _NOISE_DEFAULTS:
            return _NOISE_DEFAULTS[(sensor, channel)]
        raise AerosimError(f"{self.vehicle.source or self.vehicle.name}: sensor {sensor!r} gives no noise "
                           f"for channel {channel!r} ([sensors.noise] {channel} = ...)")

    def describe(self) -> dict:
        return {name: {"rate_hz": s.rate_hz, "position_m": list(map(float, s.position_m)),
                       "noise": {k: float(v) for k, v in s.noise.items()}}
                for name, s in self.sensors.items()} | {"output_rate_hz": self.rate_hz}

    def measure(self, clean: pd.DataFrame, ground_velocity_offset: tuple[float, float] = (0.0, 0.0)):
        from ..flightdata import FlightData

        t_clean = clean["time_s"].to_numpy()
        t_end = t_clean[-1]
        t = np.round(np.arange(0.0, t_end + 1e-9, 1.0 / self.rate_hz), 9)
        rng = {name: np.random.default_rng([self.seed, i]) for i, name in
               enumerate(("gyro", "accel", "attitude", "vane", "pressure", "gps", "surface", "bias", "thrust"))}
        v = self.vehicle

        def sample(col: str, rate: float, delay: float = 0.0) -> np.ndarray:
            """Zero-order-held samples at ``rate`` of a clean channel, delayed by ``delay``."""
            ts = np.floor(t * rate + 1e-9) / rate - delay
            return np.interp(ts, t_clean, clean[col].to_numpy())

        def noisy(x, sensor, channel, stream, quantum=None):
            y = x + (rng[stream].normal(0.0, self._sigma(sensor, channel), x.shape) if self.noise else 0.0)
            return np.round(y / quantum) * quantum if (quantum and self.noise) else y

        out = {"time_s": t}
        imu = self.sensors["imu"]
        r_imu = v.to_body(imu.position_m)
        w = np.column_stack([sample(c, imu.rate_hz) for c in ("p_rad_s", "q_rad_s", "r_rad_s")])
        wdot = np.column_stack([sample(c, imu.rate_hz) for c in ("pdot_rad_s2", "qdot_rad_s2", "rdot_rad_s2")])
        a_cg = np.column_stack([sample(c, imu.rate_hz) for c in ("ax_m_s2", "ay_m_s2", "az_m_s2")])
        a_imu = a_cg + np.cross(wdot, r_imu) + np.cross(w, np.cross(w, r_imu))
        gyro_bias = rng["bias"].normal(0.0, _BIAS_SIGMA["rate"], 3) if self.noise else np.zeros(3)
        acc_bias = rng["bias"].normal(0.0, _BIAS_SIGMA["accel"], 3) if self.noise else np.zeros(3)
        vane_bias = rng["bias"].normal(0.0, _BIAS_SIGMA["vane"], 2) if self.noise else np.zeros(2)
        self.biases = {"gyro_rad_s": gyro_bias.tolist(), "accel_m_s2": acc_bias.tolist(),
                       "vane_rad": vane_bias.tolist()}
        if (e := self.effects.get("structural_mode")) is not None:
            slope_rate, slope_acc = _bending_mode(clean, v, e)
            w[:, 1] += np.interp(t, t_clean, slope_rate)
            a_imu[:, 2] += np.interp(t, t_clean, slope_acc) * e["dz_per_slope_m"]
        for i, c in enumerate(("p_rad_s", "q_rad_s", "r_rad_s")):
            out[c] = noisy(w[:, i] + gyro_bias[i], "imu", c, "gyro", _QUANTUM["rate"])
            if (e := self.effects.get("gyro_saturation")) is not None:
                out[c] = np.clip(out[c], -math.radians(e["limit_deg_s"]), math.radians(e["limit_deg_s"]))
        for i, c in enumerate(("ax_m_s2", "ay_m_s2", "az_m_s2")):
            out[c] = noisy(a_imu[:, i] + acc_bias[i], "imu", c, "accel", _QUANTUM["accel"])
        for c in ("phi_rad", "theta_rad", "psi_rad"):
            out[c] = noisy(sample(c, imu.rate_hz), "imu", c, "attitude")

        ad = self.sensors["air_data"]
        e = self.effects.get("air_data") or {"alpha_bias_deg": 0.0, "alpha_scale": 1.0, "beta_bias_deg": 0.0,
                                             "beta_scale": 1.0, "delay_s": 0.0}
        delay = e["delay_s"]
        x_boom = v.to_body(ad.position_m)[0]
        vt = sample("tas_m_s", ad.rate_hz, delay)
        alpha = sample("alpha_rad", ad.rate_hz, delay) - sample("q_rad_s", ad.rate_hz, delay) * x_boom / vt
        beta = sample("beta_rad", ad.rate_hz, delay) + sample("r_rad_s", ad.rate_hz, delay) * x_boom / vt
        if (vd := self.effects.get("vane_dynamics")) is not None:
            vanes = _vane_readings(clean, x_boom, vd)
            ts = np.floor(t * ad.rate_hz + 1e-9) / ad.rate_hz
            alpha, beta = (np.interp(ts, t_clean, x) for x in vanes)
        out["alpha_rad"] = noisy(alpha * e["alpha_scale"] + math.radians(e["alpha_bias_deg"]) + vane_bias[0], "air_data",
                                 "alpha_rad", "vane", _QUANTUM["vane"])
        out["beta_rad"] = noisy(beta * e["beta_scale"] + math.radians(e["beta_bias_deg"]) + vane_bias[1], "air_data",
                                "beta_rad", "vane", _QUANTUM["vane"])
        p_static = sample("p_static_pa", ad.rate_hz, delay)
        mach_true = sample("mach", ad.rate_hz, delay)
        p_total = p_static * _total_over_static(mach_true)
        # pressure noise sized to give vehicle.toml's altitude and Mach noise: dp/p = -g dh / (R T)
        # (scale height ~6.3 km in the stratosphere), and d(pt/p)/(pt/p) ~ gamma M dM / (1 + 0.2 M^2)
        sig_p = self._sigma("air_data", "h_m") / 6340.0
        p_s = p_static * (1.0 + rng["pressure"].normal(0.0, 1.0, t.shape) * sig_p)
        m_ = np.maximum(mach_true, 0.3)
        sig_t = self._sigma("air_data", "mach") * GAMMA * m_ / (1 + 0.2 * m_ ** 2)
        p_t = p_total * (1.0 + rng["pressure"].normal(0.0, 1.0, t.shape) * sig_t) * p_s / p_static
        out["h_m"] = standard_atmosphere().pressure_altitude(p_s)
        out["mach"] = _mach_from_pressures(p_t / p_s)
        out["tas_m_s"] = noisy(vt, "air_data", "tas_m_s", "pressure")
        out["qbar_pa"] = 0.5 * GAMMA * p_s * out["mach"] ** 2

        gps = self.sensors["gps"]
        out["h_gps_m"] = noisy(sample("h_m", gps.rate_hz), "gps", "h_m", "gps")
        out["lat_rad"] = sample("lat_rad", gps.rate_hz)    # ~1 m resolution is beyond what matters here
        out["lon_rad"] = sample("lon_rad", gps.rate_hz)
        for c, off in zip(("vn_m_s", "ve_m_s", "vd_m_s"), (*ground_velocity_offset, 0.0)):
            out[c] = noisy(sample(c, gps.rate_hz) + off, "gps", c, "gps")
        for s in v.surfaces:
            ch = s.channel if "surfaces" in self.sensors and s.channel in self.sensors["surfaces"].noise \
                else ("surface_rad" if s.position == "angle" else "surface_frac")
            out[s.channel] = noisy(sample(s.channel, self.rate_hz), "surfaces", ch,
                                         "surface", _QUANTUM["surface"])
        if "thrust_n" in clean.columns:   # a powered vehicle's thrust measurement (load cell, engine model)
            eng = self.sensors.get("engine")
            out["thrust_n"] = noisy(sample("thrust_n", eng.rate_hz if eng is not None else self.rate_hz),
                                    "engine", "thrust_n", "thrust")
        frame = pd.DataFrame(out)
        return FlightData(frame, {"source": "synthetic sensors"})


def _vane_readings(clean: pd.DataFrame, x_boom: float, e: dict) -> tuple[np.ndarray, np.ndarray]:
    """The ``vane_dynamics`` effect's alpha and beta vane angles on the clean time grid: the local
    flow at the boom (the rate-induced angles, an upwash of ``upwash_deg_per_cl`` per unit C_L,
    the sidewash scale) through the vanes' second-order dynamics, w^2 / (s^2 + 2 zeta w s + w^2),
    started at rest in the initial flow."""
    from scipy.signal import lsim

    t = clean["time_s"].to_numpy()
    vt = np.maximum(clean["tas_m_s"].to_numpy(), 1.0)
    alpha = (clean["alpha_rad"].to_numpy() - clean["q_rad_s"].to_numpy() * x_boom / vt
             + math.radians(e["upwash_deg_per_cl"]) * clean["CL"].to_numpy())
    beta = (clean["beta_rad"].to_numpy() + clean["r_rad_s"].to_numpy() * x_boom / vt) * e["beta_scale"]
    w, z = e["omega_rad_s"], e["zeta"]
    vane = ([w * w], [1.0, 2.0 * z * w, w * w])
    return tuple(u[0] + lsim(vane, u - u[0], t)[1] for u in (alpha, beta))

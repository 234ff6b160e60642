"""Data compatibility check: sensor errors from the flight itself, by kinematic consistency.

The check SIDPAC (``compat``) and FVSysID provide before any aerodynamic identification. The
rigid-body kinematics, with no aerodynamics at all, tie the sensors together (over JSBSim's rotating WGS84 Earth: J2 gravity, Coriolis and transport
rate, which matter at the accelerometers' resolution): integrating the
gyros gives the attitude, integrating the accelerometers gives the ground velocity and the
height, and the ground velocity less the wind seen in body axes gives airspeed, angle of attack
and sideslip. Sensor errors break that consistency; output error on the kinematics finds them:

    omega = omega_m - b_omega - rho                 (gyro biases; rho the transport rate)
    a_CG  = a_m - b_a - (omega' x r + omega x (omega x r))   (accelerometer biases; IMU lever arm)
    attitude' = E(phi, theta) omega ;  v_NED' = C_bn a_CG + g - (2 Omega + rho) x v_NED ;  h' = -v_D
    v_b = C_nb (v_NED - w_NED);  V = |v_b|, alpha = atan(w/u), beta = asin(v/V)
    alpha_m(t + tau) = (1 + k_alpha)(alpha - q x_boom / V) + b_alpha     (vane bias, scale, delay)
    beta_m(t + tau)  = (1 + k_beta)(beta + r x_boom / V) + b_beta
    V_m(t + tau)     = (1 + k_V) V + b_V

The parameters — the six IMU biases, the air-data biases, scale factors and delay, a constant
wind and the initial attitude, ground velocity and height — are estimated by Gauss-Newton
(scipy's ``least_squares``) with finite-difference sensitivities over every output: attitude,
alpha, beta, airspeed, pressure altitude and, when recorded, GPS height and ground velocity. The
integration is vectorised over the perturbed parameter vectors, so one Jacobian is one pass over
the data. Bounds are Cramér-Rao, conventional and corrected for coloured residuals
(:func:`aerosim.ident.postflight.coloured_bounds`), the IMU biases' with the random-walk limit of
their integrated noise added. :meth:`CompatibilityResult.corrected`
writes the flight with the estimated errors removed.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from ..errors import AerosimError
from ..flightdata import FlightData
from ..vehicle import Vehicle
from ..vectors import cross, dcm_body_to_ned, dcm_from_trig
from .postflight import coloured_bounds

OMEGA_E = 7.292115e-5
R_EQ = 6378137.0
#: Sensor-error parameters: name -> (unit, finite-difference step, whether it needs re-integration).
ERRORS = {
    "b_p": ("rad/s", 1e-5, True), "b_q": ("rad/s", 1e-5, True), "b_r": ("rad/s", 1e-5, True),
    "b_ax": ("m/s^2", 1e-4, True), "b_ay": ("m/s^2", 1e-4, True), "b_az": ("m/s^2", 1e-4, True),
    "b_alpha": ("rad", 1e-4, False), "k_alpha": ("-", 1e-4, False),
    "b_beta": ("rad", 1e-4, False), "k_beta": ("-", 1e-4, False),
    "b_tas": ("m/s", 1e-2, False), "k_tas": ("-", 1e-4, False),
    "tau_air": ("s", 2e-3, False),
    "w_n": ("m/s", 1e-2, False), "w_e": ("m/s", 1e-2, False),
}
INITIAL = {"phi0": ("rad", 1e-5), "theta0": ("rad", 1e-5), "psi0": ("rad", 1e-5), "vn0": ("m/s", 1e-3),
           "ve0": ("m/s", 1e-3), "vd0": ("m/s", 1e-3), "h0": ("m", 1e-2)}
#: Output floors (1 sigma) where the vehicle gives no sensor noise.
_FLOOR = {"phi_rad": 5e-4, "theta_rad": 5e-4, "psi_rad": 5e-4, "alpha_rad": 1e-3, "beta_rad": 1e-3,
          "tas_m_s": 0.1, "h_m": 1.0, "h_gps_m": 1.0, "vn_m_s": 0.05, "ve_m_s": 0.05, "vd_m_s": 0.05}


@dataclass
class CompatibilityResult:
    """Estimated sensor errors (and wind, initial states) with both kinds of bounds.

    table : DataFrame — parameter, unit, estimate, std_conventional, std_corrected
    residual_rms : channel -> RMS of the final kinematic residual
    seconds, iterations
    fit : the measured outputs beside the kinematic model's, at the fit rate
    """

    table: pd.DataFrame
    residual_rms: dict[str, float]
    seconds: float
    iterations: int
    start_s: float
    end_s: float
    fit: pd.DataFrame | None = None   # time_s, and per output <channel> (measured), <channel>_kinematic
    assumed: list[str] = field(default_factory=list)   # what the record lacked and was taken as given
    filled: tuple[str, ...] = ()                        # channels filled in for the fit (not written back)

    @property
    def applied(self) -> dict[str, float]:
        """The errors removed from the flight by :meth:`corrected` (estimated and determined, or a given wind)."""
        t = self.table[self.table.applied]
        return dict(zip(t.parameter, t.estimate.astype(float)))

    @property
    def flagged(self) -> pd.DataFrame:
        """The estimates not applied: implausible, or not determined."""
        return self.table[self.table.status.str.startswith(("implausible", "not determined"))]

    def corrected(self, flight: FlightData) -> FlightData:
        """``flight`` with the applied errors (:attr:`applied`) removed; Mach follows the corrected airspeed."""
        f = flight.frame.copy()
        est = self.applied
        g = lambda k: float(est.get(k, 0.0))  # noqa: E731
        for c, b in (("p_rad_s", "b_p"), ("q_rad_s", "b_q"), ("r_rad_s", "b_r"), ("ax_m_s2", "b_ax"),
                     ("ay_m_s2", "b_ay"), ("az_m_s2", "b_az")):
            if c in f.columns:
                f[c] = f[c] - g(b)
        t = f["time_s"].to_numpy()
        tau = g("tau_air")
        tas_measured = np.interp(t + tau, t, f["tas_m_s"].to_numpy())
        for c, b, k in (("alpha_rad", "b_alpha", "k_alpha"), ("beta_rad", "b_beta", "k_beta"),
                        ("tas_m_s", "b_tas", "k_tas")):
            if c in f.columns:
                y = (f[c].to_numpy() - g(b)) / (1.0 + g(k))
                f[c] = np.interp(t + tau, t, y)
        if "mach" in f.columns:
            # the Mach meter and the airspeed share the air data: the speed of sound it implies is kept
            mach = np.interp(t + tau, t, f["mach"].to_numpy())
            f["mach"] = mach * f["tas_m_s"].to_numpy() / np.where(tas_measured > 0, tas_measured, np.nan)
            f["mach"] = f["mach"].fillna(pd.Series(mach))
        meta = dict(flight.meta)
        meta["compatibility"] = {k: float(v) for k, v in est.items()}
        return FlightData(f, meta)


class _Kinematics:
    """Vectorised strapdown integration of a batch of (bias, initial-state) vectors."""

    def __init__(self, f: pd.DataFrame, vehicle: Vehicle):
        self.t = f["time_s"].to_numpy()
        self.w = f[["p_rad_s", "q_rad_s", "r_rad_s"]].to_numpy()
        self.a = f[["ax_m_s2", "ay_m_s2", "az_m_s2"]].to_numpy()
        imu = next((s for s in vehicle.sensors if s.name == "imu"), None)
        self.r_imu = vehicle.to_body(imu.position_m) if imu is not None else np.zeros(3)
        lat = float(np.mean(f["lat_rad"])) if "lat_rad" in f.columns else 0.0
        self.lat = lat
        self.omega_e = np.array([OMEGA_E * math.cos(lat), 0.0, -OMEGA_E * math.sin(lat)])

    def run(self, B: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """B (K, 13): b_p b_q b_r b_ax b_ay b_az phi0 theta0 psi0 vn0 ve0 vd0 h0 ->
        attitude (K, N, 3), ground velocity (K, N, 3), height (K, N)."""
        K, N = B.shape[0], self.t.size
        w = self.w[None, :, :] - B[:, None, 0:3]
        wdot = np.gradient(w, self.t, axis=1)
        r = self.r_imu
        lever = cross(wdot, r) + cross(w, cross(w, r))
        a = self.a[None, :, :] - B[:, None, 3:6] - lever
        att = np.empty((K, N, 3))
        vel = np.empty((K, N, 3))
        h = np.empty((K, N))
        att[:, 0], vel[:, 0], h[:, 0] = B[:, 6:9], B[:, 9:12], B[:, 12]
        oe = self.omega_e
        lat = self.lat

        g_ref = _gravity(np.array([float(B[0, 12])]), lat)[0]     # at the start height ...
        dg_dh = -2.0 * g_ref[2] / (R_EQ + float(B[0, 12]))          # ... and its vertical gradient
        two_oe = 2.0 * oe
        tan_lat = math.tan(lat)

        h0 = B[:, 12]

        def rates(x, v, hk, wk, ak):
            s, c = np.sin(x), np.cos(x)
            sf, st, cf, ct = s[:, 0], s[:, 1], c[:, 0], c[:, 1]
            C = dcm_from_trig(sf, cf, st, ct, s[:, 2], c[:, 2])       # body -> NED
            # the gyros measure rates relative to the Earth; the local-level frame turns over it at
            # the transport rate rho (JSBSim's WGS84 Earth, spherical radius here)
            inv_r = 1.0 / (R_EQ + hk)
            rho = np.column_stack([v[:, 1], -v[:, 0], -tan_lat * v[:, 1]]) * inv_r[:, None]
            wk = wk - np.einsum("kji,kj->ki", C, rho)
            p, q, rr = wk[:, 0], wk[:, 1], wk[:, 2]
            qs_rc = q * sf + rr * cf
            dx = np.column_stack([p + qs_rc * st / ct, q * cf - rr * sf, qs_rc / ct])
            # Coriolis and transport: -(2 Omega + rho) x v; gravity linear in height about the start
            dv = np.einsum("kij,kj->ki", C, ak) + g_ref - cross(two_oe + rho, v)
            dv[:, 2] += dg_dh * (hk - h0)
            return dx, dv

        for k in range(N - 1):
            dt = self.t[k + 1] - self.t[k]
            x, v = att[:, k], vel[:, k]
            dx1, dv1 = rates(x, v, h[:, k], w[:, k], a[:, k])
            dx2, dv2 = rates(x + dt * dx1, v + dt * dv1, h[:, k] - dt * v[:, 2], w[:, k + 1], a[:, k + 1])
            att[:, k + 1] = x + 0.5 * dt * (dx1 + dx2)
            vel[:, k + 1] = v + 0.5 * dt * (dv1 + dv2)
            h[:, k + 1] = h[:, k] - 0.5 * dt * (v[:, 2] + vel[:, k + 1, 2])
        return att, vel, h


#: Plausible range of each sensor error (SI); an estimate outside it is implausible and not applied.
PLAUSIBLE: dict[str, tuple[float, float]] = {
    "b_p": (-0.05, 0.05), "b_q": (-0.05, 0.05), "b_r": (-0.05, 0.05),
    "b_ax": (-1.0, 1.0), "b_ay": (-1.0, 1.0), "b_az": (-1.0, 1.0),
    "b_alpha": (-0.1, 0.1), "k_alpha": (-0.3, 0.3), "b_beta": (-0.1, 0.1), "k_beta": (-0.3, 0.3),
    "b_tas": (-10.0, 10.0), "k_tas": (-0.1, 0.1), "tau_air": (-0.05, 0.3),
    "w_n": (-60.0, 60.0), "w_e": (-60.0, 60.0),
}
_LATERAL_ERRORS = {"p_rad_s": ("b_p",), "r_rad_s": ("b_r",), "ay_m_s2": ("b_ay",), "beta_rad": ("b_beta", "k_beta")}
_NO_GPS = "no GPS or inertial velocities: the wind cannot be told from the ground speed; held"


def check_compatibility(flight: FlightData, vehicle: Vehicle, start: float | None = None, end: float | None = None,
                        estimate: tuple[str, ...] | None = None, rate_hz: float = 50.0,
                        passes: int = 3, wind: tuple[float, float] | None = None,
                        plausible: dict[str, tuple[float, float]] | None = None) -> CompatibilityResult:
    """Estimate the sensor errors of ``flight`` over [start, end] by kinematic consistency.

    ``estimate`` names the error parameters of :data:`ERRORS` to estimate (default: all the
    flight can show; the others are held at zero); the initial states are always estimated.
    What the flight cannot show is held and said so (``result.table.status``): without GPS
    velocities the wind (at zero, or ``wind`` = (north, east) m/s); on a longitudinal record the
    lateral sensors' errors. An estimate outside its plausible range (:data:`PLAUSIBLE`, updated
    by ``plausible``) or with a corrected bound larger than itself is *not determined*: it is held
    at zero, the others refitted without it, and it is not applied to the corrected flight.
    """
    from ..jobs import prepare

    t0 = time.perf_counter()
    flight, assumed = prepare(flight, "check")
    filled = tuple(flight.meta.get("assumed_channels", ()))
    ranges = dict(PLAUSIBLE)
    for k, v in (plausible or {}).items():
        if k not in ERRORS:
            raise AerosimError(f"plausible range for unknown parameter {k!r}; parameters are {', '.join(ERRORS)}")
        lo, hi = (float(x) for x in v)
        if not lo < hi:
            raise AerosimError(f"plausible range of {k}: {lo:g} is not below {hi:g}")
        ranges[k] = (lo, hi)
    f = flight.frame
    t = f["time_s"].to_numpy()
    a = t[0] if start is None else start
    b = t[-1] if end is None else end
    sel = (t >= a - 1e-9) & (t <= b + 1e-9)
    if sel.sum() < 50:
        raise AerosimError(f"compatibility check: [{a:g}, {b:g}] s holds {int(sel.sum())} samples (need 50)")
    f = f[sel].reset_index(drop=True)
    names = list(estimate) if estimate is not None else list(ERRORS)
    bad = [n for n in names if n not in ERRORS]
    if bad:
        raise AerosimError(f"unknown compatibility parameter(s) {', '.join(bad)}; choose from {', '.join(ERRORS)}")
    gps = all(c in f.columns for c in ("vn_m_s", "ve_m_s", "vd_m_s"))
    held: dict[str, tuple[float, str]] = {}
    if not gps:
        if estimate is not None and {"w_n", "w_e"} & set(estimate):
            raise AerosimError("compatibility check: the wind cannot be estimated without GPS or inertial velocities "
                               "(vn_m_s, ve_m_s, vd_m_s); give it with --wind NORTH,EAST or leave it out")
        w = wind or (0.0, 0.0)
        held["w_n"], held["w_e"] = (float(w[0]), f"{_NO_GPS} at the given value" if wind else f"{_NO_GPS} at zero"), \
            (float(w[1]), f"{_NO_GPS} at the given value" if wind else f"{_NO_GPS} at zero")
    elif wind is not None:
        if estimate is None:
            names = [n for n in names if n not in ("w_n", "w_e")]
        held["w_n"], held["w_e"] = (float(wind[0]), "given (--wind)"), (float(wind[1]), "given (--wind)")
    for ch, errs in _LATERAL_ERRORS.items():
        if ch in filled:
            for e in errs:
                held[e] = (0.0, f"longitudinal record: no {ch}")
    names = [n for n in names if n not in held]
    step = max(int(round(1.0 / (rate_hz * np.median(np.diff(f["time_s"]))))), 1)
    kin = _Kinematics(f, vehicle)
    air = next((s for s in vehicle.sensors if s.name == "air_data"), None)
    x_boom = float(vehicle.to_body(air.position_m)[0]) if air is not None else 0.0
    outputs = [c for c in ("phi_rad", "theta_rad", "psi_rad", "alpha_rad", "beta_rad", "tas_m_s", "h_m")
               if c not in filled]
    outputs += [c for c in ("h_gps_m", "vn_m_s", "ve_m_s", "vd_m_s") if c in f.columns]
    initial = [k for k in INITIAL if not ((k == "psi0" and "psi_rad" in filled) or (k == "phi0" and "phi_rad" in filled))]
    fits = _Fit(f, vehicle, kin, outputs, initial, x_boom, step, passes)
    rejected: dict[str, tuple[float, float, float, str]] = {}
    warm: dict | None = None
    iterations = 0
    for _ in range(len(names) + 1):
        fixed = {k: v for k, (v, _) in held.items()} | {k: 0.0 for k in rejected}
        free = [n for n in names if n not in rejected]
        x, sd_conv, sd_corr, res, evaluations, corr = fits.run(free, fixed, warm)
        iterations += evaluations
        warm = dict(zip(free, x)) | {"init": x[len(free):]}
        new = {}
        for i, nm in enumerate(free):
            lo, hi = ranges[nm]
            if not lo <= x[i] <= hi:
                new[nm] = (x[i], sd_conv[i], sd_corr[i], f"implausible: outside [{lo:g}, {hi:g}] {ERRORS[nm][0]}")
            elif sd_corr[i] > abs(x[i]):
                new[nm] = (x[i], sd_conv[i], sd_corr[i], "not determined: its bound is larger than itself")
        if not new:
            break
        # implausible estimates drag the others with them: all go at once; of the merely undetermined,
        # the least significant goes first (backward elimination: a correlated pair may need only one held)
        implausible = {k: v for k, v in new.items() if v[3].startswith("implausible")}
        if implausible:
            rejected.update(implausible)
        else:
            # every undetermined estimate uncorrelated with the other undetermined ones goes at once; of a
            # correlated group only the least significant (a pair may be separable with one of them held)
            order = sorted(new, key=lambda k: abs(new[k][0]) / max(new[k][2], 1e-300))
            idx = {n: i for i, n in enumerate(free)}
            kept: list[str] = []
            for k in order:
                if all(abs(corr[idx[k], idx[j]]) < 0.5 for j in kept):
                    kept.append(k)
            rejected.update({k: new[k] for k in kept})
    n_err = len(free)
    rows = []
    for i, nm in enumerate(free):
        rows.append((nm, ERRORS[nm][0], x[i], sd_conv[i], sd_corr[i], "estimated",
                     nm not in ("w_n", "w_e")))        # a wind is not a sensor error: nothing to remove
    for nm, (v, sc, sr, why) in rejected.items():
        rows.append((nm, ERRORS[nm][0], v, sc, sr, why, False))
    for nm, (v, why) in held.items():
        if nm in ERRORS:
            rows.append((nm, ERRORS[nm][0], v, np.nan, np.nan, f"held: {why}", False))
    order = {n: i for i, n in enumerate(ERRORS)}
    rows.sort(key=lambda r: order[r[0]])
    x0 = fits.x0_init
    for j, nm in enumerate(initial):
        rows.append((nm, INITIAL[nm][0], x0[list(INITIAL).index(nm)] + x[n_err + j], sd_conv[n_err + j],
                     sd_corr[n_err + j], "estimated", False))
    table = pd.DataFrame(rows, columns=["parameter", "unit", "estimate", "std_conventional", "std_corrected",
                                        "status", "applied"])
    rms = {c: float(np.sqrt(np.mean(res[:, i] ** 2))) for i, c in enumerate(outputs)}
    Y = fits.Y
    fit = pd.DataFrame({"time_s": kin.t[fits.every], **{c: Y[:, i] for i, c in enumerate(outputs)},
                        **{f"{c}_kinematic": Y[:, i] - res[:, i] for i, c in enumerate(outputs)}})
    return CompatibilityResult(table, rms, time.perf_counter() - t0, iterations, float(a), float(b), fit,
                               assumed=list(assumed), filled=filled)


class _Fit:
    """The kinematic output-error fit of a chosen set of sensor errors, the others held."""

    def __init__(self, f: pd.DataFrame, vehicle: Vehicle, kin: _Kinematics, outputs: list[str], initial: list[str],
                 x_boom: float, step: int, passes: int):
        self.f, self.vehicle, self.kin, self.outputs, self.initial = f, vehicle, kin, outputs, initial
        self.x_boom, self.passes = x_boom, passes
        self.every = np.arange(0, kin.t.size, step)
        self.Y = np.column_stack([f[c].to_numpy()[self.every] for c in outputs])
        self.psi_col = outputs.index("psi_rad") if "psi_rad" in outputs else None
        self.noise = np.array([max([_FLOOR[c]] + [s.noise.get(c, 0.0) for s in vehicle.sensors]) for c in outputs])
        row0 = f.iloc[0]
        v0 = _initial_velocity(f)
        self.x0_init = np.array([row0["phi_rad"], row0["theta_rad"], row0["psi_rad"], *v0, row0["h_m"]])
        self.init_idx = [list(INITIAL).index(k) for k in initial]

    def run(self, names: list[str], fixed: dict[str, float], start: dict[str, float] | None = None):
        """Fit ``names`` (and the initial states) with ``fixed`` held, from ``start`` (name -> value, the
        initial states as ``"init"``: array): x, both bounds, residuals, evaluations."""
        kin, outputs, tt, every, Y = self.kin, self.outputs, self.kin.t, self.every, self.Y
        x_boom, x0_init, init_idx = self.x_boom, self.x0_init, self.init_idx
        n_err = len(names)
        imu_names = ["b_p", "b_q", "b_r", "b_ax", "b_ay", "b_az"]
        integ = [i for i, n in enumerate(names) if ERRORS[n][2]]
        steps = np.array([ERRORS[n][1] for n in names] + [INITIAL[k][1] for k in self.initial])

        def batch(xs: np.ndarray) -> np.ndarray:
            B = np.zeros((xs.shape[0], 13))
            for n, v in fixed.items():
                if n in imu_names:
                    B[:, imu_names.index(n)] = v
            for i, n in enumerate(names):
                if ERRORS[n][2]:
                    B[:, imu_names.index(n)] = xs[:, i]
            B[:, 6:13] = x0_init
            B[:, [6 + k for k in init_idx]] += xs[:, n_err:]
            return B

        def predict(x: np.ndarray, traj) -> np.ndarray:
            att, vel, h = traj
            e = {**fixed, **dict(zip(names, x[:n_err]))}
            g = lambda k: e.get(k, 0.0)  # noqa: E731
            wind = np.array([g("w_n"), g("w_e"), 0.0])
            phi, th, psi = att[:, 0], att[:, 1], att[:, 2]
            sf, cf, st, ct, sp, cp = np.sin(phi), np.cos(phi), np.sin(th), np.cos(th), np.sin(psi), np.cos(psi)
            va = vel - wind
            u = ct * cp * va[:, 0] + ct * sp * va[:, 1] - st * va[:, 2]
            v = (sf * st * cp - cf * sp) * va[:, 0] + (sf * st * sp + cf * cp) * va[:, 1] + sf * ct * va[:, 2]
            w = (cf * st * cp + sf * sp) * va[:, 0] + (cf * st * sp - sf * cp) * va[:, 1] + cf * ct * va[:, 2]
            V = np.sqrt(u * u + v * v + w * w)
            q = kin.w[:, 1] - g("b_q")
            r = kin.w[:, 2] - g("b_r")
            alpha = (1 + g("k_alpha")) * (np.arctan2(w, u) - q * x_boom / V) + g("b_alpha")
            beta = (1 + g("k_beta")) * (np.arcsin(np.clip(v / V, -1, 1)) + r * x_boom / V) + g("b_beta")
            tas = (1 + g("k_tas")) * V + g("b_tas")
            tau = g("tau_air")
            te = tt[every]
            cols = {"phi_rad": phi, "theta_rad": th, "psi_rad": psi, "h_m": h, "h_gps_m": h,
                    "vn_m_s": vel[:, 0], "ve_m_s": vel[:, 1], "vd_m_s": vel[:, 2]}
            out = []
            for c in outputs:
                if c in ("alpha_rad", "beta_rad", "tas_m_s"):
                    y = {"alpha_rad": alpha, "beta_rad": beta, "tas_m_s": tas}[c]
                    out.append(np.interp(te - tau, tt, y))
                else:
                    out.append(cols[c][every])
            return np.column_stack(out)

        weights = None

        def residual_of(pred: np.ndarray) -> np.ndarray:
            v = Y - pred
            if self.psi_col is not None:
                v[:, self.psi_col] = (v[:, self.psi_col] + np.pi) % (2 * np.pi) - np.pi
            return v

        reint = list(integ) + list(range(n_err, n_err + len(init_idx)))
        last: dict = {}

        def trajectories(x):
            """The base and every re-integrated perturbation at ``x``, in one vectorised pass (its
            cost is the per-sample loop, nearly the same for one trajectory or twenty), kept for the
            Jacobian the fit asks for at an accepted point."""
            key = np.asarray(x, float).tobytes()
            if last.get("key") != key:
                xs = np.repeat(np.asarray(x, float)[None], 1 + len(reint), axis=0)
                for k, i in enumerate(reint):
                    xs[k + 1, i] += steps[i]
                last.update(key=key, xs=xs, traj=kin.run(batch(xs)))
            return last["xs"], last["traj"]

        def weighted(x):
            _, (att, vel, h) = trajectories(x)
            return (residual_of(predict(x, (att[0], vel[0], h[0]))) / weights).ravel()

        def jacobian(x):
            xs, (att, vel, h) = trajectories(x)
            base = (residual_of(predict(x, (att[0], vel[0], h[0]))) / weights).ravel()
            J = np.zeros((base.size, x.size))
            for k, i in enumerate(reint):
                J[:, i] = ((residual_of(predict(xs[k + 1], (att[k + 1], vel[k + 1], h[k + 1]))) / weights).ravel()
                           - base) / steps[i]
            for i in range(n_err):
                if i not in integ:
                    xp = x.copy()
                    xp[i] += steps[i]
                    J[:, i] = ((residual_of(predict(xp, (att[0], vel[0], h[0]))) / weights).ravel() - base) / steps[i]
            return J

        x = np.zeros(n_err + len(init_idx))
        if start:
            x[:n_err] = [start.get(n, 0.0) for n in names]
            x[n_err:] = start.get("init", 0.0)
        iterations = 0
        _, traj = trajectories(x)
        weights = np.maximum(np.sqrt(np.mean(residual_of(predict(x, (traj[0][0], traj[1][0], traj[2][0]))) ** 2,
                                             axis=0)), self.noise)
        for _ in range(self.passes):
            sol = least_squares(weighted, x, jac=jacobian, method="lm", x_scale="jac", max_nfev=30)
            iterations += int(sol.nfev)
            x = sol.x
            _, traj = trajectories(x)
            res = residual_of(predict(x, (traj[0][0], traj[1][0], traj[2][0])))
            new = np.maximum(np.sqrt(np.mean(res ** 2, axis=0)), self.noise)
            settled = np.max(np.abs(new / weights - 1.0)) < 0.05
            weights = new
            if settled:
                break
        J = jacobian(x)
        v = weighted(x)
        M_inv = np.linalg.pinv(J.T @ J)
        n = Y.shape[0]
        Jr, vr = J.reshape(n, len(outputs), -1), v.reshape(n, len(outputs))
        corr = coloured_bounds([Jr[:, c, :] for c in range(len(outputs))], [vr[:, c] for c in range(len(outputs))],
                               M_inv)
        sd_corr = np.sqrt(np.maximum(np.diag(corr), 0.0))
        # An IMU bias is a drift of the integrated gyro/accelerometer noise, a random walk the residuals'
        # autocorrelation (taken after the fit, which absorbs part of it) does not show in full: its
        # information limit is sigma^2 dt / T (the drift of a Wiener process observed over T).
        imu = next((s for s in self.vehicle.sensors if s.name == "imu"), None)
        T, dt_imu = float(tt[-1] - tt[0]), float(np.median(np.diff(tt)))
        for i, nm in enumerate(names):
            ch = {"b_p": "p_rad_s", "b_q": "q_rad_s", "b_r": "r_rad_s", "b_ax": "ax_m_s2", "b_ay": "ay_m_s2",
                  "b_az": "az_m_s2"}.get(nm)
            if ch is not None and imu is not None:
                sd_corr[i] = math.hypot(sd_corr[i], imu.noise.get(ch, 0.0) * math.sqrt(dt_imu / T))
        sd = np.sqrt(np.maximum(np.diag(M_inv), 0.0))
        correlation = M_inv / np.outer(np.where(sd > 0, sd, 1.0), np.where(sd > 0, sd, 1.0))
        return x, sd, sd_corr, res, iterations, correlation


def _gravity(h: np.ndarray, lat: float) -> np.ndarray:
    """Gravity plus centrifugal acceleration in NED [m/s^2] (WGS84 with J2, as JSBSim's Earth)."""
    from .reconstruction import GM, J2

    r = R_EQ + h
    g = GM / r ** 2 * (1.0 + 1.5 * J2 * (R_EQ / r) ** 2 * (1.0 - 3.0 * math.sin(lat) ** 2))
    cent = OMEGA_E ** 2 * r * math.cos(lat)
    return np.column_stack([cent * math.sin(lat), np.zeros_like(h), g - cent * math.cos(lat)])


def _initial_velocity(f: pd.DataFrame) -> tuple[float, float, float]:
    """Ground velocity at the start: GPS when recorded, else airspeed along the air-relative direction."""
    r = f.iloc[0]
    if all(c in f.columns for c in ("vn_m_s", "ve_m_s", "vd_m_s")):
        return float(r["vn_m_s"]), float(r["ve_m_s"]), float(r["vd_m_s"])
    V, al, be = r["tas_m_s"], r["alpha_rad"], r["beta_rad"]
    ub = np.array([V * math.cos(al) * math.cos(be), V * math.sin(be), V * math.sin(al) * math.cos(be)])
    phi, th, psi = r["phi_rad"], r["theta_rad"], r["psi_rad"]

    v = dcm_body_to_ned(np.array([phi]), np.array([th]), np.array([psi]))[0] @ ub
    return float(v[0]), float(v[1]), float(v[2])

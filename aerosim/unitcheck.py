"""Units checked by physics: the rigid-body kinematics tie the angles to the rates.

A range check cannot see an angle recorded in degrees while it stays inside ±π rad (θ of a few
degrees), nor a rate in deg/s below 10. The kinematics can: with every channel in radians,

    θ' = q cos φ − r sin φ,    φ' = p + (q sin φ + r cos φ) tan θ,    ψ' = (q sin φ + r cos φ) / cos θ,
    β' ≈ p sin α − r cos α + (a_y + g cos θ sin φ) / V,
    α ≈ θ − γ  (wings level),  γ = atan(−v_D / √(v_N² + v_E²))  or  asin(ḣ / V),

so an angle in degrees makes the left side 57.3 times the right one, a rate in deg/s 1/57.3 of
it. :func:`check_kinematic_units` regresses each left side on its right side where the flight
moves enough to tell (the channels smoothed alike by a Savitzky-Golay filter, which also gives
the derivatives) and refuses a factor nearer 57.3 or 1/57.3 than 1, naming the column. A set
of columns all in degrees is consistent with itself and is left to the range checks.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .errors import AerosimError

DEG = 180.0 / np.pi
#: |log(factor)| beyond this is a unit slip (halfway between 1 and 57.3 in log)
_LOG_LIMIT = 0.5 * np.log(DEG)
_MIN_CORRELATION = 0.8
#: The channels the relations read (the others are not smoothed).
_USED = ("p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad", "psi_rad", "alpha_rad", "beta_rad", "ay_m_s2",
         "tas_m_s", "h_m", "vn_m_s", "ve_m_s", "vd_m_s")


def _smooth(x: np.ndarray, window: int, deriv: int, dt: float) -> np.ndarray:
    from scipy.signal import savgol_filter

    return savgol_filter(x, window, 2, deriv=deriv, delta=dt, mode="interp")


def _factor(lhs: np.ndarray, rhs: np.ndarray, min_std: float) -> float | None:
    """Least-squares factor k of lhs ≈ k rhs + c, or None when the flight does not tell."""
    ok = np.isfinite(lhs) & np.isfinite(rhs)
    lhs, rhs = lhs[ok], rhs[ok]
    if lhs.size < 20 or np.std(rhs) < min_std and np.std(lhs) < min_std:
        return None
    if np.std(rhs) == 0 or np.std(lhs) == 0:
        return None
    r = float(np.corrcoef(lhs, rhs)[0, 1])
    if not np.isfinite(r) or abs(r) < _MIN_CORRELATION:
        return None
    return float(np.cov(lhs, rhs)[0, 1] / np.var(rhs, ddof=1))


def check_kinematic_units(frame: pd.DataFrame, source: str) -> list[dict]:
    """Refuse an angle or rate column whose unit the kinematics contradict; return what was checked.

    Each check returns {relation, factor} (factor None: not enough motion to tell).
    """
    cols = set(frame.columns)
    if "time_s" not in cols or len(frame) < 30:
        return []
    t = frame["time_s"].to_numpy(float)
    dt = float(np.median(np.diff(t)))
    if not dt > 0 or t[-1] - t[0] < 2.0:
        return []
    window = int(max(5, 2 * int(0.25 / dt) + 1))
    if window >= t.size:
        return []
    used = cols & set(_USED)
    get = {c: frame[c].to_numpy(float) for c in used}
    sm = {c: _smooth(v, window, 0, dt) for c, v in get.items()}
    zero = np.zeros(t.size)
    p, q, r = (sm.get(c, zero) for c in ("p_rad_s", "q_rad_s", "r_rad_s"))
    phi, theta = sm.get("phi_rad", zero), sm.get("theta_rad", zero)
    checks: list[dict] = []

    def judge(relation: str, lhs, rhs, angle: str, rates: str, min_std: float):
        k = _factor(lhs, rhs, min_std)
        checks.append({"relation": relation, "factor": k})
        if k is None or abs(np.log(abs(k))) <= _LOG_LIMIT or k < 0:
            return
        if k > 1:
            raise AerosimError(f"{source}: column {angle!r} holds degrees, not radians: its rate is {k:.3g} times "
                               f"{relation} (the kinematics say 1; 57.3 is a degree); convert it (aerosim import: "
                               f"unit = \"deg\")")
        raise AerosimError(f"{source}: column(s) {rates} hold deg/s, not rad/s: {relation} is {1 / k:.3g} times "
                           f"the rate of {angle!r} (the kinematics say 1; 57.3 is a degree); convert them "
                           f"(aerosim import: unit = \"deg/s\")")

    cph, sph = np.cos(phi), np.sin(phi)
    if {"theta_rad", "q_rad_s"} <= cols:
        judge("q cos(phi) - r sin(phi)", _smooth(get["theta_rad"], window, 1, dt), q * cph - r * sph, "theta_rad",
              "'q_rad_s' (and 'r_rad_s')", 0.01)
    if {"phi_rad", "p_rad_s"} <= cols and np.max(np.abs(theta)) < 1.3:
        judge("p + (q sin(phi) + r cos(phi)) tan(theta)", _smooth(get["phi_rad"], window, 1, dt),
              p + (q * sph + r * cph) * np.tan(theta), "phi_rad", "'p_rad_s'", 0.01)
    if {"psi_rad", "r_rad_s"} <= cols and np.max(np.abs(theta)) < 1.3:
        judge("(q sin(phi) + r cos(phi)) / cos(theta)", _smooth(get["psi_rad"], window, 1, dt),
              (q * sph + r * cph) / np.cos(theta), "psi_rad", "'r_rad_s'", 0.01)
    if {"beta_rad", "p_rad_s", "r_rad_s", "ay_m_s2", "alpha_rad", "tas_m_s"} <= cols:
        alpha, v = sm["alpha_rad"], np.maximum(sm["tas_m_s"], 1.0)
        judge("p sin(alpha) - r cos(alpha) + (a_y + g cos(theta) sin(phi)) / V",
              _smooth(get["beta_rad"], window, 1, dt),
              p * np.sin(alpha) - r * np.cos(alpha) + (sm["ay_m_s2"] + 9.80665 * np.cos(theta) * sph) / v,
              "beta_rad", "'p_rad_s' and 'r_rad_s'", 0.01)
    if {"alpha_rad", "theta_rad"} <= cols:
        gamma = None
        if {"vn_m_s", "ve_m_s", "vd_m_s"} <= cols:
            gamma = np.arctan2(-sm["vd_m_s"], np.hypot(sm["vn_m_s"], sm["ve_m_s"]))
        elif {"h_m", "tas_m_s"} <= cols:
            gamma = np.arcsin(np.clip(_smooth(get["h_m"], window, 1, dt) / np.maximum(sm["tas_m_s"], 1.0), -1, 1))
        if gamma is not None:
            level = np.abs(phi) < np.radians(15.0)
            if level.sum() > 20:
                # alpha moves with theta - gamma (the wind adds a level, not a factor): alpha's unit
                k = _factor(sm["alpha_rad"][level], (theta - gamma)[level], 0.01)
                checks.append({"relation": "theta - gamma", "factor": k})
                if k is not None and k > 0 and np.log(k) > _LOG_LIMIT:
                    raise AerosimError(f"{source}: column 'alpha_rad' holds degrees, not radians: it moves {k:.3g} "
                                       "times theta - gamma (the kinematics say about 1; 57.3 is a degree); "
                                       "convert it (aerosim import: unit = \"deg\")")
                if k is not None and k > 0 and np.log(k) < -_LOG_LIMIT:
                    raise AerosimError(f"{source}: column 'alpha_rad' moves {k:.3g} times theta - gamma (the "
                                       "kinematics say about 1): is theta_rad in degrees, or alpha_rad scaled?")
    return checks

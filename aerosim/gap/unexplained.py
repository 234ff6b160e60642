"""What no hypothesis explains: evidence in the data that something outside the candidate library
is at work, against an absolute floor set by the sensor noise of vehicle.toml.

When no candidate is significant the diagnosis would answer "none". It answers "unexplained"
instead when one of two checks finds more in the data than the sensor noise allows — each uses
only what a flight test gives (the measured channels, the base replay's residuals, the sensors'
1 sigma), not the share of the gap a candidate removes:

* **kinematic consistency of the rate gyros with the attitude**: over windows of
  :data:`KINEMATIC_WINDOW_S`, theta(t) - theta(t0) - integral(q cos(phi) - r sin(phi)) dt and
  phi(t) - phi(t0) - integral(p + (q sin(phi) + r cos(phi)) tan(theta)) dt (the Euler-angle
  kinematics), less a straight line (a gyro bias and an initial error), must be as large as the
  attitude's noise; the RMS over that 1 sigma above :data:`KINEMATIC_RATIO` in any window means a
  gyro or an attitude channel reads what the vehicle did not do (a clipped gyro, a structural
  vibration, a time skew).
* **high-frequency power in the replay residuals**: above :data:`HIGH_FREQUENCY_HZ` (beyond the
  rigid-body modes) a right model leaves only sensor noise in its residual. The mean power
  spectral density there (Welch, per replay window) over the white level of that channel's sensor
  noise above :data:`SPECTRAL_RATIO` points at an oscillation no rigid-body hypothesis can make
  (a structural mode seen by the IMU, a limit cycle), at the frequency of its peak.

The floors were set against four null flights of the synthetic world (DTFT1 with and without light
turbulence, DTFT2, the stall manoeuvre; :func:`test_gap_scenarios`), whose statistics stay below
1.2 and 1.6.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.signal import welch

from ..flightdata import FlightData
from ..vehicle import Vehicle

#: Window of the kinematic check [s]: long enough to integrate a rate error into an angle error,
#: short enough that a gyro bias is a straight line.
KINEMATIC_WINDOW_S = 4.0
#: The kinematic residual's RMS over the attitude noise beyond which a window is inconsistent
#: (about 1.0 in a consistent record; a chi-square with hundreds of samples hardly reaches 1.3).
KINEMATIC_RATIO = 2.0
#: Above this frequency [Hz] a residual should hold sensor noise only.
HIGH_FREQUENCY_HZ = 3.0
#: The residual's mean power there over its sensor's white-noise level beyond which it holds more.
SPECTRAL_RATIO = 3.0
#: Attitude beyond which the roll kinematics (tan theta) are not checked [rad].
_STEEP_THETA = np.radians(60.0)


def _noise(vehicle: Vehicle, channel: str) -> float:
    return max((s.noise.get(channel, 0.0) for s in vehicle.sensors), default=0.0)


def kinematic_inconsistency(flight: FlightData, vehicle: Vehicle, start: float, end: float,
                            window_s: float = KINEMATIC_WINDOW_S) -> list[dict]:
    """Per attitude angle and window: the RMS of the detrended kinematic residual over the angle's
    1 sigma (rows above :data:`KINEMATIC_RATIO` only, the worst first)."""
    f = flight.frame
    need = ("p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad")
    if any(c not in f.columns for c in need):
        return []
    x = f[(f["time_s"] >= start - 1e-9) & (f["time_s"] <= end + 1e-9)]
    t = x["time_s"].to_numpy()
    p, q, r, phi, theta = (x[c].to_numpy() for c in need)
    rates = {"theta_rad": q * np.cos(phi) - r * np.sin(phi),
             "phi_rad": p + (q * np.sin(phi) + r * np.cos(phi)) * np.tan(theta)}
    angles = {"theta_rad": theta, "phi_rad": phi}
    out = []
    for c, rate in rates.items():
        sigma = _noise(vehicle, c)
        if sigma <= 0:
            continue
        for a in np.arange(start, end - 0.5 * window_s + 1e-9, window_s):
            m = (t >= a - 1e-9) & (t < a + window_s - 1e-9)
            if m.sum() < 20 or (c == "phi_rad" and np.any(np.abs(theta[m]) > _STEEP_THETA)):
                continue
            tw, rw = t[m], rate[m]
            integral = np.concatenate([[0.0], np.cumsum(0.5 * (rw[1:] + rw[:-1]) * np.diff(tw))])
            e = angles[c][m] - angles[c][m][0] - integral
            A = np.column_stack([np.ones(tw.size), tw - a])
            e = e - A @ np.linalg.lstsq(A, e, rcond=None)[0]
            ratio = float(np.sqrt(np.mean(e ** 2)) / sigma)
            if ratio > KINEMATIC_RATIO:
                out.append({"check": "kinematics", "channel": c, "ratio": ratio,
                            "time_s": [float(tw[0]), float(tw[-1])],
                            "what": f"{c} disagrees with the integrated rate gyros over t = {tw[0]:.0f}-{tw[-1]:.0f} s "
                                    f"({ratio:.1f} x its noise; consistent data give about 1)"})
    return sorted(out, key=lambda d: -d["ratio"])


def residual_spectra(residuals: pd.DataFrame, vehicle: Vehicle) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per replay channel with a stated sensor noise: the frequencies [Hz] and the residual's power
    spectral density over the white level of that noise (Welch, 32-sample segments, per replay
    window, averaged). ``residuals``: :func:`.where.replay_residuals` (time_s, window, channel,
    residual)."""
    out = {}
    for c, g in residuals.groupby("channel", sort=False):
        sigma = _noise(vehicle, c)
        if sigma <= 0:
            continue
        spectra, fs, nper = [], None, None
        for _, gw in g.groupby("window"):
            x = gw["residual"].to_numpy() / sigma
            if x.size < 16 or not np.all(np.isfinite(x)):
                continue
            fs = 1.0 / float(np.median(np.diff(gw["time_s"])))
            nper = min(32, x.size) if nper is None else nper
            if x.size < nper:
                continue
            freq, psd = welch(x, fs=fs, nperseg=nper, detrend="linear")
            spectra.append(psd)
        if spectra and fs is not None:
            out[c] = (freq, np.mean(spectra, axis=0) / (2.0 / fs))   # white noise of unit variance: 2 / fs
    return out


def high_frequency_excess(residuals: pd.DataFrame, vehicle: Vehicle,
                          f_min: float = HIGH_FREQUENCY_HZ) -> list[dict]:
    """Per replay channel: the residual's mean power spectral density above ``f_min`` over the
    white level of its sensor noise (:func:`residual_spectra`; rows above :data:`SPECTRAL_RATIO`
    only, the worst first)."""
    out = []
    for c, (freq, level) in residual_spectra(residuals, vehicle).items():
        band = freq >= f_min
        if freq[-1] <= f_min or not band.any():
            continue
        ratio = float(np.mean(level[band]))
        if ratio > SPECTRAL_RATIO:
            peak = float(freq[band][np.argmax(level[band])])
            out.append({"check": "spectrum", "channel": c, "ratio": ratio, "peak_hz": peak,
                        "what": f"the {c} residual holds {ratio:.1f} x its sensor noise's power above "
                                f"{f_min:g} Hz, peaking at {peak:.1f} Hz: an oscillation no rigid-body "
                                f"hypothesis makes"})
    return sorted(out, key=lambda d: -d["ratio"])


def evidence(flight: FlightData, vehicle: Vehicle, residuals: pd.DataFrame, start: float, end: float) -> list[dict]:
    """Both checks' findings, the strongest first."""
    found = kinematic_inconsistency(flight, vehicle, start, end) + high_frequency_excess(residuals, vehicle)
    return sorted(found, key=lambda d: -d["ratio"])

"""Where the gap lies: residuals by time window and flight regime, against what noise explains.

Two kinds of residual are decomposed:

* the **replay residuals** per channel (simulated - measured, windowed replay of the base model);
  what they should be if the model were right: the sensor noise (vehicle.toml) and the spread the
  parameters' 1 sigma gives the replay (:meth:`GapReplay._parameter_sigma`);
* the **coefficient residuals** (step-1 reconstructed coefficients minus the model's, Eq. 31); what
  they should be: the reconstruction's own 1 sigma and the parameters' (Eq. 16 Jacobian x std).

Each is binned by time window and by regime — Mach, alpha, q-hat, delta_e, and the sign of
alpha-dot — and each bin gets its RMS, the ratio of that RMS to the explained level, its
*concentration* (its share of the squared residual over its share of the samples), a runs test
of the residual's signs (Wald-Wolfowitz: few runs = a systematic, not random, error) and a
Ljung-Box whiteness test. A bin is a gap region when its concentration is high and both tests
reject randomness; regions are ranked by concentration x RMS ratio and described by the flight
conditions of their samples ("C_m, Mach 0.95-1.05, alpha-dot < 0, t = 31-36 s").
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import chi2, norm

from ..aero import StructuredAeroModel
from ..catalog import COEFFICIENTS
from ..flightdata import FlightData
from ..ident.postflight import aero_states
from ..ident.reconstruction import Reconstruction
from ..params import ParameterSet
from ..vehicle import Vehicle

LABEL = {"alpha_rad": "α", "beta_rad": "β", "p_rad_s": "p", "q_rad_s": "q", "r_rad_s": "r", "phi_rad": "φ",
         "theta_rad": "θ", "psi_rad": "ψ", "ax_m_s2": "a_x", "ay_m_s2": "a_y", "az_m_s2": "a_z", "mach": "Mach",
         "CD": "C_D", "CS": "C_S", "CL": "C_L", "Cl": "C_l", "Cm": "C_m", "Cn": "C_n"}


def runs_test(x: np.ndarray) -> float:
    """Two-sided p-value of the Wald-Wolfowitz runs test on the signs of ``x`` about its median."""
    s = x - np.median(x)
    s = s[s != 0] > 0
    n1, n2 = int(s.sum()), int((~s).sum())
    if n1 < 2 or n2 < 2:
        return 1.0
    runs = 1 + int(np.count_nonzero(s[1:] != s[:-1]))
    n = n1 + n2
    mu = 2.0 * n1 * n2 / n + 1
    var = 2.0 * n1 * n2 * (2.0 * n1 * n2 - n) / (n ** 2 * (n - 1))
    return float(2 * norm.sf(abs(runs - mu) / np.sqrt(var))) if var > 0 else 1.0


def ljung_box(x: np.ndarray, lags: int = 10) -> float:
    """p-value of the Ljung-Box portmanteau test of whiteness."""
    x = x - x.mean()
    n = x.size
    den = float(np.dot(x, x))
    if n <= lags + 2 or den == 0:
        return 1.0
    rho = np.array([np.dot(x[k:], x[:-k]) / den for k in range(1, lags + 1)])
    q = n * (n + 2) * np.sum(rho ** 2 / (n - np.arange(1, lags + 1)))
    return float(chi2.sf(q, lags))


def coefficient_residuals(reconstruction: pd.DataFrame, flight: FlightData, vehicle: Vehicle,
                          params: ParameterSet, start: float, end: float) -> pd.DataFrame:
    """Reconstructed minus modelled coefficients with the flight conditions and explained 1 sigma."""
    state, y, sig, t = aero_states(Reconstruction(reconstruction, 0.0, 0), flight, vehicle, start, end)
    model = StructuredAeroModel(params)
    c = model.coefficients(state).as_array()
    std = params.std.ravel()
    names = [n for n, sd in zip(params.names(), std) if sd > 0]
    sds = std[std > 0]
    jac = model.jacobian(state, names)
    rec = reconstruction[(reconstruction["time_s"] >= start - 1e-9) & (reconstruction["time_s"] <= end + 1e-9)]
    out = {"time_s": t, "mach": state.mach, "alpha_rad": state.alpha, "beta_rad": state.beta, "q_hat": state.q_hat,
           "de_rad": state.de,
           "alphadot_hat": state.alphadot_hat, "tas_m_s": np.interp(t, rec["time_s"], rec["tas_m_s"])}
    for k, name in enumerate(COEFFICIENTS):
        J, cn = jac.of(name)
        sp = np.sqrt(np.sum((J * sds[[names.index(n) for n in cn]]) ** 2, axis=1)) if cn else np.zeros(t.size)
        out[name] = y[:, k] - c[:, k]
        out[f"model_{name}"] = c[:, k]
        out[f"explained_{name}"] = np.sqrt(sig[:, k] ** 2 + sp ** 2)
    return pd.DataFrame(out)


def replay_residuals(engine) -> pd.DataFrame:
    """The base replay's residuals (SI) per row, with the flight conditions and explained 1 sigma."""
    r = engine.vector(engine.base, scale=False)
    f = engine.part
    t = engine.row_time
    noise = np.array([engine.noise[c] for c in engine.row_channel])
    out = pd.DataFrame({"time_s": t, "window": engine.row_window, "channel": engine.row_channel, "residual": r,
                        "explained": np.sqrt(noise ** 2 + engine.sigma_parameters ** 2)})
    for col in ("mach", "alpha_rad"):
        out[col] = np.interp(t, f["time_s"], f[col])
    return out


def _bins(frame: pd.DataFrame, window_s: float) -> dict[str, pd.Series]:
    """Bin labels of each sample by time and by regime."""
    t0 = frame["time_s"].min()
    out = {"time": np.floor((frame["time_s"] - t0) / window_s).astype(int)}
    out["mach"] = np.floor(frame["mach"] / 0.05).astype(int)
    out["alpha"] = np.floor(np.degrees(frame["alpha_rad"]) / 1.0).astype(int)
    for col, key in (("q_hat", "q_hat"), ("de_rad", "de")):
        if col in frame:
            out[key] = pd.qcut(frame[col], 4, labels=False, duplicates="drop")
    if "alphadot_hat" in frame:
        out["alphadot"] = np.sign(frame["alphadot_hat"]).astype(int)
    return out


def _describe(signal: str, g: pd.DataFrame) -> str:
    m0, m1 = g["mach"].min(), g["mach"].max()
    a0, a1 = np.degrees(g["alpha_rad"].min()), np.degrees(g["alpha_rad"].max())
    t = np.sort(g["time_s"].to_numpy())
    parts = [LABEL.get(signal, signal), f"Mach {m0:.2f}-{m1:.2f}", f"α {a0:.1f}-{a1:.1f}°"]
    if "alphadot_hat" in g:
        neg = float(np.mean(g["alphadot_hat"] < 0))
        if neg >= 0.7:
            parts.append("α̇ < 0")
        elif neg <= 0.3:
            parts.append("α̇ > 0")
    # the time spans the samples cover (gaps > 0.5 s split them)
    cuts = np.flatnonzero(np.diff(t) > 0.5)
    spans = [(t[a], t[b]) for a, b in zip(np.r_[0, cuts + 1], np.r_[cuts, t.size - 1])]
    spans = [s for s in spans if s[1] - s[0] >= 0.2] or spans[:1]
    parts.append("t = " + ", ".join(f"{a:.0f}-{b:.0f} s" for a, b in spans[:3]) + (" ..." if len(spans) > 3 else ""))
    return ", ".join(parts)


def gap_regions(coef: pd.DataFrame, replay: pd.DataFrame, window_s: float = 2.0, top: int = 10,
                min_concentration: float = 1.5, p_level: float = 0.01) -> list[dict]:
    """The ranked gap regions over both kinds of residual."""
    rows = []
    signals = [(c, coef, coef[c].to_numpy(), coef[f"explained_{c}"].to_numpy()) for c in COEFFICIENTS]
    for ch, g in replay.groupby("channel", sort=False):
        g = g.reset_index(drop=True)
        signals.append((ch, g, g["residual"].to_numpy(), g["explained"].to_numpy()))
    for name, frame, r, expl in signals:
        total = float(np.sum(r ** 2))
        if total <= 0:
            continue
        for by, labels in _bins(frame, window_s).items():
            labels = np.asarray(labels)
            for lab in np.unique(labels[~pd.isna(labels)]):
                sel = labels == lab
                n = int(sel.sum())
                if n < 10:
                    continue
                x = r[sel]
                rms = float(np.sqrt(np.mean(x ** 2)))
                ratio = rms / max(float(np.sqrt(np.mean(expl[sel] ** 2))), 1e-12)
                conc = (float(np.sum(x ** 2)) / total) / (n / r.size)
                p_runs, p_white = runs_test(x), ljung_box(x)
                rows.append({"signal": name, "kind": "coefficient" if name in COEFFICIENTS else "replay",
                             "binned_by": by, "bin": int(lab), "n": n, "rms": rms, "ratio_to_explained": ratio,
                             "concentration": conc, "p_runs": p_runs, "p_whiteness": p_white,
                             "systematic": bool(p_runs < p_level and p_white < p_level),
                             "description": _describe(name, frame[sel])})
    table = pd.DataFrame(rows)
    if table.empty:
        return []
    table["rank_score"] = table["concentration"] * np.minimum(table["ratio_to_explained"], 100.0)
    hits = table[(table["concentration"] >= min_concentration) & table["systematic"]]
    hits = hits.sort_values("rank_score", ascending=False)
    out, seen = [], set()
    for _, h in hits.iterrows():
        key = (h["signal"], h["description"])
        if key in seen:
            continue
        seen.add(key)
        out.append({k: (v.item() if hasattr(v, "item") else v) for k, v in h.items()})
        if len(out) >= top:
            break
    return out


def residual_map(coef: pd.DataFrame, mach_step: float = 0.05, alpha_step_deg: float = 1.0) -> pd.DataFrame:
    """Mean coefficient residual over Mach x alpha, in units of its explained 1 sigma."""
    m = np.floor(coef["mach"] / mach_step) * mach_step
    a = np.floor(np.degrees(coef["alpha_rad"]) / alpha_step_deg) * alpha_step_deg
    rows = []
    for (mb, ab), g in coef.groupby([m, a]):
        row = {"mach": float(mb) + 0.5 * mach_step, "alpha_deg": float(ab) + 0.5 * alpha_step_deg, "n": len(g)}
        for c in COEFFICIENTS:
            row[c] = float(np.mean(g[c]) / max(np.sqrt(np.mean(g[f"explained_{c}"] ** 2)), 1e-12))
        rows.append(row)
    return pd.DataFrame(rows)

"""Figures (matplotlib, Agg backend) and machine-readable summaries.

Figures read from result objects and never recompute a model result of their own; every figure is
written atomically (rendered to memory, then written through :mod:`aerosim.fileio`).
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from .fileio import atomic_write_bytes


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: str | os.PathLike, dpi: int = 110) -> Path:
    """Render ``fig`` to PNG in memory, write it atomically, close it."""
    plt = _pyplot()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return atomic_write_bytes(path, buf.getvalue())


def _gain_panels(n: int, height: float, ncol: int = 4):
    """A figure of ``n`` panels against Mach, ``ncol`` to a row."""
    plt = _pyplot()
    nrow = int(np.ceil(n / ncol))
    return plt.subplots(nrow, ncol, figsize=(3.4 * ncol, height * nrow), sharex=True, squeeze=False)


def _finish_mach_panels(fig, axes, n_used: int, title: str):
    """Mach 1 marked, grid style, legend on the first panel, title; returns the figure."""
    for ax in axes.ravel()[:n_used]:
        ax.axvline(1.0, color="0.7", lw=0.6, ls=":")
    _finish_grid(axes, n_used, "Mach [-]")
    axes.ravel()[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return fig


def _finish_grid(axes, n_used: int, xlabel: str) -> None:
    """Grid and tick style on every used panel, unused panels hidden, x labels on the bottom row."""
    for ax in axes.ravel()[:n_used]:
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in axes.ravel()[n_used:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel, fontsize=8)


#: The derivatives a flight-test engineer looks at first, as (gain, label) pairs (paper Figs. 5-8).
MAIN_GAINS: tuple[tuple[str, str], ...] = (
    ("CD.F_uu", r"$C_{D0}=F^D_{uu}$"), ("CD.F_uw", r"$C_{D\alpha}=F^D_{uw}$"),
    ("CD.F_ww", r"$F^D_{ww}$"), ("CL.F_uu", r"$C_{L0}=F^L_{uu}$"),
    ("CL.F_uw", r"$C_{L\alpha}=F^L_{uw}$ [1/rad]"), ("CL.F_ww", r"$F^L_{ww}$"),
    ("Cm.F_uu", r"$C_{m0}=F^m_{uu}$"), ("Cm.F_uw", r"$C_{m\alpha}=F^m_{uw}$ [1/rad]"),
    ("Cm.G_uq", r"$C_{mq}=G^m_{uq}$"), ("CL.F_e1", r"$C_{L\delta_e}=F^L_{e1}$ [1/rad]"),
    ("Cm.F_e1", r"$C_{m\delta_e}=F^m_{e1}$ [1/rad]"), ("CS.F_uv", r"$C_{S\beta}=F^S_{uv}$ [1/rad]"),
    ("Cl.F_uv", r"$C_{l\beta}=F^l_{uv}$ [1/rad]"), ("Cn.F_uv", r"$C_{n\beta}=F^n_{uv}$ [1/rad]"),
    ("Cl.G_up", r"$C_{lp}=G^l_{up}$"), ("Cn.G_ur", r"$C_{nr}=G^n_{ur}$"),
)


def plot_characteristic_functions(mach: np.ndarray, curves: Sequence[tuple[str, np.ndarray, np.ndarray | None]],
                                  gains: Iterable[tuple[str, str]], gain_index: dict[str, int]):
    """Characteristic functions against Mach (the paper's Figs. 5-8), one panel per gain.

    Parameters
    ----------
    mach : (N,) Mach grid [-]
    curves : list of (label, values (N, G), 1-sigma (N, G) or None) — one line (and band) per set
    gains : (gain name, axis label) pairs to draw
    gain_index : gain name -> column of ``values``
    """
    gains = list(gains)
    fig, axes = _gain_panels(len(gains), 2.5)
    for ax, (gain, label) in zip(axes.ravel(), gains):
        k = gain_index[gain]
        for name, values, sigma in curves:
            line, = ax.plot(mach, values[:, k], label=name, lw=1.4)
            if sigma is not None:
                ax.fill_between(mach, values[:, k] - sigma[:, k], values[:, k] + sigma[:, k],
                                color=line.get_color(), alpha=0.2, lw=0)
        ax.set_title(label, fontsize=9)
    return _finish_mach_panels(fig, axes, len(gains), "Characteristic functions of the structured model (Eq. 16) vs Mach")


def plot_gain_uncertainty(mach: np.ndarray, curves: Sequence[tuple[str, np.ndarray, str]],
                          gains: Iterable[tuple[str, str]], gain_index: dict[str, int]):
    """1 sigma of gains against Mach, one panel per gain, one line per set (the paper's Fig. 13).

    ``curves`` holds (label, 1-sigma (N, G), line style).
    """
    gains = list(gains)
    fig, axes = _gain_panels(len(gains), 2.4)
    for ax, (gain, label) in zip(axes.ravel(), gains):
        k = gain_index[gain]
        for name, sigma, style in curves:
            ax.plot(mach, sigma[:, k], label=name, lw=1.3, ls=style)
        ax.set_title(f"σ of {label}", fontsize=9)
        ax.set_ylim(bottom=0)
    return _finish_mach_panels(fig, axes, len(gains), "1σ uncertainty of the main derivatives")


#: Panels of a time-history figure: (channel, label, factor to the plotted unit).
TIME_HISTORY_PANELS: tuple[tuple[str, str, float], ...] = (
    ("alpha_rad", r"$\alpha$ [deg]", 180 / np.pi), ("beta_rad", r"$\beta$ [deg]", 180 / np.pi),
    ("mach", "Mach [-]", 1.0),
    ("p_rad_s", "p [deg/s]", 180 / np.pi), ("q_rad_s", "q [deg/s]", 180 / np.pi),
    ("r_rad_s", "r [deg/s]", 180 / np.pi),
    ("phi_rad", r"$\phi$ [deg]", 180 / np.pi), ("theta_rad", r"$\theta$ [deg]", 180 / np.pi),
    ("h_m", "h [km]", 1e-3),
    ("de_rad", r"$\delta_e$ [deg]", 180 / np.pi), ("da_rad", r"$\delta_a$ [deg]", 180 / np.pi),
    ("dr_rad", r"$\delta_r$ [deg]", 180 / np.pi),
)


def plot_time_histories(series: Sequence[tuple[str, "object"]], title: str = "",
                        panels: Sequence[tuple[str, str, float]] = TIME_HISTORY_PANELS):
    """Time histories, one panel per channel, one line per series.

    ``series`` holds (label, pandas DataFrame with ``time_s`` and channels); a channel a series
    lacks is simply not drawn for it. The first series is drawn solid, the others dashed on top.
    """
    plt = _pyplot()
    ncol = 3
    nrow = int(np.ceil(len(panels) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.0 * ncol, 2.1 * nrow), sharex=True, squeeze=False)
    for ax, (ch, label, k) in zip(axes.ravel(), panels):
        for i, (name, frame) in enumerate(series):
            if ch in frame.columns:
                ax.plot(frame["time_s"], frame[ch] * k, lw=1.2 if i == 0 else 1.0,
                        ls="-" if i == 0 else "--", label=name)
        ax.set_ylabel(label, fontsize=8)
    _finish_grid(axes, len(panels), "time [s]")
    if len(series) > 1:
        axes.ravel()[0].legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return fig


def plot_database_fit(db, params, mach_values=(0.6, 0.95, 1.05, 1.3)):
    """Database against the fitted model: C_L, C_D, C_m vs alpha at a few Mach numbers (static):
    the database's own Mach numbers nearest to ``mach_values``."""
    from .aero import StructuredAeroModel

    plt = _pyplot()
    static = db.sweep("static").frame
    present = np.unique(static["mach"].to_numpy())
    if present.size:
        mach_values = list(dict.fromkeys(float(present[np.argmin(np.abs(present - M))]) for M in mach_values))
    model = StructuredAeroModel(params)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for M in mach_values:
        rows = static[np.isclose(static["mach"], M)]
        if rows.empty:
            continue
        from .aero import AeroState

        a = np.linspace(rows["alpha_rad"].min(), rows["alpha_rad"].max(), 60)
        c = model.coefficients(AeroState.from_mapping({"mach": np.full_like(a, M), "alpha": a}))
        for ax, name in zip(axes, ("CL", "CD", "Cm")):
            line, = ax.plot(np.degrees(a), getattr(c, name), lw=1.2, label=f"model M {M:g}")
            ax.plot(np.degrees(rows["alpha_rad"]), rows[name], "o", ms=3.5, color=line.get_color())
    for ax, name in zip(axes, ("$C_L$", "$C_D$", "$C_m$")):
        ax.set_xlabel(r"$\alpha$ [deg]", fontsize=8)
        ax.set_ylabel(name, fontsize=9)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    axes[0].legend(fontsize=7)
    fig.suptitle("Preflight fit: database (dots) and the structured model (lines)", fontsize=11)
    fig.tight_layout()
    return fig


def plot_reconstruction(result, vehicle, flight):
    """Step-1 coefficient histories (with 2 sigma) against the prior and the updated model."""
    from .aero import StructuredAeroModel
    from .ident.postflight import aero_states

    plt = _pyplot()
    t0 = min(w.t_start for w in result.windows.values())
    t1 = max(w.t_end for w in result.windows.values())
    state, y, sig, t = aero_states(result.reconstruction, flight, vehicle, t0, t1)
    before = StructuredAeroModel(result.prior).coefficients(state).as_array()
    after = StructuredAeroModel(result.params).coefficients(state).as_array()
    fig, axes = plt.subplots(2, 3, figsize=(13, 6), sharex=True)
    for k, (ax, name) in enumerate(zip(axes.ravel(), ("CD", "CS", "CL", "Cl", "Cm", "Cn"))):
        ax.fill_between(t, y[:, k] - 2 * sig[:, k], y[:, k] + 2 * sig[:, k], color="0.8", lw=0, label="step 1 ± 2σ")
        ax.plot(t, y[:, k], color="k", lw=0.8, label="step 1 (UKF + RTS)")
        ax.plot(t, before[:, k], lw=1.0, ls="--", label="preflight model")
        ax.plot(t, after[:, k], lw=1.0, label="updated model")
        for w in result.windows.values():
            ax.axvspan(w.t_start, w.t_end, color="C2", alpha=0.04)
        ax.set_ylabel(name, fontsize=9)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Postflight identification: reconstructed coefficients and models", fontsize=11)
    fig.tight_layout()
    return fig


def plot_output_error(result, truth=None):
    """Output-error estimates: the change from the start value in units of the corrected bound, with
    both bounds as error bars (thick: corrected for coloured residuals, thin: conventional), and the
    fit's Theil inequality coefficient per channel."""
    plt = _pyplot()
    n = len(result.names)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 0.32 * n + 2.0), gridspec_kw={"width_ratios": [3, 1]})
    scale = np.where(np.abs(result.start) > 0, np.abs(result.start), 1.0)
    y = np.arange(n)[::-1]
    rel = (result.estimate - result.start) / scale
    ident = np.array([nm in result.identified for nm in result.names])
    sd_conv = np.where(np.isfinite(result.std_conventional), result.std_conventional, 0.0)
    sd_corr = np.where(np.isfinite(result.std_corrected), result.std_corrected, 0.0)
    for mask, colour, label in ((ident, "C0", "identified"), (~ident, "0.6", "not identifiable (kept at joint fit)")):
        if mask.any():
            ax.errorbar(rel[mask], y[mask], xerr=2 * sd_conv[mask] / scale[mask], fmt="none",
                        ecolor=colour, elinewidth=0.8, capsize=2)
            ax.errorbar(rel[mask], y[mask], xerr=2 * sd_corr[mask] / scale[mask], fmt="o", color=colour,
                        elinewidth=2.5, label=label)
    if truth is not None:
        tv = np.array([truth.value(nm) for nm in result.names])
        ax.plot((tv - result.start) / scale, y, "k|", markersize=10, label="truth (synthetic world)")
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_yticks(y, result.names, fontsize=8)
    ax.set_xlabel("(estimate − start) / |start|   (bars: ±2σ, thick corrected, thin conventional)")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    chans = list(result.tic)
    ax2.barh(np.arange(len(chans))[::-1], [result.tic[c] for c in chans], color="C2")
    ax2.set_yticks(np.arange(len(chans))[::-1], chans, fontsize=8)
    ax2.set_xlabel("TIC of the fit")
    ax2.grid(alpha=0.3)
    fig.suptitle(f"Output error: {n} parameters, {len(result.identified)} identified, "
                 f"{result.replays} replays, {result.seconds:.1f} s")
    fig.tight_layout()
    return fig


def plot_compatibility(result, channels=("alpha_rad", "beta_rad", "tas_m_s", "h_m", "phi_rad", "theta_rad")):
    """Measured air data and attitude beside what the kinematics (IMU integrated, estimated errors
    applied) say the sensors should read, with the residual below each."""
    plt = _pyplot()
    chans = [c for c in channels if c in result.fit.columns]
    fig, axes = plt.subplots(2, len(chans), figsize=(3.2 * len(chans), 5.2), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1]}, squeeze=False)
    f = result.fit
    for j, c in enumerate(chans):
        k = 180 / np.pi if c.endswith("_rad") else 1.0
        unit = "deg" if c.endswith("_rad") else c.rsplit("_", 1)[-1] if c != "tas_m_s" else "m/s"
        axes[0, j].plot(f["time_s"], f[c] * k, lw=0.8, label="measured")
        axes[0, j].plot(f["time_s"], f[f"{c}_kinematic"] * k, lw=0.8, label="kinematic, errors estimated")
        axes[0, j].set_title(f"{c} [{unit}]", fontsize=9)
        axes[1, j].plot(f["time_s"], (f[c] - f[f"{c}_kinematic"]) * k, lw=0.6, color="C3")
        axes[1, j].set_xlabel("time [s]")
        for a in axes[:, j]:
            a.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    axes[1, 0].set_ylabel("residual")
    fig.suptitle("Data compatibility: the sensors against the kinematics", fontsize=11)
    fig.tight_layout()
    return fig

"""The library of candidate unmodelled effects: hypotheses, each with its augmentation of the chain.

A candidate is a *model of a hypothesis*, written from the physics a flight-test engineer would
suspect, not from how the synthetic world happens to implement its effects (the diagnosis never
sees :mod:`aerosim.world`). Each has parameters with a starting value, physical bounds and a
finite-difference step, and builds an :class:`~.engine.Augmentation` of the replay:

===================== ======================= ==============================================================
name                  acts on                 hypothesis (parameters)
===================== ======================= ==============================================================
unsteady_alphadot     aerodynamics            added dC/d(alphadot L/V) on C_L and C_m
unsteady_betadot      aerodynamics            added dC/d(betadot L/V) on C_S, C_l and C_n
wake_lag              aerodynamics            part of C_L, C_m follows a first-order lag of alpha,
                                              time constant ``lag_lengths`` L/V (Theodorsen/Wagner-like)
transonic_break       aerodynamics            a local change of the C_L and C_m slopes, Gaussian in Mach
flow_separation       aerodynamics            a separation point x, tau1 dx/dt + x = x0(alpha - tau2 alpha-dot),
                                              x0 = (1 - tanh(s (alpha - alpha*))) / 2; C_L, C_m, C_D change by
                                              (1 - x) times an amplitude (x C_L's alpha) — stall hysteresis
control_nonlinearity  aerodynamics            effective deflection s tanh(d/s) (``curvature`` = 1/s)
actuator_lag          actuation chain         effective deflection = first-order lag of the measured one, delayed
alpha_vane_bias_scale measurement chain       alpha vane = (1 + k) x alpha + b
beta_vane_bias_scale  measurement chain       beta vane = (1 + k) x beta + b
air_data_delay        measurement chain       the vanes (and Mach) lag the motion by a time delay
cg_offset             vehicle                 the CG is not where the mass properties say (body x, z)
mass_error            vehicle                 mass and inertias off by a ratio (all loads scale by 1/ratio)
wind_shear            environment             a horizontal wind changing linearly with altitude
wind_layer            environment             a wind layer peaked at one altitude (a jet): Bickley's
                                              U sech^2((h - h_core)/L), north and east peaks, the core
                                              within the altitudes the segment flew through
vertical_gust         environment             one 1-cosine vertical gust (amplitude, start, length)
external_event        event                   a body-axis force pulse (fx, fz, start, duration)
none                  —                       nothing is missing
===================== ======================= ==============================================================

The base parameters of the structured model are held while a candidate's are fitted (the
ranking compares hypotheses, not re-identifications); the winner is then re-identified with the
base: :func:`with_reidentification` fits it together with constant increments of the main
derivatives (:func:`derivative_corrections`) of the axes it acts on (``Candidate.axes``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pandas as pd
from scipy.signal import lfilter

from ..jsbsim.units import FT
from ..jsbsim.xmlwriter import ALPHA_LAG_LENGTHS, MACH_PEAK_CENTRE, MACH_PEAK_WIDTH
from ..vehicle import Vehicle
from .engine import Augmentation, coefficient_hook, compose

@dataclass(frozen=True)
class CandidateParameter:
    name: str
    start: float
    lower: float
    upper: float
    step: float
    unit: str


@dataclass
class Context:
    """What a candidate may look at to start its fit: the vehicle and the base residuals."""

    vehicle: Vehicle
    times: np.ndarray                 # residual rows: time
    channels: np.ndarray              # residual rows: channel
    residual: np.ndarray              # base residual (scaled)
    segment: tuple[float, float]
    mach_of_time: Callable[[np.ndarray], np.ndarray]
    reconstruction: pd.DataFrame | None = None
    envelope: dict = field(default_factory=dict)   # the ranges the parameter set was identified on
    earlier: dict = field(default_factory=dict)    # candidate -> its fold solutions from the round it fitted best

    def peak(self, channel: str, smooth_s: float = 0.5) -> tuple[float, float, float]:
        """Time of the largest smoothed |residual| of a channel, and the span above half of it."""
        sel = self.channels == channel
        t, r = self.times[sel], np.abs(self.residual[sel])
        order = np.argsort(t)
        t, r = t[order], r[order]
        grid = np.arange(self.segment[0], self.segment[1], 0.05)
        y = np.interp(grid, t, r)
        n = max(int(smooth_s / 0.05), 1)
        y = np.convolve(y, np.ones(n) / n, mode="same")
        k = int(np.argmax(y))
        below = y < 0.5 * y[k]  # the contiguous span around the peak above half of it
        lo = k - int(np.argmax(below[k::-1])) + 1 if below[:k + 1].any() else 0
        hi = k + int(np.argmax(below[k:])) - 1 if below[k:].any() else y.size - 1
        return float(grid[k]), float(grid[lo]), float(grid[hi])


@dataclass
class Candidate:
    """One hypothesis: name, what it acts on, parameters, and its augmentation builder."""

    name: str
    acts_on: str
    description: str
    parameters: tuple[CandidateParameter, ...]
    build: Callable[[np.ndarray, Vehicle], Augmentation | None]
    start: Callable[["Candidate", Context], np.ndarray] | None = None
    linear: tuple[str, ...] = ()      # amplitudes (the effect linear in them): fitted first, the shape
                                      # parameters held; polished to convergence once accepted
    sensor_channels: tuple[str, ...] = ()  # a sensor's error: the only channels it can change
    grid: Callable[["Candidate", Context], list[np.ndarray]] | None = None  # alternative starts
    axes: tuple[str, ...] = ("longitudinal", "lateral")  # whose derivatives absorb it while it is missing
    excited: Callable[["Candidate", Context], str | None] | None = None  # why the flight cannot show it
    contradicts: tuple[str, ...] = ()  # vehicle.toml [known] quantities it would change (mass, inertia, cg)
    bounds: Callable[["Candidate", Context], tuple[np.ndarray, np.ndarray]] | None = None  # the flight's own

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.parameters]

    def x0(self, ctx: Context) -> np.ndarray:
        return self.start(self, ctx) if self.start is not None else np.array([p.start for p in self.parameters])

    def starts(self, ctx: Context) -> list[np.ndarray]:
        """Starting points to try (the best after a fit of the amplitudes alone is kept)."""
        return self.grid(self, ctx) if self.grid is not None else [self.x0(ctx)]

    @property
    def linear_mask(self) -> np.ndarray:
        return np.array([p.name in self.linear for p in self.parameters])

    @property
    def lower(self) -> np.ndarray:
        return np.array([p.lower for p in self.parameters])

    @property
    def upper(self) -> np.ndarray:
        return np.array([p.upper for p in self.parameters])

    @property
    def steps(self) -> np.ndarray:
        return np.array([p.step for p in self.parameters])

    def augmentation(self, theta, vehicle: Vehicle) -> Augmentation | None:
        return self.build(np.asarray(theta, float), vehicle)


_UNSTEADY = {"alpha": ("adothat", ("CL", "Cm")), "beta": ("bdothat", ("CS", "Cl", "Cn"))}


def _unsteady(rate: str):
    """Added dC/d(alphadot L/V) on C_L, C_m (``rate="alpha"``), or dC/d(betadot L/V) on C_S, C_l, C_n."""

    state, coefficients = _UNSTEADY[rate]

    def build(theta, vehicle):
        return Augmentation(increments={(c, state): float(k) for c, k in zip(coefficients, theta)})

    return build


def _wake_lag(theta, vehicle):
    """Increments g_L (a_lag - alpha) and g_m (a_lag - alpha) of C_L and C_m, a_lag a first-order
    lag of alpha with time constant n L / V, evaluated by JSBSim in the step (the derived state
    ``alpha_lag`` and its run-time n)."""
    n_lengths, g_cl, g_cm = (float(x) for x in theta)
    return Augmentation(increments={("CL", "alpha_lag"): g_cl, ("Cm", "alpha_lag"): g_cm},
                        properties={ALPHA_LAG_LENGTHS: n_lengths})


def _transonic(theta, vehicle):
    """Increments a_L g and a_m g of C_L and C_m, g = alpha exp(-((M - M_c) / w)^2 / 2), evaluated by
    JSBSim in the step (the derived state ``mach_peak`` and its run-time centre and width)."""
    a_cm, a_cl, m0, width = (float(x) for x in theta)
    return Augmentation(increments={("CL", "mach_peak"): a_cl, ("Cm", "mach_peak"): a_cm},
                        properties={MACH_PEAK_CENTRE: m0, MACH_PEAK_WIDTH: width})


def _transonic_start(cand, ctx: Context):
    """Centre the break where the pitch-rate residual is largest inside Mach 0.85-1.15."""
    sel = ctx.channels == "q_rad_s"
    t, r = ctx.times[sel], ctx.residual[sel]
    m = ctx.mach_of_time(t)
    edges = np.arange(0.85, 1.151, 0.025)
    best, m0 = -1.0, 1.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        k = (m >= lo) & (m < hi)
        if k.sum() > 5:
            v = float(np.sqrt(np.mean(r[k] ** 2)))
            if v > best:
                best, m0 = v, 0.5 * (lo + hi)
    x = np.array([p.start for p in cand.parameters])
    x[2] = m0
    return x


class SeparationPoint:
    """The flow-separation hypothesis' internal state, stepped along a history of alpha.

    tau1 dx/dt + x = x0(alpha - tau2 alpha-dot), x0(a) = (1 - tanh(s (a - alpha*))) / 2, with the time
    constants in vehicle lengths travelled (L/V), tau2 >= 0 (Goman and Khrabrov's quasi-steady delay
    of the separation point: a lag, not a lead); x = 1 attached, 0 separated. It starts at its
    static value (a window's history before its start is unknown).
    """

    def __init__(self, alpha_star_deg, steepness_per_deg, tau1_lengths, tau2_lengths, length_m):
        self.a_star, self.steep = float(alpha_star_deg), float(steepness_per_deg)
        self.tau1, self.tau2, self.L = float(tau1_lengths), float(tau2_lengths), float(length_m)
        self.x = None

    def step(self, alpha: float, alphadot: float, v: float, dt: float) -> float:
        h = self.L / max(v, 1.0)
        a_eff = math.degrees(alpha - self.tau2 * alphadot * h)
        x0 = 0.5 * (1.0 - math.tanh(self.steep * (a_eff - self.a_star)))
        if self.x is None:
            self.x = x0
        else:
            tau = max(self.tau1 * h, 1e-4)
            self.x += (x0 - self.x) * dt / (tau + dt)
        return self.x


def separation_increments(theta, alpha: np.ndarray, alphadot_hat: np.ndarray, v: np.ndarray, t: np.ndarray,
                          length_m: float) -> np.ndarray:
    """(N, 3) increments of C_D, C_L, C_m of the flow-separation hypothesis along a history
    (alpha [rad], alpha-dot L/V, airspeed [m/s], time [s])."""
    a_star, steep, tau1, tau2, dcl, dcm, dcd = (float(x) for x in theta)
    sp = SeparationPoint(a_star, steep, tau1, tau2, length_m)
    out = np.zeros((alpha.size, 3))
    for k in range(alpha.size):
        dt = t[k] - t[k - 1] if k else 0.0
        sep = 1.0 - sp.step(alpha[k], alphadot_hat[k] * v[k] / length_m, v[k], dt)
        out[k] = dcd * sep, dcl * sep * alpha[k], dcm * sep
    return out


def _separation(theta, vehicle):
    a_star, steep, tau1, tau2, dcl, dcm, dcd = (float(x) for x in theta)

    def make():
        sp = SeparationPoint(a_star, steep, tau1, tau2, vehicle.length_m)

        def delta(s, dt):
            sep = 1.0 - sp.step(s["alpha"], s["adot"], s["vt_m_s"], dt)
            return dcd * sep, 0.0, dcl * sep * s["alpha"], 0.0, dcm * sep, 0.0
        return delta

    return Augmentation(hook=coefficient_hook(vehicle, make, ("adot",)))


def _separation_excited(cand, ctx: Context) -> str | None:
    """A break point can only be located where the flight flew through a range of alpha above its
    median: with less than 2 deg between the median and the 95th percentile it is not excited."""
    r = ctx.reconstruction
    if r is None or "alpha_rad" not in r:
        return None
    sel = (r["time_s"] >= ctx.segment[0]) & (r["time_s"] <= ctx.segment[1])
    a = np.degrees(r.loc[sel, "alpha_rad"].to_numpy())
    p50, p95 = np.percentile(a, [50, 95])
    if p95 - p50 < 2.0:
        return f"not excited: alpha spans {p50:.1f}-{p95:.1f} deg above its median (< 2 deg) — no break point to locate"
    return None


def _separation_grid(cand, ctx: Context):
    """Break points over the upper half of the alpha the flight flew (and a little beyond)."""
    r = ctx.reconstruction
    if r is None or "alpha_rad" not in r:
        return [np.array([p.start for p in cand.parameters])]
    sel = (r["time_s"] >= ctx.segment[0]) & (r["time_s"] <= ctx.segment[1])
    a = np.degrees(r.loc[sel, "alpha_rad"].to_numpy())
    lo, hi = np.percentile(a, 50), np.max(a) + 1.0
    return [np.array([a_star, 0.3, 10.0, 3.0, -0.1, 0.0, 0.005]) for a_star in np.linspace(lo, hi, 5)]


def _surface_transform(fn):
    def surfaces(frame: pd.DataFrame) -> pd.DataFrame:
        t = frame["time_s"].to_numpy()
        for c in frame.columns.drop("time_s"):
            frame[c] = fn(t, frame[c].to_numpy())
        return frame
    return surfaces


def _control_nonlinearity(theta, vehicle):
    k = theta[0] / math.radians(1.0)  # curvature in 1/rad
    if k < 1e-6:
        return Augmentation(surfaces=lambda f: f)
    return Augmentation(surfaces=_surface_transform(lambda t, d: np.tanh(k * d) / k))


def _actuator_lag(theta, vehicle):
    delay, tau = theta

    def fn(t, d):
        dt = float(np.median(np.diff(t)))
        y = np.interp(t - delay, t, d)
        if tau > 1e-4:
            a = dt / (tau + dt)
            y = lfilter([a], [1.0, a - 1.0], y, zi=[y[0] * (1 - a)])[0]
        return y

    return Augmentation(surfaces=_surface_transform(fn))


def _vane(channel: str):
    """Vane reading = (1 + k) x flow angle + b, for one vane."""
    def build(theta, vehicle):
        k, b = float(theta[0]), math.radians(float(theta[1]))

        def outputs(frame):
            if channel in frame:
                frame[channel] = frame[channel] * (1.0 + k) + b
            return frame

        return Augmentation(outputs=outputs)
    return build


def _air_data_delay(theta, vehicle):
    delay = float(theta[0])

    def outputs(frame):
        t = np.asarray(frame["time_s"])
        for c in ("alpha_rad", "beta_rad", "mach"):
            if c in frame:
                y = np.asarray(frame[c])
                ok = np.isfinite(y)
                if ok.sum() > 2:
                    frame[c] = np.where(ok, np.interp(t - delay, t[ok], y[ok]), np.nan)
        return frame

    return Augmentation(outputs=outputs)


def _cg_offset(theta, vehicle):
    """The moments about the true CG: M + (r_nominal - r_true) x F with r_true - r_nominal = (dx, 0, dz)
    (body x forward, z down): increments of C_l, C_m, C_n linear in the body-axis force coefficients
    (the derived states ``cx, cy, cz``), evaluated by JSBSim in the step; all moments over the
    vehicle length, as the model's (Eq. 9)."""
    dx, dz = (float(x) for x in theta)
    L = vehicle.length_m
    return Augmentation(increments={("Cl", "cy"): dz / L, ("Cm", "cz"): dx / L, ("Cm", "cx"): -dz / L,
                                    ("Cn", "cy"): -dx / L})


def _mass_error(theta, vehicle):
    f = 1.0 / float(theta[0]) - 1.0

    def make():
        def delta(s, dt):
            return f * s["CD"], f * s["CS"], f * s["CL"], f * s["Cl"], f * s["Cm"], f * s["Cn"]
        return delta

    return Augmentation(hook=coefficient_hook(vehicle, make, ("CD", "CS", "CL", "Cl", "Cm", "Cn")))


def _wind_shear(theta, vehicle):
    gn, ge = theta  # m/s per km of altitude

    def factory(t0):
        h0 = [None]

        def hook(ctx):
            if ctx.k == 0:
                return
            h = ctx.get("position/h-sl-meters")
            if h0[0] is None:
                h0[0] = h
            dh = (h - h0[0]) / 1000.0
            ctx.set("atmosphere/wind-north-fps", gn * dh / FT)
            ctx.set("atmosphere/wind-east-fps", ge * dh / FT)
        return hook

    return Augmentation(hook=factory)


def _wind_start(cand, ctx: Context):
    """The step-1 reconstruction's wind gradient (its g_n, g_e states, or the slope of its wind
    against altitude), in m/s per km."""
    r = ctx.reconstruction
    if r is None or "h_m" not in r:
        return np.zeros(2)
    sel = (r["time_s"] >= ctx.segment[0]) & (r["time_s"] <= ctx.segment[1])
    if "g_n" in r:
        return 1000.0 * np.array([float(np.mean(r.loc[sel, c])) for c in ("g_n", "g_e")])
    h = r.loc[sel, "h_m"].to_numpy() / 1000.0
    if "w_n" not in r or np.ptp(h) < 0.2:
        return np.zeros(2)
    return np.array([np.polyfit(h, r.loc[sel, c].to_numpy(), 1)[0] for c in ("w_n", "w_e")])


def wind_layer_speed(h_m, core_m: float, half_width_m: float):
    """The wind layer's profile per unit peak, sech^2((h - h_core)/L) (Bickley's jet): 1 at the core,
    0.42 at one half-width, its gradient changing sign through the core."""
    return 1.0 / np.cosh(np.clip((np.asarray(h_m, float) - core_m) / max(half_width_m, 1.0), -300.0, 300.0)) ** 2


def _wind_layer(theta, vehicle):
    un, ue, core, width = theta

    def factory(t0):
        w0 = [None]

        def hook(ctx):
            if ctx.k == 0:
                return
            s = float(wind_layer_speed(ctx.get("position/h-sl-meters"), core, width))
            if w0[0] is None:  # the window starts from the reconstruction's air-relative state
                w0[0] = s
            ctx.set("atmosphere/wind-north-fps", un * (s - w0[0]) / FT)
            ctx.set("atmosphere/wind-east-fps", ue * (s - w0[0]) / FT)
        return hook

    return Augmentation(hook=factory)


def _flown_altitudes(ctx: Context) -> tuple[float, float] | None:
    r = ctx.reconstruction
    if r is None or "h_m" not in r:
        return None
    sel = (r["time_s"] >= ctx.segment[0]) & (r["time_s"] <= ctx.segment[1])
    h = r.loc[sel, "h_m"].to_numpy()
    return (float(np.min(h)), float(np.max(h))) if h.size else None


def _wind_layer_grid(cand, ctx: Context):
    """Cores at five altitudes across the segment's (from the reconstruction), two half-widths."""
    flown = _flown_altitudes(ctx)
    if flown is None:
        return [cand.x0(ctx)]
    return [np.array([0.0, 0.0, c, w]) for c in np.linspace(*flown, 5) for w in (1000.0, 2500.0)]


def _wind_layer_bounds(cand, ctx: Context):
    """The core within the altitudes the segment flew through: a layer whose core the flight does
    not cross is a shear curving with altitude, which the hypothesis does not claim."""
    lower, upper = cand.lower.copy(), cand.upper.copy()
    flown = _flown_altitudes(ctx)
    if flown is not None and flown[1] > flown[0]:
        j = cand.names.index("core_altitude_m")
        lower[j], upper[j] = flown
    return lower, upper


def _start_within_segment(cand, ctx: Context):
    """An event's start time within the segment (from a second before it)."""
    lower, upper = cand.lower.copy(), cand.upper.copy()
    j = cand.names.index("start_s")
    lower[j], upper[j] = ctx.segment[0] - 1.0, ctx.segment[1]
    return lower, upper


def _gust(theta, vehicle):
    amp, t0, length = theta
    length = max(length, 0.05)

    def factory(start):
        def hook(ctx):
            if ctx.k == 0:  # the initial state is the reconstruction's, gust included
                return
            t = ctx.t + start
            x = (t - t0) / length
            w = 0.5 * amp * (1.0 - math.cos(2.0 * math.pi * x)) if 0.0 <= x <= 1.0 else 0.0
            ctx.set("atmosphere/gust-down-fps", w / FT)
        return hook

    return Augmentation(hook=factory, windows=lambda a, b: a < t0 + length and b > t0)


def _gust_start(cand, ctx: Context):
    t_peak, lo, hi = ctx.peak("alpha_rad")
    length = float(np.clip(hi - lo, 0.5, 3.0))
    return np.array([0.0, max(t_peak - 0.5 * length, ctx.segment[0]), length])


def _gust_grid(cand, ctx: Context):
    """Starts every 0.5 s over the whole segment, two lengths: the gust may be anywhere."""
    starts = np.arange(ctx.segment[0], ctx.segment[1] - 0.5, 0.5)
    return [np.array([0.0, t0, length]) for t0 in starts for length in (1.0, 2.0)]


def _wake_grid(cand, ctx: Context):
    return [np.array([n, 0.0, 0.0]) for n in (1.0, 3.0, 8.0)]


def _event(theta, vehicle):
    fx, fz, t0, duration = theta
    ramp = 0.1

    def external(a, b):
        if not (a < t0 + duration + 2 * ramp and b > t0):
            return None
        t = np.array([t0, t0 + ramp, t0 + ramp + duration, t0 + 2 * ramp + duration]) - a
        grid = np.concatenate([[min(t[0], 0.0) - 1.0], t, [max(t[-1], b - a) + 1.0]])
        shape = np.array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0])
        return pd.DataFrame({"time_s": grid, "fx_n": fx * shape, "fz_n": fz * shape})

    return Augmentation(external=external, windows=lambda a, b: a < t0 + duration + 0.2 and b > t0)


def _event_start(cand, ctx: Context):
    t_peak, lo, hi = ctx.peak("ax_m_s2", smooth_s=0.3)
    return np.array([0.0, 0.0, lo, float(np.clip(hi - lo, 0.3, 4.0))])


#: The coefficients of each axis.
AXES = {"longitudinal": {"CD", "CL", "Cm"}, "lateral": {"CS", "Cl", "Cn"}}

_LATERAL = (("dCS_dbeta", 0.3, 0.02), ("dCl_dbeta", 0.1, 0.002), ("dCn_dbeta", 0.1, 0.002),
            ("dCl_dp_hat", 2.0, 0.05), ("dCn_dr_hat", 2.0, 0.05), ("dCl_dda", 0.2, 0.005), ("dCn_ddr", 0.2, 0.005))
_LONGITUDINAL = (("dCL0", 0.05, 0.01), ("dCL_dalpha", 0.5, 0.05), ("dCm0", 0.01, 0.001), ("dCm_dalpha", 0.1, 0.01),
                 ("dCm_dq_hat", 2.0, 0.2), ("dCm_dde", 0.1, 0.01))


#: Each correction as the (coefficient, state) of its run-time increment (rates as p L/V etc., Eq. 10).
_CORRECTION_KEYS = {"dCS_dbeta": ("CS", "beta"), "dCl_dbeta": ("Cl", "beta"), "dCn_dbeta": ("Cn", "beta"),
                    "dCl_dp_hat": ("Cl", "phat"), "dCn_dr_hat": ("Cn", "rhat"), "dCl_dda": ("Cl", "da"),
                    "dCn_ddr": ("Cn", "dr"), "dCL0": ("CL", "one"), "dCL_dalpha": ("CL", "alpha"),
                    "dCm0": ("Cm", "one"), "dCm_dalpha": ("Cm", "alpha"), "dCm_dq_hat": ("Cm", "qhat"),
                    "dCm_dde": ("Cm", "de")}


#: Every (coefficient, state) increment the library's hypotheses evaluated by JSBSim set (derivative
#: corrections, alpha-dot and beta-dot terms, the wake lag, the transonic break, the CG offset): what the diagnosis's
#: aircraft is built with (:class:`~.engine.GapReplay`).
LINEAR_INCREMENTS = (tuple(_CORRECTION_KEYS.values()) + tuple((c, st) for st, cs in _UNSTEADY.values() for c in cs)
                     + (("CL", "mach_peak"), ("Cm", "mach_peak"), ("Cl", "cy"), ("Cm", "cx"), ("Cm", "cz"), ("Cn", "cy"),
                        ("CL", "alpha_lag"), ("Cm", "alpha_lag"), ("CL", "alpha_above"), ("CL", "alpha_above2"),
                        ("Cm", "alpha_above"), ("Cm", "alpha_above2"), ("CD", "alpha_above")))


def derivative_corrections(params, vehicle: Vehicle, axes: tuple[str, ...] | None = None) -> Candidate | None:
    """Linear corrections of the classical derivatives, as constant increments.

    ``axes=None``: the axes the flight did not identify. Parameters the postflight update left at
    their preflight values are the first suspects of a gap; they are refitted as part of the base
    model before any unmodelled effect is considered, so that a parameter error is not taken for an
    effect. Returns None when every axis had identified parameters.

    ``axes=("longitudinal", "lateral")`` or one of them: those axes — the re-identification of the
    base model once an effect acting on them has joined it (the identified derivatives absorbed the
    effect while it was missing).
    """
    if axes is None:
        identified = {params.catalog[params.index(n)[0]].coefficient for n in params.free_names}
        axes = tuple(a for a, coeffs in AXES.items() if not identified & coeffs)
    unknown = set(axes) - set(AXES)
    if unknown:
        raise ValueError(f"unknown axes {sorted(unknown)}; axes are {', '.join(AXES)}")
    groups = [g for a, g in (("lateral", _LATERAL), ("longitudinal", _LONGITUDINAL)) if a in axes]
    if not groups:
        return None
    spec = [item for g in groups for item in g]
    names = [n for n, _, _ in spec]
    keys = [_CORRECTION_KEYS[n] for n in names]

    def build(theta, v):
        return Augmentation(increments={k: float(x) for k, x in zip(keys, theta)})

    params_ = tuple(_p(n, 0.0, -bound, bound, step, "1/rad" if "dbeta" in n or "dalpha" in n or "dd" in n else "1")
                    for n, bound, step in spec)
    return Candidate("derivative_corrections", "base model",
                     f"constant increments of the {' and '.join(axes)} derivatives", params_, build)


def with_reidentification(effect: Candidate, theta: np.ndarray, corrections: Candidate) -> Candidate:
    """The effect and the base model's derivative corrections as one hypothesis, to be fitted
    together (the re-identification), starting from the effect's own fit and no correction."""
    n = len(effect.parameters)
    x0 = np.concatenate([np.asarray(theta, float), [p.start for p in corrections.parameters]])
    clash = set(effect.names) & set(corrections.names)
    if clash:
        raise ValueError(f"parameter names shared by {effect.name} and the corrections: {sorted(clash)}")

    def build(th, v):
        augs = [a for a in (effect.augmentation(th[:n], v), corrections.augmentation(th[n:], v)) if a is not None]
        return compose(augs)

    def bounds(c, ctx):
        lo, hi = effect.bounds(effect, ctx)
        return np.concatenate([lo, corrections.lower]), np.concatenate([hi, corrections.upper])

    return Candidate(f"{effect.name}+reidentified", effect.acts_on,
                     f"{effect.description}, with the base derivatives refitted", effect.parameters
                     + corrections.parameters, build, start=lambda c, ctx: x0.copy(), axes=effect.axes,
                     bounds=bounds if effect.bounds is not None else None)


def _event_grid(cand, ctx: Context):
    _, lo, hi = ctx.peak("ax_m_s2", smooth_s=0.3)
    return [np.array([0.0, 0.0, max(lo - dt, ctx.segment[0]), d]) for dt in (0.0, 0.3, 0.6) for d in (0.5, 1.0, 2.0)]


def _none(theta, vehicle):
    return None


def _p(name, start, lower, upper, step, unit):
    return CandidateParameter(name, float(start), float(lower), float(upper), float(step), unit)


CANDIDATES: dict[str, Candidate] = {c.name: c for c in (
    Candidate("unsteady_alphadot", "aerodynamics", "alpha-dot terms of C_L and C_m beyond the model's",
              (_p("dCL_dalphadot_hat", 0, -40, 40, 2.0, "1"), _p("dCm_dalphadot_hat", 0, -40, 40, 1.0, "1")),
              _unsteady("alpha"), linear=("dCL_dalphadot_hat", "dCm_dalphadot_hat"), axes=("longitudinal",)),
    Candidate("unsteady_betadot", "aerodynamics", "beta-dot terms of C_S, C_l and C_n beyond the model's",
              (_p("dCS_dbetadot_hat", 0, -3, 3, 0.2, "1"), _p("dCl_dbetadot_hat", 0, -0.5, 0.5, 0.02, "1"),
               _p("dCn_dbetadot_hat", 0, -1, 1, 0.05, "1")), _unsteady("beta"),
              linear=("dCS_dbetadot_hat", "dCl_dbetadot_hat", "dCn_dbetadot_hat"), axes=("lateral",)),
    Candidate("wake_lag", "aerodynamics", "part of C_L and C_m follows a first-order lag of alpha",
              (_p("lag_lengths", 3.0, 0.3, 10.0, 0.5, "L/V"), _p("dCL_dalpha_lagged", 0, -6, 6, 0.3, "1/rad"),
               _p("dCm_dalpha_lagged", 0, -3, 3, 0.1, "1/rad")), _wake_lag,
              linear=("dCL_dalpha_lagged", "dCm_dalpha_lagged"), grid=_wake_grid, axes=("longitudinal",)),
    Candidate("transonic_break", "aerodynamics", "a local change of the C_L and C_m slopes near Mach 1",
              (_p("dCm_dalpha_peak", 0, -3, 3, 0.1, "1/rad"), _p("dCL_dalpha_peak", 0, -8, 8, 0.3, "1/rad"),
               _p("mach_center", 1.0, 0.85, 1.2, 0.01, "-"), _p("mach_width", 0.04, 0.015, 0.08, 0.005, "-")),
              _transonic, _transonic_start, linear=("dCm_dalpha_peak", "dCL_dalpha_peak"), axes=("longitudinal",)),
    Candidate("flow_separation", "aerodynamics", "flow separation with a separation-point state (stall hysteresis)",
              (_p("alpha_star_deg", 12.0, 3.0, 30.0, 0.25, "deg"), _p("steepness_per_deg", 0.3, 0.05, 2.0, 0.02, "1/deg"),
               _p("tau1_lengths", 10.0, 0.5, 80.0, 1.0, "L/V"), _p("tau2_lengths", 3.0, 0.0, 30.0, 0.5, "L/V"),
               # separated flow loses lift and adds drag (physical bounds); the pitch break has either sign
               _p("dCL_separated", -0.1, -10.0, 0.0, 0.1, "1/rad"), _p("dCm_separated", 0.0, -0.3, 0.3, 0.002, "1"),
               _p("dCD_separated", 0.005, 0.0, 0.5, 0.005, "1")), _separation,
              linear=("dCL_separated", "dCm_separated", "dCD_separated"), grid=_separation_grid,
              axes=("longitudinal",), excited=_separation_excited),
    Candidate("control_nonlinearity", "aerodynamics", "effectiveness saturating with deflection, s tanh(d/s)",
              (_p("curvature_per_deg", 0.02, 0.0, 1.0, 0.01, "1/deg"),), _control_nonlinearity),
    Candidate("actuator_lag", "actuation chain", "the effective deflection lags the measured one",
              (_p("delay_s", 0.02, 0.0, 0.25, 0.01, "s"), _p("tau_s", 0.02, 0.0, 0.2, 0.01, "s")), _actuator_lag),
    Candidate("alpha_vane_bias_scale", "measurement chain", "alpha vane bias and scale factor (upwash)",
              (_p("alpha_scale_error", 0, -0.3, 0.3, 0.01, "1"), _p("alpha_bias_deg", 0, -3, 3, 0.1, "deg")),
              _vane("alpha_rad"), sensor_channels=("alpha_rad",), axes=("longitudinal",)),
    Candidate("beta_vane_bias_scale", "measurement chain", "beta vane bias and scale factor (sidewash)",
              (_p("beta_scale_error", 0, -0.3, 0.3, 0.01, "1"), _p("beta_bias_deg", 0, -3, 3, 0.1, "deg")),
              _vane("beta_rad"), sensor_channels=("beta_rad",), axes=("lateral",)),
    Candidate("air_data_delay", "measurement chain", "the air data lag the motion by a time delay",
              (_p("delay_s", 0.02, 0.0, 0.4, 0.01, "s"),), _air_data_delay,
              sensor_channels=("alpha_rad", "beta_rad", "mach")),
    Candidate("cg_offset", "vehicle", "the CG is not where the mass properties say",
              (_p("dx_m", 0, -0.6, 0.6, 0.02, "m"), _p("dz_m", 0, -0.3, 0.3, 0.02, "m")), _cg_offset,
              linear=("dx_m", "dz_m"), contradicts=("cg",)),
    Candidate("mass_error", "vehicle", "mass and inertias off by a ratio",
              (_p("mass_ratio", 1.0, 0.7, 1.4, 0.01, "1"),), _mass_error, contradicts=("mass", "inertia")),
    Candidate("wind_shear", "environment", "a horizontal wind changing linearly with altitude",
              (_p("north_m_s_per_km", 0, -20, 20, 0.5, "m/s/km"), _p("east_m_s_per_km", 0, -20, 20, 0.5, "m/s/km")),
              _wind_shear, _wind_start),
    Candidate("wind_layer", "environment", "a wind layer peaked at one altitude (a jet)",
              (_p("north_peak_m_s", 0, -60, 60, 1.0, "m/s"), _p("east_peak_m_s", 0, -60, 60, 1.0, "m/s"),
               _p("core_altitude_m", 15000.0, 0.0, 50000.0, 100.0, "m"),
               _p("half_width_m", 1500.0, 300.0, 8000.0, 100.0, "m")),
              _wind_layer, linear=("north_peak_m_s", "east_peak_m_s"), grid=_wind_layer_grid,
              bounds=_wind_layer_bounds),
    Candidate("vertical_gust", "environment", "one 1-cosine vertical gust",
              (_p("amplitude_m_s", 0, -30, 30, 0.5, "m/s"), _p("start_s", 0, -1e9, 1e9, 0.05, "s"),
               _p("length_s", 1.0, 0.2, 5.0, 0.1, "s")), _gust, _gust_start, linear=("amplitude_m_s",),
              grid=_gust_grid, axes=("longitudinal",), bounds=_start_within_segment),
    Candidate("external_event", "event", "a body-axis force pulse",
              (_p("fx_n", 0, -1e5, 1e5, 200.0, "N"), _p("fz_n", 0, -1e5, 1e5, 200.0, "N"),
               _p("start_s", 0, -1e9, 1e9, 0.05, "s"), _p("duration_s", 1.0, 0.1, 6.0, 0.05, "s")),
              _event, _event_start, linear=("fx_n", "fz_n"), grid=_event_grid, axes=("longitudinal",),
              bounds=_start_within_segment),
)}

def _model_error(axis: str) -> Candidate:
    from dataclasses import replace

    base = derivative_corrections(None, None, axes=(axis,))
    return replace(base, name=f"model_error_{axis}", acts_on="base model",
                   description=f"no effect is missing: the base model's {axis} derivatives are off "
                               "(constant corrections)", axes=(axis,))


#: "The model is wrong here" as answers of their own (issue 22): constant corrections of one axis's
#: derivatives, fitted and scored like any effect. A parameter set carries at their preflight value
#: the parameters its flight could not identify, and those are off on a real vehicle; an effect is
#: named only where it explains the held-out data better than such corrections do.
def _beyond_envelope(theta, v):
    cl1, cl2, cm1, cm2, cd1 = theta
    return Augmentation(increments={("CL", "alpha_above"): cl1, ("CL", "alpha_above2"): cl2,
                                    ("Cm", "alpha_above"): cm1, ("Cm", "alpha_above2"): cm2,
                                    ("CD", "alpha_above"): cd1})


def _beyond_envelope_excited(cand, ctx: Context) -> str | None:
    """Only a flight that flies above the identified alpha range (by the envelope's margin) shows
    how the base model extrapolates there."""
    from ..envelope import MARGIN, TAIL

    r, edge = ctx.reconstruction, ctx.envelope.get("alpha_deg")
    if edge is None:
        return "not excited: the parameter set records no identified alpha range"
    if r is None or "alpha_rad" not in r:
        return None
    sel = (r["time_s"] >= ctx.segment[0]) & (r["time_s"] <= ctx.segment[1])
    top = float(np.quantile(np.degrees(r.loc[sel, "alpha_rad"].to_numpy()), 1.0 - TAIL))   # as the envelope's
    if top - edge[1] <= MARGIN["alpha_deg"]:
        return (f"not excited: alpha stays within {MARGIN['alpha_deg']:g} deg of the identified range "
                f"(up to {top:.1f} deg, identified to {edge[1]:.1f} deg)")
    return None


#: The base model extrapolated above the alpha range its parameters were identified on (issue 22:
#: "base-model error outside the identified envelope"): the structured model's alpha polynomials
#: carry the identified slopes beyond where they were seen, and a real vehicle's lift, drag and
#: pitching moment bend there. Increments linear and quadratic in alpha - alpha_max (C_L, C_m; C_D
#: linear), zero inside the identified range; alpha_max is the parameter file's own (the replay sets it).
BEYOND_ENVELOPE = Candidate(
    "model_error_beyond_envelope", "base model",
    "no effect is missing: the base model is extrapolated above the identified alpha range "
    "(C_L, C_m, C_D bend with alpha - alpha_max)",
    # (steps of a few thousandths of C_L, C_m and C_D at 10 deg above the edge: the replay stays linear)
    (_p("dCL_dalpha_above", 0, -10, 10, 0.05, "1/rad"), _p("dCL_dalpha2_above", 0, -100, 100, 0.5, "1/rad^2"),
     _p("dCm_dalpha_above", 0, -2, 2, 0.005, "1/rad"), _p("dCm_dalpha2_above", 0, -20, 20, 0.05, "1/rad^2"),
     _p("dCD_dalpha_above", 0, -3, 3, 0.01, "1/rad")),
    _beyond_envelope, linear=("dCL_dalpha_above", "dCL_dalpha2_above", "dCm_dalpha_above", "dCm_dalpha2_above",
                              "dCD_dalpha_above"),
    axes=("longitudinal",), excited=_beyond_envelope_excited)

MODEL_ERRORS: dict[str, Candidate] = {c.name: c for c in (_model_error("longitudinal"), _model_error("lateral"),
                                                           BEYOND_ENVELOPE)}
CANDIDATES.update(MODEL_ERRORS)


NONE = Candidate("none", "—", "nothing is missing: the gap is what the noise and the parameters explain", (), _none)

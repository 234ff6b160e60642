"""What to fly next: an input that would tell apart the hypotheses a flight could not.

When the held-out data cannot separate the first round's answer from another significant candidate
(:func:`aerosim.gap.which.inseparable`), the diagnosis names them all. This module then designs the
manoeuvre that would separate them: each candidate, with the parameters it was fitted to on this
flight, is flown again on the same record with a trial input added to the measured surfaces — a
doublet or a multisine on one of the vehicle's pseudo-controls (``[controls]`` of vehicle.toml,
δe/δa/δr), within the surfaces' position and rate limits — and the trial whose responses differ most
is proposed.

The figure of merit is the **predicted score difference**: were hypothesis A the truth, the flight
with the input would measure A's response; the base model's gap is then ‖r_A − r_0‖², and B, its
amplitudes (:attr:`Candidate.linear`) refitted to that record (a linearised least-squares step,
so B may mimic A as far as its own shape allows), leaves ‖(r_A − r_B)⊥‖² on top of what A
itself leaves unexplained of the record as flown (noise, turbulence, the rest: taken to stay, and
added to the gap). Their ratio is the share
of the gap by which A would beat B in held-out score, the quantity the ambiguity was measured in
(:func:`aerosim.gap.which.score_difference`). What decides whether the flight will show that lead
is the refitted difference against the sensor noise: with data y_A + n, J_B − J_A ≈ ‖d⊥‖² + 2 d⊥·n,
whose spread is 2σ‖d⊥‖, so the lead stands out by ‖d⊥‖/2σ. The design therefore maximises the
**separation** — the refitted difference over each channel's noise (vehicle.toml), RMS over the
record — of the least separated pair and direction (A true, B true) of the answer set, and reports
that pair's predicted lead. Both figures are given for the record as flown (no input) beside them.

Limits, stated: the candidates' shape parameters (lags, time constants, onsets) are held at their
fitted values, and sensor noise and turbulence are not simulated, so the figure is a prediction for
a vehicle that behaves like the fitted hypotheses, not a guarantee.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pandas as pd

from ..vehicle import Vehicle
from .candidates import CANDIDATES
from .engine import Augmentation, GapReplay, compose

#: Amplitude of a trial input on its pseudo-control [rad] (less where the surfaces' limits leave less room).
AMPLITUDE_RAD = math.radians(2.0)
#: Doublet half-periods [s].
DOUBLET_WIDTHS_S = (0.5, 1.0, 2.0)
#: Multisine band [Hz] and number of harmonics (one period over the record).
MULTISINE_BAND_HZ = (0.2, 2.0)
MULTISINE_HARMONICS = 6


@dataclass(frozen=True)
class TrialInput:
    """One input added to the measured surfaces on ``control``: a doublet (``start_s``, ``width_s``:
    up for a width, down for a width) or a multisine (``start_s`` to ``end_s``: the band's harmonics
    of that period, with phases for a low peak)."""

    kind: str
    control: str
    amplitude_rad: float
    start_s: float
    width_s: float = 0.0
    end_s: float = 0.0
    ramp_s: float = 0.0     # the doublet's edges, within the surfaces' rate limits

    def signal(self, t: np.ndarray) -> np.ndarray:
        """The pseudo-control's added deflection [rad] at absolute times ``t``."""
        if self.kind == "doublet":
            a, w, e = self.start_s, self.width_s, max(self.ramp_s, 1e-6)
            up = np.clip((t - a) / e, 0, 1) - np.clip((t - a - w) / e, 0, 1)
            down = np.clip((t - a - w) / e, 0, 1) - np.clip((t - a - 2 * w) / e, 0, 1)
            return self.amplitude_rad * (up - down)
        period = self.end_s - self.start_s
        k, phases, peak = _multisine(period)
        x = np.zeros_like(t, dtype=float)
        inside = (t >= self.start_s) & (t <= self.end_s)
        x[inside] = _sines(t[inside] - self.start_s, period, k, phases)
        return self.amplitude_rad * x / peak

    def describe(self) -> str:
        deg = math.degrees(self.amplitude_rad)
        if self.kind == "doublet":
            return (f"a {self.control} doublet of ±{deg:.2g}° at t = {self.start_s:.1f} s, {self.width_s:g} s each way "
                    f"(period {2 * self.width_s:g} s)")
        lo, hi = MULTISINE_BAND_HZ
        return (f"a {self.control} multisine of {deg:.2g}° peak from t = {self.start_s:.1f} to {self.end_s:.1f} s "
                f"({MULTISINE_HARMONICS} harmonics, {lo:g}–{hi:g} Hz)")

    def as_dict(self) -> dict:
        return {"kind": self.kind, "control": self.control, "amplitude_deg": math.degrees(self.amplitude_rad),
                "start_s": self.start_s, "width_s": self.width_s, "end_s": self.end_s, "ramp_s": self.ramp_s,
                "description": self.describe()}

    @classmethod
    def from_dict(cls, d: dict) -> "TrialInput":
        """The input of :meth:`as_dict` (e.g. a diagnosis summary's ``next_input.input``)."""
        return cls(d["kind"], d["control"], math.radians(d["amplitude_deg"]), d["start_s"], d.get("width_s", 0.0),
                   d.get("end_s", 0.0), d.get("ramp_s", 0.0))

    def surface_signals(self, vehicle: Vehicle) -> dict[str, Callable[[float], float]]:
        """{surface: f(t) [rad]}: the input as each surface's added deflection at time ``t``."""
        return {n: (lambda t, k=k: k * float(self.signal(np.array([t], float))[0]))
                for n, k in surface_deltas(vehicle, self.control).items()}


def _harmonics(period: float) -> np.ndarray:
    lo, hi = MULTISINE_BAND_HZ
    k_lo, k_hi = max(int(math.ceil(lo * period)), 1), max(int(math.floor(hi * period)), 1)
    return np.unique(np.round(np.linspace(k_lo, max(k_hi, k_lo), MULTISINE_HARMONICS)).astype(int))


def _sines(tau: np.ndarray, period: float, k: np.ndarray, phases: np.ndarray) -> np.ndarray:
    return np.sum(np.sin(2 * np.pi * np.outer(tau, k) / period + phases), axis=1)


@functools.lru_cache(maxsize=32)
def _multisine(period: float) -> tuple[np.ndarray, np.ndarray, float]:
    """The harmonics, their phases and the peak of a unit-amplitude multisine over ``period``: of
    Schroeder's phases and 63 seeded random sets, the one with the lowest peak (harmonics spread
    over the band are not consecutive, for which Schroeder's formula is made)."""
    k = _harmonics(period)
    m = len(k)
    tau = np.linspace(0.0, period, 20001)
    rng = np.random.default_rng(0)
    sets = [-np.pi * np.arange(1, m + 1) * np.arange(m) / m] + [rng.uniform(0, 2 * np.pi, m) for _ in range(63)]
    peaks = [float(np.max(np.abs(_sines(tau, period, k, ph)))) for ph in sets]
    best = int(np.argmin(peaks))
    return k, sets[best], peaks[best]


def surface_deltas(vehicle: Vehicle, control: str) -> dict[str, float]:
    """The surface deflections giving a unit change of ``control`` and none of the other pseudo-
    controls (the least-norm solution of the mixing table)."""
    controls = [c for c in ("de", "da", "dr") if vehicle.mixing.get(c)]
    surfaces = [s.name for s in vehicle.surfaces]
    W = np.array([[vehicle.mixing[c].get(s, 0.0) for s in surfaces] for c in controls])
    target = np.array([1.0 if c == control else 0.0 for c in controls])
    x = np.linalg.lstsq(W, target, rcond=None)[0]
    return {s: float(v) for s, v in zip(surfaces, x) if abs(v) > 1e-12}


def trial_inputs(vehicle: Vehicle, part: pd.DataFrame, segment: tuple[float, float],
                 amplitude_rad: float = AMPLITUDE_RAD) -> list[TrialInput]:
    """The trial set: doublets of each width at two times and a multisine, on every pseudo-control
    the vehicle has, each scaled down where the measured surfaces leave less room to their limits."""
    a, b = segment
    t = part["time_s"].to_numpy()
    sel = (t >= a) & (t <= b)
    trials = []
    for control in ("de", "da", "dr"):
        if not vehicle.mixing.get(control):
            continue
        deltas = surface_deltas(vehicle, control)
        room, ramp = amplitude_rad, 0.0
        for name, k in deltas.items():
            s = vehicle.surface(name)
            pos = part[s.channel].to_numpy()[sel]
            margin = min(s.max_rad - pos.max(), pos.min() - s.min_rad)   # either sign of the input
            room = min(room, 0.9 * max(margin, 0.0) / abs(k))
            if math.isfinite(s.rate_limit_rad_s) and s.rate_limit_rad_s > 0:
                ramp = max(ramp, 2 * amplitude_rad * abs(k) / (0.5 * s.rate_limit_rad_s))
        if room <= math.radians(0.1):
            continue
        for start in (a + 2.0, a + 0.5 * (b - a)):
            for w in DOUBLET_WIDTHS_S:
                if start + 2 * w <= b - 1.0:
                    trials.append(TrialInput("doublet", control, room, float(start), w, ramp_s=ramp))
        trials.append(TrialInput("multisine", control, room, float(a + 1.0), end_s=float(b - 1.0)))
    return trials


def _input_augmentation(vehicle: Vehicle, trial: TrialInput) -> Augmentation:
    deltas = surface_deltas(vehicle, trial.control)
    channels = {vehicle.surface(n).channel: k for n, k in deltas.items()}

    def surfaces(frame: pd.DataFrame) -> pd.DataFrame:
        x = trial.signal(frame["time_s"].to_numpy())
        for c, k in channels.items():
            frame[c] = frame[c] + k * x
        return frame
    return Augmentation(surfaces=surfaces)


@dataclass
class InputDesign:
    """The proposed input and what it is predicted to show (see the module docstring)."""

    hypotheses: list[str]
    best: TrialInput | None
    predicted_lead: float          # the predicted score difference of the least separated pair and direction
    flown_lead: float              # the same figure for the record as flown
    separation_sigma: float        # that pair's refitted response difference, RMS in sensor-noise units
    pair: tuple[str, str] | None   # that pair: (the one taken as true, the one refitted to it)
    trials: list[dict] = field(default_factory=list)
    flown_separation_sigma: float = float("nan")

    def as_dict(self) -> dict:
        return {"hypotheses": self.hypotheses, "input": self.best.as_dict() if self.best else None,
                "predicted_lead": self.predicted_lead, "flown_lead": self.flown_lead,
                "separation_sigma": self.separation_sigma, "flown_separation_sigma": self.flown_separation_sigma,
                "pair": list(self.pair) if self.pair else None,
                "trials": self.trials}


class _Flights:
    """The engine's replays of every hypothesis (and the base) under one trial input."""

    def __init__(self, engine: GapReplay, vehicle: Vehicle, scores: dict):
        self.engine, self.vehicle, self.scores = engine, vehicle, scores
        self.noise = np.array([engine.noise.get(c, 0.0) for c in engine.row_channel])
        self.heading = engine.row_channel == "psi_rad"

    def residual(self, augs: list) -> np.ndarray | None:
        out = self.engine.run(compose(augs))
        if out.diverged:
            return None
        r = self.engine.vector(out)
        return r if np.all(np.isfinite(r)) else None

    def response(self, name: str, inp: Augmentation | None, theta: np.ndarray | None = None):
        theta = self.scores[name] if theta is None else theta
        return self.residual([a for a in (inp, CANDIDATES[name].augmentation(theta, self.vehicle)) if a is not None])

    def amplitude_jacobian(self, name: str, inp, r: np.ndarray) -> np.ndarray | None:
        """d r / d (the hypothesis's amplitudes), by one-sided differences at its fitted values."""
        cand = CANDIDATES[name]
        theta = self.scores[name]
        cols = []
        for j, p in enumerate(cand.parameters):
            if p.name not in cand.linear:
                continue
            h = p.step if p.step > 0 else 1e-3 * max(abs(theta[j]), 1.0)
            th = theta.copy()
            th[j] += h
            rj = self.response(name, inp, th)
            if rj is None:
                return None
            cols.append((rj - r) / h)
        return np.column_stack(cols) if cols else None

    def wrap(self, d: np.ndarray) -> np.ndarray:
        d = d.copy()
        scale = self.engine.row_scale
        d[self.heading] = ((d[self.heading] * scale[self.heading] + np.pi) % (2 * np.pi) - np.pi) / scale[self.heading]
        return d


def _lead(fl: _Flights, truth: str, other: str, r: dict, r0: np.ndarray, J: dict,
          floor: float) -> tuple[float, float]:
    """Predicted score lead of ``truth`` over ``other`` (its amplitudes refitted) and their refitted
    response difference in noise units. ``floor``: what ``truth`` leaves unexplained of the record
    as flown (noise, turbulence, the rest), taken to stay in the gap of a flight with the input."""
    d = fl.wrap(r[truth] - r[other])
    if J.get(other) is not None:
        coef = np.linalg.lstsq(J[other], d, rcond=None)[0]
        d = d - J[other] @ coef
    gap = fl.wrap(r[truth] - r0)
    J0 = float(gap @ gap) + floor
    lead = float(d @ d) / J0 if J0 > 0 else 0.0
    ok = fl.noise > 0
    sigma = float(np.sqrt(np.mean((d[ok] * fl.engine.row_scale[ok] / fl.noise[ok]) ** 2))) if ok.any() else 0.0
    return lead, sigma


def _responses(fl: _Flights, names: list[str], inp):
    """The base's and each hypothesis's residuals with input ``inp``, and each one's amplitude
    Jacobian (None if a run diverged)."""
    r0 = fl.residual([inp] if inp is not None else [])
    if r0 is None:
        return None
    r, J = {}, {}
    for n in names:
        r[n] = fl.response(n, inp)
        if r[n] is None:
            return None
        J[n] = fl.amplitude_jacobian(n, inp, r[n])
    return r0, r, J


def _least_separated(fl: _Flights, names: list[str], got, floors: dict) -> tuple[float, float, tuple[str, str]]:
    r0, r, J = got
    worst = (math.inf, math.inf, None)
    for a, b in itertools.combinations(names, 2):
        for truth, other in ((a, b), (b, a)):
            lead, sigma = _lead(fl, truth, other, r, r0, J, floors[truth])
            if sigma < worst[1]:
                worst = (lead, sigma, (truth, other))
    return worst


def design_input(engine: GapReplay, vehicle: Vehicle, answer_set: list, segment: tuple[float, float],
                 say=None) -> InputDesign:
    """The trial input that best separates the hypotheses of ``answer_set`` (their :class:`Score`
    objects, as fitted on ``engine``'s flight); see the module docstring."""
    say = say or (lambda msg: None)
    scores = {s.name: np.array([s.parameters[n] for n in CANDIDATES[s.name].names], float) for s in answer_set}
    names = list(scores)
    fl = _Flights(engine, vehicle, scores)
    got = _responses(fl, names, None)
    if got is None:
        return InputDesign(names, None, float("nan"), float("nan"), float("nan"), None)
    floors = {n: float(got[1][n] @ got[1][n]) for n in names}   # (r of the record as flown: against its data)
    flown = _least_separated(fl, names, got, floors)
    trials = trial_inputs(vehicle, engine.part, segment)
    best, rows = (None, float("nan"), -math.inf, None), []
    for i, trial in enumerate(trials):
        resp = _responses(fl, names, _input_augmentation(vehicle, trial))
        sep = None if resp is None else _least_separated(fl, names, resp, floors)
        rows.append({**trial.as_dict(), "predicted_lead": None if sep is None else sep[0],
                     "separation_sigma": None if sep is None else sep[1]})
        say(f"what to fly next: trial {i + 1}/{len(trials)}, {trial.describe()}: "
            + ("diverged" if sep is None else f"separation {sep[1]:.2f} sigma, predicted lead {sep[0]:.3f}"))
        if sep is not None and sep[1] > best[2]:
            best = (trial, sep[0], sep[1], sep[2])
    separation = float(best[2]) if best[0] is not None else float("nan")
    return InputDesign(names, best[0], float(best[1]), flown[0], separation, best[3], rows, flown[1])

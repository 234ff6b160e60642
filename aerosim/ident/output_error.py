"""Output-error identification: free parameters that make the JSBSim replay match the flight.

Beside the two-step scheme of the paper (UKF reconstruction, then regression of the coefficients;
:mod:`aerosim.ident.postflight`) this is the method of FVSysID and SIDPAC's ``oe``: simulate the
vehicle open loop from the measured inputs (the surfaces, and the thrust of a powered vehicle),
and minimise the weighted output residuals

    J(theta) = 1/2 sum_k v_k^T R^-1 v_k,   v_k = y_meas(t_k) - y_sim(t_k; theta)

over one or several manoeuvres at once, by Gauss-Newton with a Levenberg-Marquardt trust region
(scipy's ``least_squares``) and sensitivities dy/dtheta by finite differences through the
simulation. R, the diagonal noise covariance, is re-estimated from the residuals between passes
(the relaxation of Jategaonkar's book, Ch. 4), starting from the sensors' noise of vehicle.toml.
Per manoeuvre, each sensor channel's output bias (:data:`BIAS_CHANNELS`) is estimated with the
parameters (eliminated in closed form: those residuals are centred), and on an unstable vehicle the replay restarts from the flight's state every ``window_s`` seconds. The
initial state of every window (by default alpha, q, theta and Mach; beta, p, r, phi too when a
lateral parameter is estimated) is corrected with the parameters, as FVSysID does per manoeuvre:
a measured initial state carries the vanes' bias and noise into the whole window.

The parameters are F0 and Fsup of the model's gains (Eq. 16 is linear in them): the simulation is
one tabulated JSBSim aircraft with those gains written as run-time increments
(:func:`aerosim.jsbsim.xmlwriter.dispersion_prop`), so a parameter change sets a property and
needs no new aircraft file.

Uncertainty: the conventional Cramér-Rao bounds, sqrt(diag M^-1) with M = S^T R^-1 S, and the
bounds corrected for coloured residuals (Morelli & Klein's residual-autocorrelation method),
M^-1 (sum_c S_c^T Rvv_c S_c) M^-1 with Rvv_c the tapered autocorrelation of channel c's residuals
(:func:`aerosim.ident.postflight.coloured_bounds`, as the two-step method's), plus the share of
the measured inputs' noise (errors in the variables, :func:`input_noise_covariance`): the replay
is driven by the measured surfaces and thrust, whose noise the residual-based correction does not
see. On the c172 multistep that share is larger than the coloured-residual bound itself (refits
with one more draw of the inputs' noise moved the estimates by a median 1.65 of that bound).
"""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from ..errors import AerosimError, JSBSimError
from ..flightdata import FlightData
from ..jsbsim.build import write_aircraft
from ..jsbsim.simulator import Simulator
from ..jsbsim.xmlwriter import dispersion_prop
from ..mach import mach_function
from ..params import ParameterSet
from ..jsbsim.simulator import SimulationError
from ..replay import _EXTRA, SensorView, check_flight, initial_state, input_channels, replay_windows, thrust_loads
from .postflight import coloured_bounds, surface_lowpass
from ..vehicle import Vehicle

#: Channels fitted when the flight has them, and the floor of their noise 1 sigma.
OE_CHANNELS: dict[str, float] = {
    "alpha_rad": 1e-3, "beta_rad": 1e-3, "p_rad_s": 5e-4, "q_rad_s": 5e-4, "r_rad_s": 5e-4,
    "phi_rad": 5e-4, "theta_rad": 5e-4, "tas_m_s": 0.1, "ax_m_s2": 0.01, "ay_m_s2": 0.01, "az_m_s2": 0.01}
#: Channels fitted only when asked for (``channels=``), with their noise floor.
OPTIONAL_CHANNELS: dict[str, float] = {"pdot_rad_s2": 0.01, "qdot_rad_s2": 0.01, "rdot_rad_s2": 0.01}


@dataclass(frozen=True)
class Manoeuvre:
    """One stretch of flight fitted: the data, its start and end [s], a label."""

    flight: FlightData
    start: float
    end: float
    label: str = ""


@dataclass
class OutputErrorResult:
    """Estimates, both kinds of Cramér-Rao bounds, and how the fit went.

    params : the input set with the estimates, their corrected bounds as std, only they free
    names, estimate, std_conventional, std_corrected, correlation : per estimated parameter
    std_corrected : the coloured-residual bound and the inputs' noise share together
      (``std_coloured``, ``std_input_noise``: each alone; ``input_noise_draws`` of the inputs' noise)
    start : the values the fit started from
    residual_rms : channel -> RMS of the final output residual (bias removed)
    tic : channel -> Theil's inequality coefficient of the final fit
    identified : the estimated parameters the Cramér-Rao selection keeps
    rejected : estimated parameter -> why the selection does not count it as identified
    biases : (manoeuvre label, channel) -> the output bias estimated with the parameters
    initial : per replay window, the initial-state corrections estimated with the parameters
    iterations, replays, seconds : cost
    cost_history : J at each R-relaxation pass
    channels : the outputs fitted; derived : those computed from others (how)
    initial_channels, bias_channels : the initial-state and output-bias channels estimated
    """

    params: ParameterSet
    names: list[str]
    estimate: np.ndarray
    std_conventional: np.ndarray
    std_corrected: np.ndarray
    correlation: np.ndarray
    start: np.ndarray
    residual_rms: dict[str, float]
    tic: dict[str, float]
    biases: dict[tuple[str, str], float]
    initial: list[dict]
    identified: list[str]
    rejected: dict[str, str]
    iterations: int
    replays: int
    seconds: float
    cost_history: list[float] = field(default_factory=list)
    channels: list[str] = field(default_factory=list)
    derived: dict[str, str] = field(default_factory=dict)
    initial_channels: tuple[str, ...] = ()
    bias_channels: tuple[str, ...] = ()
    std_coloured: np.ndarray | None = None      # the coloured-residual bound alone
    std_input_noise: np.ndarray | None = None   # the measured inputs' noise alone
    input_noise_draws: int = 0
    followed: str | None = None                 # the axis driven by its measured states (a one-axis fit)

    def table(self, truth: ParameterSet | None = None) -> pd.DataFrame:
        rows = {"parameter": self.names, "start": self.start, "estimate": self.estimate,
                "std_conventional": self.std_conventional, "std_corrected": self.std_corrected}
        if truth is not None:
            rows["truth"] = [truth.value(n) for n in self.names]
        return pd.DataFrame(rows)


#: The relaxation stops when no channel's noise estimate changed by more than this (relative).
R_TOLERANCE = 0.05
#: A pass of Gauss-Newton stops at the first accepted step that lowers the cost by less than this
#: share of it (a change of the estimates of order 1e-3 of their bounds on the c172 multistep).
#: scipy's own ftol also needs the step's predicted and actual reductions to agree, which near the
#: minimum they stop doing: the trust region then shrank and retried until the evaluation budget,
#: four or five more Jacobians per pass that moved nothing (25 of 60 s on the c172 multistep).
COST_TOLERANCE = 1e-5

#: Cut-off of the zero-phase low-pass on the measured inputs [Hz] (None: raw inputs, the default).
#: A 5 Hz low-pass made C_L_de 3-11 % large on the c172 multistep (seeds 32-34), the raw inputs
#: left it unbiased: the filter reshapes the elevator steps the normal force follows at once, and
#: the surfaces' noise (0.05 deg) integrated by the dynamics is small beside it.
INPUT_CUTOFF_HZ = None

#: Channels whose output bias is estimated by default: the sensors that carry one (vanes, airspeed,
#: gyros, accelerometers), not the attitude, whose offset would let a pitching-moment error hide.
#: Not the airspeed: with its bias free the airspeed level, so the dynamic pressure, is left to the
#: weak kinematic coupling, and every derivative trades with it (a 0.75 % airspeed offset against
#: all derivatives 1.5 % large fitted the c172 multistep as well as the truth).
BIAS_CHANNELS = ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2")
#: Every channel whose bias may be estimated on request (``biases=``).
BIASABLE = BIAS_CHANNELS + ("tas_m_s", "phi_rad", "theta_rad", "qdot_rad_s2", "pdot_rad_s2", "rdot_rad_s2")
#: Output channels by axis, for a longitudinal-only or lateral-only fit.
AXIS_CHANNELS = {"longitudinal": ("alpha_rad", "q_rad_s", "theta_rad", "tas_m_s", "ax_m_s2", "az_m_s2", "qdot_rad_s2"),
                 "lateral": ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad", "ay_m_s2", "pdot_rad_s2", "rdot_rad_s2")}
#: Rate derivatives that can be fitted as outputs: measured if the flight has them, else the rate
#: differentiated by a Savitzky-Golay filter (quadratic, :data:`DERIVATIVE_WINDOW_S` long).
RATE_DERIVATIVES = {"pdot_rad_s2": "p_rad_s", "qdot_rad_s2": "q_rad_s", "rdot_rad_s2": "r_rad_s"}
DERIVATIVE_WINDOW_S = 0.11

#: Initial-state channels that can be estimated per window, and their finite-difference step.
IC_STEPS = {"alpha_rad": 2e-3, "beta_rad": 2e-3, "p_rad_s": 2e-3, "q_rad_s": 2e-3, "r_rad_s": 2e-3,
            "phi_rad": 2e-3, "theta_rad": 2e-3, "mach": 2e-3}
#: Largest initial-state correction: many times any sensor's error, well inside the attitude's range.
IC_BOUNDS = {"alpha_rad": 0.05, "beta_rad": 0.05, "p_rad_s": 0.1, "q_rad_s": 0.1, "r_rad_s": 0.1,
             "phi_rad": 0.05, "theta_rad": 0.05, "mach": 0.03}
LONGITUDINAL_IC = ("alpha_rad", "q_rad_s", "theta_rad", "mach")
LATERAL_IC = ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad")


@dataclass
class _Window:
    """One replay window: where its samples sit in its segment, its inputs and measured start."""

    seg: int
    a: float
    b: float
    rows: slice
    times: np.ndarray
    surfaces: pd.DataFrame
    loads: pd.DataFrame | None
    ic: dict
    follow: pd.DataFrame | None = None    # the other axis's measured states (a one-axis fit)


class _Segment:
    """One manoeuvre prepared for the fit: its data at the fit rate and its replay windows."""

    def __init__(self, i: int, m: Manoeuvre, vehicle: Vehicle, window_s: float | None, rate_hz: float, channels,
                 lowpass: float | None, follow: str | None = None):
        self.label = m.label or f"{m.flight.meta.get('source', 'flight')} {m.start:g}-{m.end:g} s"
        self.part = check_flight(m.flight, vehicle, m.start, m.end)
        self.lowpass = lowpass
        t = self.part["time_s"].to_numpy()
        if lowpass:
            filt = surface_lowpass(t, lowpass)
            for c in input_channels(vehicle):
                self.part[c] = filt(self.part[c].to_numpy())
        self.derived = {}
        for c in channels:
            if c in RATE_DERIVATIVES and c not in self.part.columns:
                self.part[c] = differentiate(t, self.part[RATE_DERIVATIVES[c]].to_numpy())
                self.derived[c] = (f"d/dt of {RATE_DERIVATIVES[c]} (Savitzky-Golay, quadratic, "
                                   f"{DERIVATIVE_WINDOW_S:g} s)")
        step = max(int(round(1.0 / (rate_hz * np.median(np.diff(t))))), 1)
        self.times = t[::step]
        self.channels = [c for c in channels if c in self.part.columns]
        self.measured = np.column_stack([np.interp(self.times, t, self.part[c]) for c in self.channels])
        self.windows = []
        edges = replay_windows(m.start, m.end, window_s)
        for k, (a, b) in enumerate(edges):
            last = k == len(edges) - 1
            sel = np.flatnonzero((self.times >= a - 1e-9) & ((self.times <= b + 1e-9) if last else (self.times < b - 1e-9)))
            self.windows.append(_Window(i, a, b, slice(int(sel[0]), int(sel[-1]) + 1), self.times[sel],
                                        *window_inputs(self.part, vehicle, a), initial_state(self.part, a, vehicle, None),
                                        followed_states(self.part, vehicle, a, follow) if follow else None))


def window_inputs(part: pd.DataFrame, vehicle: Vehicle, a: float) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """The surface positions and the thrust loads that drive a replay window starting at ``a``
    (times counted from ``a``)."""
    s = part[["time_s"] + [c.channel for c in vehicle.surfaces]].copy()
    s["time_s"] -= a
    return s[s["time_s"] >= -1e-9], thrust_loads(part, vehicle, a)


#: The measured channels that drive the other axis of a one-axis fit (:func:`followed_states`).
FOLLOWED_CHANNELS = {"lateral": ("phi_rad", "p_rad_s", "r_rad_s", "beta_rad"),
                     "longitudinal": ("theta_rad", "q_rad_s", "alpha_rad", "tas_m_s")}


def followed_states(part: pd.DataFrame, vehicle: Vehicle, a: float, axis: str) -> pd.DataFrame:
    """The measured states of ``axis`` as the follower's property histories (times from ``a``;
    :data:`aerosim.jsbsim.xmlwriter.FOLLOWED_STATES`): the flow angles moved from the air-data
    boom to the CG (the vane reads alpha - q x / V, beta + r x / V), the airspeed in ft/s."""
    from ..jsbsim.units import FT
    from ..jsbsim.xmlwriter import FOLLOWED_STATES

    x = SensorView.of(vehicle).x_boom
    V = np.maximum(part["tas_m_s"].to_numpy(float), 1.0)
    props = FOLLOWED_STATES[axis]
    out = {"time_s": part["time_s"].to_numpy(float) - a}
    if axis == "lateral":
        out[props["phi"][1]] = part["phi_rad"].to_numpy(float)
        out[props["p"][1]] = part["p_rad_s"].to_numpy(float)
        out[props["r"][1]] = part["r_rad_s"].to_numpy(float)
        out[props["beta"][1]] = part["beta_rad"].to_numpy(float) - part["r_rad_s"].to_numpy(float) * x / V
    else:
        out[props["theta"][1]] = part["theta_rad"].to_numpy(float)
        out[props["q"][1]] = part["q_rad_s"].to_numpy(float)
        out[props["alpha"][1]] = part["alpha_rad"].to_numpy(float) + part["q_rad_s"].to_numpy(float) * x / V
        out[props["vt"][1]] = V / FT
    frame = pd.DataFrame(out)
    return frame[frame["time_s"] >= -1e-9]


def differentiate(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """dy/dt by a quadratic Savitzky-Golay filter over :data:`DERIVATIVE_WINDOW_S` (scipy)."""
    from scipy.signal import savgol_filter

    dt = float(np.median(np.diff(t)))
    n = max(int(round(DERIVATIVE_WINDOW_S / dt)) | 1, 5)
    return savgol_filter(np.asarray(y, float), n, 2, deriv=1, delta=dt)


#: Draws of the measured inputs' noise for its share of the parameter covariance (0: none).
INPUT_NOISE_DRAWS = 8


def input_noise_sigma(vehicle: Vehicle, part: pd.DataFrame) -> dict[str, tuple[float, int]]:
    """Per input channel the sensor's 1-sigma noise (vehicle.toml) and how many record samples one
    sensor sample is held for (a 20-Hz thrust in a 100-Hz record: 5)."""
    dt = float(np.median(np.diff(part["time_s"].to_numpy())))
    out = {}
    for c in input_channels(vehicle):
        for s in vehicle.sensors:
            if s.noise.get(c, 0.0) > 0.0:
                hold = max(int(round(1.0 / (s.rate_hz * dt))), 1) if s.rate_hz > 0 else 1
                out[c] = (float(s.noise[c]), hold)
                break
    return out


def _with_input_noise(seg: "_Segment", vehicle: Vehicle, sigma: dict, rng) -> list["_Window"]:
    """The segment's windows driven by its measured inputs plus one draw of their noise."""
    from dataclasses import replace

    part = seg.part.copy()
    t = part["time_s"].to_numpy()
    filt = surface_lowpass(t, seg.lowpass) if seg.lowpass else None
    for c, (sd, hold) in sigma.items():
        e = np.repeat(rng.normal(0.0, sd, part.shape[0] // hold + 1), hold)[:part.shape[0]]
        part[c] = part[c].to_numpy() + (filt(e) if filt is not None else e)
    return [replace(w, **dict(zip(("surfaces", "loads"), window_inputs(part, vehicle, w.a)))) for w in seg.windows]


def input_noise_covariance(J: np.ndarray, M_inv: np.ndarray, base: np.ndarray, perturbed: list[np.ndarray]) -> np.ndarray:
    """The share of the inputs' noise in the covariance of the estimate (errors in the variables).

    ``J`` is the Jacobian of the weighted residuals at the estimate, ``M_inv`` = (J^T J)^-1, ``base``
    the weighted residuals there and ``perturbed`` those of the same replay driven by the measured
    inputs plus a fresh draw of their noise (the sensors' sigma of vehicle.toml). To first order
    each draw moves the estimate by dx = -M_inv J^T (r_k - r); the mean of dx dx^T over the draws
    (uncentred: a systematic shift counts too) is the share."""
    shifts = np.array([-M_inv @ (J.T @ (r - base)) for r in perturbed])
    return shifts.T @ shifts / max(len(perturbed), 1)


class _Converged(Exception):
    """Raised from the Jacobian at an accepted step that lowered the cost by less than
    :data:`COST_TOLERANCE` of it: the pass ends there, without that Jacobian's replays."""

    def __init__(self, x: np.ndarray, cost: float, size: int):
        super().__init__("converged")
        self.x, self.cost, self.size = x, cost, size


class _Model:
    """The dispersion aircraft: y_sim(theta, initial-state corrections) window by window."""

    def __init__(self, vehicle: Vehicle, params: ParameterSet, names: list[str], dt: float, n_windows: int,
                 follow: str | None = None):
        from ..jsbsim.xmlwriter import follow_switch_prop

        self.vehicle, self.names = vehicle, names
        self.theta0 = np.array([params.value(n) for n in names])
        self._tmp = tempfile.TemporaryDirectory(prefix="aerosim-oe-")
        built = write_aircraft(vehicle, params, "tabulated", self._tmp.name, dispersion=tuple(names),
                               follow=(follow,) if follow else ())
        self.sim = Simulator(built.path, vehicle, dt=dt, check_load=False, extra_channels=_EXTRA,
                             max_rate_rad_s=5.0)
        if follow:
            self.sim.fdm[follow_switch_prop(follow)] = 1.0
        self.props = [dispersion_prop(*n.rsplit(".", 1)) for n in names]
        self.view = SensorView.of(vehicle)
        self.n_windows = n_windows
        self.window_runs = 0
        self._theta = None

    @property
    def replays(self) -> int:
        """Full replays run so far (window runs over the windows of one replay)."""
        return int(round(self.window_runs / self.n_windows))

    def outputs(self, segs, windows, chans, theta, d_ic, only: int | None = None, base=None) -> list[np.ndarray]:
        """Per segment (times x channels) over every window; with ``only``, that window alone
        re-run over ``base``."""
        ys = [np.empty_like(s.measured) for s in segs] if base is None else [y.copy() for y in base]
        for i, w in enumerate(windows):
            if only is None or i == only:
                ys[w.seg][w.rows] = self.window(theta, w, chans, d_ic[i])
        return ys

    def window(self, theta: np.ndarray, w: _Window, channels, d_ic: dict) -> np.ndarray:
        """Simulated ``channels`` (times x channels) of window ``w``; NaN-free (a replay that left the
        envelope holds its last value, which the residuals then penalise)."""
        if self._theta is None or not np.array_equal(theta, self._theta):
            for prop, d in zip(self.props, theta - self.theta0):
                self.sim.fdm[prop] = float(d)
            self._theta = theta.copy()
        ic = {k: v + d_ic.get(k, 0.0) for k, v in w.ic.items()}
        try:
            try:
                frame = self.sim.run(ic, w.b - w.a, w.surfaces, surface_input="position", external=w.loads,
                                     properties=w.follow, record_times=w.times - w.a).data.frame
            except JSBSimError as exc:
                if isinstance(exc, SimulationError) or "after run_ic" not in str(exc):
                    raise
                # run_ic converges from the previous run's state: once more from this one
                frame = self.sim.run(ic, w.b - w.a, w.surfaces, surface_input="position", external=w.loads,
                                     properties=w.follow, record_times=w.times - w.a).data.frame
        except SimulationError as exc:
            frame = exc.partial.frame if exc.partial is not None and len(exc.partial.frame) > 1 else None
        self.window_runs += 1
        if frame is None:
            return np.zeros((w.times.size, len(channels)))
        out = self.view.sample(frame, w.a, w.times, channels)
        y = np.column_stack([out[c] for c in channels])
        return pd.DataFrame(y).ffill().fillna(0.0).to_numpy()

    def close(self) -> None:
        self._tmp.cleanup()


#: Basis functions (aerosim.catalog) that need no lateral motion to be excited.
LONGITUDINAL_BASES = frozenset({"uu", "uw", "ww", "uq", "wq", "de", "de_alpha", "de2", "de3", "A1", "A2", "B1", "B3"})
#: Lateral motion counts as excited when beta, p or r vary by more than this (1 sigma) [rad, rad/s].
LATERAL_EXCITATION = {"beta_rad": np.radians(0.5), "p_rad_s": np.radians(1.0), "r_rad_s": np.radians(1.0)}


def lateral_excited(manoeuvres: list[Manoeuvre]) -> bool:
    """Whether any manoeuvre moves beta, p or r beyond :data:`LATERAL_EXCITATION`."""
    for m in manoeuvres:
        sel = (m.flight.time_s >= m.start) & (m.flight.time_s <= m.end)
        for c, limit in LATERAL_EXCITATION.items():
            if c in m.flight.frame.columns and np.std(m.flight[c][sel]) > limit:
                return True
    return False


AXES = ("auto", "both", "longitudinal", "lateral")


def other_axis(names: list[str], channels, manoeuvres: list[Manoeuvre], assumed=frozenset()) -> str | None:
    """The axis a one-axis fit drives by its measured states (None: both axes fitted, or the record
    lacks the other axis's states): the axis none of whose parameters is estimated and none of whose
    outputs is fitted."""
    from ..catalog import LATERAL

    lateral = any(n.split(".")[0] in LATERAL for n in names)
    longitudinal = any(n.split(".")[0] not in LATERAL for n in names)
    have = [c for c in manoeuvres[0].flight.frame.columns if c not in assumed]
    if not lateral and not any(c in AXIS_CHANNELS["lateral"] for c in channels) \
            and all(c in have for c in FOLLOWED_CHANNELS["lateral"]):
        return "lateral"
    if not longitudinal and not any(c in AXIS_CHANNELS["longitudinal"] for c in channels) \
            and all(c in have for c in FOLLOWED_CHANNELS["longitudinal"]):
        return "longitudinal"
    return None


def default_parameters(params: ParameterSet, manoeuvres: list[Manoeuvre], axes: str = "auto") -> list[str]:
    """F0 / Fsup of the free gains that the flights' Mach range weights (H_sub, H_sup > 5 %): with
    ``axes="auto"`` the lateral terms only when the manoeuvres excite the lateral motion
    (:func:`lateral_excited`); ``"longitudinal"`` or ``"lateral"``: that axis's terms only."""
    from ..catalog import LATERAL, LONGITUDINAL, is_extension, monomial_powers

    if axes not in AXES:
        raise AerosimError(f"axes must be one of {', '.join(AXES)}, got {axes!r}")
    mach = np.concatenate([m.flight["mach"][(m.flight.time_s >= m.start) & (m.flight.time_s <= m.end)]
                           for m in manoeuvres])
    lateral = lateral_excited(manoeuvres) if axes == "auto" else axes in ("both", "lateral")
    out = []
    for n in params.free_names:
        gain, which = n.rsplit(".", 1)
        gi, pi = params.index(n)
        t = params.catalog[gi]
        new_input = is_extension(t)  # an additional input's or a further term's gain may start at zero
        if which not in ("F0", "Fsup") or params.std[gi, pi] <= 0 or (params.value(n) == 0.0 and not new_input):
            continue
        longitudinal = (t.coefficient in LONGITUDINAL and (monomial_powers(t.basis) or (0, 0, 0))[1] == 0) \
            if new_input else t.basis in LONGITUDINAL_BASES
        if not lateral and not longitudinal:
            continue
        if axes == "lateral" and gain.split(".")[0] not in LATERAL:
            continue
        theta = params.values[gi].copy()
        theta[0], theta[6] = (1.0, 0.0) if which == "F0" else (0.0, 1.0)
        if np.max(np.abs(mach_function(mach, theta))) > 0.05:
            out.append(n)
    return out


_POOL: dict = {}   # per worker process: its loaded model and the segments


def _pool_init(vehicle, params, names, dt, chans, segs, follow=None) -> None:
    windows = [w for s in segs for w in s.windows]
    _POOL.update(model=_Model(vehicle, params, names, dt, len(windows), follow), segs=segs, windows=windows,
                 chans=chans)


def _pool_outputs(thetas: list[np.ndarray], d_ic: list[dict]) -> list[list[np.ndarray]]:
    """Full replays (every window) for each parameter vector, with the given initial states."""
    p = _POOL
    return [p["model"].outputs(p["segs"], p["windows"], p["chans"], theta, d_ic) for theta in thetas]


def information_inverse(J: np.ndarray, rcond: float = 1e-8) -> tuple[np.ndarray, np.ndarray]:
    """(S^T S)^-1 of weighted sensitivities, and which parameters the data cannot see.

    Columns are scaled to unit norm first; directions whose singular value is below ``rcond`` of
    the largest carry no information. A pseudo-inverse would give them zero variance, so a
    parameter with a share in them is flagged (its bound is infinite) instead.
    """
    scale = np.maximum(np.linalg.norm(J, axis=0), 1e-300)
    _, sv, Vt = np.linalg.svd(J / scale, full_matrices=False)
    keep = sv > rcond * sv[0]
    blind = np.sum(Vt[~keep] ** 2, axis=0) > 1e-6
    inv = (Vt[keep].T / sv[keep] ** 2) @ Vt[keep]
    return inv / np.outer(scale, scale), blind


def classify(names: list[str], theta: np.ndarray, sd: np.ndarray, correlation: np.ndarray,
             max_relative_bound: float, max_correlation: float) -> tuple[list[str], dict[str, str]]:
    """The identified parameters of a joint estimate, and why the others are not.

    Repeatedly drops the parameter with the largest relative bound above ``max_relative_bound``,
    then, of the most correlated pair beyond ``max_correlation``, the one with the larger relative
    bound, until neither happens among those left.
    """
    rel = sd / np.maximum(np.abs(theta), 1e-300)
    why: dict[str, str] = {names[i]: "no output sensitivity independent of the others (unidentifiable)"
                           for i in range(len(names)) if not np.isfinite(sd[i])}
    keep = [i for i in range(len(names)) if np.isfinite(sd[i])]
    while keep:
        worst = max(keep, key=lambda i: rel[i])
        if rel[worst] > max_relative_bound:
            why[names[worst]] = f"relative Cramér-Rao bound {rel[worst]:.2g} > {max_relative_bound:g}"
            keep.remove(worst)
            continue
        sub = np.abs(correlation[np.ix_(keep, keep)])
        np.fill_diagonal(sub, 0.0)
        if sub.size and sub.max() > max_correlation:
            a, b = np.unravel_index(int(np.argmax(sub)), sub.shape)
            i, j = (keep[a], keep[b]) if rel[keep[a]] >= rel[keep[b]] else (keep[b], keep[a])
            why[names[i]] = f"correlation {correlation[i, j]:+.3f} with {names[j]} beyond {max_correlation:g}"
            keep.remove(i)
            continue
        break
    return [names[i] for i in keep], why


def identify_output_error(manoeuvres: list[Manoeuvre], vehicle: Vehicle, params: ParameterSet,
                          names: list[str] | None = None, window_s: float | None = None,
                          rate_hz: float = 25.0, dt: float = 1.0 / 120.0, biases="auto",
                          initial: tuple[str, ...] | None = None, channels=None, axes: str = "auto",
                          lowpass: float | None = INPUT_CUTOFF_HZ,
                          passes: int = 3, max_nfev: int = 15, max_relative_bound: float = 0.2, max_correlation: float = 0.95,
                          workers: int | None = None, progress=None,
                          input_noise_draws: int = INPUT_NOISE_DRAWS, drive_other_axis: bool = True) -> OutputErrorResult:
    """Estimate ``names`` (default: :func:`select_parameters`) by output error over ``manoeuvres``.

    ``initial`` lists the initial-state channels corrected per window (default: the longitudinal
    ones, and the lateral ones too when a lateral parameter is estimated; ``()``: none, the
    measured state is taken as it is). ``channels`` are the outputs fitted (default: those of
    :data:`OE_CHANNELS` the flight has, of one axis with ``axes`` ``"longitudinal"``/``"lateral"``;
    a rate derivative such as ``qdot_rad_s2`` is measured if the flight has it, else the rate
    differentiated, :func:`differentiate`). ``biases``: the channels whose constant output bias is
    estimated per manoeuvre, ``"auto"`` (:data:`BIAS_CHANNELS`) or ``()``.
    ``lowpass`` [Hz] smooths the measured inputs (surfaces, thrust) with the zero-phase low-pass of the
    two-step method before they drive the replay, for inputs whose noise, integrated by the
    dynamics, would dominate the output residuals (errors in the variables); off by default
    (:data:`INPUT_CUTOFF_HZ`). ``input_noise_draws`` replays at the estimate with fresh draws of
    the inputs' noise give its share of the bounds (:func:`input_noise_covariance`; 0: left out).

    All ``names`` are estimated together, so that none held at a wrong prior value biases the
    others; then the Cramér-Rao selection (the paper's Eq. 33-34 criterion) keeps as identified
    those whose corrected bound is below ``max_relative_bound`` of their value and that no other is
    correlated with beyond ``max_correlation`` (the weaker of a correlated pair goes first). The
    returned set frees the identified ones with their corrected bound as std; the others keep
    their joint-fit value, not free, with their prior std, as the two-step method's default does.
    """
    from ..catalog import LATERAL

    t_start = time.perf_counter()
    if not manoeuvres:
        raise AerosimError("output error needs at least one manoeuvre")
    # channels a job filled in (a longitudinal record's lateral ones: aerosim.jobs.prepare) are not data
    assumed = {c for m in manoeuvres for c in m.flight.meta.get("assumed_channels", ())}
    if assumed & {"beta_rad", "p_rad_s", "r_rad_s"}:
        if axes in ("both", "lateral"):
            raise AerosimError(f"the record is longitudinal (no {', '.join(sorted(assumed))}): the lateral axis "
                               f"cannot be fitted (axes = {axes!r}); use axes 'longitudinal' or 'auto'")
        axes = "longitudinal"
    channels_defaulted = channels is None
    if channels is None:
        channels = tuple(c for c in OE_CHANNELS if (axes in ("auto", "both") or c in AXIS_CHANNELS[axes])
                         and c not in assumed)
    elif assumed & set(channels):
        raise AerosimError(f"output channel(s) {', '.join(sorted(assumed & set(channels)))} are not in the record "
                           "(taken as zero for a longitudinal record); leave them out of the outputs")
    unknown = [c for c in channels if c not in OE_CHANNELS and c not in OPTIONAL_CHANNELS]
    if unknown:
        raise AerosimError(f"output channel(s) {', '.join(unknown)} cannot be fitted; choose from "
                           f"{', '.join(list(OE_CHANNELS) + list(OPTIONAL_CHANNELS))}")
    if isinstance(biases, str):
        if biases != "auto":
            raise AerosimError(f"biases must be 'auto' or a list of channels, got {biases!r}")
        biases = BIAS_CHANNELS
    bad = [c for c in (biases if not isinstance(biases, bool) else ()) if c not in BIASABLE]
    if bad:
        raise AerosimError(f"no output bias can be estimated on {', '.join(bad)}; choose from {', '.join(BIASABLE)}")
    names = list(names) if names is not None else default_parameters(params, manoeuvres, axes)
    if not names:
        raise AerosimError(f"{params.source or 'parameter set'}: no free F0/Fsup parameter to estimate "
                           f"over the manoeuvres' Mach range")
    for n in names:
        params.index(n)
        if n.rsplit(".", 1)[1] not in ("F0", "Fsup"):
            raise AerosimError(f"{n}: output error estimates gains' F0 and Fsup only (shape parameters stay fixed)")
    if initial is None:
        lateral = any(n.split(".")[0] in LATERAL for n in names)
        initial = LONGITUDINAL_IC + (LATERAL_IC if lateral else ())
    bad = [c for c in initial if c not in IC_STEPS]
    if bad:
        raise AerosimError(f"initial-state channel(s) {', '.join(bad)} cannot be estimated; choose from {', '.join(IC_STEPS)}")
    if drive_other_axis and axes == "auto" and channels_defaulted and not any(n.split(".")[0] in LATERAL for n in names):
        channels = tuple(c for c in channels if c not in AXIS_CHANNELS["lateral"])   # unexcited: not fitted
    follow = other_axis(names, channels, manoeuvres, assumed) if drive_other_axis else None
    segs = [_Segment(i, m, vehicle, window_s, rate_hz, channels, lowpass, follow) for i, m in enumerate(manoeuvres)]
    chans = segs[0].channels
    if any(s.channels != chans for s in segs):
        raise AerosimError("the manoeuvres do not all hold the same channels: "
                           + "; ".join(f"{s.label}: {', '.join(s.channels)}" for s in segs))
    windows = [w for s in segs for w in s.windows]
    if biases is True or biases is False:
        biases = tuple(chans) if biases else ()
    biased = np.array([c in biases for c in chans], float)
    workers = min(2, os.cpu_count() or 1) if workers is None else max(int(workers), 1)
    model = _Model(vehicle, params, names, dt, len(windows), follow)
    P, K = len(names), len(initial)
    prior_sd = np.array([params.std[params.index(n)] for n in names])
    scale = np.concatenate([np.where(prior_sd > 0, prior_sd, np.maximum(np.abs(model.theta0) * 0.1, 1e-3)),
                            np.tile([IC_STEPS[c] * 5 for c in initial], len(windows))])
    floor = {**OE_CHANNELS, **OPTIONAL_CHANNELS}
    noise = np.array([max([floor.get(c, 0.0)] + [s.noise.get(c, 0.0) for s in vehicle.sensors]) for c in chans])

    def split(x):
        return x[:P], [dict(zip(initial, x[P + K * i:P + K * (i + 1)])) for i in range(len(windows))]

    def simulate(x, only: int | None = None, base: list | None = None) -> list[np.ndarray]:
        theta, d_ic = split(x)
        return model.outputs(segs, windows, chans, theta, d_ic, only, base)

    def centre(blocks):
        return [v - v.mean(axis=0) * biased for v in blocks]

    weights = None

    def weighted_of(ys):
        return np.concatenate([(v / weights[i]).ravel() for i, v in
                               enumerate(centre([s.measured - y for s, y in zip(segs, ys)]))])

    cache = {}
    steps = [0.05 * scale[j] if j < P else IC_STEPS[initial[(j - P) % K]] for j in range(P + K * len(windows))]

    def residual(x):
        ys = simulate(x)
        cache["x"], cache["ys"] = x.copy(), ys
        cache["evals"] = cache.get("evals", 0) + 1
        r = weighted_of(ys)
        cache["cost"] = 0.5 * float(r @ r)
        cache["size"] = r.size
        return r

    accepted = []   # the costs at which this pass computed Jacobians (least_squares's accepted steps)

    def checked_jacobian(x):
        if np.array_equal(cache.get("x"), x):
            cost = cache["cost"]
            if accepted and accepted[-1] - cost < COST_TOLERANCE * cost:
                runs["converged"] = x.copy()
                raise _Converged(x.copy(), cost, cache["size"])
            accepted.append(cost)
        return jacobian(x)

    runs = {}   # the last Jacobian's replays: (x, base outputs, perturbed outputs per column)

    def jacobian(x):
        """Forward differences of the weighted residuals; the replays are kept, so that the same x
        under new weights (the next pass of the relaxation, the bounds at the end) costs none. At
        the point a pass converged to (:class:`_Converged`: a step that moved the estimates by
        about 1e-3 of their bounds) the sensitivities of the step's start serve."""
        if "x" in runs and (np.array_equal(runs["x"], x) or np.array_equal(runs.get("converged"), x)):
            base, perturbed = runs["base"], runs["perturbed"]
        else:
            base = cache["ys"] if "x" in cache and np.array_equal(cache["x"], x) else simulate(x)
            perturbed = [None] * x.size
            # balance: this process takes the initial-state columns (K full replays' worth) and enough
            # parameter columns to match each of the other workers' share
            own = P if pool is None else min(P, max(int(round((P + K) / workers)) - K, 0))
            pending, remote = [], list(range(own, P))
            if remote:
                theta, d_ic = split(x)
                chunks = [remote[i::workers - 1] for i in range(workers - 1)]
                pending = [(c, pool.submit(_pool_outputs, [theta + steps[j] * np.eye(P)[j] for j in c], d_ic))
                           for c in chunks if c]
            for j in list(range(own)) + list(range(P, x.size)):
                xp = x.copy()
                xp[j] += steps[j]
                perturbed[j] = simulate(xp) if j < P else simulate(xp, only=(j - P) // K, base=base)
            for cols, fut in pending:
                for j, ys in zip(cols, fut.result()):
                    perturbed[j] = ys
            model.window_runs += len(remote) * len(windows)
            runs.update(x=x.copy(), base=base, perturbed=perturbed)
        r0 = weighted_of(base)
        J = np.empty((r0.size, x.size))
        for j, ys in enumerate(perturbed):
            J[:, j] = (weighted_of(ys) - r0) / steps[j]
        return J

    pool = None
    if workers > 1 and P > 1:
        from ..workers import open_pool

        pool = open_pool(workers - 1, _pool_init, (vehicle, params, names, dt, chans, segs, follow))
    x = np.concatenate([model.theta0, np.zeros(K * len(windows))])
    bound = np.concatenate([np.full(P, np.inf), np.tile([IC_BOUNDS[c] for c in initial], len(windows))])
    history, iterations = [], 0
    failed = True
    try:
        ys = simulate(x)
        def noise_estimate(ys):   # R of the relaxation: each channel's residual RMS (at least its noise)
            return [np.maximum(np.sqrt(np.mean(v ** 2, axis=0)), noise)
                    for v in centre([s.measured - y for s, y in zip(segs, ys)])]

        weights = [noise.copy() for _ in segs]   # R starts at the sensors' noise (vehicle.toml)
        for k in range(passes):
            evals = cache.setdefault("evals", 0)
            accepted.clear()
            try:
                sol = least_squares(residual, x, jac=checked_jacobian, method="trf", x_scale=scale,
                                    max_nfev=max_nfev, bounds=(-bound, bound), xtol=1e-10, ftol=1e-10)
                x, cost, size = sol.x, float(sol.cost), sol.fun.size
            except _Converged as done:
                x, cost, size = done.x, done.cost, done.size
            iterations += cache["evals"] - evals
            ys = cache["ys"] if np.array_equal(cache["x"], x) else simulate(x)
            history.append(cost / size)
            if progress is not None:
                progress(k, history[-1], model.replays)
            new = noise_estimate(ys)
            settled = max(float(np.max(np.abs(a / b - 1.0))) for a, b in zip(new, weights)) < R_TOLERANCE
            weights = new
            if settled:
                break
        cache.clear()
        v = residual(x)
        J = jacobian(x)
        theta_f, d_ic_f = split(x)
        perturbed = []
        sigmas = [input_noise_sigma(vehicle, s.part) for s in segs]
        if input_noise_draws > 0 and any(sigmas):    # no sensor noise on any input: no share
            rng = np.random.default_rng(0)
            for _ in range(input_noise_draws):
                noisy = [w for s, sg in zip(segs, sigmas) for w in _with_input_noise(s, vehicle, sg, rng)]
                perturbed.append(weighted_of(model.outputs(segs, noisy, chans, theta_f, d_ic_f)))
        failed = False
    finally:
        model.close()
        if pool is not None:
            from ..workers import close_pool

            close_pool(pool, failed)
    # bounds of the parameters with the initial states as nuisance: the parameter block of the inverse
    M_inv_full, blind = information_inverse(J)
    S_blocks, v_blocks, row = [], [], 0
    for s in segs:
        n, m = s.measured.shape
        Jseg, vseg = J[row:row + n * m].reshape(n, m, -1), v[row:row + n * m].reshape(n, m)
        for c in range(m):
            S_blocks.append(Jseg[:, c, :])
            v_blocks.append(vseg[:, c])
        row += n * m
    coloured = coloured_bounds(S_blocks, v_blocks, M_inv_full)[:P, :P]
    from_inputs = (input_noise_covariance(J, M_inv_full, v, perturbed)[:P, :P] if perturbed
                   else np.zeros((P, P)))
    corr = coloured + from_inputs
    conv = M_inv_full[:P, :P]

    def bound(cov):
        return np.where(blind[:P], np.inf, np.sqrt(np.maximum(np.diag(cov), 0.0)))

    sd_conv, sd_corr = bound(conv), bound(corr)
    d = np.where((sd_corr > 0) & np.isfinite(sd_corr), sd_corr, 1.0)
    theta, d_ic = split(x)
    correlation = corr / np.outer(d, d)
    identified, rejected = classify(names, theta, sd_corr, correlation, max_relative_bound, max_correlation)
    out = params.copy()
    out.name = f"output-error estimate from {params.name or 'the prior'}"
    out.free[:] = False
    for n, value, sd in zip(names, theta, sd_corr):
        if n in identified and np.isfinite(sd):
            out.set(n, float(value), std=float(sd), free=True)
        else:
            out.set(n, float(value))
    out.validate("output-error parameter set")
    rms, tics, bias = {}, {}, {}
    raw = [s.measured - y for s, y in zip(segs, ys)]
    for s, r in zip(segs, raw):
        for j, c in enumerate(chans):
            bias[(s.label, c)] = float(np.mean(r[:, j])) if biased[j] else 0.0
    fin = centre(raw)
    for j, c in enumerate(chans):
        rv = np.concatenate([r[:, j] for r in fin])
        ym = np.concatenate([s.measured[:, j] for s in segs])
        ysim = ym - rv
        rms[c] = float(np.sqrt(np.mean(rv ** 2)))
        tics[c] = float(rms[c] / (np.sqrt(np.mean(ysim ** 2)) + np.sqrt(np.mean(ym ** 2))))
    initial_out = [{"window_start_s": w.a, **{k: float(val) for k, val in d_ic[i].items()}}
                   for i, w in enumerate(windows)]
    return OutputErrorResult(out, names, theta.copy(), sd_conv, sd_corr, correlation, model.theta0.copy(),
                             rms, tics, bias, initial_out, identified, rejected, iterations, model.replays,
                             time.perf_counter() - t_start, history, list(chans),
                             {c: d for seg in segs for c, d in seg.derived.items()}, tuple(initial),
                             tuple(c for c in chans if c in biases), bound(coloured), bound(from_inputs),
                             len(perturbed), follow)

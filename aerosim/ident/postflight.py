"""Step 2 of the postflight identification, with the Cramér-Rao selection (Eq. 33-34).

From the step-1 reconstruction (:mod:`.reconstruction`) the coefficients C_D ... C_n are known as
time histories with the flight state that produced them. Eq. 31 is linear in each gain's F0 and
Fsup, and each parameter belongs to one coefficient, so for a window of the flight and a set of
parameters the update is, per coefficient, the linear least-squares problem

    y_c(t) - C_c(theta_fixed; x(t)) = J_c(x(t)) theta_c + residual,

solved with scipy. Two standard deviations are reported for every estimate (../shared/notes/
sysid-practice.md): the conventional Cramér-Rao bound sigma^2 (J^T J)^-1 (white residuals), and
the bound corrected for coloured residuals by the residual-autocorrelation method
(Morelli & Klein): (J^T J)^-1 J^T R J (J^T J)^-1 with R the Toeplitz matrix of the residuals'
autocorrelation.

Consistent smoothing (the default, ``smoothed_regressors``). Step 1 returns its coefficients
smoothed: to first order S C_true, S the low-pass its random walks and the RTS smoother make of
them, which lags every change faster than the walks allow (the safety-mode transient of DTFT1,
a 3-2-1-1 input). Regressed on plain regressors, that lag biased the estimates by up to 7 sigma.
So both sides are passed through the same linear operators — the smoother's own linearised
transfer S (:class:`SmootherTransfer`) and a zero-phase 5 Hz low-pass L:

    L y_c = L S C_c(theta_fixed) + (L S J_c) theta_c + residual,

with the surface positions as measured (L S filters their noise; what is left is taken out of
J^T J by corrected least squares, its size estimated by passing seeded white noise through L S).
The moment coefficients are placed at the sample times first (:func:`aero_states`), the vanes'
bias uncertainty from step 1 joins the accelerometers' as a common-mode error of the bounds
(:func:`vane_modes`, :func:`bias_modes`), and the correlation check of the selection is made on
the data's covariance without those common modes (they move all the estimates together; they do
not make them indistinguishable). ``smoothed_regressors=False`` fits the plain regressors with
low-passed surfaces instead.

The updated set: the identifiable parameters take their estimates (with their corrected bounds
as 1 sigma); the excited but not identifiable ones of the same coefficients keep their values from
the joint fit (flagged fixed, prior 1 sigma), so that the coefficient model matches the flight it
was fitted to — holding them at the preflight values instead, as the paper does, leaves a model
that replays the flight several times worse (``carry_joint=False`` restores that). With consistent
smoothing the carried values are those of the same joint fit with their preflight prior added (the
maximum a-posteriori estimate, each carried parameter's prior 1 sigma weighed against the fit's
residual variance; the identifiable ones have none): the data alone leave the combinations of them
that they cannot tell apart free, and on a constant-alpha flight such a combination went 166 prior
sigma out (Cm's delta_e x alpha gain against its delta_e gain) and broke the diagnosis of other
flights and manoeuvres. Parameters of coefficients with nothing identifiable, and those not
excited, stay at the prior.

Selection: starting from the candidates (F0 in the subsonic window, Fsup in the supersonic one),
a parameter whose term never rises above the step-1 uncertainty of its coefficient is not excited
and is rejected; then the parameter with the worst relative corrected bound
sigma/|theta_prior| is dropped while that exceeds ``max_relative_bound``, then the weaker of any
pair correlated beyond ``max_correlation``; each rejection keeps its reason. As in the paper, the
subsonic (17-36 s) window informs the F0 and the supersonic (38-44 s) window the Fsup; but Eq. 17's
transonic blend reaches into both (at Mach 1.05, H_sub is still ~0.25), and estimating them
separately with the other window's parameters held leaves biases of up to 20 sigma on synthetic
flights, so the two windows' data are fitted together, F0 and Fsup at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pandas as pd
from scipy.linalg import lstsq

from ..aero import STATE_FIELDS, AeroState, StructuredAeroModel, body_to_wind_matrix
from ..atmosphere import standard_atmosphere
from ..catalog import COEFFICIENTS, is_extension
from ..envelope import envelope_of
from ..errors import AerosimError
from ..flightdata import FlightData
from ..params import ParameterSet
from ..vehicle import Vehicle
from .reconstruction import FlightPathReconstruction, Reconstruction, ReconstructionSettings

SURFACE_CUTOFF_HZ = 2.0
STEP2_CUTOFF_HZ = 5.0     # the low-pass L applied to both sides of the smoothed step 2
DEFAULT_WINDOWS = {"subsonic": (17.0, 36.0, "F0"), "supersonic": (38.0, 44.0, "Fsup")}


@dataclass
class WindowResult:
    """One window's selection and estimates."""

    name: str
    t_start: float
    t_end: float
    candidates: list[str]
    selected: list[str]
    rejected: dict[str, str]
    estimate: dict[str, float] = field(default_factory=dict)
    std_conventional: dict[str, float] = field(default_factory=dict)
    std_corrected: dict[str, float] = field(default_factory=dict)
    correlation: pd.DataFrame | None = None
    residual_rms: dict[str, float] = field(default_factory=dict)


@dataclass
class PostflightResult:
    params: ParameterSet
    prior: ParameterSet
    windows: dict[str, WindowResult]
    reconstruction: Reconstruction

    def table(self, truth: ParameterSet | None = None) -> pd.DataFrame:
        """Table 1 style: preflight value, estimate, conventional and corrected 1 sigma."""
        rows = []
        for w in self.windows.values():
            for n in w.selected:
                row = {"parameter": n, "window": w.name, "preflight": self.prior.value(n),
                       "estimate": w.estimate[n], "std_conventional": w.std_conventional[n],
                       "std_corrected": w.std_corrected[n]}
                if truth is not None:
                    row["truth"] = truth.value(n)
                rows.append(row)
        return pd.DataFrame(rows)


def aero_states(rec: Reconstruction, flight: FlightData, vehicle: Vehicle,
                t_start: float, t_end: float, surface_cutoff_hz: float | None = SURFACE_CUTOFF_HZ,
                moments_at_sample_times: bool = True) -> tuple[AeroState, np.ndarray, np.ndarray, np.ndarray]:
    """The model's states, the coefficient histories (N, 6) and their 1 sigma over a window
    (``surface_cutoff_hz``: the measured surface positions' zero-phase low-pass; None: as measured).

    Step 1's process model holds the coefficients over each step, from one sample to the next.
    The accelerometers pin the force coefficients to the sample times, but the moment
    coefficients are seen only through the rates they integrate into, so the estimate of sample k
    is the moment acting over [t_k, t_k+1], that of the middle of the step: C_l, C_m, C_n are
    returned at the sample times, interpolated between the steps on either side. Left half a step
    early, a fast moment change (a 3-2-1-1 elevator input) biases C_mq by several sigma.
    """
    full = rec.frame
    tf = full["time_s"].to_numpy()
    sel = (tf >= t_start - 1e-9) & (tf <= t_end + 1e-9)
    f = full[sel]
    if len(f) < 20:
        raise AerosimError(f"window [{t_start}, {t_end}] s: {len(f)} reconstructed samples")
    t = f["time_s"].to_numpy()
    V = f["tas_m_s"].to_numpy()
    L = vehicle.length_m
    alpha, beta = f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy()
    m = flight.frame
    # the surface sensors' noise, entering the regressors, biases least squares (errors in
    # variables, amplified by the near-collinear trim deflections of a constant-alpha flight):
    # the positions are low-passed without phase lag below the actuators' bandwidth first
    tm = m["time_s"].to_numpy()
    lowpass = surface_lowpass(tm, surface_cutoff_hz) if surface_cutoff_hz else (lambda x: x)
    surf = {s.name: np.interp(t, tm, lowpass(m[s.channel].to_numpy()))
            for s in vehicle.surfaces if s.channel in m.columns}
    missing = [s.name for s in vehicle.surfaces if s.name not in surf]
    if missing:
        raise AerosimError(f"flight data lacks surface channel(s) {', '.join(s + '_rad' for s in missing)}")
    ctrl = vehicle.pseudo_controls(surf)
    state = AeroState(inputs={name: surf[name] for name in vehicle.inputs},
                      mach=f["mach"].to_numpy(), alpha=alpha, beta=beta,
                      p_hat=f["p_rad_s"].to_numpy() * L / V, q_hat=f["q_rad_s"].to_numpy() * L / V,
                      r_hat=f["r_rad_s"].to_numpy() * L / V,
                      alphadot_hat=np.gradient(alpha, t) * L / V, betadot_hat=np.gradient(beta, t) * L / V,
                      de=ctrl["de"], da=ctrl["da"], dr=ctrl["dr"], tas_m_s=V)
    y = (moments_at_samples(full) if moments_at_sample_times else full[list(COEFFICIENTS)].to_numpy())[sel]
    sig = f[[f"sigma_{c}" for c in COEFFICIENTS]].to_numpy()
    return state, y, sig, t


def moments_at_samples(frame: pd.DataFrame) -> np.ndarray:
    """(N, 6) step-1 coefficients at the sample times: the forces as estimated, the moments
    (estimates of the middle of each step) as the mean of the steps before and after."""
    y = frame[list(COEFFICIENTS)].to_numpy().copy()
    y[1:, 3:] = 0.5 * (y[1:, 3:] + y[:-1, 3:])
    return y


class SmootherTransfer:
    """Step 1's smoothing of the coefficients, applied to other histories (its transfer S).

    The step-1 coefficients are random walks seen through the dynamics; the RTS smoother returns,
    to first order, S C_true + noise, with S a low-pass of the coefficient histories (it lags a
    fast transient and rounds a surface step). Regressing S C_true on unsmoothed regressors biases
    step 2 wherever the flight moves faster than the walks allow; regressing it on S J does not,
    since Eq. 31 is linear in the updated parameters: S C(theta) = S pred + S J (theta - theta0).
    S is the smoother's own linearisation (:class:`~aerosim.ukf.SmootherLinearisation`), with the
    body-axis force coefficients of step 1 rotated to and from the wind axes of the model.
    """

    def __init__(self, rec: Reconstruction):
        if rec.linear is None:
            raise AerosimError("the reconstruction was not run with linearise=True")
        self.lin = rec.linear
        f = rec.frame
        self.Lwb = body_to_wind_matrix(f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy())

    def __call__(self, D: np.ndarray) -> np.ndarray:
        """D (N, 6, K): coefficient histories (C_D C_S C_L C_l C_m C_n) over the reconstruction's
        rows -> (N, 6, K), as step 1 would have returned them."""
        body = D.copy()
        body[:, :3, :] = np.einsum("nji,njk->nik", self.Lwb, D[:, :3, :])   # wind -> body: L^T
        out = self.lin.response(list(range(10, 16)), body)[:, 10:16, :]
        out[:, :3, :] = np.einsum("nij,njk->nik", self.Lwb, out[:, :3, :])
        return out

    def columns(self, J: np.ndarray, ci: int) -> np.ndarray:
        """(N, K) histories of coefficient ``ci`` -> the same coefficient as step 1 sees them."""
        D = np.zeros((J.shape[0], 6, J.shape[1]))
        D[:, ci, :] = J
        return self(D)[:, ci, :]


def surface_lowpass(time_s: np.ndarray, cutoff_hz: float = SURFACE_CUTOFF_HZ):
    """The zero-phase low-pass (4th-order Butterworth at SURFACE_CUTOFF_HZ, forward-backward)
    applied to measured surface positions sampled at ``time_s``."""
    from scipy.signal import butter, filtfilt

    fs = 1.0 / float(np.median(np.diff(time_s)))
    b, a = butter(4, min(cutoff_hz / (0.5 * fs), 0.99))
    return lambda x, axis=-1: filtfilt(b, a, x, axis=axis)


def control_noise_variance(vehicle: Vehicle, flight: FlightData,
                           cutoff_hz: float | None = SURFACE_CUTOFF_HZ) -> dict[str, float]:
    """Noise variance of the pseudo-controls (de, da, dr): the surface sensors' noise (vehicle.toml
    sensor ``surfaces``), through the mixing and the low-pass used on them (None: unfiltered)."""
    sensor = next((s for s in vehicle.sensors if s.name == "surfaces"), None)
    if sensor is None:
        return {}
    gain = 1.0
    if cutoff_hz:
        lowpass = surface_lowpass(flight.frame["time_s"].to_numpy(), cutoff_hz)
        white = np.random.default_rng(0).normal(0.0, 1.0, 40000)
        gain = float(np.var(lowpass(white)[1000:-1000]))  # variance ratio of the filter
    return {c: gain * sum(w ** 2 * float(sensor.noise.get(f"{s}_rad", 0.0)) ** 2
                          for s, w in vehicle.mixing.get(c, {}).items()) for c in ("de", "da", "dr")}


def bias_modes(rec: Reconstruction, vehicle: Vehicle, t_start: float, t_end: float) -> np.ndarray:
    """(N, 6, 3) common-mode errors of the coefficient histories from the accelerometer biases:
    step 1 infers the force coefficients from a = F/m + b, so a bias error db shifts C_X, C_Y, C_Z
    by -m db / (qbar S) over the whole window at once (times its step-1 1 sigma)."""
    f = rec.frame
    f = f[(f["time_s"] >= t_start - 1e-9) & (f["time_s"] <= t_end + 1e-9)]
    qs = 0.5 * standard_atmosphere().density(f["h_m"].to_numpy()) * f["tas_m_s"].to_numpy() ** 2 * vehicle.area_m2
    Lwb = body_to_wind_matrix(f["alpha_rad"].to_numpy(), f["beta_rad"].to_numpy())
    sig_b = np.array([float(f[f"sigma_b_a{k}"].mean()) for k in "xyz"])
    out = np.zeros((len(f), 6, 3))
    out[:, :3, :] = Lwb * (-vehicle.mass_kg / qs)[:, None, None] * sig_b[None, None, :]
    return out


def vane_modes(rec: Reconstruction, params: ParameterSet, state: AeroState, t_start: float, t_end: float,
               step: float = 1e-4) -> np.ndarray:
    """(N, 6, 2) common-mode errors of the model's side from the vane biases: the reconstructed
    alpha and beta carry step 1's error in b_alpha and b_beta, a constant offset over the flight,
    which moves every regressor by dC/dalpha (dC/dbeta) times it (times its step-1 1 sigma).
    ``state``: the model's states over the window (or over all rows of the reconstruction)."""
    import dataclasses

    f = rec.frame
    f = f[(f["time_s"] >= t_start - 1e-9) & (f["time_s"] <= t_end + 1e-9)]
    model = StructuredAeroModel(params)
    out = np.zeros((state.mach.size, 6, 2))
    for k, (field_, bias) in enumerate((("alpha", "b_alpha"), ("beta", "b_beta"))):
        x = getattr(state, field_)
        up = model.coefficients(dataclasses.replace(state, **{field_: x + step})).as_array()
        down = model.coefficients(dataclasses.replace(state, **{field_: x - step})).as_array()
        out[:, :, k] = (up - down) / (2 * step) * float(f[f"sigma_{bias}"].mean())
    return out


def coloured_covariance(J: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Conventional and residual-autocorrelation-corrected covariance of a linear LS estimate
    (:func:`coloured_bounds` with one residual block, scaled by N / dof)."""
    N, P = J.shape
    JtJ_inv = np.linalg.pinv(J.T @ J)
    dof = max(N - P, 1)
    return JtJ_inv * float(r @ r) / dof, coloured_bounds([J], [r], JtJ_inv) * (N / dof)


def coloured_bounds(S_blocks: list[np.ndarray], v_blocks: list[np.ndarray], M_inv: np.ndarray) -> np.ndarray:
    """M^-1 (sum_b S_b^T Rvv_b S_b) M^-1, each block one channel of one manoeuvre (already weighted).

    Rvv_b is the Toeplitz matrix of the block's residual autocorrelation with a Bartlett taper out
    to three times the lag where the correlation first falls inside its 2/sqrt(N) band (at most N/4);
    the sum over all lags would cancel the part of every sensitivity the residuals are orthogonal to.
    """
    P = M_inv.shape[0]
    inner = np.zeros((P, P))
    for S, v in zip(S_blocks, v_blocks):
        N = v.size
        vc = v - v.mean()
        acf = np.correlate(vc, vc, mode="full")[N - 1:] / N
        rho = acf / max(acf[0], 1e-300)
        below = np.flatnonzero(rho < 2.0 / np.sqrt(N))
        k0 = int(below[0]) if below.size else N // 4
        L = int(min(max(3 * k0, 1), N // 4))
        inner += acf[0] * S.T @ S
        for k in range(1, L + 1):
            w = acf[k] * (1.0 - k / (L + 1))
            C = S[k:].T @ S[:-k]
            inner += w * (C + C.T)
    return M_inv @ inner @ M_inv


#: d(basis)/d(control) of the basis functions that hold a control: the noise of a measured
#: deflection (errors in variables) enters a regressor column through this factor.
_CONTROL_BASIS = {"de": ("de", lambda s: 1.0), "de_alpha": ("de", lambda s: s.alpha),
                  "de2": ("de", lambda s: 2 * s.de), "de3": ("de", lambda s: 3 * s.de ** 2),
                  "da": ("da", lambda s: 1.0), "da_alpha": ("da", lambda s: s.alpha),
                  "da2": ("da", lambda s: 2 * s.da), "da_absda": ("da", lambda s: 2 * np.abs(s.da)),
                  "dr": ("dr", lambda s: 1.0), "dr_alpha": ("dr", lambda s: s.alpha),
                  "dr2": ("dr", lambda s: 2 * s.dr), "dr_absdr": ("dr", lambda s: 2 * np.abs(s.dr))}


def _noise_columns(model: StructuredAeroModel, state: AeroState, names: list[str]) -> list:
    """Per parameter, (control, d(regressor)/d(control) history) if its basis holds a control."""
    from ..mach import mach_function_jacobian

    cols = []
    for n in names:
        gi, pi = model.params.index(n)
        basis = model.params.catalog[gi].basis
        if basis not in _CONTROL_BASIS:
            cols.append(None)
            continue
        ctrl, dphi = _CONTROL_BASIS[basis]
        _, dF = mach_function_jacobian(state.mach, model.params.values[gi][None, :])
        cols.append((ctrl, dF[:, 0, pi] * dphi(state)))
    return cols


def regressor_noise(model: StructuredAeroModel, state: AeroState, names: list[str],
                    control_var: dict[str, float] | None, smoothed: "_Smoothed | None" = None,
                    realisations: int = 16) -> np.ndarray | None:
    """E[dJ^T dJ]: what the measured controls' noise adds to J^T J for the columns ``names``
    (first order in the noise; the controls' noises independent of each other).

    On plain regressors this is a sum over the samples. On smoothed ones (``smoothed``: the
    columns are step 1's smoothing S of the regressors over all reconstructed rows) the noise is
    coloured by S, and E[(S dJ)^T (S dJ)] is estimated from ``realisations`` seeded white-noise
    histories passed through S."""
    if not control_var:
        return None
    cols = _noise_columns(model, smoothed.state if smoothed is not None else state, names)
    if all(c is None for c in cols):
        return None
    P = len(names)
    if smoothed is None:
        S = np.zeros((P, P))
        for i, ci in enumerate(cols):
            for j, cj in enumerate(cols):
                if ci is not None and cj is not None and ci[0] == cj[0]:
                    S[i, j] = float(np.sum(ci[1] * cj[1])) * control_var.get(ci[0], 0.0)
        return S
    rng = np.random.default_rng(0)
    N = smoothed.state.mach.size
    ci_coef = int(model.jacobian(smoothed.state, names[:1]).coefficient_index[0])
    noise = {c: rng.normal(0.0, np.sqrt(control_var.get(c, 0.0)), (realisations, N)) for c in ("de", "da", "dr")}
    D = np.zeros((N, P * realisations))
    for i, c in enumerate(cols):
        if c is not None:
            D[:, i * realisations:(i + 1) * realisations] = (noise[c[0]] * c[1][None, :]).T
    SD = smoothed.columns(D, ci_coef).reshape(-1, P, realisations)
    return np.einsum("nir,njr->ij", SD, SD) / realisations


@dataclass
class _Smoothed:
    """Step 2 on smoothed regressors: the transfer, the state over all reconstructed rows, and
    which of those rows the windows hold."""

    transfer: SmootherTransfer
    state: AeroState
    rows: np.ndarray
    lowpass: Callable[[np.ndarray], np.ndarray]   # zero-phase low-pass along axis 0, on both sides
    pred: np.ndarray | None = None    # L S applied to the model's coefficients, (N_rows, 6)

    def columns(self, J: np.ndarray, ci: int) -> np.ndarray:
        """L S J over the windows' rows (J over all reconstructed rows)."""
        return self.lowpass(self.transfer.columns(J, ci))[self.rows]


@dataclass
class _Regression:
    """One coefficient's linear regression target = J theta + residual (``S``: the regressors'
    noise, taken out of J^T J by corrected least squares; None for none)."""

    J: np.ndarray
    target: np.ndarray
    S: np.ndarray | None
    theta0: np.ndarray

    def map_estimate(self, names: list[str], prior_std: dict[str, float]) -> np.ndarray:
        """The estimate with a Gaussian prior of 1 sigma ``prior_std[n]`` about theta0 on the
        parameters named there (maximum a posteriori; each prior weighed against the residual
        variance of the fit without priors)."""
        J, target = self.J, self.target
        noise_var = float(np.mean((target - J @ lstsq(J, target)[0]) ** 2))
        weight = np.array([noise_var / prior_std[n] ** 2 if n in prior_std else 0.0 for n in names])
        normal = J.T @ J - (self.S if self.S is not None else 0.0) + np.diag(weight)
        return np.linalg.solve(normal, J.T @ target + weight * self.theta0)


def _fit_coefficient(model: StructuredAeroModel, state: AeroState, y_c: np.ndarray, names: list[str],
                     modes: np.ndarray | None = None, control_var: dict[str, float] | None = None,
                     pred: np.ndarray | None = None, smoothed: _Smoothed | None = None):
    """Least-squares update of the parameters ``names`` (all of one coefficient; F0/Fsup: linear).

    ``modes`` (N, K): common-mode errors of the data (1 sigma each, e.g. from the estimated sensor
    biases), whose effect on the estimate is added to both covariances. ``control_var``: noise
    variance of the measured controls, taken out of J^T J (corrected least squares): on a
    constant-alpha flight the control terms are nearly collinear with the static ones, and plain
    least squares is biased by several sigma by 0.05 deg of surface-sensor noise. ``smoothed``:
    regress on L S J instead (module docstring); ``state`` then only names the windows' rows.

    Returns the estimate, its conventional and corrected covariances (common modes included),
    the residuals, the corrected covariance from the data alone, and the regression itself."""
    theta0 = np.array([model.params.value(n) for n in names])
    if smoothed is None:
        jac = model.jacobian(state, names)
        J = jac.values
        ci = int(jac.coefficient_index[0])
        pred = (model.coefficients(state).as_array() if pred is None else pred)[:, ci]
        S = regressor_noise(model, state, names, control_var)
    else:  # S C(theta) = S pred + S J (theta - theta0)
        jac = model.jacobian(smoothed.state, names)
        ci = int(jac.coefficient_index[0])
        J = smoothed.columns(jac.values, ci)
        pred = smoothed.pred[:, ci]
        S = regressor_noise(model, state, names, control_var, smoothed)
    target = y_c - pred + J @ theta0          # exact for parameters that enter linearly
    theta = lstsq(J, target)[0]
    if S is not None:
        JtJ = J.T @ J
        try:
            np.linalg.cholesky(JtJ - S)
            theta = np.linalg.solve(JtJ - S, J.T @ target)
        except np.linalg.LinAlgError:
            pass  # the correction would leave no positive definite system: plain least squares
    r = target - J @ theta
    conv, corr = coloured_covariance(J, r)
    from_data = corr
    if modes is not None and modes.size:
        A = np.linalg.pinv(J.T @ J) @ J.T
        Am = A @ modes
        conv, corr = conv + Am @ Am.T, corr + Am @ Am.T
    return theta, conv, corr, r, from_data, _Regression(J, target, S, theta0)


def _select_and_fit(params: ParameterSet, state: AeroState, y: np.ndarray, sigma: np.ndarray,
                    candidates: list[str], max_relative_bound: float, max_correlation: float,
                    prior: ParameterSet, min_excitation: float, modes: np.ndarray | None = None,
                    control_var: dict[str, float] | None = None, smoothed: _Smoothed | None = None,
                    carried_prior: bool = False):
    rejected: dict[str, str] = {}
    model = StructuredAeroModel(params)
    if smoothed is not None:
        full = model.coefficients(smoothed.state).as_array()
        smoothed.pred = smoothed.lowpass(smoothed.transfer(full[:, :, None])[:, :, 0])[smoothed.rows]
    # excitation first: a term whose contribution theta_prior * dC/dtheta stays below the
    # coefficient's step-1 uncertainty cannot be told from the reconstruction's own errors
    jac = model.jacobian(state, candidates) if candidates else None
    active = []
    weak: dict[str, float] = {}
    for k, n in enumerate(candidates):
        col = jac.values[:, k]
        ci = int(jac.coefficient_index[k])
        contribution = float(np.sqrt(np.mean((col * prior.value(n)) ** 2)))
        noise = float(np.sqrt(np.mean(sigma[:, ci] ** 2)))
        ratio = contribution / max(noise, 1e-12)
        if contribution == 0.0:
            rejected[n] = "no sensitivity in this window"
        elif ratio < min_excitation:
            rejected[n] = (f"not excited: its term contributes {ratio:.2g} x the step-1 uncertainty of "
                           f"{COEFFICIENTS[ci]} (< {min_excitation:g})")
        else:
            active.append(n)
            if ratio < 1.0:  # in the joint fit (so it cannot bias the others), but not identifiable
                weak[n] = ratio
    # every excited parameter of a coefficient is estimated jointly, so that a poorly determined
    # one cannot bias the others by being held at its preflight value; the marginal corrected
    # bounds of that joint fit then decide which are identifiable
    est, conv_sd, corr_sd, corr_mat, res_rms = {}, {}, {}, {}, {}
    pred = model.coefficients(state).as_array()
    for ci, c in enumerate(COEFFICIENTS):
        names = [n for n in active if model.params.catalog[model.params.index(n)[0]].coefficient == c]
        if not names:
            continue
        theta, conv, corr, r, from_data, regression = _fit_coefficient(model, state, y[:, ci], names,
                                                           None if modes is None else modes[:, ci, :],
                                                           control_var, pred, smoothed)
        sd = np.sqrt(np.maximum(np.diag(corr), 0.0))
        # the correlation check asks whether the data tell the parameters apart: from the data's
        # covariance, without the common-mode sensor-bias errors, which move them all together
        # (the plain step 2 of earlier releases checks the covariance with them)
        basis = from_data if smoothed is not None else corr
        d = np.sqrt(np.maximum(np.diag(basis), 1e-300))
        rho = basis / np.outer(d, d)
        corr_mat[c] = pd.DataFrame(rho, index=names, columns=names)
        res_rms[c] = float(np.sqrt(np.mean(r ** 2)))
        for k, n in enumerate(names):
            est[n], conv_sd[n], corr_sd[n] = float(theta[k]), float(np.sqrt(max(conv[k, k], 0))), float(sd[k])
        ok = list(range(len(names)))
        rel = {k: sd[k] / max(abs(prior.value(names[k])), 1e-6) for k in ok}
        for k in list(ok):
            if names[k] in weak:
                rejected[names[k]] = (f"weakly excited: its term contributes {weak[names[k]]:.2g} x the step-1 "
                                      f"uncertainty of {c} (< 1); estimated jointly, not identifiable")
                ok.remove(k)
        for k in sorted(ok, key=lambda k: -rel[k]):
            if rel[k] > max_relative_bound:
                rejected[names[k]] = f"relative Cramér-Rao bound {rel[k]:.3g} > {max_relative_bound:g}"
                ok.remove(k)
        changed = True
        while changed:  # among the survivors, the weaker of a highly correlated pair goes
            changed = False
            pairs = [(abs(rho[i, j]), i, j) for i in ok for j in ok if i < j and abs(rho[i, j]) > max_correlation]
            if pairs:
                _, i, j = max(pairs)
                drop, keep = (i, j) if rel[i] >= rel[j] else (j, i)
                rejected[names[drop]] = (f"correlation {rho[i, j]:+.3f} with {names[keep]} beyond "
                                         f"{max_correlation:g}")
                ok.remove(drop)
                changed = True
        carried = [names[k] for k in range(len(names)) if k not in ok]
        if carried_prior and carried and ok:
            # the data leave the carried parameters' combinations that they cannot tell apart free to
            # wander (e.g. the elevator's Cm terms along delta_e x alpha at DTFT1's constant alpha);
            # their preflight prior holds those combinations and nothing the data determine
            theta = regression.map_estimate(names, {n: float(prior.std[prior.index(n)]) for n in carried})
            for k, n in enumerate(names):
                est[n] = float(theta[k])
    selected = [n for n in active if n not in rejected]
    return selected, rejected, est, conv_sd, corr_sd, corr_mat, res_rms




def window_half(flight: FlightData, vehicle: Vehicle, start: float, end: float) -> str:
    """The half of Eq. 16 a stretch of flight informs: ``Fsup`` if it is supersonic on average
    (and the vehicle is not subsonic-only), else ``F0``."""
    t = flight.time_s
    sel = (t >= start - 1e-9) & (t <= end + 1e-9)
    return "Fsup" if not vehicle.subsonic_only and float(np.mean(flight["mach"][sel])) > 1.0 else "F0"


def default_windows(flight: FlightData, vehicle: Vehicle) -> dict[str, tuple[float, float, str]]:
    """The paper's DTFT1 windows (:data:`DEFAULT_WINDOWS`) for a flight of that shape — covering
    17-44 s, supersonic over 38-44 s — else the whole flight, as one window of its half of Eq. 16."""
    t = flight.time_s
    if (not vehicle.subsonic_only and t[0] <= 17.0 and t[-1] >= 44.0
            and window_half(flight, vehicle, 38.0, 44.0) == "Fsup"):
        return DEFAULT_WINDOWS
    a, b = float(t[0]), float(t[-1])
    return {"flight": (a, b, window_half(flight, vehicle, a, b))}


def candidates_for(params: ParameterSet, which: str) -> list[str]:
    """F0 or Fsup of every gain whose value in ``params`` is not identically zero, and of every
    additional input's or further term's gain left free (a new one's gains start at zero)."""
    k = 0 if which == "F0" else 6
    return [f"{t.name}.{which}" for gi, t in enumerate(params.catalog)
            if params.values[gi, k] != 0.0 or (is_extension(t) and params.free[gi, k])]


def identify_flight(flight: FlightData, vehicle: Vehicle, prior: ParameterSet,
                    windows: dict[str, tuple[float, float, str]] | None = None,
                    max_relative_bound: float = 0.2, max_correlation: float = 0.9, min_excitation: float = 0.1,
                    settings: ReconstructionSettings | None = None, carry_joint: bool = True,
                    smoothed_regressors: bool = True) -> PostflightResult:
    """Two-step postflight identification: step-1 reconstruction, then selection and update
    over ``windows`` (name -> (start, end, 'F0' or 'Fsup'); default :func:`default_windows`).

    ``smoothed_regressors``: step 2 regresses the step-1 coefficients on regressors passed through
    the same smoothing (:class:`SmootherTransfer`), with the surfaces as measured; False: the plain
    step 2 of earlier releases — plain regressors, surfaces low-passed (corrected least squares for
    their noise), the coefficients as step 1 stamps them, accelerometer-bias modes only, the carried
    parameters as the data alone put them."""
    windows = windows or default_windows(flight, vehicle)
    t0 = min(w[0] for w in windows.values())
    t1 = max(w[1] for w in windows.values())
    rec = FlightPathReconstruction(vehicle, settings).run(flight, t0, t1, linearise=smoothed_regressors)
    smoothed = None
    if smoothed_regressors:
        state_all, y_all, sig_all, t_all = aero_states(rec, flight, vehicle, t0, t1, surface_cutoff_hz=None)
        rows = np.concatenate([np.flatnonzero((t_all >= a - 1e-9) & (t_all <= b + 1e-9))
                               for (a, b, _) in windows.values()])
        filt = surface_lowpass(t_all, STEP2_CUTOFF_HZ)
        lowpass = lambda a: filt(np.asarray(a), axis=0)  # noqa: E731
        smoothed = _Smoothed(SmootherTransfer(rec), state_all, rows, lowpass)
        state = state_all.take(rows)
        y, sig = lowpass(y_all)[rows], sig_all[rows]
    else:
        data = [aero_states(rec, flight, vehicle, a, b, moments_at_sample_times=False) for (a, b, _) in windows.values()]
        state = AeroState(**{k: np.concatenate([getattr(d[0], k) for d in data]) for k in STATE_FIELDS},
                          inputs={k: np.concatenate([d[0].inputs[k] for d in data]) for k in vehicle.inputs},
                          tas_m_s=np.concatenate([d[0].tas_m_s for d in data]))
        y = np.concatenate([d[1] for d in data])
        sig = np.concatenate([d[2] for d in data])
    modes = np.concatenate([bias_modes(rec, vehicle, a, b) for (a, b, _) in windows.values()])
    if smoothed is not None:  # the vanes' offsets seen through the same smoothing as the regressors
        vm = vane_modes(rec, prior, smoothed.state, t0, t1)
        vm = np.stack([smoothed.lowpass(smoothed.transfer(vm[:, :, k:k + 1])[:, :, 0]) for k in range(2)], -1)
        modes = np.concatenate([modes, vm[smoothed.rows]], axis=2)
    params = prior.copy()
    params.name = f"postflight update of {prior.name or 'preflight'}"
    which_of = {name: which for name, (_, _, which) in windows.items()}
    cands = [c for name in windows for c in candidates_for(prior, which_of[name])]
    active, rejected, est, conv_sd, corr_sd, corr_mat, res_rms = _select_and_fit(
        params, state, y, sig, cands, max_relative_bound, max_correlation, prior, min_excitation, modes,
        control_noise_variance(vehicle, flight, None if smoothed_regressors else SURFACE_CUTOFF_HZ), smoothed,
        carried_prior=carry_joint and smoothed_regressors)
    rec.linear = None  # large, and of no use once step 2 is done
    # identifiable parameters take their estimates; with ``carry_joint`` the excited but not
    # identifiable ones keep their joint-fit values too (the coefficient model then matches the
    # flight it was fitted to), otherwise they return to the prior, as in the paper
    coefficient_of = lambda n: params.catalog[params.index(n)[0]].coefficient  # noqa: E731
    informed = {coefficient_of(n) for n in active}
    for n in est:
        carry = carry_joint and coefficient_of(n) in informed
        if n in active or carry:
            params.set(n, est[n], std=corr_sd[n] if n in active else prior.std[prior.index(n)])
    results: dict[str, WindowResult] = {}
    for name, (a, b, which) in windows.items():
        mine = lambda n: n.endswith("." + which)  # noqa: E731
        results[name] = WindowResult(
            name, a, b, [c for c in cands if mine(c)], [n for n in active if mine(n)],
            {n: r for n, r in rejected.items() if mine(n)},
            {n: est[n] for n in active if mine(n)}, {n: conv_sd[n] for n in active if mine(n)},
            {n: corr_sd[n] for n in active if mine(n)}, None, res_rms)
    params.free[:] = False
    for w in results.values():
        for n in w.selected:
            params.set(n, free=True)
    params.envelope = envelope_of(state.mach, state.alpha, state.beta, state.q_hat, state.de)
    params.validate("postflight parameter set")
    return PostflightResult(params, prior, results, rec)

"""The Mach characteristic function of the structured model (Eq. 16-17).

Every gain of the model (static F, rotational G, unsteady A/B and control gains) is a function of
the flight Mach number of the form of Eq. 16,

.. math::

    \\mathcal F(M) = F_0 H_{sub}(M) \\sqrt{\\frac{\\varepsilon + m(1 + h_1 M^2 + h_2 M^3)}
                                            {\\varepsilon + m |1 - M^\\xi|^2}}
                   + F_{sup} H_{sup}(M) \\frac{1 + g_1 M^{y_1}}{1 + g_2 M^{y_2}},

with the sigmoids of Eq. 17, :math:`H_{sub} = (\\tanh h(1-M) + 1)/2` and
:math:`H_{sup} = (\\tanh h(M-1) + 1)/2 = 1 - H_{sub}`. They are evaluated in the exactly equal
logistic form :math:`H_{sub} = 1/(1+e)`, :math:`H_{sup} = e/(1+e)` with :math:`e = \\exp 2h(M-1)`,
which keeps full relative precision where one of them is tiny (``(1 - tanh)/2`` does not) and
needs only ``exp``, which JSBSim's function language has (it has no ``tanh``).

One gain carries the 11 parameters of Eq. 16 plus its own transonic sharpness ``h``: the 12
parameters of :data:`PARAM_NAMES`, in that order, form the last axis of every parameter array here.

Notes
-----
* :math:`|1 - M^\\xi|^2 = (1 - M^\\xi)^2` for real arguments; the derivative with respect to
  :math:`\\xi` is taken on that form.
* At ``M = 0`` the powers are evaluated as limits (``M**y -> 0`` for ``y > 0``, ``1`` for
  ``y = 0``) and ``M**y ln M -> 0``; exponents must therefore be ``xi > 0``, ``y1, y2 >= 0``
  (see :func:`check_mach_parameters`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import ParameterError

#: The 12 parameters of one gain: the 11 of Eq. 16 and the transonic sharpness ``h`` of Eq. 17.
PARAM_NAMES: tuple[str, ...] = ("F0", "m", "eps", "h1", "h2", "xi", "Fsup", "g1", "y1", "g2", "y2", "h")
N_PARAMS = len(PARAM_NAMES)
(I_F0, I_M, I_EPS, I_H1, I_H2, I_XI, I_FSUP, I_G1, I_Y1, I_G2, I_Y2, I_H) = range(N_PARAMS)

#: Shape parameters that make Eq. 16 a plain blend of two constants, F0 below and Fsup above M = 1:
#: with m = 0 the subsonic root is exactly 1, with g1 = g2 = 0 the supersonic ratio is exactly 1.
NEUTRAL_SHAPE = {"m": 0.0, "eps": 1.0, "h1": 0.0, "h2": 0.0, "xi": 2.0,
                 "g1": 0.0, "y1": 1.0, "g2": 0.0, "y2": 1.0, "h": 10.0}

#: Mach range on which a parameter set must be well defined [-].
VALID_MACH_RANGE = (0.0, 3.0)

_TINY_MACH = 1e-300  # ln(0) stand-in: exp(y * ln(1e-300)) underflows to 0 for any y > 0.4
_MAX_EXP = 700.0     # exp(700) is finite: the logistic form of Eq. 17 never meets inf/inf


def _split(theta: np.ndarray):
    theta = np.asarray(theta, dtype=float)
    if theta.shape[-1] != N_PARAMS:
        raise ParameterError(f"Mach-function parameters need a last axis of {N_PARAMS} "
                             f"({', '.join(PARAM_NAMES)}); got shape {theta.shape}")
    return [theta[..., i] for i in range(N_PARAMS)]


@dataclass
class _Parts:
    """Intermediate quantities of Eq. 16 shared by the value and its derivatives."""

    lnM: np.ndarray
    M2: np.ndarray
    M3: np.ndarray
    Mxi: np.ndarray
    P: np.ndarray      # 1 + h1 M^2 + h2 M^3
    N: np.ndarray      # eps + m P
    D: np.ndarray      # eps + m (1 - M^xi)^2
    S: np.ndarray      # sqrt(N / D)
    Hsub: np.ndarray
    Hsup: np.ndarray
    My1: np.ndarray
    My2: np.ndarray
    den: np.ndarray    # 1 + g2 M^y2
    R: np.ndarray      # (1 + g1 M^y1) / den


def _parts(mach: np.ndarray, theta: np.ndarray) -> _Parts:
    F0, m, eps, h1, h2, xi, Fsup, g1, y1, g2, y2, h = _split(theta)
    M = mach
    lnM = np.log(np.maximum(M, _TINY_MACH))
    M2 = M * M
    M3 = M2 * M
    Mxi = np.exp(xi * lnM)
    P = 1.0 + h1 * M2 + h2 * M3
    N = eps + m * P
    one_minus = 1.0 - Mxi
    D = eps + m * one_minus * one_minus
    S = np.sqrt(N / D)
    e = np.exp(np.minimum(2.0 * h * (M - 1.0), _MAX_EXP))
    Hsub = 1.0 / (1.0 + e)
    Hsup = e * Hsub
    My1 = np.exp(y1 * lnM)
    My2 = np.exp(y2 * lnM)
    den = 1.0 + g2 * My2
    R = (1.0 + g1 * My1) / den
    return _Parts(lnM, M2, M3, Mxi, P, N, D, S, Hsub, Hsup, My1, My2, den, R)


def _broadcast_mach(mach, theta) -> tuple[np.ndarray, np.ndarray]:
    mach = np.asarray(mach, dtype=float)
    theta = np.asarray(theta, dtype=float)
    if np.any(mach < 0) or not np.all(np.isfinite(mach)):
        raise ParameterError("Mach number must be finite and >= 0")
    if theta.ndim == 2 and mach.ndim >= 1:
        mach = mach[..., None]  # (N,) Mach x (G, 12) gains -> (N, G)
    return mach, theta


def mach_function(mach, theta) -> np.ndarray:
    """Evaluate Eq. 16 (with the sigmoids of Eq. 17).

    Parameters
    ----------
    mach : array_like, shape (N,) or scalar
        Flight Mach number [-], ``>= 0``.
    theta : array_like, shape (12,) or (G, 12)
        Parameters of one gain or of G gains, in the order of :data:`PARAM_NAMES`.

    Returns
    -------
    ndarray
        Shape ``(N,)`` for one gain, ``(N, G)`` for G gains (scalar Mach drops the N axis).
    """
    mach, theta = _broadcast_mach(mach, theta)
    if theta.ndim == 2 and mach.ndim == 2:
        return GainSet(theta).values(mach[:, 0])
    p = _parts(mach, theta)
    return theta[..., I_F0] * p.Hsub * p.S + theta[..., I_FSUP] * p.Hsup * p.R


def mach_function_jacobian(mach, theta) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 16 and its analytic derivatives with respect to all 12 parameters.

    Parameters
    ----------
    mach : array_like, shape (N,) or scalar
        Flight Mach number [-].
    theta : array_like, shape (12,) or (G, 12)
        Gain parameters (order of :data:`PARAM_NAMES`).

    Returns
    -------
    value : ndarray, shape (N,) or (N, G)
        Eq. 16.
    jac : ndarray, shape value.shape + (12,)
        ``jac[..., k] = d value / d theta_k``.

    Notes
    -----
    With :math:`T_1 = F_0 H_{sub} S`, :math:`S = \\sqrt{N/D}` and :math:`T_2 = F_{sup} H_{sup} R`:
    :math:`\\partial T_1/\\partial\\varepsilon = T_1 (1/N - 1/D)/2`,
    :math:`\\partial T_1/\\partial m = T_1 (P/N - (1-M^\\xi)^2/D)/2`,
    :math:`\\partial T_1/\\partial h_1 = T_1 m M^2/(2N)`,
    :math:`\\partial T_1/\\partial\\xi = T_1 m (1-M^\\xi) M^\\xi \\ln M / D`,
    :math:`\\partial T_2/\\partial g_2 = -T_2 M^{y_2}/(1+g_2M^{y_2})`, and
    :math:`\\partial H_{sub}/\\partial h = -\\partial H_{sup}/\\partial h = (1-M)(1-\\tanh^2)/2
    = 2(1-M) H_{sub} H_{sup}`.
    """
    mach, theta = _broadcast_mach(mach, theta)
    F0, m, eps, h1, h2, xi, Fsup, g1, y1, g2, y2, h = _split(theta)
    p = _parts(mach, theta)
    T1 = F0 * p.Hsub * p.S
    T2 = Fsup * p.Hsup * p.R
    value = T1 + T2
    jac = np.empty(value.shape + (N_PARAMS,))
    half_T1_over_N = 0.5 * T1 / p.N
    half_T1_over_D = 0.5 * T1 / p.D
    one_minus = 1.0 - p.Mxi
    jac[..., I_F0] = p.Hsub * p.S
    jac[..., I_M] = half_T1_over_N * p.P - half_T1_over_D * one_minus * one_minus
    jac[..., I_EPS] = half_T1_over_N - half_T1_over_D
    jac[..., I_H1] = half_T1_over_N * m * p.M2
    jac[..., I_H2] = half_T1_over_N * m * p.M3
    jac[..., I_XI] = 2.0 * half_T1_over_D * m * one_minus * p.Mxi * p.lnM
    jac[..., I_FSUP] = p.Hsup * p.R
    Fsup_Hsup_over_den = Fsup * p.Hsup / p.den
    jac[..., I_G1] = Fsup_Hsup_over_den * p.My1
    jac[..., I_Y1] = Fsup_Hsup_over_den * g1 * p.My1 * p.lnM
    T2_over_den = T2 / p.den
    jac[..., I_G2] = -T2_over_den * p.My2
    jac[..., I_Y2] = -T2_over_den * g2 * p.My2 * p.lnM
    dHsub_dh = 2.0 * (1.0 - mach) * p.Hsub * p.Hsup  # = (1 - M)(1 - tanh^2)/2
    jac[..., I_H] = dHsub_dh * (F0 * p.S - Fsup * p.R)
    return value, jac


class GainSet:
    """Eq. 16 for a fixed set of G gains, arranged for speed.

    Holds each parameter as a contiguous length-G array, evaluates Mach in chunks that keep the
    (chunk, G) temporaries in cache, and skips exactly-zero work: a gain with ``F0 = 0`` has no
    subsonic part and one with ``Fsup = 0`` no supersonic part (the Jacobian keeps all terms).

    Parameters
    ----------
    theta : array_like, shape (G, 12)
        Gain parameters in the order of :data:`PARAM_NAMES`.
    """

    chunk = 1024

    def __init__(self, theta):
        theta = np.atleast_2d(np.asarray(theta, dtype=float))
        if theta.shape[-1] != N_PARAMS:
            raise ParameterError(f"Mach-function parameters need a last axis of {N_PARAMS}; got {theta.shape}")
        self.theta = theta
        self.n_gains = theta.shape[0]
        self._sub = np.flatnonzero(theta[:, I_F0] != 0.0)
        self._sup = np.flatnonzero(theta[:, I_FSUP] != 0.0)
        col = lambda idx, k: np.ascontiguousarray(theta[idx, k])  # noqa: E731
        self._sub_cols = [col(self._sub, k) for k in (I_F0, I_M, I_EPS, I_H1, I_H2, I_XI, I_H)]
        self._sup_cols = [col(self._sup, k) for k in (I_FSUP, I_G1, I_Y1, I_G2, I_Y2, I_H)]
        self._sub_cols[-1] = 2.0 * self._sub_cols[-1]  # 2h of the logistic form
        self._sup_cols[-1] = 2.0 * self._sup_cols[-1]

    def values(self, mach) -> np.ndarray:
        """Eq. 16 for every gain at every Mach: shape (N, G)."""
        mach = np.atleast_1d(np.asarray(mach, dtype=float))
        out = np.zeros((mach.size, self.n_gains))
        for start in range(0, mach.size, self.chunk):
            sl = slice(start, start + self.chunk)
            self._values_into(mach[sl, None], out[sl])
        return out

    def _values_into(self, M: np.ndarray, out: np.ndarray) -> None:
        lnM = np.log(np.maximum(M, _TINY_MACH))
        Mm1 = M - 1.0
        if self._sub.size:
            F0, m, eps, h1, h2, xi, two_h = self._sub_cols
            M2 = M * M
            omx = 1.0 - np.exp(xi * lnM)
            root = np.sqrt((eps + m * (1.0 + h1 * M2 + h2 * (M2 * M))) / (eps + m * omx * omx))
            out[:, self._sub] = F0 * root / (1.0 + np.exp(np.minimum(two_h * Mm1, _MAX_EXP)))
        if self._sup.size:
            Fsup, g1, y1, g2, y2, two_h = self._sup_cols
            ratio = (1.0 + g1 * np.exp(y1 * lnM)) / (1.0 + g2 * np.exp(y2 * lnM))
            out[:, self._sup] += Fsup * ratio / (1.0 + np.exp(np.minimum(-two_h * Mm1, _MAX_EXP)))

    def jacobian(self, mach) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 16 and its derivatives: shapes (N, G) and (N, G, 12); see :func:`mach_function_jacobian`."""
        return mach_function_jacobian(mach, self.theta)


def check_mach_parameters(theta, names=None, mach_range=VALID_MACH_RANGE) -> None:
    """Refuse gain parameters for which Eq. 16 is undefined somewhere on ``mach_range``.

    Raises :class:`~aerosim.errors.ParameterError` naming the gain and the offending Mach when a
    square root would be imaginary or zero (numerator ``eps + m(1 + h1 M^2 + h2 M^3) <= 0``), the
    subsonic denominator ``eps + m |1 - M^xi|^2`` vanishes, the supersonic denominator
    ``1 + g2 M^y2`` vanishes, an exponent is out of range (``xi > 0``, ``y1, y2 >= 0``) or the
    sharpness is not positive (``h > 0``).

    The extremes are found exactly, not only on a grid: the cubic numerator is checked at the ends
    and at its interior stationary point; for ``m >= 0`` the subsonic denominator is smallest at
    ``M = 1`` (value ``eps``), for ``m < 0`` at the ends; ``g2 M^y2`` is monotonic in M.
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    if names is None:
        names = [f"gain {i}" for i in range(theta.shape[0])]
    lo, hi = mach_range
    for name, row in zip(names, theta):
        bad = [PARAM_NAMES[k] for k in range(N_PARAMS) if not np.isfinite(row[k])]
        if bad:
            raise ParameterError(f"{name}: parameter(s) {', '.join(bad)} not finite")
        F0, m, eps, h1, h2, xi, Fsup, g1, y1, g2, y2, h = row
        if not xi > 0:
            raise ParameterError(f"{name}: xi = {xi:g} must be > 0 (M**xi at M = 0)")
        if y1 < 0 or y2 < 0:
            raise ParameterError(f"{name}: y1 = {y1:g}, y2 = {y2:g} must be >= 0 (M**y at M = 0)")
        if not h > 0:
            raise ParameterError(f"{name}: transonic sharpness h = {h:g} must be > 0")
        # numerator of the subsonic root: eps + m (1 + h1 M^2 + h2 M^3)
        candidates = [lo, hi]
        if h2 != 0.0:
            with np.errstate(all="ignore"):
                stationary = -2.0 * h1 / (3.0 * h2)
            if np.isfinite(stationary) and lo < stationary < hi:
                candidates.append(stationary)
        grid = np.concatenate([np.array(candidates), np.linspace(lo, hi, 301)])
        num = eps + m * (1.0 + h1 * grid**2 + h2 * grid**3)
        k = int(np.argmin(num))
        if not num[k] > 0:
            raise ParameterError(
                f"{name}: eps + m(1 + h1 M^2 + h2 M^3) = {num[k]:.3g} <= 0 at Mach {grid[k]:.3f} "
                f"(square root of Eq. 16 not real)")
        # denominator of the subsonic root: eps + m (1 - M^xi)^2
        dgrid = np.array([lo, hi, 1.0]) if lo <= 1.0 <= hi else np.array([lo, hi])
        with np.errstate(over="ignore"):
            den = eps + m * (1.0 - dgrid**xi) ** 2
        k = int(np.argmin(den))
        if not den[k] > 0:
            raise ParameterError(
                f"{name}: eps + m|1 - M^xi|^2 = {den[k]:.3g} <= 0 at Mach {dgrid[k]:.3f} "
                f"(Eq. 16 denominator vanishes or its root is not real)")
        # supersonic denominator 1 + g2 M^y2: monotonic in M, extremes at the ends
        sgrid = np.array([lo, hi])
        sden = 1.0 + g2 * np.where(sgrid > 0, sgrid, 0.0) ** y2 if y2 > 0 else np.full(2, 1.0 + g2)
        k = int(np.argmin(sden))
        if not sden[k] > 0:
            raise ParameterError(
                f"{name}: 1 + g2 M^y2 = {sden[k]:.3g} <= 0 at Mach {sgrid[k]:.3f} "
                f"(Eq. 16 supersonic denominator vanishes)")

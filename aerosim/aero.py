"""The fully structured aerodynamic model: six coefficients from the term catalog (Eq. 14-31).

``StructuredAeroModel(params)`` evaluates, for arrays of states, C_D, C_S, C_L (wind axes, Eq. 9
and 20) and C_l, C_m, C_n (body axes about the moment reference point, Eq. 21), each the sum of
Eq. 31 over its terms in :data:`aerosim.catalog.CATALOG`, plus the body-axis force coefficients
C_X, C_Y, C_Z through the wind-to-body matrix L_BW, the per-term contributions and the Jacobian
with respect to the parameters.

Sign conventions (DESIGN.md, *Axes*): Eq. 9 reads F_wind = -qbar S [C_D, C_S, C_L], so C_D is
positive aft, C_L positive up and **C_S positive towards -y (left)** in wind axes. The body-axis
coefficients here are plain components, ``F_body = qbar S [C_X, C_Y, C_Z]`` (x forward, y right,
z down): at alpha = beta = 0, C_X = -C_D, C_Y = -C_S, C_Z = -C_L. JSBSim's SIDE force (positive
right) is therefore ``-qbar S C_S``; the JSBSim writer maps that sign.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Mapping, Sequence

import numpy as np

from .catalog import COEFFICIENTS, BASIS_FORMULAS, INPUT_BASIS_PREFIX, SPEED_BASIS, Term, monomial_powers
from .errors import StateError
from .mach import N_PARAMS, GainSet, mach_function_jacobian
from .params import ParameterSet

STATE_FIELDS: tuple[str, ...] = ("mach", "alpha", "beta", "p_hat", "q_hat", "r_hat",
                                 "alphadot_hat", "betadot_hat", "de", "da", "dr")


@dataclass
class AeroState:
    """Arrays of aerodynamic states, all of one length N.

    Attributes
    ----------
    mach : Mach number [-], >= 0
    alpha, beta : angle of attack and sideslip [rad]
    p_hat, q_hat, r_hat : body rates made non-dimensional with L/V, p L / V (Eq. 10) [-]
    alphadot_hat, betadot_hat : (d alpha/dt) L / V and (d beta/dt) L / V (Eq. 25) [-]
    de, da, dr : elevator (symmetric elevon), aileron (differential elevon) and rudder [rad]
    inputs : dict — additional inputs (vehicle.toml ``[inputs]``): surface name → position [rad];
        an input the model has and the state lacks is taken as 0
    tas_m_s : true airspeed [m/s], needed only by a model with a ``speed`` term
    """

    mach: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    p_hat: np.ndarray
    q_hat: np.ndarray
    r_hat: np.ndarray
    alphadot_hat: np.ndarray
    betadot_hat: np.ndarray
    de: np.ndarray
    da: np.ndarray
    dr: np.ndarray
    inputs: dict[str, np.ndarray] = field(default_factory=dict)
    tas_m_s: np.ndarray | None = None

    def __post_init__(self):
        arrays = {f: np.atleast_1d(np.asarray(getattr(self, f), dtype=float)) for f in STATE_FIELDS}
        arrays.update({f"inputs.{k}": np.atleast_1d(np.asarray(v, dtype=float)) for k, v in self.inputs.items()})
        if self.tas_m_s is not None:
            arrays["tas_m_s"] = np.atleast_1d(np.asarray(self.tas_m_s, dtype=float))
        self.inputs = dict(self.inputs)
        n = arrays["mach"].size  # every other field has this length or is a scalar
        for f, a in arrays.items():
            if a.ndim != 1:
                raise StateError(f"state field {f!r} must be one-dimensional, got shape {a.shape}")
            if a.size == 1 and n > 1:
                a = np.full(n, a[0])
            elif a.size != n:
                raise StateError(f"state field {f!r} has {a.size} values, expected {n}")
            bad = np.flatnonzero(~np.isfinite(a))
            if bad.size:
                raise StateError(f"state field {f!r} not finite at row {bad[0]}")
            if f.startswith("inputs."):
                self.inputs[f[len("inputs."):]] = a
            else:
                setattr(self, f, a)
        if self.tas_m_s is not None and np.any(self.tas_m_s <= 0):
            raise StateError(f"state field 'tas_m_s' not positive at row {int(np.flatnonzero(self.tas_m_s <= 0)[0])}")
        neg = np.flatnonzero(self.mach < 0)
        if neg.size:
            raise StateError(f"state field 'mach' negative at row {neg[0]} ({self.mach[neg[0]]:g})")

    @property
    def n(self) -> int:
        return self.mach.size

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any], defaults_zero: bool = True,
                     inputs: Sequence[str] = ()) -> "AeroState":
        """Build from a dict or DataFrame holding the :data:`STATE_FIELDS` columns, and a column
        per additional input named in ``inputs``.

        ``mach`` and ``alpha`` are required; other fields default to 0 unless
        ``defaults_zero=False``.
        """
        given = {k: np.asarray(data[k], dtype=float) for k in inputs if k in data}
        missing = [k for k in inputs if k not in data]
        if missing and not defaults_zero:
            raise StateError(f"additional input {missing[0]!r} missing")
        kwargs = {}
        for f in STATE_FIELDS:
            if f in data:
                kwargs[f] = np.asarray(data[f], dtype=float)
            elif defaults_zero and f not in ("mach", "alpha"):
                kwargs[f] = 0.0
            else:
                raise StateError(f"state field {f!r} missing; expected {', '.join(STATE_FIELDS)}")
        return cls(**kwargs, inputs=given)

    @classmethod
    def from_dimensional(cls, mach, alpha, beta, p, q, r, alphadot, betadot, tas, length,
                         de=0.0, da=0.0, dr=0.0, inputs: Mapping[str, Any] | None = None) -> "AeroState":
        """Build from dimensional rates [rad/s] and true airspeed ``tas`` [m/s] with reference
        length ``length`` [m] (Eq. 10, 25)."""
        k = np.asarray(length, float) / np.asarray(tas, float)
        return cls(mach, alpha, beta, np.multiply(p, k), np.multiply(q, k), np.multiply(r, k),
                   np.multiply(alphadot, k), np.multiply(betadot, k), de, da, dr, dict(inputs or {}),
                   np.broadcast_to(np.asarray(tas, float), np.shape(mach)).copy())

    def take(self, rows) -> "AeroState":
        """The states at ``rows`` (an index array, a mask or a slice)."""
        return AeroState(**{f: getattr(self, f)[rows] for f in STATE_FIELDS},
                         inputs={k: v[rows] for k, v in self.inputs.items()},
                         tas_m_s=None if self.tas_m_s is None else self.tas_m_s[rows])

    def row(self, i: int) -> dict[str, float]:
        out = {f: float(getattr(self, f)[i]) for f in STATE_FIELDS}
        if self.inputs:
            out["inputs"] = {k: float(v[i]) for k, v in self.inputs.items()}
        return out


def _basis_values(s: AeroState, inputs: Sequence[str] = (), extra: Sequence[str] = (),
                  v_ref: float | None = None) -> dict[str, np.ndarray]:
    """Every basis function of :data:`aerosim.catalog.BASIS_FORMULAS` at the states ``s``, the
    further terms ``extra`` (monomials u^a v^b w^c, ``speed`` = V / ``v_ref`` - 1) and the position of
    each additional input in ``inputs`` (0 where the state has none)."""
    ca, sa = np.cos(s.alpha), np.sin(s.alpha)
    cb, sb = np.cos(s.beta), np.sin(s.beta)
    cacb, sacb = ca * cb, sa * cb
    return {
        "uu": cacb * cacb, "uw": cacb * sacb, "ww": sacb * sacb, "vv": sb * sb,
        "uq": cacb * s.q_hat, "wq": sacb * s.q_hat, "vr": sb * s.r_hat, "vp": sb * s.p_hat,
        "uv": ca * sb * cb, "vw": sa * sb * cb,
        "up": cacb * s.p_hat, "ur": cacb * s.r_hat, "vq": sb * s.q_hat,
        "wp": sacb * s.p_hat, "wr": sacb * s.r_hat,
        "A1": sacb * s.alphadot_hat, "A2": cacb * s.alphadot_hat,
        "B1": ca * sb * s.betadot_hat, "B2": cb * s.betadot_hat, "B3": sa * sb * s.betadot_hat,
        "de": s.de, "de_alpha": s.de * s.alpha, "de2": s.de * s.de, "de3": s.de ** 3,
        "da": s.da, "da_alpha": s.da * s.alpha, "da2": s.da * s.da, "da_absda": s.da * np.abs(s.da),
        "dr": s.dr, "dr_alpha": s.dr * s.alpha, "dr2": s.dr * s.dr, "dr_absdr": s.dr * np.abs(s.dr),
        **{INPUT_BASIS_PREFIX + k: s.inputs[k] if k in s.inputs else np.zeros_like(s.mach) for k in inputs},
        **{k: _further(k, cacb, sb, sacb, s, v_ref) for k in extra},
    }


def _further(key: str, u, v, w, s, v_ref: float | None) -> np.ndarray:
    """A further term's basis: u^a v^b w^c (Eq. 20 continued), or V / V_ref - 1."""
    if key == SPEED_BASIS:
        if getattr(s, "tas_m_s", None) is None:
            raise StateError("the model has a speed term (V / V_ref - 1): the states need tas_m_s")
        return s.tas_m_s / v_ref - 1.0
    a, b, c = monomial_powers(key)
    return u ** a * v ** b * w ** c


@dataclass(frozen=True)
class _Layout:
    """How a catalog's terms map onto the basis functions and the coefficients (Eq. 31)."""

    inputs: tuple[str, ...]        # additional inputs, in basis order
    extra: tuple[str, ...]         # further terms' basis functions (monomials, speed)
    basis_keys: tuple[str, ...]    # every basis function: the paper's, the further ones, the inputs'
    basis_of_term: np.ndarray      # (G,) index into basis_keys
    coef_of_term: np.ndarray       # (G,) index into COEFFICIENTS
    sum: np.ndarray                # (G, 6) 0/1 matrix summing term contributions into coefficients


@lru_cache(maxsize=32)
def _layout(catalog: tuple[Term, ...]) -> _Layout:
    inputs = tuple(dict.fromkeys(t.basis[len(INPUT_BASIS_PREFIX):] for t in catalog
                                 if t.basis.startswith(INPUT_BASIS_PREFIX)))
    extra = tuple(dict.fromkeys(t.basis for t in catalog if t.basis not in BASIS_FORMULAS
                                and not t.basis.startswith(INPUT_BASIS_PREFIX)))
    keys = tuple(BASIS_FORMULAS) + extra + tuple(INPUT_BASIS_PREFIX + k for k in inputs)
    coef = np.array([COEFFICIENTS.index(t.coefficient) for t in catalog])
    total = np.zeros((len(catalog), len(COEFFICIENTS)))
    total[np.arange(len(catalog)), coef] = 1.0
    return _Layout(inputs, extra, keys, np.array([keys.index(t.basis) for t in catalog]), coef, total)


class _Slice:
    """Rows ``sl`` of an :class:`AeroState`, without re-validation."""

    __slots__ = STATE_FIELDS + ("inputs", "tas_m_s")

    def __init__(self, state: AeroState, sl: slice):
        for f in STATE_FIELDS:
            setattr(self, f, getattr(state, f)[sl])
        self.inputs = {k: v[sl] for k, v in state.inputs.items()}
        self.tas_m_s = None if state.tas_m_s is None else state.tas_m_s[sl]


def wind_to_body(CD, CS, CL, alpha, beta):
    """Body-axis force coefficients (C_X, C_Y, C_Z) from wind-axis (C_D, C_S, C_L).

    Implements F_body = L_BW F_wind with F_wind = -qbar S [C_D, C_S, C_L] (Eq. 9) and

    L_BW = [[ca cb, -ca sb, -sa], [sb, cb, 0], [sa cb, -sa sb, ca]].
    """
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    CX = -(ca * cb * CD - ca * sb * CS - sa * CL)
    CY = -(sb * CD + cb * CS)
    CZ = -(sa * cb * CD - sa * sb * CS + ca * CL)
    return CX, CY, CZ


def body_to_wind_matrix(alpha, beta) -> np.ndarray:
    """(N, 3, 3) matrix taking body force coefficients (C_X, C_Y, C_Z) to (C_D, C_S, C_L):
    the inverse of :func:`wind_to_body`, i.e. -L_BW^T of Eq. 9."""
    alpha, beta = np.atleast_1d(alpha), np.atleast_1d(beta)
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    return np.stack([np.stack([-ca * cb, -sb, -sa * cb], -1),
                     np.stack([ca * sb, -cb, sa * sb], -1),
                     np.stack([sa, np.zeros_like(sa), -ca], -1)], 1)


@dataclass
class AeroCoefficients:
    """The six coefficients of Eq. 31 at N states (arrays of shape (N,)).

    C_D, C_S, C_L are wind-axis force coefficients (Eq. 9 signs); C_l, C_m, C_n body-axis moment
    coefficients about the moment reference point, normalised with qbar S L.
    """

    CD: np.ndarray
    CS: np.ndarray
    CL: np.ndarray
    Cl: np.ndarray
    Cm: np.ndarray
    Cn: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray

    def as_array(self) -> np.ndarray:
        """(N, 6) array in the order of :data:`aerosim.catalog.COEFFICIENTS`."""
        return np.column_stack([getattr(self, c) for c in COEFFICIENTS])

    def body_forces(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(C_X, C_Y, C_Z): body-axis force coefficients, F_body = qbar S [C_X, C_Y, C_Z]."""
        return wind_to_body(self.CD, self.CS, self.CL, self.alpha, self.beta)

    def __getitem__(self, name: str) -> np.ndarray:
        if name in COEFFICIENTS:
            return getattr(self, name)
        if name in ("CX", "CY", "CZ"):
            return dict(zip(("CX", "CY", "CZ"), self.body_forces()))[name]
        raise KeyError(f"unknown coefficient {name!r}; expected one of {', '.join(COEFFICIENTS)}, CX, CY, CZ")


@dataclass
class ModelJacobian:
    """Derivatives of the coefficients with respect to selected parameters.

    Every parameter belongs to exactly one gain, hence to exactly one coefficient, so the Jacobian
    is stored compactly: ``values[:, k]`` is d C_{coefficient_index[k]} / d theta_k at each state,
    and the derivative of every other coefficient with respect to theta_k is zero.

    Attributes
    ----------
    values : ndarray, shape (N, P)
    names : list of str, length P — full parameter names
    coefficient_index : ndarray of int, shape (P,) — index into :data:`aerosim.catalog.COEFFICIENTS`
    """

    values: np.ndarray
    names: list[str]
    coefficient_index: np.ndarray

    def of(self, coefficient: str) -> tuple[np.ndarray, list[str]]:
        """(N, P_c) block of one coefficient and the names of its parameters."""
        ci = COEFFICIENTS.index(coefficient)
        cols = np.flatnonzero(self.coefficient_index == ci)
        return self.values[:, cols], [self.names[k] for k in cols]

    def dense(self) -> np.ndarray:
        """(N, 6, P) array: d C_c / d theta_k for every coefficient c."""
        n, p = self.values.shape
        out = np.zeros((n, len(COEFFICIENTS), p))
        out[:, self.coefficient_index, np.arange(p)] = self.values
        return out


class StructuredAeroModel:
    """The structured aerodynamic model of Eq. 14-31 for one parameter set.

    Parameters
    ----------
    params : ParameterSet
        Values (and free flags, used by :meth:`jacobian`) of every gain's Eq. 16 parameters.
    validate : bool
        Check the set first (:meth:`ParameterSet.validate`); a fitting loop that checks the gains it
        changes passes False.

    Examples
    --------
    >>> model = StructuredAeroModel(ParameterSet.load("aircraft/ftb1/params/preflight.json"))
    >>> c = model.coefficients(AeroState.from_mapping({"mach": [0.8], "alpha": [0.12]}))
    >>> float(c.CL[0])  # doctest: +SKIP
    """

    def __init__(self, params: ParameterSet, validate: bool = True):
        if validate:  # False only in fitting loops that check the rows they change themselves
            params.validate(params.source or "parameter set")
        self.params = params
        self._layout = _layout(params.catalog)
        self._theta = np.ascontiguousarray(params.values)
        self._gainset = GainSet(self._theta)
        # per-parameter 1-D copies for the single-state path (contiguous, no strided slicing)
        self._cols = [np.ascontiguousarray(self._theta[:, k]) for k in range(N_PARAMS)]

    # ------------------------------------------------------------------ batch path
    def gains(self, mach) -> np.ndarray:
        """Every gain of the catalog at the given Mach numbers, shape (N, G) (Eq. 16)."""
        return self._gainset.values(mach)

    def gain_uncertainty(self, mach) -> np.ndarray:
        """1-sigma of every gain at the given Mach numbers, shape (N, G).

        First-order propagation of the parameter standard deviations through Eq. 16, taking the
        parameters as uncorrelated: sigma_F^2 = sum_k (dF/dtheta_k sigma_k)^2.
        """
        _, jac = mach_function_jacobian(np.atleast_1d(np.asarray(mach, float)), self._theta)
        return np.sqrt(np.sum((jac * self.params.std) ** 2, axis=-1))

    @property
    def inputs(self) -> tuple[str, ...]:
        """The additional inputs the model reads (vehicle.toml ``[inputs]``), in order."""
        return self._layout.inputs

    @property
    def needs_airspeed(self) -> bool:
        """Whether the model has a ``speed`` term (its states need the true airspeed)."""
        return SPEED_BASIS in self._layout.extra

    def basis(self, state: AeroState) -> np.ndarray:
        """Every term's basis function at the states, shape (N, G), catalog order."""
        lay = self._layout
        b = _basis_values(state, lay.inputs, lay.extra, self.params.v_ref_m_s)
        stacked = np.column_stack([b[k] for k in lay.basis_keys])
        return stacked[:, lay.basis_of_term]

    def contributions(self, state: AeroState) -> np.ndarray:
        """Per-term contributions gain(M) * basis(state), shape (N, G), catalog order."""
        return self.gains(state.mach) * self.basis(state)

    def coefficients(self, state: AeroState) -> AeroCoefficients:
        """The six coefficients of Eq. 31 at the states.

        Evaluated in chunks of states so that no (N, G) array is ever formed (cache-sized work).
        """
        lay = self._layout
        c = np.empty((state.n, len(COEFFICIENTS)))
        step = GainSet.chunk
        gains = np.empty((step, len(lay.coef_of_term)))
        for start in range(0, state.n, step):
            sl = slice(start, start + step)
            view = _Slice(state, sl)
            g = gains[: view.mach.size]
            g.fill(0.0)
            self._gainset._values_into(view.mach[:, None], g)
            b = _basis_values(view, lay.inputs, lay.extra, self.params.v_ref_m_s)
            basis = np.column_stack([b[k] for k in lay.basis_keys])[:, lay.basis_of_term]
            np.matmul(g * basis, lay.sum, out=c[sl])
        return AeroCoefficients(*(c[:, i] for i in range(len(COEFFICIENTS))),
                                alpha=state.alpha, beta=state.beta)

    def contributions_frame(self, state: AeroState):
        """Per-term contributions as a pandas DataFrame with one column per gain name."""
        import pandas as pd

        return pd.DataFrame(self.contributions(state), columns=list(self.params.gain_names))

    def jacobian(self, state: AeroState, parameters: Sequence[str] | None = None) -> ModelJacobian:
        """Analytic derivatives of the coefficients w.r.t. parameters (default: the free ones).

        d C / d theta_{g,k} = (d F_g / d theta_k)(M) * basis_g(state) (Eq. 16 and Eq. 31).
        """
        if parameters is None:
            idx = self.params.free_indices
        else:
            idx = np.array([self.params.index(n) for n in parameters], dtype=int).reshape(-1, 2)
        names = self.params.names(map(tuple, idx))
        if idx.size == 0:
            return ModelJacobian(np.zeros((state.n, 0)), names, np.zeros(0, int))
        gains_used = np.unique(idx[:, 0])
        _, dF = mach_function_jacobian(state.mach, self._theta[gains_used])  # (N, g, 12)
        basis = self.basis(state)[:, gains_used]
        pos = np.searchsorted(gains_used, idx[:, 0])
        values = dF[:, pos, idx[:, 1]] * basis[:, pos]
        return ModelJacobian(values, names, self._layout.coef_of_term[idx[:, 0]])

    # ------------------------------------------------------------------ single-state path
    def coefficients_one(self, mach: float, alpha: float, beta: float = 0.0, p_hat: float = 0.0,
                         q_hat: float = 0.0, r_hat: float = 0.0, alphadot_hat: float = 0.0,
                         betadot_hat: float = 0.0, de: float = 0.0, da: float = 0.0,
                         dr: float = 0.0, inputs: Sequence[float] = (), tas_m_s: float = math.nan
                         ) -> tuple[float, float, float, float, float, float]:
        """(C_D, C_S, C_L, C_l, C_m, C_n) at one state; the per-step path of the JSBSim callback.

        Same mathematics as :meth:`coefficients`, arranged for one state: scalar trigonometry and
        one vectorised Eq. 16 over the gains. ``inputs`` holds the additional inputs' positions
        [rad] in the order of :attr:`inputs` (missing ones are 0); ``tas_m_s`` the true airspeed a
        ``speed`` term needs.
        """
        F0, m, eps, h1, h2, xi, Fsup, g1, y1, g2, y2, h = self._cols
        lnM = math.log(mach) if mach > 0 else math.log(1e-300)
        M2 = mach * mach
        N = eps + m * (1.0 + h1 * M2 + h2 * (M2 * mach))
        omx = 1.0 - np.exp(xi * lnM)
        e = np.exp(np.minimum((2.0 * (mach - 1.0)) * h, 700.0))
        h_sub = 1.0 / (1.0 + e)
        gain = F0 * h_sub * np.sqrt(N / (eps + m * omx * omx)) \
            + Fsup * (e * h_sub) * (1.0 + g1 * np.exp(y1 * lnM)) / (1.0 + g2 * np.exp(y2 * lnM))
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        cacb, sacb = ca * cb, sa * cb
        b = (cacb * cacb, cacb * sacb, sacb * sacb, sb * sb,
             cacb * q_hat, sacb * q_hat, sb * r_hat, sb * p_hat,
             ca * sb * cb, sa * sb * cb, cacb * p_hat, cacb * r_hat, sb * q_hat,
             sacb * p_hat, sacb * r_hat,
             sacb * alphadot_hat, cacb * alphadot_hat,
             ca * sb * betadot_hat, cb * betadot_hat, sa * sb * betadot_hat,
             de, de * alpha, de * de, de * de * de,
             da, da * alpha, da * da, da * abs(da),
             dr, dr * alpha, dr * dr, dr * abs(dr))
        lay = self._layout
        if lay.extra:
            b = b + tuple(_further_one(k, cacb, sb, sacb, tas_m_s, self.params.v_ref_m_s) for k in lay.extra)
        if lay.inputs:
            b = b + tuple(inputs) + (0.0,) * (len(lay.inputs) - len(inputs))
        c = (gain * np.array(b)[lay.basis_of_term]) @ lay.sum
        return float(c[0]), float(c[1]), float(c[2]), float(c[3]), float(c[4]), float(c[5])


def _further_one(key: str, u: float, v: float, w: float, tas_m_s: float, v_ref: float | None) -> float:
    if key == SPEED_BASIS:
        if not tas_m_s > 0:
            raise StateError("the model has a speed term (V / V_ref - 1): give tas_m_s")
        return tas_m_s / v_ref - 1.0
    a, b, c = monomial_powers(key)
    return u ** a * v ** b * w ** c


__all__ = ["AeroState", "AeroCoefficients", "ModelJacobian", "StructuredAeroModel", "wind_to_body",
           "body_to_wind_matrix",
           "STATE_FIELDS"]

"""Preflight identification (Eq. 32): fit the structured model to a tabular aerodynamic database.

The fit is staged as in the paper's Sec. V.A. Each stage fits the gains one group of database
sweeps excites, with the gains of the stages before it held:

1. ``static``      — C_D, C_L, C_m at beta = p = q = r = 0 and zero controls: the uu, uw, ww gains;
2. ``beta``        — differences of the beta = 2, 4, 6 deg sets from the static set: the lateral
                     uv, vw gains (C_S, C_l, C_n) and the longitudinal vv gains;
3. ``pitch_rate``  — differences of the q-hat sets from q-hat = 0: uq, wq gains;
4. ``roll_rate``, ``yaw_rate`` — likewise for p-hat and r-hat: up, wp and ur, wr gains;
5. ``elevator``, ``aileron``, ``rudder`` — the control sweeps: the control gains.

A stage's residual is the change of each coefficient from the row's base condition (same Mach and
alpha in the static set), model minus database, divided by that coefficient's range over the
stage's data (so that every coefficient counts alike and the cost is the paper's error measure).
scipy's ``least_squares`` (trust-region reflective, bounded) minimises it with the model's analytic
Jacobian (Eq. 16's derivatives times the basis functions); stages whose cost can have several
minima in the Mach-shape parameters start from several seeded points and keep the best.

Gains no sweep excites (the alpha-dot and beta-dot terms, beta x rate products) keep their prior
values. The result is a parameter set whose F0 and Fsup are flagged free for the flight update,
and a :class:`FitReport` with, per coefficient, the max and RMS error as a percentage of that
coefficient's range over the database.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import least_squares
from threadpoolctl import threadpool_limits

from ..adb import AeroDatabase
from ..aero import StructuredAeroModel
from ..catalog import BASIS_FORMULAS, CATALOG, COEFFICIENTS, input_of, monomial_powers
from ..errors import AerosimError, ParameterError
from ..mach import PARAM_NAMES, check_mach_parameters
from ..params import ParameterSet

#: Stage -> (database sweep, coefficients it informs, basis functions of the gains it fits).
STAGES: tuple[tuple[str, tuple[str, ...], tuple[str, ...]], ...] = (
    ("static", ("CD", "CL", "Cm"), ("uu", "uw", "ww")),
    ("beta", ("CD", "CS", "CL", "Cl", "Cm", "Cn"), ("vv", "uv", "vw")),
    ("pitch_rate", ("CD", "CL", "Cm"), ("uq", "wq")),
    ("roll_rate", ("CS", "Cl", "Cn"), ("up", "wp")),
    ("yaw_rate", ("CS", "Cl", "Cn"), ("ur", "wr")),
    ("elevator", ("CD", "CL", "Cm"), ("de", "de_alpha", "de2", "de3")),
    ("aileron", ("CD", "CS", "CL", "Cl", "Cm", "Cn"), ("da", "da_alpha", "da2", "da_absda")),
    ("rudder", ("CD", "CS", "CL", "Cl", "Cm", "Cn"), ("dr", "dr_alpha", "dr2", "dr_absdr")),
)

#: Bounds of the Mach-shape parameters during the fit (they keep Eq. 16 defined on Mach 0-3).
SHAPE_BOUNDS = {"m": (0.0, 5.0), "eps": (0.005, 10.0), "h1": (0.0, 3.0), "h2": (0.0, 3.0), "xi": (0.5, 12.0),
                "g1": (-3.0, 5.0), "y1": (0.0, 6.0), "g2": (0.0, 5.0), "y2": (0.0, 6.0), "h": (2.0, 60.0)}
SHAPES = tuple(SHAPE_BOUNDS)
#: Shape parameters fitted for the gains of each stage (the others stay as in the prior).
STAGE_SHAPES = {"static": SHAPES, "elevator": ("m", "eps", "xi", "g2", "y2"),
                "beta": ("m", "eps", "xi", "g2", "y2"), "aileron": ("m", "eps", "xi", "g2", "y2"),
                "rudder": ("m", "eps", "xi", "g2", "y2")}


@dataclass
class StageResult:
    name: str
    parameters: list[str]
    rows: int
    cost: float
    nfev: int
    starts: int
    seconds: float


@dataclass
class FitReport:
    """Fit errors per coefficient as % of that coefficient's range over the database."""

    max_error_pct: dict[str, float]
    rms_error_pct: dict[str, float]
    stages: list[StageResult] = field(default_factory=list)
    seconds: float = 0.0

    def table(self) -> pd.DataFrame:
        return pd.DataFrame({"max_error_pct": self.max_error_pct, "rms_error_pct": self.rms_error_pct})

    def markdown(self) -> str:
        lines = ["| coefficient | max error [% of range] | RMS error [% of range] |", "|---|---:|---:|"]
        lines += [f"| {c} | {self.max_error_pct[c]:.2f} | {self.rms_error_pct[c]:.2f} |" for c in COEFFICIENTS]
        return "\n".join(lines)


def _base_index(db: AeroDatabase) -> tuple[dict[str, np.ndarray], pd.DataFrame]:
    """For each row, the index of its base row (static sweep, same Mach and alpha)."""
    f = db.frame
    static = f[f["sweep"] == "static"]
    key = lambda d: (np.round(d["mach"].to_numpy(), 9), np.round(d["alpha_rad"].to_numpy(), 9))  # noqa: E731
    lookup = {k: i for k, i in zip(zip(*key(static)), static.index)}
    base = np.array([lookup.get(k, -1) for k in zip(*key(f))])
    return base, static


def _stage_bases(stage: str, bases: tuple[str, ...], catalog) -> tuple[str, ...]:
    """A stage's basis functions with the vehicle's further monomials (vehicle.toml [model.terms]):
    those even in v (nonzero at beta = 0) join the static sweep, the odd and the v^2 ones the beta
    sweep. A speed term has no database sweep (the database varies Mach and alpha, not V at one
    Mach): it stays at its prior for the flight to identify."""
    more = [t.basis for t in catalog if monomial_powers(t.basis) is not None and t.basis not in BASIS_FORMULAS]
    if stage == "static":
        return bases + tuple(k for k in more if monomial_powers(k)[1] == 0)
    if stage == "beta":
        return bases + tuple(k for k in more if monomial_powers(k)[1] > 0)
    return bases


def _stage_parameters(params: ParameterSet, stage: str, bases: tuple[str, ...], shapes: bool) -> list[str]:
    names = []
    bases = _stage_bases(stage, bases, params.catalog)
    for t in params.catalog:
        if t.basis not in bases:
            continue
        names += [f"{t.name}.F0", f"{t.name}.Fsup"]
        if shapes:
            names += [f"{t.name}.{p}" for p in STAGE_SHAPES.get(stage, ())]
    return names


def fit_preflight(db: AeroDatabase, prior: ParameterSet, shapes: bool = True, starts: int = 3,
                  seed: int = 0, progress=None) -> tuple[ParameterSet, FitReport]:
    """Fit ``prior``'s gains to ``db`` stage by stage; returns the fitted set and its report.

    The linear algebra runs on one BLAS thread: the stages end at their evaluation budget, where
    the last bits of a threaded BLAS (which depend on the machine's core count) would move the
    result, and on these small matrices one thread is also faster (51 s against 77 s on 2 cores,
    measured). Across CPU types the last bits still differ, and with them the poorly determined
    shape parameters; what the fit predicts does not (tests/test_ident.py)."""
    with threadpool_limits(limits=1, user_api="blas"):
        return _fit_preflight(db, prior, shapes, starts, seed, progress)


def _fit_preflight(db, prior, shapes, starts, seed, progress):
    t_all = time.perf_counter()
    params = prior.copy()
    params.name = f"preflight fit to {db.meta.get('description', db.source or 'database')}"
    f = db.frame
    base, _ = _base_index(db)
    states_all = db.states()
    C_db = db.coefficients()
    rng = np.random.default_rng(seed)
    stage_results = []
    for stage, coefs, bases in STAGES:
        if stage not in db.sweep_names:
            continue
        rows = np.flatnonzero(f["sweep"].to_numpy() == stage)
        if stage != "static" and np.any(base[rows] < 0):
            raise AerosimError(f"{db.source}: sweep {stage!r} has rows with no static row at the same Mach and alpha")
        names = _stage_parameters(params, stage, bases, shapes)
        t0 = time.perf_counter()
        res = _fit_stage(params, states_all, C_db, rows, None if stage == "static" else base[rows],
                         coefs, names, starts if stage == "static" else 1, rng,
                         max_nfev=600 if stage == "static" else 200)
        params = res[0]
        stage_results.append(StageResult(stage, names, len(rows), res[1], res[2], res[3], time.perf_counter() - t0))
        if progress is not None:
            progress(stage, stage_results[-1])
    prune_negligible_gains(params, db, prior)
    for gi, t in enumerate(params.catalog):
        if input_of(t) is not None or t.kind == "speed":
            continue   # no database sweep informs them: as the prior has them, for the flight
        params.free[gi, :] = False
        if params.values[gi, 0] != 0.0 or params.values[gi, 6] != 0.0:
            params.free[gi, 0] = params.free[gi, 6] = True
    assign_database_std(params, db)
    params.validate("preflight fit")
    report = fit_errors(db, params)
    report.stages = stage_results
    report.seconds = time.perf_counter() - t_all
    return params, report


def _fit_stage(params, states_all, C_db, rows, base_rows, coefs, names, starts, rng, max_nfev=200):
    ci = [COEFFICIENTS.index(c) for c in coefs]
    def sub(idx):
        return states_all.take(idx)

    s_row = sub(rows)
    s_base = sub(base_rows) if base_rows is not None else None
    target = C_db[rows][:, ci] - (C_db[base_rows][:, ci] if base_rows is not None else 0.0)
    # each coefficient's change over the stage, floored at 1 % of its range over the whole database
    scale = np.maximum(np.ptp(target, axis=0), 0.01 * np.ptp(C_db[:, ci], axis=0) + 1e-12)
    idx = np.array([params.index(n) for n in names])
    lower = np.array([SHAPE_BOUNDS.get(PARAM_NAMES[p], (-np.inf, np.inf))[0] for _, p in idx])
    upper = np.array([SHAPE_BOUNDS.get(PARAM_NAMES[p], (-np.inf, np.inf))[1] for _, p in idx])

    def with_x(x):
        trial = params.copy()
        trial.values[idx[:, 0], idx[:, 1]] = x
        return trial

    def model_of(x):
        trial = with_x(x)
        try:
            check_mach_parameters(trial.values[np.unique(idx[:, 0])])
        except ParameterError:
            return None
        return StructuredAeroModel(trial)

    def resid(x):
        m = model_of(x)
        if m is None:
            return np.full(target.size, 1e3)
        pred = m.coefficients(s_row).as_array()[:, ci]
        if s_base is not None:
            pred = pred - m.coefficients(s_base).as_array()[:, ci]
        return ((pred - target) / scale).ravel()

    def jac(x):
        m = model_of(x)
        if m is None:
            return np.zeros((target.size, len(names)))
        J = m.jacobian(s_row, names).dense()[:, ci, :]
        if s_base is not None:
            J = J - m.jacobian(s_base, names).dense()[:, ci, :]
        return (J / scale[None, :, None]).reshape(target.size, len(names))

    x0 = np.clip(params.values[idx[:, 0], idx[:, 1]], lower, upper)
    best = None
    nfev = 0
    for k in range(starts):
        start = x0.copy()
        if k > 0:  # seeded restarts: shape parameters perturbed inside their bounds
            shape_cols = np.isfinite(lower) & np.isfinite(upper)
            span = upper[shape_cols] - lower[shape_cols]
            start[shape_cols] = np.clip(start[shape_cols] + rng.normal(0, 0.15, shape_cols.sum()) * span,
                                        lower[shape_cols], upper[shape_cols])
        r = least_squares(resid, start, jac=jac, bounds=(lower, upper), method="trf", x_scale="jac",
                          max_nfev=max_nfev, ftol=1e-10, xtol=1e-10, gtol=1e-10)
        nfev += r.nfev
        if best is None or r.cost < best.cost:
            best = r
    return with_x(best.x), float(best.cost), nfev, starts


NEGLIGIBLE = 1e-4


def prune_negligible_gains(params: ParameterSet, db: AeroDatabase, prior: ParameterSet,
                           threshold: float = NEGLIGIBLE) -> list[str]:
    """Zero again the gains the prior had at zero whose largest contribution over the database is
    below ``threshold`` times their coefficient's range (a fitted 1e-18 is a zero the optimiser
    did not reach); gains the prior carries are kept, excited by the database or not."""
    model = StructuredAeroModel(params)
    contrib = np.max(np.abs(model.contributions(db.states())), axis=0)
    span = np.ptp(db.coefficients(), axis=0)
    pruned = []
    for gi, t in enumerate(CATALOG):
        if prior.values[gi, 0] == 0.0 and prior.values[gi, 6] == 0.0 and \
                contrib[gi] < threshold * span[COEFFICIENTS.index(t.coefficient)]:
            params.values[gi, 0] = params.values[gi, 6] = 0.0
            pruned.append(t.name)
    return pruned


#: Main derivatives of a database's uncertainty model -> the gain that carries them.
DERIVATIVE_GAINS = {"CL_alpha": "CL.F_uw", "CD_0": "CD.F_uu", "Cm_alpha": "Cm.F_uw", "Cm_q": "Cm.G_uq",
                    "Cm_de": "Cm.F_e1", "CL_de": "CL.F_e1", "CS_beta": "CS.F_uv", "Cl_beta": "Cl.F_uv",
                    "Cn_beta": "Cn.F_uv", "Cl_p": "Cl.G_up", "Cn_r": "Cn.G_ur", "Cl_da": "Cl.F_a1",
                    "Cn_dr": "Cn.F_r1"}
DEFAULT_STD_FRACTION = 0.10
MIN_STD = 1e-4


def assign_database_std(params: ParameterSet, db: AeroDatabase) -> None:
    """1-sigma of every F0 and Fsup from the database's uncertainty model (the prior of the
    flight update): a main derivative's fraction away from Mach 1, else 10 % of the value."""
    values = db.meta.get("uncertainty", {}).get("derivatives", {}).get("values", {})
    frac = {g: values[d]["lo"] for d, g in DERIVATIVE_GAINS.items() if d in values}
    for gi, t in enumerate(CATALOG):
        f = frac.get(t.name, DEFAULT_STD_FRACTION)
        for k in (0, 6):
            params.std[gi, k] = max(f * abs(params.values[gi, k]), MIN_STD)


def fit_errors(db: AeroDatabase, params: ParameterSet) -> FitReport:
    """Max and RMS model-minus-database error per coefficient, in % of its range over the database."""
    pred = StructuredAeroModel(params).coefficients(db.states()).as_array()
    C = db.coefficients()
    err = pred - C
    span = np.maximum(np.ptp(C, axis=0), 1e-12)
    mx = 100 * np.max(np.abs(err), axis=0) / span
    rms = 100 * np.sqrt(np.mean(err ** 2, axis=0)) / span
    return FitReport(dict(zip(COEFFICIENTS, map(float, mx))), dict(zip(COEFFICIENTS, map(float, rms))))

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

By default (``regularise``; ``--plain`` / ``regularise=False`` is the plain least-squares fit of
earlier versions) the fit is posed as a maximum a posteriori estimate, so that it has one answer and
the optimiser reaches it. The database residual counts in units of :data:`DATABASE_SIGMA` (its stated accuracy, a
share of each coefficient's range), and every fitted Mach-shape parameter has a Gaussian prior at the
engineering prior's value with the stated 1-sigma of :data:`SHAPE_PRIOR_STD`. Shape parameters the
database determines move as far as it says; those it does not (a supersonic ratio of a gain that is
nearly zero above Mach 1) stay near the prior instead of wandering along a flat valley to wherever
the optimiser's budget ran out, which is what made an unregularised fit depend on the CPU type. Each
stage runs to convergence (``ftol``/``xtol`` of :data:`TOLERANCE`); a stage that stops at the safety
cap :data:`MAX_NFEV` says so in its :class:`StageResult` (``converged``).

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
from ..catalog import BASIS_FORMULAS, CATALOG, COEFFICIENTS, input_of, is_extension, monomial_powers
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
#: Stated accuracy of a database value, as a share of its coefficient's change over a stage: the
#: unit of the data residual in the maximum a posteriori cost.
DATABASE_SIGMA = 0.02
#: 1-sigma of the engineering prior of each Mach-shape parameter (the prior's value is the mean).
SHAPE_PRIOR_STD = {"m": 1.0, "eps": 1.0, "h1": 0.5, "h2": 0.5, "xi": 2.0,
                   "g1": 1.0, "y1": 1.0, "g2": 1.0, "y2": 1.0, "h": 10.0}
#: Convergence tolerance of every stage (relative change of the cost and of the parameters).
TOLERANCE = 1e-10
#: Safety cap on a stage's cost evaluations; a stage that reaches it is reported not converged.
MAX_NFEV = 4000
#: The stated reproducibility of the converged fit (tests/test_ident.py): refitted on another BLAS
#: thread count from a prior moved in its last bits, no prediction moves by more than this share of
#: its coefficient's range over the database [%] ...
REPRODUCIBLE_PREDICTION_PCT = 0.01
#: ... and no F0 or Fsup carried into the flight update by more than this share of its 1-sigma.
REPRODUCIBLE_PARAMETER_SIGMA = 0.05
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
    converged: bool = True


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


def _stage_parameters(params: ParameterSet, stage: str, bases: tuple[str, ...], shapes: bool,
                      well_posed: bool = False, drop: frozenset[str] = frozenset()) -> list[str]:
    """The parameters a stage fits. ``well_posed`` leaves out ``eps``: Eq. 16's subsonic root
    depends on m and eps only through m / eps (divide numerator and denominator by eps), so the
    pair is one parameter and fitting both leaves the cost flat along a line."""
    names = []
    bases = _stage_bases(stage, bases, params.catalog)
    for t in params.catalog:
        if t.basis not in bases or t.name in drop:
            continue
        names += [f"{t.name}.F0", f"{t.name}.Fsup"]
        if shapes:  # a vehicle's own terms get every shape parameter: nothing in the prior fixes them
            fitted = SHAPES if is_extension(t) else STAGE_SHAPES.get(stage, ())
            names += [f"{t.name}.{p}" for p in fitted if not (well_posed and p == "eps")]
    return names


def fit_preflight(db: AeroDatabase, prior: ParameterSet, shapes: bool = True, starts: int = 3,
                  seed: int = 0, progress=None, blas_threads: int | None = 1,
                  regularise: bool = True, drop=()) -> tuple[ParameterSet, FitReport]:
    """Fit ``prior``'s gains to ``db`` stage by stage; returns the fitted set and its report.

    ``regularise`` (the default) is the maximum a posteriori fit of the module docstring, each stage
    run to convergence, the same for any BLAS thread count and start moved in its last bits within
    :data:`REPRODUCIBLE_PREDICTION_PCT` / :data:`REPRODUCIBLE_PARAMETER_SIGMA` (tests/test_ident.py).
    It wrote the shipped FTB1 preflight set (and the synthetic world's truth base,
    ``aircraft/ftb1/world/``). ``regularise=False`` is the plain least-squares fit of earlier
    versions: its stages stop at their evaluation budget on Mach-shape parameters that run along
    flat valleys, so its last digits depend on the CPU.
    ``drop``: gain names (``CD.F_vv``) held at zero and not fitted — terms a structure selection
    dropped (:attr:`aerosim.ident.selection.SelectionReport.dropped`).
    ``blas_threads`` caps the BLAS threads (None: as the machine has); on these small matrices one
    thread is the faster (51 s against 77 s on 2 cores, measured)."""
    drop = frozenset(drop)
    unknown = sorted(drop - set(prior.gain_names))
    if unknown:
        raise AerosimError(f"cannot drop {', '.join(unknown)}: not gains of the parameter set")
    if blas_threads is None:
        return _fit_preflight(db, prior, shapes, starts, seed, progress, regularise, drop)
    with threadpool_limits(limits=blas_threads, user_api="blas"):
        return _fit_preflight(db, prior, shapes, starts, seed, progress, regularise, drop)


def _fit_preflight(db, prior, shapes, starts, seed, progress, regularise=True, drop=frozenset()):
    t_all = time.perf_counter()
    params = prior.copy()
    for name in drop:
        gi = params.gain_names.index(name)
        params.values[gi, 0] = params.values[gi, 6] = 0.0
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
        names = _stage_parameters(params, stage, bases, shapes, well_posed=regularise, drop=drop)
        t0 = time.perf_counter()
        if regularise:
            budget = dict(max_nfev=MAX_NFEV, prior_std=SHAPE_PRIOR_STD, prior=prior)
        else:
            budget = dict(max_nfev=600 if stage == "static" else 200)
        cost = nfev = 0
        converged = True
        # the cost is a sum over coefficients whose gains are disjoint: the MAP fit fits each alone
        # (faster to converge); the plain fit keeps its joint form, which the shipped set came from
        groups = [(c,) for c in coefs] if regularise else [coefs]
        for group in groups:
            mine = [n for n in names if n.split(".", 1)[0] in group]
            if not mine:
                continue
            res = _fit_stage(params, states_all, C_db, rows, None if stage == "static" else base[rows],
                             group, mine, starts if stage == "static" else 1, rng, **budget)
            params = res[0]
            cost, nfev, converged = cost + res[1], nfev + res[2], converged and res[4]
        stage_results.append(StageResult(stage, names, len(rows), cost, nfev, starts if stage == "static" else 1,
                                         time.perf_counter() - t0, converged=converged))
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


def _fit_stage(params, states_all, C_db, rows, base_rows, coefs, names, starts, rng, max_nfev=200,
               prior_std=None, prior=None):
    """Fit ``names`` to one stage's rows. With ``prior_std`` (shape parameter -> 1-sigma) the cost
    is the maximum a posteriori one: data residuals in units of :data:`DATABASE_SIGMA`, plus each
    fitted shape parameter's distance from its value in ``prior`` in its sigma; tolerances are
    then :data:`TOLERANCE`. Returns (fitted set, cost, evaluations, starts, converged)."""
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

    data_unit = DATABASE_SIGMA if prior_std is not None else 1.0
    reg = [k for k, (_, p) in enumerate(idx) if prior_std is not None and PARAM_NAMES[p] in prior_std]
    reg = np.array(reg, dtype=int)
    reg_sigma = np.array([prior_std[PARAM_NAMES[idx[k][1]]] for k in reg]) if len(reg) else np.zeros(0)
    reg_centre = (np.array([(prior if prior is not None else params).values[idx[k][0], idx[k][1]] for k in reg])
                  if len(reg) else np.zeros(0))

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
        return StructuredAeroModel(trial, validate=False)  # the rows x changes are checked above

    def resid(x):
        m = model_of(x)
        if m is None:
            return np.full(target.size + len(reg), 1e3 / data_unit)
        pred = m.coefficients(s_row).as_array()[:, ci]
        if s_base is not None:
            pred = pred - m.coefficients(s_base).as_array()[:, ci]
        return np.concatenate([((pred - target) / (scale * data_unit)).ravel(), (x[reg] - reg_centre) / reg_sigma])

    def jac(x):
        J_reg = np.zeros((len(reg), len(names)))
        J_reg[np.arange(len(reg)), reg] = 1.0 / reg_sigma
        m = model_of(x)
        if m is None:
            return np.vstack([np.zeros((target.size, len(names))), J_reg])
        J = m.jacobian(s_row, names).dense()[:, ci, :]
        if s_base is not None:
            J = J - m.jacobian(s_base, names).dense()[:, ci, :]
        return np.vstack([(J / (scale * data_unit)[None, :, None]).reshape(target.size, len(names)), J_reg])

    params.validate("preflight stage start")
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
        tol = TOLERANCE if prior_std is not None else 1e-10
        r = least_squares(resid, start, jac=jac, bounds=(lower, upper), method="trf", x_scale="jac",
                          max_nfev=max_nfev, ftol=tol, xtol=tol, gtol=tol)
        nfev += r.nfev
        if best is None or r.cost < best.cost:
            best = r
    return with_x(best.x), float(best.cost), nfev, starts, bool(best.status > 0)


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

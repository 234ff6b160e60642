"""Structure selection for the preflight fit: which further terms a database needs, per coefficient.

The paper's catalog (Eq. 14-30) fits FTB1; another vehicle's database may need the series of Eq. 20
in the direction cosines u = cos(alpha) cos(beta), v = sin(beta), w = sin(alpha) cos(beta) carried
further (a sideslip derivative cubic in alpha is v w^3 ...). :func:`select_terms` chooses them per
coefficient by forward selection with a backward check, on two measures a practitioner would ask
for:

* **held-out database error** — the coefficient's basis with a free gain at every Mach breakpoint
  (the basis limit of :mod:`aerosim.ident.limits`), fitted on all but one fold of the database's
  alpha breakpoints and scored on the fold left out (:data:`FOLDS` interleaved folds): a term that
  only bends the fit between the points it was fitted to does not lower it;
* **the Cramér-Rao bound of the new gain** — its least-squares standard error at each Mach
  breakpoint, relative to its value; the median over Mach must be at most
  :data:`MAX_RELATIVE_CRB` (the gain is determined by the database, not by its noise or misfit).

At each step the candidate (a monomial of degree <= :data:`MAX_DEGREE` that keeps the coefficient's
symmetry in beta, :func:`aerosim.catalog.check_term`, and is not already in the span of the
coefficient's basis) that lowers the held-out RMS error most is added, if it lowers it by at least
:data:`MIN_GAIN` of its value and passes the bound. Selection stops when the held-out max error is
within :data:`TARGET_SHARE` of the paper's bound (room for the Mach law's own error), when nothing
helps, or after :data:`MAX_ADDED` terms; then every added term is tried out again and dropped if the
others do as well without it. A term of the paper's is dropped (its gain held at zero in the fit,
:attr:`SelectionReport.dropped`) when the database does not determine it — its median relative
Cramér-Rao bound above :data:`MAX_RELATIVE_CRB` — and the others, without it, leave the held-out RMS
within :data:`DROP_TOLERANCE`; a term the database does not excite at all (the alpha-dot ones) is
left for the flight.

The Mach law: where one Eq. 16 per gain, fitted to each gain's per-Mach least-squares values, leaves
the coefficient beyond :data:`MACH_GATE` of its bound, the gains that two Eq. 16 features follow
better get a second one (``<basis>#2``, :data:`MAX_SECOND` per coefficient). The selected terms go
into the fit of :func:`aerosim.ident.preflight.fit_preflight` through ``[model.terms]``, which starts
from those per-Mach fits (:meth:`SelectionReport.apply`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np

from ..adb import AeroDatabase
from ..aero import StructuredAeroModel
from ..catalog import COEFFICIENTS, SECOND_FEATURE, check_term, is_extension
from ..params import ParameterSet
from .limits import MACH_TOLERANCE, PAPER_BOUNDS_PCT

#: Interleaved folds of the alpha breakpoints for the held-out error.
FOLDS = 4
#: Highest degree of a candidate monomial.
MAX_DEGREE = 4
#: A candidate must lower the held-out RMS error by at least this share of it.
MIN_GAIN = 0.10
#: Largest median relative Cramér-Rao bound (sigma / |gain|) of a new gain over the Mach breakpoints.
MAX_RELATIVE_CRB = 0.10
#: Selection stops once the held-out max error is within this share of the paper's bound.
TARGET_SHARE = 0.5
#: At most this many terms added to one coefficient.
MAX_ADDED = 4
#: The Mach law is judged on a database with at least this many Mach breakpoints, by the fit of Eq. 16
#: to every breakpoint: held out over Mach breakpoints, a transonic feature one or two breakpoints
#: wide (the database's spacing near Mach 1) is predicted by neither one nor two features, so the
#: held-out error cannot tell them apart; the coefficient gate below and the achieved fit decide ...
MIN_MACH_BREAKPOINTS = 6
#: ... it is tried on a coefficient only when one Eq. 16 per gain, fitted to the gains' per-Mach
#: values, leaves the coefficient further from the database than this share of the bound ...
MACH_GATE = 0.75
#: ... a gain gets a second transonic feature when one Eq. 16 misses its per-Mach values by more
#: than this share of the bound (weighted by its basis's size) and two features do better ...
MACH_SHARE = 0.5
#: ... at most this many per coefficient ...
MAX_SECOND = 2
#: ... fitted with per-Mach values in units of this share of their range (MAP, the shape prior).
LAW_SIGMA = 0.01
#: Evaluation cap of one such fit (19 Mach values, 12 or 24 parameters: converged well before).
LAW_NFEV = 500
#: Seeded restarts of a two-feature fit, and their seed.
LAW_RESTARTS = 8
LAW_SEED = 0
#: An added term is dropped again when the others, without it, leave the held-out RMS within this factor.
DROP_TOLERANCE = 1.02
#: A candidate whose column is within this relative distance of the span of the basis is dependent
#: (u^2 + v^2 + w^2 = 1 makes some monomials sums of others).
DEPENDENT = 1e-6


@dataclass
class Step:
    """One decision of the selection for one coefficient."""

    action: str              # "add", "drop", "keep" or "stop"
    term: str                # the monomial key ("vwww"), or "" for a stop
    heldout_max_pct: float   # held-out max error after the decision [% of range]
    heldout_rms_pct: float
    relative_crb: float      # median sigma / |gain| over Mach of the term (nan for a stop)
    reason: str


@dataclass
class SelectionReport:
    """The chosen further terms per coefficient and how each was chosen."""

    terms: dict[str, tuple[str, ...]]
    start_max_pct: dict[str, float]
    start_rms_pct: dict[str, float]
    steps: dict[str, list[Step]] = field(default_factory=dict)
    #: The paper's gains dropped per coefficient (held at zero by the fit: ``fit_preflight(drop=...)``).
    dropped: dict[str, tuple[str, ...]] = field(default_factory=dict)
    #: Starting Eq. 16 parameters (gain name -> 12 values) of every static gain: one Eq. 16 (two for a
    #: doubled basis) fitted to the gain's per-Mach least-squares values with the chosen basis, which
    #: puts the staged fit near its optimum where the prior's shapes are far from the database's.
    starts: dict[str, np.ndarray] = field(default_factory=dict)

    def apply(self, params: ParameterSet) -> ParameterSet:
        """``params`` with the chosen terms after its own, their gains (and those of the coefficients
        they join) starting from :attr:`starts`: the structure and start of the preflight fit."""
        terms = {c: tuple(params.terms.get(c, ())) + tuple(self.terms.get(c, ()))
                 for c in COEFFICIENTS if params.terms.get(c) or self.terms.get(c)}
        out = params.extended(terms=terms, std=0.0) if self.terms else params.copy()
        from .preflight import SHAPE_BOUNDS
        from ..mach import PARAM_NAMES

        lo = np.array([SHAPE_BOUNDS.get(n, (-np.inf, np.inf))[0] for n in PARAM_NAMES])
        hi = np.array([SHAPE_BOUNDS.get(n, (-np.inf, np.inf))[1] for n in PARAM_NAMES])
        for name, x in self.starts.items():
            out.values[out.gain_names.index(name)] = np.clip(x, lo, hi)
        for name in self.dropped_gains:
            gi = out.gain_names.index(name)
            out.values[gi, 0] = out.values[gi, 6] = 0.0
        return out

    @property
    def dropped_gains(self) -> tuple[str, ...]:
        """Every dropped gain's name (``CD.F_vv``), for ``fit_preflight(drop=...)``."""
        return tuple(g for c in COEFFICIENTS for g in self.dropped.get(c, ()))

    def final(self, c: str) -> tuple[float, float]:
        """Held-out (max, RMS) error of coefficient ``c`` with its chosen terms [% of range]."""
        kept = [s for s in self.steps.get(c, []) if s.action in ("add", "drop", "keep")]
        return (kept[-1].heldout_max_pct, kept[-1].heldout_rms_pct) if kept else (self.start_max_pct[c],
                                                                                     self.start_rms_pct[c])

    def markdown(self) -> str:
        lines = ["| coefficient | held-out max / RMS before [%] | terms chosen | paper's terms dropped | "
                 "held-out max / RMS after [%] | why it stopped |", "|---|---:|---|---|---:|---|"]
        for c in COEFFICIENTS:
            after = self.final(c)
            stop = next((s.reason for s in self.steps.get(c, []) if s.action == "stop"), "")
            lines.append(f"| {c} | {self.start_max_pct[c]:.2f} / {self.start_rms_pct[c]:.2f} | "
                         f"{', '.join(self.terms.get(c, ())) or '—'} | {', '.join(self.dropped.get(c, ())) or '—'} | "
                         f"{after[0]:.2f} / {after[1]:.2f} | {stop} |")
        lines += ["", "Each decision (held-out error after it; relative Cramér-Rao bound of the term's gain, median "
                  "over Mach):", "", "| coefficient | decision | term | held-out max / RMS [%] | σ/|gain| | reason |",
                  "|---|---|---|---:|---:|---|"]
        for c in COEFFICIENTS:
            for s in self.steps.get(c, []):
                crb = "" if not np.isfinite(s.relative_crb) else f"{s.relative_crb:.3g}"
                lines.append(f"| {c} | {s.action} | {s.term or '—'} | {s.heldout_max_pct:.2f} / "
                             f"{s.heldout_rms_pct:.2f} | {crb} | {s.reason} |")
        return "\n".join(lines)

    def toml(self) -> str:
        """The ``[model.terms]`` table of vehicle.toml that holds the chosen terms."""
        body = "\n".join(f'{c} = [{", ".join(chr(34) + k + chr(34) for k in ks)}]' for c, ks in self.terms.items())
        return "[model.terms]\n" + body + "\n"

    def as_dict(self) -> dict:
        return {c: {"terms": list(self.terms.get(c, ())), "dropped": list(self.dropped.get(c, ())),
                    "heldout_before_pct": {"max": round(self.start_max_pct[c], 4), "rms": round(self.start_rms_pct[c], 4)},
                    "heldout_after_pct": dict(zip(("max", "rms"), (round(x, 4) for x in self.final(c)))),
                    "steps": [{"action": s.action, "term": s.term, "heldout_max_pct": round(s.heldout_max_pct, 4),
                               "heldout_rms_pct": round(s.heldout_rms_pct, 4),
                               "relative_crb": None if not np.isfinite(s.relative_crb) else round(s.relative_crb, 5),
                               "reason": s.reason} for s in self.steps.get(c, [])]}
                for c in COEFFICIENTS}


def candidate_terms(coefficient: str, present: tuple[str, ...] = ()) -> list[str]:
    """Every monomial in u, v, w of degree 1..:data:`MAX_DEGREE` that :func:`check_term` accepts for
    ``coefficient`` (its symmetry in beta, not the paper's), less those in ``present``."""
    out = []
    for degree in range(1, MAX_DEGREE + 1):
        for combo in itertools.combinations_with_replacement("uvw", degree):
            key = "".join(combo)
            try:
                key = check_term(coefficient, key)
            except ValueError:
                continue
            if key not in present and key not in out:
                out.append(key)
    return out


def _mach_groups(mach: np.ndarray) -> list[np.ndarray]:
    order = np.argsort(mach, kind="stable")
    return np.split(order, np.flatnonzero(np.diff(mach[order]) > MACH_TOLERANCE) + 1)


def _folds(alpha: np.ndarray, folds: int) -> np.ndarray:
    """Fold number of each row: the database's distinct alpha values dealt round-robin."""
    levels = np.unique(np.round(alpha, 9))
    return np.searchsorted(levels, np.round(alpha, 9)) % folds


class _Scorer:
    """Held-out error and Cramér-Rao bound of one coefficient's basis columns, per Mach breakpoint."""

    def __init__(self, B: np.ndarray, y: np.ndarray, span: float, groups, fold, folds: int):
        self.B, self.y, self.span, self.groups, self.fold, self.folds = B, y, span, groups, fold, folds

    def heldout(self, cols: list[int]) -> tuple[float, float]:
        err = np.zeros_like(self.y)
        for rows in self.groups:
            A = self.B[np.ix_(rows, cols)]
            used = np.any(A != 0.0, axis=0)
            if not used.any():
                err[rows] = -self.y[rows]
                continue
            A = A[:, used]
            for k in range(self.folds):
                test = self.fold[rows] == k
                if not test.any():
                    continue
                train = ~test
                if train.sum() < A.shape[1]:
                    train = np.ones_like(test)   # too few rows at this Mach to hold any out
                a, *_ = np.linalg.lstsq(A[train], self.y[rows][train], rcond=None)
                err[rows[test]] = A[test] @ a - self.y[rows][test]
        pct = 100 * err / self.span
        return float(np.max(np.abs(pct))), float(np.sqrt(np.mean(pct ** 2)))

    def per_mach(self, cols: list[int], mach: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The Mach breakpoints and each column's least-squares gain at each (NaN where unused)."""
        M = np.array([float(np.mean(mach[rows])) for rows in self.groups])
        out = np.full((len(self.groups), len(cols)), np.nan)
        for i, rows in enumerate(self.groups):
            A = self.B[np.ix_(rows, cols)]
            used = np.any(A != 0.0, axis=0)
            a, *_ = np.linalg.lstsq(A[:, used], self.y[rows], rcond=None)
            out[i, used] = a
        return M, out

    def relative_crb(self, cols: list[int], j: int) -> float:
        """Median over Mach of sigma/|gain| of column ``j`` (least squares on every row at that Mach)."""
        ratios = []
        for rows in self.groups:
            A = self.B[np.ix_(rows, cols)]
            used = np.any(A != 0.0, axis=0)
            k = cols.index(j)
            if not used[k]:
                continue
            A = A[:, used]
            kk = int(np.sum(used[:k]))
            a, *_ = np.linalg.lstsq(A, self.y[rows], rcond=None)
            dof = max(len(rows) - A.shape[1], 1)
            s2 = float(np.sum((A @ a - self.y[rows]) ** 2)) / dof
            cov = s2 * np.linalg.pinv(A.T @ A)
            ratios.append(np.sqrt(max(cov[kk, kk], 0.0)) / max(abs(a[kk]), 1e-300))
        return float(np.median(ratios)) if ratios else float("inf")

    def dependent(self, cols: list[int], j: int) -> bool:
        """Whether column ``j`` lies in the span of ``cols`` at every Mach breakpoint."""
        for rows in self.groups:
            A, b = self.B[np.ix_(rows, cols)], self.B[rows, j]
            if not np.any(b):
                continue
            x, *_ = np.linalg.lstsq(A, b, rcond=None)
            if np.linalg.norm(A @ x - b) > DEPENDENT * np.linalg.norm(b):
                return False
        return True


def select_terms(db: AeroDatabase, params: ParameterSet, bounds: dict[str, float] = PAPER_BOUNDS_PCT,
                 coefficients: tuple[str, ...] = COEFFICIENTS, folds: int = FOLDS,
                 mach_law: bool = True) -> SelectionReport:
    """Choose further terms per coefficient for ``params``'s catalog on ``db`` (module docstring).

    Returns the report; its ``terms`` (coefficient -> monomials, after any the set already has) go
    to :meth:`ParameterSet.extended` and vehicle.toml's ``[model.terms]``."""
    candidates = {c: candidate_terms(c, params.terms.get(c, ())) for c in coefficients}
    wide = params.extended(terms={c: tuple(params.terms.get(c, ())) + tuple(candidates.get(c, ()))
                                  for c in COEFFICIENTS if params.terms.get(c) or candidates.get(c)}, std=0.0)
    states = db.states()
    B = StructuredAeroModel(wide).basis(states)
    C = db.coefficients()
    groups = _mach_groups(states.mach)
    fold = _folds(states.alpha, folds)
    catalog = wide.catalog
    report = SelectionReport({}, {}, {})
    for c in COEFFICIENTS:
        ci = COEFFICIENTS.index(c)
        span = max(float(np.ptp(C[:, ci])), 1e-12)
        scorer = _Scorer(B, C[:, ci], span, groups, fold, folds)
        mine = {t.basis: j for j, t in enumerate(catalog) if t.coefficient == c}
        base = [j for j, t in enumerate(catalog) if t.coefficient == c and t.basis not in candidates.get(c, ())]
        start = scorer.heldout(base)
        report.start_max_pct[c], report.start_rms_pct[c] = start
        if c not in coefficients:
            continue
        chosen: list[str] = []
        current = start
        steps: list[Step] = []
        target = TARGET_SHARE * bounds[c]
        while True:
            if current[0] <= target:
                steps.append(Step("stop", "", *current, float("nan"),
                                  f"held-out max {current[0]:.2f} % within {TARGET_SHARE:g} x the {bounds[c]:g} % bound"))
                break
            if len(chosen) >= MAX_ADDED:
                steps.append(Step("stop", "", *current, float("nan"), f"{MAX_ADDED} terms added"))
                break
            cols = base + [mine[k] for k in chosen]
            trials = []
            for key in candidates[c]:
                if key in chosen or scorer.dependent(cols, mine[key]):
                    continue
                trials.append((scorer.heldout(cols + [mine[key]]), key))
            if not trials:
                steps.append(Step("stop", "", *current, float("nan"), "no independent candidate left"))
                break
            (best, key) = min(trials, key=lambda t: t[0][1])
            if best[1] > (1.0 - MIN_GAIN) * current[1]:
                steps.append(Step("stop", "", *current, float("nan"),
                                  f"nothing lowers the held-out RMS by {100 * MIN_GAIN:g} % (best {key}: "
                                  f"{current[1]:.3f} -> {best[1]:.3f} %)"))
                break
            crb = scorer.relative_crb(cols + [mine[key]], mine[key])
            if crb > MAX_RELATIVE_CRB:
                steps.append(Step("stop", key, *best, crb, f"best candidate {key}'s gain is not determined "
                                  f"(σ/|gain| {crb:.2g} > {MAX_RELATIVE_CRB:g})"))
                break
            chosen.append(key)
            previous, current = current, best
            steps.append(Step("add", key, *best, crb, f"held-out RMS {previous[1]:.3f} -> {best[1]:.3f} %"))
        for key in list(chosen):   # backward check: a term the later ones made redundant goes
            if len(chosen) < 2:
                break
            rest = [k for k in chosen if k != key]
            without = scorer.heldout(base + [mine[k] for k in rest])
            if without[1] <= DROP_TOLERANCE * current[1]:
                chosen, current = rest, without
                steps.append(Step("drop", key, *without, float("nan"), "the other added terms do as well without it"))
        cols = base + [mine[k] for k in chosen]
        for j in [j for j in base if not is_extension(catalog[j])]:   # the paper's own terms
            if len(cols) < 2 or not np.any(B[:, j]):
                continue   # not excited by the database: left for the flight
            crb = scorer.relative_crb(cols, j)
            rest = [k for k in cols if k != j]
            without = scorer.heldout(rest)
            if crb > MAX_RELATIVE_CRB and without[1] <= DROP_TOLERANCE * current[1]:
                cols, current = rest, without
                report.dropped[c] = report.dropped.get(c, ()) + (catalog[j].name,)
                steps.append(Step("drop", catalog[j].basis, *without, crb,
                                  f"the paper's {catalog[j].name} is not determined by the database (σ/|gain| "
                                  f"{crb:.2g} > {MAX_RELATIVE_CRB:g}) and the others do as well without it"))
        base = [j for j in base if catalog[j].name not in report.dropped.get(c, ())]
        report.steps[c] = steps
        if chosen:
            report.terms[c] = tuple(k for k in candidates[c] if k in chosen)
        if mach_law:
            cols = base + [mine[k] for k in chosen]
            doubled = _second_features(scorer, catalog, cols, states.mach, B, bounds[c])
            for key, e1, e2 in doubled:
                steps.append(Step("add", key + SECOND_FEATURE, *scorer.heldout(cols), float("nan"),
                                  f"one Eq. 16 follows this gain's per-Mach values to {e1:.2f} %, "
                                  f"two features to {e2:.2f} %"))
            if doubled:
                report.terms[c] = report.terms.get(c, ()) + tuple(k + SECOND_FEATURE for k, _, _ in doubled)
        final = {c: tuple(params.terms.get(c, ())) + report.terms.get(c, ())}
        report.starts.update(_starts(scorer, catalog, base + [mine[k] for k in chosen], states.mach, c,
                                     params.extended(terms=final, std=0.0).catalog if final[c] else params.catalog,
                                     report.terms.get(c, ())))
    return report


def _starts(scorer: "_Scorer", catalog, cols: list[int], mach: np.ndarray, c: str, final_catalog,
            terms: tuple[str, ...]) -> dict[str, np.ndarray]:
    """One Eq. 16 per monomial gain of ``cols`` (two where its basis is doubled in ``terms``) fitted to
    the gain's per-Mach values: gain name -> 12 parameters."""
    from ..catalog import monomial_powers

    M, per_mach = scorer.per_mach(cols, mach)
    out = {}
    for j, col in enumerate(cols):
        t = catalog[col]
        if monomial_powers(t.basis) is None or np.isnan(per_mach[:, j]).any():
            continue
        x = _fit_law(M, per_mach[:, j], 1)
        out[t.name] = x
        if t.basis + SECOND_FEATURE in terms:
            x2 = _fit_law(M, per_mach[:, j], 2, start=x)
            second = next(u for u in final_catalog if u.coefficient == c and u.basis == t.basis and u.name != t.name)
            out[t.name], out[second.name] = x2[:12], x2[12:]
    return out


def _fit_law(mach: np.ndarray, g: np.ndarray, features: int, start: np.ndarray | None = None) -> np.ndarray:
    """Eq. 16 (``features`` copies summed) fitted to per-Mach gain values, MAP with the shape prior."""
    from scipy.optimize import least_squares

    from ..mach import NEUTRAL_SHAPE, PARAM_NAMES, mach_function, mach_function_jacobian
    from .preflight import SHAPE_BOUNDS, SHAPE_PRIOR_STD

    one = np.array([NEUTRAL_SHAPE.get(n, 0.0) for n in PARAM_NAMES])
    one[[0, 6]] = np.mean(g)
    x0 = np.tile(one, features)
    if features > 1:
        x0[12 * 1 + 0] = x0[12 * 1 + 6] = 0.0
    if start is not None:
        x0[:12] = start
    lo = np.tile([SHAPE_BOUNDS.get(n, (-np.inf, np.inf))[0] for n in PARAM_NAMES], features)
    hi = np.tile([SHAPE_BOUNDS.get(n, (-np.inf, np.inf))[1] for n in PARAM_NAMES], features)
    shape = np.isfinite(lo)
    centre = np.tile(one, features)
    sigma = np.tile([SHAPE_PRIOR_STD.get(n, np.inf) for n in PARAM_NAMES], features)
    unit = max(float(np.ptp(g)), float(np.max(np.abs(g))) * 1e-3, 1e-12) * LAW_SIGMA

    J_prior = np.zeros((int(shape.sum()), x0.size))
    J_prior[np.arange(int(shape.sum())), np.flatnonzero(shape)] = 1.0 / sigma[shape]

    def resid(x):
        F = mach_function(mach, x.reshape(features, 12)).sum(axis=1)
        return np.concatenate([(F - g) / unit, (x[shape] - centre[shape]) / sigma[shape]])

    def jac(x):
        _, dF = mach_function_jacobian(mach, x.reshape(features, 12))   # (N, features, 12)
        return np.vstack([dF.reshape(len(mach), -1) / unit, J_prior])

    best = least_squares(resid, np.clip(x0, lo, hi), jac=jac, bounds=(lo, hi), max_nfev=LAW_NFEV, x_scale="jac")
    if features > 1:   # the added feature starts at zero, where its shapes have no gradient: seeded restarts
        rng = np.random.default_rng(LAW_SEED)
        bounded = np.isfinite(lo) & np.isfinite(hi)
        bounded[:12] = False
        for _ in range(LAW_RESTARTS):
            x = best.x.copy() if start is None else x0.copy()
            x[bounded] = np.clip(x[bounded] + rng.normal(0, 0.25, bounded.sum()) * (hi - lo)[bounded],
                                 lo[bounded], hi[bounded])
            x[12::12][:features - 1] = rng.normal(0, 0.5) * np.ptp(g)
            x[18::12][:features - 1] = rng.normal(0, 0.5) * np.ptp(g)
            r = least_squares(resid, np.clip(x, lo, hi), jac=jac, bounds=(lo, hi), max_nfev=LAW_NFEV, x_scale="jac")
            if r.cost < best.cost:
                best = r
    return best.x


def _law_error(mach: np.ndarray, g: np.ndarray, features: int) -> float:
    """Largest error of Eq. 16 (``features`` copies) fitted to the per-Mach values ``g``."""
    from ..mach import mach_function

    x = _fit_law(mach, g, 1)
    if features > 1:
        x = _fit_law(mach, g, features, start=x)
    return float(np.max(np.abs(mach_function(mach, x.reshape(features, 12)).sum(axis=1) - g)))


def _second_features(scorer: "_Scorer", catalog, cols: list[int], mach: np.ndarray, B: np.ndarray,
                     bound: float) -> list[tuple[str, float, float]]:
    """The bases whose gain one Eq. 16 cannot follow in Mach and two features can, the largest gain
    first, at most :data:`MAX_SECOND`: (basis, error with one feature, with two) in % of the
    coefficient's range (:data:`MIN_MACH_BREAKPOINTS` says why not held out)."""
    from ..catalog import monomial_powers
    from ..mach import mach_function

    if len(scorer.groups) < MIN_MACH_BREAKPOINTS:
        return []
    M, per_mach = scorer.per_mach(cols, mach)
    # the gate: the coefficient rebuilt from one Eq. 16 per gain (fitted to its per-Mach values)
    smooth = np.zeros_like(scorer.y)
    for j, col in enumerate(cols):
        if np.isnan(per_mach[:, j]).any():
            continue
        F = mach_function(mach, _fit_law(M, per_mach[:, j], 1))
        smooth += F * B[:, col]
    if 100 * np.max(np.abs(smooth - scorer.y)) / scorer.span <= MACH_GATE * bound:
        return []
    out = []
    for j, col in enumerate(cols):
        t = catalog[col]
        if monomial_powers(t.basis) is None or np.isnan(per_mach[:, j]).any():
            continue
        weight = float(np.max(np.abs(B[:, col]))) * 100.0 / scorer.span
        g = per_mach[:, j]
        e1 = _law_error(M, g, 1) * weight
        if e1 <= MACH_SHARE * bound:
            continue
        e2 = _law_error(M, g, 2) * weight
        if e2 <= (1.0 - MIN_GAIN) * e1:
            out.append((t.basis, e1, e2))
    out.sort(key=lambda x: x[2] - x[1])
    return out[:MAX_SECOND]

"""Which effect: fit each candidate, score it on held-out data, test it against the noise.

Each candidate's parameters are fitted by output error — the windowed replay's scaled residuals,
all channels at once — with Gauss-Newton steps on finite-difference sensitivities, bounded
(scipy's ``lsq_linear``) and with step halving; the base parameters are held.

Scores are out-of-sample. With one flight and no split time the folds are interleaved time blocks
(``block_s``, alternating A/B across the whole segment): the candidate is fitted on A and predicts
B, then fitted on B and predicts A, so every regime and every event is in both folds. With a split
time the fit uses the data before it and the score the data after; with a second flight, the fit
uses the first and the score the second.

    score = 1 - J_heldout(candidate) / J_heldout(base),   J = sum of squared scaled residuals

and significance is a partial F test on the held-out residuals with the number of independent
samples reduced for their colour (N_eff = sum over runs of n (1 - rho) / (1 + rho), rho the lag-1
autocorrelation of the base residual), at level ``alpha`` divided by the number of candidates
(Bonferroni); a candidate must also remove at least ``min_score`` of the held-out gap to count, and
none of its parameters may sit at a physical bound (a hypothesis that needs a non-physical value is
taken as absorbing something else).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import lsq_linear
from scipy.stats import f as f_dist

from .candidates import Candidate, Context
from .engine import Augmentation, GapReplay


class Problem:
    """One or more replays (flights) seen as one residual vector."""

    def __init__(self, engines: list[GapReplay]):
        self.engines = engines
        self.vehicle = engines[0].vehicle
        self.time = np.concatenate([e.row_time for e in engines])
        self.channel = np.concatenate([e.row_channel for e in engines])
        self.flight = np.concatenate([np.full(e.row_time.size, i) for i, e in enumerate(engines)])
        names = {c: i for i, c in enumerate(dict.fromkeys(self.channel))}
        self.run_id = np.concatenate([i * 100000 + e.row_window * 100 + np.array([names[c] for c in e.row_channel])
                                      for i, e in enumerate(engines)])
        self.scale = np.concatenate([e.row_scale for e in engines])
        self.measured = np.concatenate([e.meas_vector for e in engines])
        self.evaluations = 0

    def residual(self, aug: Augmentation | None) -> np.ndarray:
        """Scaled residuals of the base models (each engine's) plus ``aug``."""
        self.evaluations += 1
        return np.concatenate([e.residual(aug) for e in self.engines])

    def set_base(self, aug: Augmentation) -> None:
        for e in self.engines:
            e.set_base(aug)
        self.scale = np.concatenate([e.row_scale for e in self.engines])

    def simulated(self, r: np.ndarray) -> np.ndarray:
        """Simulated channel values (SI) from a scaled residual vector."""
        return r * self.scale + self.measured

    def effective_samples(self, r: np.ndarray, rows: np.ndarray) -> float:
        """Independent samples among ``rows`` of residual ``r``, for its lag-1 colour."""
        n_eff = 0.0
        for rid in np.unique(self.run_id[rows]):
            x = r[rows & (self.run_id == rid)]
            if x.size < 4:
                n_eff += x.size
                continue
            x = x - x.mean()
            den = float(np.dot(x, x))
            rho = float(np.dot(x[1:], x[:-1]) / den) if den > 0 else 0.0
            rho = min(max(rho, 0.0), 0.995)
            n_eff += x.size * (1 - rho) / (1 + rho)
        return max(n_eff, 1.0)


@dataclass
class Folds:
    """Which rows each fit uses and which it predicts."""

    kind: str                       # "blocks", "split" or "flight"
    pairs: list[tuple[np.ndarray, np.ndarray]]
    description: str

    @property
    def heldout(self) -> np.ndarray:
        out = np.zeros_like(self.pairs[0][1])
        for _, test in self.pairs:
            out |= test
        return out


def make_folds(problem: Problem, segment: tuple[float, float], split_s: float | None = None,
               block_s: float = 1.0) -> Folds:
    if len(problem.engines) > 1:
        fit, test = problem.flight == 0, problem.flight == 1
        return Folds("flight", [(fit, test)], "fitted on the first flight, scored on the second")
    if split_s is not None:
        fit, test = problem.time < split_s, problem.time >= split_s
        return Folds("split", [(fit, test)], f"fitted before t = {split_s:g} s, scored after")
    a = np.floor((problem.time - segment[0]) / block_s).astype(int) % 2 == 0
    return Folds("blocks", [(a, ~a), (~a, a)],
                 f"2-fold cross-validation over interleaved {block_s:g}-s blocks")


@dataclass
class Fit:
    theta: np.ndarray
    residual: np.ndarray
    cost: float
    std: np.ndarray
    iterations: int
    converged: bool


def fit_candidate(problem: Problem, cand: Candidate, x0: np.ndarray,
                  rows: np.ndarray, lower: np.ndarray, upper: np.ndarray, max_iter: int = 5,
                  r0: np.ndarray | None = None, active: np.ndarray | None = None) -> Fit:
    """Bounded Gauss-Newton on the scaled replay residuals of ``rows`` (``active``: which vary)."""
    v = problem.vehicle

    def res(theta):
        return problem.residual(cand.augmentation(theta, v))

    theta = np.clip(np.asarray(x0, float), lower, upper)
    r = res(theta) if r0 is None else r0
    cost = float(np.sum(r[rows] ** 2))
    S = np.zeros((r.size, theta.size))
    active = np.ones(theta.size, bool) if active is None else np.asarray(active, bool)
    lo_step = np.where(active, lower, theta)
    hi_step = np.where(active, upper, theta)
    converged, it = False, 0
    for it in range(1, max_iter + 1):
        for j, h in enumerate(cand.steps):
            if not active[j]:
                continue
            hj = h if theta[j] + h <= upper[j] else -h
            t2 = theta.copy()
            t2[j] += hj
            S[:, j] = (res(t2) - r) / hj
        A, b = S[rows], -r[rows]
        norms = np.linalg.norm(A, axis=0)
        norms[norms == 0] = 1.0
        lb, ub = (lo_step - theta) * norms, (hi_step - theta) * norms
        ub = np.where(ub <= lb, lb + 1e-12, ub)
        sol = lsq_linear(A / norms, b, bounds=(lb, ub), method="bvls")
        d = sol.x / norms
        lam, accepted = 1.0, False
        for _ in range(4):
            tn = np.clip(theta + lam * d, lower, upper)
            rn = res(tn)
            cn = float(np.sum(rn[rows] ** 2))
            if cn < cost:
                accepted = True
                break
            lam *= 0.5
        if not accepted:
            converged = True
            break
        gain = (cost - cn) / max(cost, 1e-12)
        theta, r, cost = tn, rn, cn
        if gain < 2e-3:
            converged = True
            break
    A = S[rows]
    n = int(rows.sum())
    n_eff = problem.effective_samples(r, rows)
    try:
        cov = np.linalg.pinv(A.T @ A) * cost / max(n - theta.size, 1) * n / n_eff
        std = np.sqrt(np.clip(np.diag(cov), 0, None))
    except np.linalg.LinAlgError:
        std = np.full(theta.size, np.nan)
    return Fit(theta, r, cost, std, it, converged)


def _best_start(problem, cand, ctx, rows, lower, upper) -> np.ndarray:
    """The candidate's starting point: of its alternatives, the best once its amplitudes are fitted."""
    starts = [np.clip(x, lower, upper) for x in cand.starts(ctx)]
    mask = cand.linear_mask
    if not mask.any():
        return starts[0]
    fits = [fit_candidate(problem, cand, x, rows, lower, upper, max_iter=1, active=mask) for x in starts]
    return min(fits, key=lambda f: f.cost).theta


@dataclass
class Score:
    """One candidate's fitted values, held-out score and significance."""

    name: str
    acts_on: str
    parameters: dict[str, float] = field(default_factory=dict)
    std: dict[str, float] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    score: float = 0.0               # share of the held-out cost removed
    f_statistic: float = 0.0
    p_value: float = 1.0
    significant: bool = False
    heldout_cost: float = float("nan")
    base_cost: float = float("nan")
    n_effective: float = float("nan")
    fold_parameters: list[dict[str, float]] = field(default_factory=list)
    heldout_residual: np.ndarray | None = field(default=None, repr=False)
    heldout_simulated: np.ndarray | None = field(default=None, repr=False)
    evaluations: int = 0
    seconds: float = 0.0
    at_bound: list[str] = field(default_factory=list)   # fitted at a physical bound: not credible
    channel_scores: dict[str, float] = field(default_factory=dict)  # share of each channel's held-out gap removed

    def as_dict(self) -> dict:
        return {"effect": self.name, "acts_on": self.acts_on, "score": _f(self.score),
                "significant": bool(self.significant), "p_value": _f(self.p_value),
                "f_statistic": _f(self.f_statistic), "n_effective": _f(self.n_effective),
                "parameters": {k: _f(v) for k, v in self.parameters.items()},
                "std": {k: _f(v) for k, v in self.std.items()}, "units": dict(self.units),
                "fold_parameters": [{k: _f(v) for k, v in d.items()} for d in self.fold_parameters],
                "at_bound": list(self.at_bound),
                "channel_scores": {k: _f(v) for k, v in self.channel_scores.items()}, "evaluations": self.evaluations, "seconds": round(self.seconds, 3)}


def _f(x) -> float | None:
    x = float(x)
    return x if np.isfinite(x) else None


def score_candidate(problem: Problem, cand: Candidate, r_base: np.ndarray,
                    folds: Folds, ctx: Context, segment: tuple[float, float], n_tests: int,
                    alpha: float = 0.01, min_score: float = 0.1, max_iter: int = 5) -> Score:
    """Fit ``cand`` on each fold, predict the held-out rows, and test the improvement."""
    import time

    t_start = time.perf_counter()
    ev0 = problem.evaluations
    lower, upper = cand.lower.copy(), cand.upper.copy()
    for j, name in enumerate(cand.names):
        if name == "start_s":
            lower[j], upper[j] = segment[0] - 1.0, segment[1]
    held = folds.heldout
    r_held = r_base.copy()
    fold_fits = []
    start = None
    for fit_rows, test_rows in folds.pairs:
        if start is None:
            start = _best_start(problem, cand, ctx, fit_rows, lower, upper)
        fit = fit_candidate(problem, cand, start, fit_rows, lower, upper, max_iter)
        fold_fits.append(fit)
        r_held[test_rows] = fit.residual[test_rows]
        start = fit.theta
    if folds.kind == "blocks":
        mid = np.mean([f.theta for f in fold_fits], axis=0)
        final = fit_candidate(problem, cand, mid, np.ones_like(held), lower, upper, max_iter=2)
    else:
        final = fold_fits[0]
    J0 = float(np.sum(r_base[held] ** 2))
    J1 = float(np.sum(r_held[held] ** 2))
    n_eff = problem.effective_samples(r_base, held)
    p = len(cand.names)
    score = 1.0 - J1 / J0 if J0 > 0 else 0.0
    if J1 < J0 and n_eff > p + 1:
        F = ((J0 - J1) / p) / (J1 / (n_eff - p))
        pv = float(f_dist.sf(F, p, n_eff - p))
    else:
        F, pv = 0.0, 1.0
    span = upper - lower
    pinned = [n for n, x, lo, hi, w in zip(cand.names, final.theta, lower, upper, span)
              if np.isfinite(w) and w < 1e8 and (x - lo < 0.005 * w or hi - x < 0.005 * w) and not (lo < 0 < hi and x == 0)]
    significant = bool(pv < alpha / max(n_tests, 1) and score >= min_score and not pinned)
    channel_scores = {}
    for c in dict.fromkeys(problem.channel):
        sel = held & (problem.channel == c)
        j0 = float(np.sum(r_base[sel] ** 2))
        channel_scores[c] = 1.0 - float(np.sum(r_held[sel] ** 2)) / j0 if j0 > 0 else 0.0
    return Score(cand.name, cand.acts_on, dict(zip(cand.names, final.theta.tolist())),
                 dict(zip(cand.names, final.std.tolist())), {q.name: q.unit for q in cand.parameters},
                 score, float(F), pv, significant, J1, J0, n_eff,
                 [dict(zip(cand.names, f.theta.tolist())) for f in fold_fits], r_held, None,
                 problem.evaluations - ev0, time.perf_counter() - t_start, pinned, channel_scores)
